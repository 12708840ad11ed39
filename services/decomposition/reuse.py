"""Reuse of a stored Policy (the Self-X loop, section 3.3).

A stored Policy answers the configuration at hand only when all of these hold:

1. the same ``config_hash`` (:meth:`EnvConfig.config_hash`, the one hash of the service):
   it was trained for exactly this configuration, so for this arm count too;
2. the Task it was trained for, if any, is one of this request's tasks (its context or
   its sub-tasks): a painting task does not reuse a reaching policy;
3. its recorded evaluation has ``success_rate >= reuse_min_success`` and
   ``collision_rate <= reuse_max_collision``;
4. its artifact is in this service's store (checked by the caller, who has the store).

Every other stored policy is listed with the reasons it was rejected, most similar
first. Similarity is reported for them, best evidence first: the cosine of the graph
embeddings of the two Configuration nodes (Eq. 3) when both have one, else the cosine
of the numeric summaries of the two specs (``spec_json`` on the node).
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Collection

from pydantic import ValidationError

from services.decomposition.marl_spec import MarlSpec, config_hash, spec_vector
from services.decomposition.models import GraphRef, RejectedPolicy, ResolvedThresholds, ReuseDecision
from services.decomposition.semantic import SemanticIndex
from services.graph.client import GraphClient

MAX_POLICIES = 200
MAX_REJECTED = 20


def cosine(a: list[float], b: list[float]) -> float:
    dot = sum(x * y for x, y in zip(a, b, strict=True))
    na, nb = math.sqrt(sum(x * x for x in a)), math.sqrt(sum(y * y for y in b))
    return 0.0 if na == 0 or nb == 0 else dot / (na * nb)


async def stored_policies(client: GraphClient) -> list[dict[str, object]]:
    """Every stored policy (fused-away ones excepted) with its evaluation and configuration."""
    return await client.read_named("decomposition/reusable_policies", limit=MAX_POLICIES)


def rejection_reasons(
    row: dict[str, object],
    *,
    wanted_hash: str,
    n_agents: int,
    task_ids: Collection[str],
    thresholds: ResolvedThresholds,
) -> list[str]:
    """Why ``row`` does not answer this request (empty: it does), each reason in words."""
    reasons: list[str] = []
    if row.get("config_hash") != wanted_hash:
        reasons.append("trained for another configuration (config_hash differs)")
    trained_arms = row.get("n_agents")
    if trained_arms is not None and trained_arms != n_agents:
        reasons.append(f"trained for {trained_arms} arms, the task has {n_agents}")
    task = row.get("task_id")
    if task and task not in task_ids:
        reasons.append(f"trained for {task}, which is not a task of this request")
    success, collision = row.get("success_rate"), row.get("collision_rate")
    if not isinstance(success, int | float) or not isinstance(collision, int | float):
        reasons.append("no recorded evaluation")
        return reasons
    if success < thresholds.reuse_min_success:
        reasons.append(f"success_rate {success:.3g} < {thresholds.reuse_min_success:.3g} (min_success_rate)")
    if collision > thresholds.reuse_max_collision:
        reasons.append(f"collision_rate {collision:.3g} > {thresholds.reuse_max_collision:.3g} (max_collision_rate)")
    return reasons


async def choose_policy(
    rows: list[dict[str, object]],
    spec: MarlSpec,
    *,
    index: SemanticIndex,
    config_id: str | None,
    task_ids: Collection[str],
    thresholds: ResolvedThresholds,
    available: Callable[[object], bool] = lambda _sha256: True,
) -> ReuseDecision:
    """The best stored policy that answers ``spec`` (highest success, then fewest
    collisions), and every other one with the reasons it does not."""
    wanted = config_hash(spec)
    accepted: list[dict[str, object]] = []
    rejected: list[RejectedPolicy] = []
    for row in rows:
        reasons = rejection_reasons(
            row, wanted_hash=wanted, n_agents=spec.n_agents, task_ids=task_ids, thresholds=thresholds
        )
        if not reasons and not available(row.get("sha256")):
            reasons.append("its artifact is not in this service's store")
        if not reasons:
            accepted.append(row)
            continue
        similarity, method = await _similarity(row, spec, wanted, index, config_id)
        rejected.append(
            RejectedPolicy(
                id=str(row["id"]),
                reasons=reasons,
                similarity=None if similarity is None else round(similarity, 4),
                similarity_method=method,
                success_rate=_rate(row.get("success_rate")),
                collision_rate=_rate(row.get("collision_rate")),
            )
        )
    rejected.sort(key=lambda r: (-(r.similarity if r.similarity is not None else -2.0), r.id))
    if not accepted:
        return ReuseDecision(
            policy=None,
            similarity=None,
            success_rate=None,
            collision_rate=None,
            method="none",
            candidates=len(rows),
            rejected=rejected[:MAX_REJECTED],
        )
    best = min(
        accepted, key=lambda r: (-(_rate(r["success_rate"]) or 0.0), _rate(r["collision_rate"]) or 0.0, str(r["id"]))
    )
    return ReuseDecision(
        policy=GraphRef(id=str(best["id"]), label="Policy", name=str(best.get("name") or best["id"])),
        similarity=1.0,
        success_rate=_rate(best["success_rate"]),
        collision_rate=_rate(best["collision_rate"]),
        method="config_hash",
        candidates=len(rows),
        rejected=rejected[:MAX_REJECTED],
    )


def _rate(value: object) -> float | None:
    return float(value) if isinstance(value, int | float) else None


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
