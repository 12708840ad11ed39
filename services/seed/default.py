"""The default seed: what ``ikg seed`` (and so ``make run``) puts into a graph.

One function, so the evaluation and the benchmarks of Algorithm 1 measure the graph a
user has after ``make run`` (the seed files and the committed policies with their
Configurations and Cases), not a subset of it.
"""

from __future__ import annotations

import asyncio
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from services.core.settings import REPO_ROOT, Settings
from services.ingest.models import IngestResult

SEED_DIR = REPO_ROOT / "schema" / "seed"
SEED_ORDER = ("ur5_reaching.yaml", "battery_disassembly.yaml")
"""The paper's main example first: the battery scenario reuses some of its nodes."""


def default_seed_files() -> list[Path]:
    def rank(path: Path) -> tuple[int, str]:
        return (SEED_ORDER.index(path.name) if path.name in SEED_ORDER else len(SEED_ORDER), path.name)

    return sorted(SEED_DIR.glob("*.yaml"), key=rank)


@dataclass(frozen=True)
class DefaultSeed:
    files: list[tuple[Path, IngestResult]]
    policies: list[dict[str, Any]]


def seed_default(settings: Settings, *, reset: bool = False) -> DefaultSeed:
    """Every file of schema/seed/ through validated ingest, then the committed policies
    (idempotent; ``reset`` deletes every IKG node first). Call it outside a running event loop."""
    from services.policies.seed import register_committed
    from services.seed.loader import seed_files

    files = asyncio.run(seed_files(default_seed_files(), reset=reset, settings=settings))
    return DefaultSeed(files=files, policies=register_committed(settings))
