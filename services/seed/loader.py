"""Loads batch files through the same validated, transactional ingest as the API."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from services.core.settings import Settings, get_settings
from services.graph.client import GraphClient, GraphUnavailable
from services.ingest.models import IngestBatch, IngestResult
from services.ingest.writer import ingest
from services.ontology.violations import ViolationError


class SeedError(RuntimeError):
    pass


def read_batch(path: Path) -> IngestBatch:
    text = path.read_text(encoding="utf-8")
    data: Any = json.loads(text) if path.suffix == ".json" else yaml.safe_load(text)
    try:
        return IngestBatch.model_validate(data)
    except ValidationError as exc:
        raise SeedError(f"{path}: not an ingest batch: {exc}") from exc


async def seed_files(
    paths: list[Path], *, reset: bool = False, settings: Settings | None = None
) -> list[tuple[Path, IngestResult]]:
    client = GraphClient(settings or get_settings())
    try:
        if reset:
            await client.run_auto_commit("maintenance/delete_all")
        results = []
        for path in paths:
            batch = read_batch(path)
            try:
                results.append((path, await ingest(client, batch, max_items=max(batch.size, 1))))
            except ViolationError as exc:
                lines = "\n".join(f"  {v.path}: {v.message}" for v in exc.violations[:50])
                raise SeedError(f"{path} violates the ontology; nothing written:\n{lines}") from exc
        return results
    except GraphUnavailable as exc:
        raise SeedError(f"{exc}; start it with `ikg neo4j start`") from exc
    finally:
        await client.close()
