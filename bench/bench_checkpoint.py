"""Size and time of a resumable training checkpoint, against SB3's own save of the same state.

The default 4-arm ``TrainConfig`` with its replay buffer filled to each ``--transitions``
(random rows: the size and the time depend on the row count, not on the values). Our
checkpoint (tensors + the filled rows of D as ``.npz``, sha256 manifest) is written, then
verified and restored into a freshly built model; the baseline is ``model.save`` plus
``save_replay_buffer`` (pickles of the whole buffer) and their load.

    .venv/bin/python bench/bench_checkpoint.py --update-results
"""

from __future__ import annotations

import argparse
import json
import shutil
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np
import torch
from stable_baselines3 import SAC

from services.core.results import add_output_options, output_flag, output_path
from services.marl.checkpoint import config_digest, save_checkpoint
from services.marl.config import TrainConfig
from services.marl.evaluate import machine
from services.marl.train import build

NAME = "checkpoint"
"""The result's name: ``var/bench/checkpoint.json``, ``--update-results``: ``bench/results/``."""


def _fill(model: SAC, transitions: int) -> None:
    buffer = model.replay_buffer
    assert buffer is not None
    rows = min(transitions // buffer.n_envs, buffer.buffer_size)
    rng = np.random.default_rng(0)
    for name in ("observations", "next_observations", "actions", "rewards"):
        part = getattr(buffer, name)[:rows]
        part[:] = rng.random(part.shape, dtype=np.float32)
    buffer.pos, buffer.full = rows % buffer.buffer_size, rows >= buffer.buffer_size
    model.num_timesteps = transitions


def _row(config: TrainConfig, model: SAC, transitions: int, work: Path) -> dict[str, Any]:
    _fill(model, transitions)
    digest = config_digest(config.to_dict())
    t0 = time.perf_counter()
    checkpoint = save_checkpoint(model, work / "ours", tolerance=0.02, digest=digest, episodes=0)
    ours_write = time.perf_counter() - t0
    t0 = time.perf_counter()
    build(config.with_(out_dir=work / "restored"), checkpoint)
    ours_load = time.perf_counter() - t0
    t0 = time.perf_counter()
    model.save(work / "sb3.zip")
    model.save_replay_buffer(work / "sb3_buffer.pkl")
    sb3_write = time.perf_counter() - t0
    t0 = time.perf_counter()
    loaded = SAC.load(work / "sb3.zip", device="cpu")
    loaded.load_replay_buffer(work / "sb3_buffer.pkl")
    sb3_load = time.perf_counter() - t0
    ours_bytes = checkpoint.tensors_path.stat().st_size + checkpoint.replay_path.stat().st_size
    sb3_bytes = (work / "sb3.zip").stat().st_size + (work / "sb3_buffer.pkl").stat().st_size
    return {
        "transitions": transitions,
        "checkpoint_bytes": ours_bytes,
        "write_s": ours_write,
        "verify_and_restore_s": ours_load,
        "sb3_bytes": sb3_bytes,
        "sb3_write_s": sb3_write,
        "sb3_load_s": sb3_load,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--transitions", default="100000,500000", help="Comma-separated fill levels of D.")
    add_output_options(parser, NAME)
    args = parser.parse_args()
    torch.set_num_threads(1)
    work = Path(tempfile.mkdtemp(prefix="ikg-bench-checkpoint-"))
    try:
        config = TrainConfig(tensorboard=False, out_dir=work / "run")
        _, model, _ = build(config)
        rows = []
        for transitions in [int(t) for t in args.transitions.split(",") if t]:
            rows.append(_row(config, model, transitions, work))
            print(json.dumps(rows[-1]), flush=True)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    out = {
        "benchmark": NAME,
        "n_arms": config.n_arms,
        "buffer_size": config.buffer_size,
        "replay_buffer_bytes": config.replay_buffer_bytes(),
        "rows": rows,
        "machine": machine(),
        "command": f"python bench/bench_checkpoint.py --transitions {args.transitions} {output_flag(args)}",
    }
    output_path(args, NAME).write_text(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
