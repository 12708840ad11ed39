"""Knowledge complement after training (section 3.3, Eq. 13).

Each configuration that has a policy is represented by

    V_i = concat(c_i || CS_i)                                            (13)

where ``c_i`` is its node embedding and ``CS_i`` the mean embedding of its first-order
neighbours. When the cosine (Eq. 3) between the new configuration's ``V`` and another's
reaches ``IKG_FUSION_SIMILARITY_THRESHOLD``, the two are fused and the configuration
whose policy performed better in MARL (success, then fewer collisions) is kept: the other
one and its policy get ``fused_into`` and a ``SIMILAR_TO {fused: true}`` edge to it.

Before comparing, the new nodes are embedded with the current embedding model (no
retraining), which also makes the new knowledge searchable.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from services.core.settings import Settings
from services.graph.client import GraphClient
from services.graph.named import write_named

log = logging.getLogger(__name__)
MAX_CANDIDATES = 500


@dataclass
class ComplementReport:
    refreshed: int = 0
    compared: int = 0
    fused: list[dict[str, Any]] = field(default_factory=list)
    skipped: str | None = None
    """Why nothing was compared (e.g. no embedding model trained yet)."""

    def to_dict(self) -> dict[str, Any]:
        return {"refreshed": self.refreshed, "compared": self.compared, "fused": self.fused, "skipped": self.skipped}


def representative(own: np.ndarray, neighbours: list[np.ndarray]) -> np.ndarray:
    """Eq. 13: the node's embedding followed by the mean of its first-order neighbours'."""
    mean = np.mean(np.stack(neighbours), axis=0) if neighbours else np.zeros_like(own)
    return np.concatenate([own, mean])


def _better(a: dict[str, Any], b: dict[str, Any]) -> bool:
    """``a`` performed better than ``b`` in MARL: higher success, then fewer collisions."""
    key_a = (float(a.get("success_rate") or 0.0), -float(a.get("collision_rate") or 1.0), b["policy_id"])
    key_b = (float(b.get("success_rate") or 0.0), -float(b.get("collision_rate") or 1.0), a["policy_id"])
    return key_a > key_b


async def complement(
    client: GraphClient, settings: Settings, *, configuration_id: str, new_node_ids: list[str]
) -> ComplementReport:
    """Embed the new nodes, then fuse the new configuration with any similar one (Eq. 13)."""
    report = ComplementReport()
    try:
        from services.embedding import (
            ModelUnusable,
            NoEmbeddingModel,
            cosine,
            current_model,
            node_vectors,
            refresh,
            trained_model,
        )
    except ImportError:  # a deployment without the embedding service
        report.skipped = "embedding service not installed"
        return report
    try:
        model = await current_model(client)
        await trained_model(client, model)
    except NoEmbeddingModel:
        report.skipped = "no embedding model trained yet (ikg embed train)"
        return report
    except ModelUnusable as exc:
        report.skipped = f"the embedding model is unusable: {exc}"
        return report
    report.refreshed = (await refresh(client, settings, node_ids=new_node_ids, model=model)).refreshed
    rows = await client.read_named("policies/fusion_candidates", limit=MAX_CANDIDATES)
    mine = next((r for r in rows if r["configuration_id"] == configuration_id), None)
    if mine is None:
        report.skipped = "the configuration has no active policy"
        return report
    others = [r for r in rows if r["configuration_id"] != configuration_id and r["n_agents"] == mine["n_agents"]]
    ids = {mine["configuration_id"], *mine["neighbours"]}
    for r in others:
        ids |= {r["configuration_id"], *r["neighbours"]}
    vectors, _ = await node_vectors(client, sorted(ids), model=model)

    def v(row: dict[str, Any]) -> np.ndarray | None:
        own = vectors.get(row["configuration_id"])
        if own is None:
            return None
        return representative(own, [vectors[n] for n in row["neighbours"] if n in vectors])

    v_mine = v(mine)
    if v_mine is None:
        report.skipped = "the new configuration has no embedding"
        return report
    for other in others:
        v_other = v(other)
        if v_other is None:
            continue
        report.compared += 1
        similarity = cosine(v_mine, v_other)
        if similarity < settings.fusion_similarity_threshold:
            continue
        better, worse = (mine, other) if _better(mine, other) else (other, mine)
        await write_named(
            client,
            "policies/fuse",
            worse_configuration=worse["configuration_id"],
            better_configuration=better["configuration_id"],
            worse_policy=worse["policy_id"],
            better_policy=better["policy_id"],
            similarity=similarity,
        )
        report.fused.append({"kept": better["policy_id"], "fused": worse["policy_id"], "similarity": similarity})
        if worse is mine:
            break  # the new configuration is fused away; it no longer absorbs others
    return report


def run_complement(settings: Settings, *, configuration_id: str, new_node_ids: list[str]) -> dict[str, Any]:
    """The blocking entry point for a worker task."""
    import asyncio

    async def go() -> ComplementReport:
        client = GraphClient(settings)
        try:
            return await complement(client, settings, configuration_id=configuration_id, new_node_ids=new_node_ids)
        finally:
            await client.close()

    return asyncio.run(go()).to_dict()
