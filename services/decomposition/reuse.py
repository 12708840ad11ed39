"""Reuse of a stored Policy (the Self-X loop, section 3.3).

A Policy solves the configuration at hand when its configuration is equivalent: at least
``reuse_min_similarity`` similar and a recorded success rate of at least
``reuse_min_success``. Similarity, best evidence first:

1. equal ``config_hash`` (the canonical marl_spec): 1.0;
2. the cosine of the graph embeddings of the Policy's Configuration node and of the
   configuration chosen here (Eq. 3), when both have embeddings;
3. the cosine of the numeric summaries of the two specs (``spec_json`` on the node).

:func:`find_reusable_policy` is the service function the training side calls too.
"""

from __future__ import annotations

import json
import math

from pydantic import ValidationError

from services.decomposition.marl_spec import MarlSpec, config_hash, spec_vector
from services.decomposition.models import GraphRef, ReuseDecision
from services.decomposition.semantic import SemanticIndex
from services.graph.client import GraphClient

MAX_POLICIES = 200


def cosine(a: list[float], b: list[float]) -> float:
    dot = sum(x * y for x, y in zip(a, b, strict=True))
    na, nb = math.sqrt(sum(x * x for x in a)), math.sqrt(sum(y * y for y in b))
    return 0.0 if na == 0 or nb == 0 else dot / (na * nb)


async def find_reusable_policy(
    client: GraphClient,
    spec: MarlSpec,
    *,
    index: SemanticIndex,
    config_id: str | None,
    min_similarity: float,
    min_success: float,
) -> ReuseDecision:
    """The best stored Policy that solves an equivalent configuration, or none."""
    rows = await stored_policies(client, min_success=min_success)
    return await choose_policy(rows, spec, index=index, config_id=config_id, min_similarity=min_similarity)


async def stored_policies(client: GraphClient, *, min_success: float) -> list[dict[str, object]]:
    """Policies with a recorded success rate of at least ``min_success``, best first."""
    return await client.read_named("decomposition/reusable_policies", min_success=min_success, limit=MAX_POLICIES)


async def choose_policy(
    rows: list[dict[str, object]],
    spec: MarlSpec,
    *,
    index: SemanticIndex,
    config_id: str | None,
    min_similarity: float,
) -> ReuseDecision:
    """The most similar of the stored policies, if at least ``min_similarity``."""
    wanted = config_hash(spec)
    best: tuple[float, str, dict[str, object]] | None = None
    for row in rows:
        similarity, method = await _similarity(row, spec, wanted, index, config_id)
        if similarity is None:
            continue
        if best is None or similarity > best[0]:
            best = (similarity, method, row)
    if best is None or best[0] < min_similarity:
        return ReuseDecision(
            policy=None,
            similarity=None if best is None else round(best[0], 4),
            success_rate=None,
            method="none" if best is None else f"best {best[1]} below threshold",
            candidates=len(rows),
        )
    similarity, method, row = best
    return ReuseDecision(
        policy=GraphRef(id=str(row["id"]), label="Policy", name=str(row.get("name") or row["id"])),
        similarity=round(similarity, 4),
        success_rate=float(row["success_rate"]),  # type: ignore[arg-type]
        method=method,
        candidates=len(rows),
    )


async def _similarity(
    row: dict[str, object], spec: MarlSpec, wanted: str, index: SemanticIndex, config_id: str | None
) -> tuple[float | None, str]:
    if row.get("config_hash") == wanted:
        return 1.0, "config_hash"
    other_config = row.get("config_id")
    if config_id is not None and other_config is not None:
        sem = await index.cosine(config_id, str(other_config))
        if sem is not None:
            return sem, "embedding"
    if row.get("spec_json"):
        try:
            other = MarlSpec.model_validate(json.loads(str(row["spec_json"])))
        except (ValueError, ValidationError):
            return None, "unreadable spec_json"
        return cosine(spec_vector(spec), spec_vector(other)), "spec_vector"
    return None, "no configuration to compare"
