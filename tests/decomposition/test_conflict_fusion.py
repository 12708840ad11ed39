"""Conflict (Eq. 4) and Fusion (Eq. 5, 6) as functions, on a small hand-made graph."""

from __future__ import annotations

import asyncio

from services.decomposition.analytics import EdgeList
from services.decomposition.conflict import ConflictContext, conflict
from services.decomposition.fusion import Ranking, fusion
from services.decomposition.models import CandidateConfig, GraphRef
from services.decomposition.semantic import Hit


class FixedCosines:
    """A semantic index with given SEM_D values (the embeddings are tested in their own area)."""

    def __init__(self, cosines: dict[frozenset[str], float]) -> None:
        self.cosines = cosines

    async def available(self) -> bool:
        return True

    async def translate(self, **_: object) -> Hit | None:
        return None

    async def most_similar(self, **_: object) -> Hit | None:
        return None

    async def cosine(self, a: str, b: str) -> float | None:
        return self.cosines.get(frozenset((a, b)))


def cfg(node_id: str, fit: float = 0.5) -> CandidateConfig:
    return CandidateConfig(
        node=GraphRef(id=node_id, label="Configuration", name=node_id),
        subtasks=[f"task:{node_id}"],
        properties={"horizon": None if node_id == "a" else 100},
        n_agents=2,
        success_rate=0.9,
        fit=fit,
        path=[],
    )


GRAPH = EdgeList.from_rows(
    [
        {"s": "a", "t": "k", "w": 1.0},
        {"s": "k", "t": "b", "w": 1.0},
        {"s": "b", "t": "x", "w": 4.0},
        {"s": "x", "t": "c", "w": 4.0},
    ]
)


def test_phi_is_str_d_minus_sem_d_compared_with_rho() -> None:
    index = FixedCosines({frozenset(("a", "b")): 0.9, frozenset(("a", "c")): 0.1})
    ctx = ConflictContext(GRAPH, set(), index, rho=0.3, str_d_scale=2.0)
    found = asyncio.run(conflict(cfg("a"), [cfg("b"), cfg("c")], ctx))
    # a-b: d = 2, STR_D = 0.5, phi = 0.5 - 0.9 < rho; a-c: d = 10, STR_D = 10/12, phi = 0.733 > rho
    assert [c.other.node.id for c in found] == ["c"]
    assert found[0].str_d == round(10 / 12, 4) and found[0].sem_d == 0.1 and found[0].phi == round(10 / 12 - 0.1, 4)


def test_a_recorded_conflict_counts_whatever_phi() -> None:
    ctx = ConflictContext(GRAPH, {frozenset(("a", "b"))}, FixedCosines({}), rho=0.3, str_d_scale=2.0)
    found = asyncio.run(conflict(cfg("a"), [cfg("b")], ctx))
    assert len(found) == 1 and found[0].recorded and found[0].phi is None


def test_fusion_keeps_the_more_important_within_a_community() -> None:
    ctx = ConflictContext(GRAPH, {frozenset(("a", "b"))}, FixedCosines({}), rho=0.3, str_d_scale=2.0)
    checks = asyncio.run(conflict(cfg("a"), [cfg("b")], ctx))
    same = Ranking({"a": 0.6, "b": 0.4}, {"a": 1, "b": 1}, "cache")
    fused, reports = fusion(cfg("a"), checks, same, rho=0.3)
    assert fused is not None and fused.node.id == "a"
    assert fused.properties["horizon"] == 100  # the gap is filled from the fused one
    assert fused.subtasks == ["task:a", "task:b"]
    assert reports[0].resolution == "fused" and reports[0].kept == "a"
    apart = Ranking({"a": 0.6, "b": 0.4}, {"a": 1, "b": 2}, "cache")
    fused, reports = fusion(cfg("a"), checks, apart, rho=0.3)
    assert fused is None and reports[0].resolution == "unfusable" and reports[0].kept == "b"
