"""Resumable checkpoints without Neo4j: what is written, what is restored, what is refused."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import torch

from services.marl.checkpoint import (
    CHECKPOINT_DIR,
    MANIFEST,
    CheckpointError,
    config_digest,
    read_manifest,
    restore,
)
from services.marl.config import TrainConfig
from services.marl.train import build, train
from tests.marl.test_marl_train import tiny as tiny_training


def tiny(out: Path, **kw: object) -> TrainConfig:
    """The training tests' tiny run, checkpointing more often than it reports a curve."""
    return tiny_training(out, **{"checkpoint_every": 150, "eval_every": 0, "tensorboard": False, **kw})


@pytest.fixture(scope="module")
def first_run(tmp_path_factory: pytest.TempPathFactory) -> TrainConfig:
    config = tiny(tmp_path_factory.mktemp("first"))
    train(config)
    return config


def test_checkpoint_keeps_only_the_latest_and_its_replay_rows(first_run: TrainConfig) -> None:
    directory = first_run.out_dir / CHECKPOINT_DIR
    checkpoint = read_manifest(directory)
    assert checkpoint is not None and checkpoint.timesteps == 300, "every 150 transitions: 150, 300"
    assert sorted(p.name for p in directory.iterdir()) == [MANIFEST, "model-300.pt", "replay-300.npz"]
    with np.load(checkpoint.replay_path, allow_pickle=False) as arrays:
        # 300 transitions of 2 agents: 150 vector rows of 2 slots each.
        assert arrays["observations"].shape[:2] == (150, 2) == arrays["actions"].shape[:2]
    assert checkpoint.replay_rows == 150 and not checkpoint.replay_full


def test_resume_restores_state_and_continues_the_count(first_run: TrainConfig, tmp_path: Path) -> None:
    checkpoint = read_manifest(first_run.out_dir / CHECKPOINT_DIR)
    assert checkpoint is not None
    config = first_run.with_(out_dir=tmp_path)
    _, model, demos = build(config, checkpoint)
    assert demos is None and model.num_timesteps == 300
    saved = torch.load(checkpoint.tensors_path, weights_only=True)
    for name, tensor in model.policy.state_dict().items():
        assert torch.equal(tensor, saved["parameters"]["policy"][name]), name
    assert torch.equal(model.log_ent_coef.detach(), saved["log_ent_coef"])
    assert model.replay_buffer is not None and model.replay_buffer.pos == 150

    result = train(config.with_(total_timesteps=500), resume=checkpoint)
    assert result.resumed_from == 300 and result.timesteps == 500


def test_a_tampered_or_foreign_checkpoint_is_refused(first_run: TrainConfig, tmp_path: Path) -> None:
    checkpoint = read_manifest(first_run.out_dir / CHECKPOINT_DIR)
    assert checkpoint is not None
    other = first_run.with_(learning_rate=5e-4)
    _, model, _ = build(other.with_(out_dir=tmp_path / "a"))
    with pytest.raises(CheckpointError, match="another training configuration"):
        restore(model, checkpoint, digest=config_digest(other.to_dict()))

    copy = tmp_path / "copy"
    copy.mkdir()
    for path in checkpoint.directory.iterdir():
        (copy / path.name).write_bytes(path.read_bytes())
    replay = copy / checkpoint.replay_path.name
    replay.write_bytes(replay.read_bytes()[:-8] + b"\0" * 8)
    tampered = read_manifest(copy)
    assert tampered is not None
    with pytest.raises(CheckpointError, match="sha256"):
        restore(model, tampered, digest=config_digest(first_run.to_dict()))

    (copy / MANIFEST).write_text(json.dumps({"format_version": 1, "timesteps": "x"}))
    with pytest.raises(CheckpointError):
        read_manifest(copy)
