"""Task_search_semantic (Eq. 2) and Find_maxprob_task (Eq. 3) over the graph embeddings.

The embeddings (GCN, Eq. 1, with a TransE head) and their search functions belong to
:mod:`services.embedding`; this module only asks them, through :class:`SemanticIndex`,
and turns the answers into sub-tasks. Candidates are restricted to the task context's
sub-tasks when there is a context, as for rule search.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, get_args

from services.core.settings import DecompositionMethods
from services.decomposition.models import Component, GraphRef, PathStep, SubTask, Unresolved


@dataclass(frozen=True)
class Hit:
    id: str
    name: str
    score: float
    cosine: float | None = None
    """translate only: cos(h + e_r, t) in [-1, 1], the scale lambda is on."""


class SemanticIndex(Protocol):
    """What the decomposition needs from the embeddings."""

    async def available(self) -> bool:
        """True when the graph has embeddings to search."""

    async def translate(
        self, *, head_id: str | None, text: str, relation: str, candidates: list[str] | None
    ) -> Hit | None:
        """Eq. 2: the Task t minimising ||h + e - t|| (score = that distance, cosine = cos(h + e, t))."""

    async def most_similar(self, *, node_id: str | None, text: str, candidates: list[str] | None) -> Hit | None:
        """Eq. 3: the Task with the highest cosine to the component (score = cosine)."""

    async def cosine(self, a: str, b: str) -> float | None:
        """SEM_D of two nodes (Eq. 3), None when either has no embedding."""


class NoEmbeddings:
    """The graph has no embeddings: semantic steps find nothing and say so."""

    async def available(self) -> bool:
        return False

    async def translate(
        self, *, head_id: str | None, text: str, relation: str, candidates: list[str] | None
    ) -> Hit | None:
        return None

    async def most_similar(self, *, node_id: str | None, text: str, candidates: list[str] | None) -> Hit | None:
        return None

    async def cosine(self, a: str, b: str) -> float | None:
        return None


MethodSet = DecompositionMethods
METHOD_SETS: tuple[MethodSet, ...] = get_args(DecompositionMethods)
"""Which of Algorithm 1's search steps run (``IKG_DECOMPOSITION_METHODS``); the evaluation
compares them."""


class WithoutMaxprob:
    """The embeddings with Find_maxprob_task switched off (the ``rules+semantic`` set)."""

    def __init__(self, index: SemanticIndex) -> None:
        self.index = index

    async def available(self) -> bool:
        return await self.index.available()

    async def translate(
        self, *, head_id: str | None, text: str, relation: str, candidates: list[str] | None
    ) -> Hit | None:
        return await self.index.translate(head_id=head_id, text=text, relation=relation, candidates=candidates)

    async def most_similar(self, *, node_id: str | None, text: str, candidates: list[str] | None) -> Hit | None:
        return None

    async def cosine(self, a: str, b: str) -> float | None:
        return await self.index.cosine(a, b)


def index_for(method_set: MethodSet, index: SemanticIndex) -> SemanticIndex:
    """Rules only: no embeddings at all (no Eq. 2, no Eq. 3, no SEM_D); + semantic: Eq. 2
    and SEM_D; + max-prob: everything."""
    if method_set == "rules":
        return NoEmbeddings()
    if method_set == "rules+semantic":
        return WithoutMaxprob(index)
    return index


def _start(component: Component) -> GraphRef:
    return component.node or GraphRef(id=component.key, label="Text", name=component.text)


async def task_search_semantic(
    index: SemanticIndex, component: Component, candidates: list[str] | None, max_distance: float, lam: float
) -> SubTask | None:
    """Task_search_semantic(comp): t = argmin ||h + e_HAS_PROPERTY - t|| (Eq. 2), kept when
    the distance is at most ``max_distance`` and the translated head points at t with a
    cosine cos(h + e, t) of at least lambda, the bar every embedding answer meets (Eq. 3's
    scale). The sub-task's score is that cosine."""
    head = component.node.id if component.node is not None else None
    hit = await index.translate(head_id=head, text=component.text, relation="HAS_PROPERTY", candidates=candidates)
    if hit is None or hit.score > max_distance or hit.cosine is None or hit.cosine < lam:
        return None
    task = GraphRef(id=hit.id, label="Task", name=hit.name)
    path = [PathStep(node=_start(component)), PathStep(node=task, via="TRANSE(HAS_PROPERTY)")]
    return SubTask(component=component.key, task=task, method="semantic", score=round(hit.cosine, 4), path=path)


async def find_maxprob_task(
    index: SemanticIndex, component: Component, candidates: list[str] | None, lam: float
) -> tuple[SubTask | None, Unresolved | None]:
    """Find_maxprob_task(comp): the Task of highest cosine (Eq. 3); kept only if >= lambda.

    Returns the sub-task, or why the component stays unresolved (with the best guess)."""
    node_id = component.node.id if component.node is not None else None
    hit = await index.most_similar(node_id=node_id, text=component.text, candidates=candidates)
    if hit is None:
        return None, Unresolved(component=component.key, reason="no rule, semantic or similar task found")
    task = GraphRef(id=hit.id, label="Task", name=hit.name)
    if hit.score < lam:
        return None, Unresolved(
            component=component.key,
            reason=f"most similar task has cosine {hit.score:.3f} < lambda {lam}",
            best=task,
            best_score=round(hit.score, 4),
        )
    path = [PathStep(node=_start(component)), PathStep(node=task, via="COSINE")]
    return SubTask(component=component.key, task=task, method="maxprob", score=round(hit.score, 4), path=path), None
