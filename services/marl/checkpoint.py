"""Resumable training checkpoints: a redelivered job continues where its last attempt stopped.

A checkpoint is the SAC state Algorithm 2 needs to go on: the networks (actor, twin
critics and their targets), the three Adam optimisers, the temperature log(alpha) of
Eq. 9, the replay buffer D, the transition count and the curriculum tolerance.

SB3's own ``.zip`` holds cloudpickled objects, so loading one can run code. A checkpoint
here holds only tensors (``torch.load(weights_only=True)``) and arrays
(``np.load(allow_pickle=False)``), and a JSON manifest with their sha256, written last
by an atomic rename: a process killed while writing leaves the previous checkpoint
whole. File names are built from the manifest's integer step count, never read from it.
"""

from __future__ import annotations

import hashlib
import json
import os
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch
from stable_baselines3 import SAC
from stable_baselines3.common.buffers import ReplayBuffer
from stable_baselines3.common.callbacks import BaseCallback

from services.marl.artifact import sha256_file

CHECKPOINT_DIR = "checkpoints"
"""Subdirectory of a run's ``out_dir`` holding its latest checkpoint."""
MANIFEST = "checkpoint.json"
FORMAT_VERSION = 1
BUFFER_FIELDS = ("observations", "next_observations", "actions", "rewards", "dones", "timeouts")


class CheckpointError(ValueError):
    """A checkpoint that is incomplete, corrupted or written for another configuration."""


@dataclass(frozen=True)
class Checkpoint:
    """The manifest of one checkpoint (the files sit beside it)."""

    directory: Path
    timesteps: int
    n_updates: int
    episodes: int
    tolerance: float
    config_digest: str
    tensors_sha256: str
    replay_sha256: str
    replay_rows: int
    replay_pos: int
    replay_full: bool

    @property
    def tensors_path(self) -> Path:
        return _tensors_path(self.directory, self.timesteps)

    @property
    def replay_path(self) -> Path:
        return _replay_path(self.directory, self.timesteps)


def _tensors_path(directory: Path, timesteps: int) -> Path:
    return directory / f"model-{int(timesteps)}.pt"


def _replay_path(directory: Path, timesteps: int) -> Path:
    return directory / f"replay-{int(timesteps)}.npz"


NOT_DIGESTED = frozenset({"out_dir", "total_timesteps", "torch_threads", "tensorboard"})
"""TrainConfig fields that may differ between attempts: each attempt's own run directory,
the budget (a resumed run trains on up to its own) and the worker's process knobs."""


def config_digest(train_config: dict[str, Any]) -> str:
    """What must match for a checkpoint to be resumed: the training configuration."""
    same = {k: v for k, v in train_config.items() if k not in NOT_DIGESTED}
    return hashlib.sha256(json.dumps(same, sort_keys=True, default=str).encode()).hexdigest()


def _buffer(model: SAC) -> ReplayBuffer:
    buffer = model.replay_buffer
    if buffer is None:
        raise CheckpointError("the model has no replay buffer")
    return buffer


def _buffer_arrays(buffer: ReplayBuffer) -> dict[str, np.ndarray]:
    """The filled rows only: a buffer of 500k transitions 10k steps in saves 10k rows."""
    rows = buffer.buffer_size if buffer.full else buffer.pos
    return {name: getattr(buffer, name)[:rows] for name in BUFFER_FIELDS if getattr(buffer, name, None) is not None}


def save_checkpoint(model: SAC, directory: Path, *, tolerance: float, digest: str, episodes: int) -> Checkpoint:
    """Write the model's state into ``directory``; the previous checkpoint is removed only
    once the new manifest is in place."""
    directory.mkdir(parents=True, exist_ok=True)
    previous = read_manifest(directory)
    steps = int(model.num_timesteps)
    buffer = _buffer(model)
    tensors_path, replay_path = _tensors_path(directory, steps), _replay_path(directory, steps)
    torch.save({"parameters": model.get_parameters(), "log_ent_coef": _log_ent_coef(model)}, tensors_path)
    arrays = _buffer_arrays(buffer)
    with replay_path.open("wb") as fh:
        np.savez(fh, allow_pickle=False, **arrays)
    checkpoint = Checkpoint(
        directory=directory,
        timesteps=steps,
        n_updates=int(model._n_updates),
        episodes=episodes,
        tolerance=float(tolerance),
        config_digest=digest,
        tensors_sha256=sha256_file(tensors_path),
        replay_sha256=sha256_file(replay_path),
        replay_rows=len(arrays["observations"]),
        replay_pos=int(buffer.pos),
        replay_full=bool(buffer.full),
    )
    record = {k: v for k, v in asdict(checkpoint).items() if k != "directory"}
    tmp = directory / f"{MANIFEST}.tmp"
    tmp.write_text(json.dumps({"format_version": FORMAT_VERSION, **record}))
    os.replace(tmp, directory / MANIFEST)
    if previous is not None and previous.timesteps != steps:
        previous.tensors_path.unlink(missing_ok=True)
        previous.replay_path.unlink(missing_ok=True)
    return checkpoint


