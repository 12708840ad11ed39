"""Link prediction on any tab-separated triple files (head, relation, tail).

The same GCN + TransE training as the IKG, with entity names as the only node text
(no labels, no numeric properties), evaluated filtered over train + valid + test.
"""

from __future__ import annotations

import csv
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from services.embedding.config import EmbeddingConfig
from services.embedding.evaluate import link_prediction
from services.embedding.train import GraphData, Progress, train


class TripleFileError(ValueError):
    pass


def read_triples(path: Path) -> list[tuple[str, str, str]]:
    """Rows of exactly three tab-separated fields; blank lines are skipped."""
    rows: list[tuple[str, str, str]] = []
    with path.open(encoding="utf-8", newline="") as handle:
        for number, row in enumerate(csv.reader(handle, delimiter="\t", quoting=csv.QUOTE_NONE), start=1):
            if not row or all(not cell.strip() for cell in row):
                continue
            if len(row) != 3:
                raise TripleFileError(f"{path}:{number}: expected 3 tab-separated fields, got {len(row)}")
            head, relation, tail = (cell.strip() for cell in row)
            rows.append((head, relation, tail))
    return rows


def index_triples(
    splits: Sequence[list[tuple[str, str, str]]],
) -> tuple[list[str], list[str], list[np.ndarray]]:
    """Entity and relation vocabularies (sorted) and each split as (E, 3) index arrays."""
    entities = sorted({e for split in splits for h, _, t in split for e in (h, t)})
    relations = sorted({r for split in splits for _, r, _ in split})
    ent = {e: i for i, e in enumerate(entities)}
    rel = {r: i for i, r in enumerate(relations)}
    arrays = [
        np.array([(ent[h], rel[r], ent[t]) for h, r, t in split], dtype=np.int64).reshape(-1, 3) for split in splits
    ]
    return entities, relations, arrays


def graph_from_triples(entities: list[str], relations: list[str], train_triples: np.ndarray) -> GraphData:
    return GraphData(
        node_ids=entities,
        labels=[""] * len(entities),
        texts=[e.replace("_", " ") for e in entities],
        numerics=[{} for _ in entities],
        relations=relations,
        triples=train_triples,
    )


def evaluate_triple_files(
    train_file: Path,
    valid_file: Path,
    test_file: Path,
    config: EmbeddingConfig,
    *,
    progress: Progress | None = None,
) -> dict[str, Any]:
    """Train on ``train_file``; filtered MRR and Hits@1/3/10 on ``test_file`` (and valid)."""
    splits = [read_triples(p) for p in (train_file, valid_file, test_file)]
    entities, relations, (train_t, valid_t, test_t) = index_triples(splits)
    trained = train(graph_from_triples(entities, relations, train_t), config, progress=progress)
    known = np.concatenate([train_t, valid_t, test_t])
    test = link_prediction(trained.embeddings, trained.relation_vectors, test_t, known, p_norm=config.p_norm)
    valid = link_prediction(trained.embeddings, trained.relation_vectors, valid_t, known, p_norm=config.p_norm)
    return {
        **{k: test[k] for k in ("mrr", "hits_at_1", "hits_at_3", "hits_at_10")},
        "valid": valid,
        "n_entities": len(entities),
        "n_relations": len(relations),
        "n_train": int(train_t.shape[0]),
        "n_valid": int(valid_t.shape[0]),
        "n_test": int(test_t.shape[0]),
        "train_seconds": trained.train_seconds,
        "config": config.to_dict(),
    }
