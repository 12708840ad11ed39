"""Which checkpoint a redelivered job resumes from, so a job whose worker was killed does
not start from zero: the newest valid one an earlier attempt of the same job wrote.

Only the service's own run directory of the job is searched (``job_run_dir``, built from
a validated job id); no path the graph or a client names is opened. A checkpoint counts
when its manifest reads, its files match their sha256 and it was written for the same
training configuration; anything else is logged and skipped.
"""

from __future__ import annotations

import logging
import shutil
from pathlib import Path

from services.marl.checkpoint import CHECKPOINT_DIR, Checkpoint, CheckpointError, read_manifest, verify

log = logging.getLogger(__name__)
ATTEMPT_PREFIX = "attempt-"


def _checkpoint_dirs(run_dir: Path) -> list[Path]:
    """``<run_dir>/attempt-*/checkpoints``, real directories only (no symlinks out)."""
    if not run_dir.is_dir():
        return []
    found = []
    for attempt in sorted(run_dir.iterdir()):
        directory = attempt / CHECKPOINT_DIR
        if attempt.name.startswith(ATTEMPT_PREFIX) and not attempt.is_symlink() and not directory.is_symlink():
            if directory.is_dir():
                found.append(directory)
    return found


def resume_point(run_dir: Path, *, digest: str) -> Checkpoint | None:
    """The checkpoint with the most transitions among the job's earlier attempts."""
    best: Checkpoint | None = None
    for directory in _checkpoint_dirs(run_dir):
        try:
            checkpoint = read_manifest(directory)
            if checkpoint is None:
                continue
            verify(checkpoint, digest=digest)
        except CheckpointError as exc:
            log.warning("not resuming from %s: %s", directory, exc)
            continue
        if best is None or checkpoint.timesteps > best.timesteps:
            best = checkpoint
    return best


def discard_checkpoints(run_dir: Path) -> None:
    """After the job wrote its policy back: its checkpoints (the replay buffer is as large
    as the filled part of D) are no longer needed."""
    for directory in _checkpoint_dirs(run_dir):
        shutil.rmtree(directory, ignore_errors=True)