def _log_ent_coef(model: SAC) -> torch.Tensor | None:
    value = getattr(model, "log_ent_coef", None)
    return None if value is None else value.detach().clone()


def read_manifest(directory: Path) -> Checkpoint | None:
    """The checkpoint recorded in ``directory`` (None if there is none); raises
    :class:`CheckpointError` when the manifest is unreadable."""
    path = directory / MANIFEST
    if not path.is_file():
        return None
    try:
        data = json.loads(path.read_text())
        if data.pop("format_version") != FORMAT_VERSION:
            raise CheckpointError(f"{path}: unknown format")
        return Checkpoint(
            directory=directory,
            timesteps=int(data["timesteps"]),
            n_updates=int(data["n_updates"]),
            episodes=int(data["episodes"]),
            tolerance=float(data["tolerance"]),
            config_digest=str(data["config_digest"]),
            tensors_sha256=str(data["tensors_sha256"]),
            replay_sha256=str(data["replay_sha256"]),
            replay_rows=int(data["replay_rows"]),
            replay_pos=int(data["replay_pos"]),
            replay_full=bool(data["replay_full"]),
        )
    except (KeyError, TypeError, ValueError) as exc:
        raise CheckpointError(f"{path}: {exc}") from exc


def verify(checkpoint: Checkpoint, *, digest: str) -> None:
    """Raise :class:`CheckpointError` unless both files match the manifest and the
    checkpoint was written for this configuration."""
    if checkpoint.config_digest != digest:
        raise CheckpointError("the checkpoint was written for another training configuration")
    files = ((checkpoint.tensors_path, checkpoint.tensors_sha256), (checkpoint.replay_path, checkpoint.replay_sha256))
    for path, expected in files:
        if not path.is_file() or sha256_file(path) != expected:
            raise CheckpointError(f"{path.name} is missing or does not match its sha256")


def restore(model: SAC, checkpoint: Checkpoint, *, digest: str) -> None:
    """Load a verified checkpoint into a freshly built model of the same configuration."""
    verify(checkpoint, digest=digest)
    tensors = torch.load(checkpoint.tensors_path, map_location=model.device, weights_only=True)
    model.set_parameters(tensors["parameters"], exact_match=True, device=model.device)
    log_ent_coef = getattr(model, "log_ent_coef", None)
    if log_ent_coef is not None and tensors["log_ent_coef"] is not None:
        with torch.no_grad():  # in place: the temperature optimiser holds this tensor
            log_ent_coef.copy_(tensors["log_ent_coef"])
    buffer = _buffer(model)
    with np.load(checkpoint.replay_path, allow_pickle=False) as arrays:
        for name in arrays.files:
            target = getattr(buffer, name)
            if arrays[name].shape[1:] != target.shape[1:] or len(arrays[name]) > len(target):
                raise CheckpointError(f"replay field {name} has shape {arrays[name].shape}, not {target.shape}")
            target[: len(arrays[name])] = arrays[name]
    buffer.pos, buffer.full = checkpoint.replay_pos, checkpoint.replay_full
    model.num_timesteps = checkpoint.timesteps
    model._n_updates = checkpoint.n_updates


class ResumableCheckpoints(BaseCallback):
    """Every ``every`` transitions, after the step's transitions are in the buffer (the
    rollout end), write a :class:`Checkpoint` into ``directory``."""

    def __init__(self, directory: Path, *, every: int, digest: str, episodes: int = 0) -> None:
        super().__init__()
        self.directory, self.every, self.digest = directory, max(1, every), digest
        self.episodes = episodes
        self._last = -1

    def _on_training_start(self) -> None:
        self._last = self.num_timesteps

    def _on_step(self) -> bool:
        self.episodes += int(bool(self.locals["dones"][0]))
        return True

    def _on_rollout_end(self) -> None:
        if self.num_timesteps - self._last >= self.every:
            self._last = self.num_timesteps
            tolerance = float(self.training_env.get_attr("tolerance", [0])[0])
            assert isinstance(self.model, SAC)
            save_checkpoint(self.model, self.directory, tolerance=tolerance, digest=self.digest, episodes=self.episodes)
