""":class:`SemanticIndex` over the graph embeddings of :mod:`services.embedding`.

Adapts its searches to what Algorithm 1 asks: candidates restricted to the task
context's sub-tasks (the search asks the vector index for ``top_k`` and keeps the
allowed ones), cosines in [-1, 1] (the embedding searches report (1 + cos) / 2), and
"no model yet", "the model is unusable" or "no such vector" as "nothing found" rather
than an error: Algorithm 1 then runs on rules alone and says so (``semantic_available``).
"""

from __future__ import annotations

import logging
import time
from typing import Any

from services.decomposition.semantic import Hit
from services.graph.client import GraphClient

log = logging.getLogger(__name__)
TOP_K = 50
TEXT_LABEL = "ObjectEntity"
"""Text-only components are objects the graph does not know: embedded with that label."""


class GraphEmbeddingIndex:
    def __init__(self, client: GraphClient, *, model_ttl_s: float | None = None) -> None:
        self.client = client
        self.model_ttl_s = client.settings.embedding_model_recheck_s if model_ttl_s is None else model_ttl_s
        self._model: Any = None
        self._model_at = -float("inf")
        self._unusable: str | None = None

    async def _current(self) -> Any:
        """The current model if its weights load and verify, else None; looked up again
        after ``model_ttl_s``, so a retrained, replaced or deleted model is picked up."""
        from services.embedding import ModelUnusable, NoEmbeddingModel, current_model, trained_model

        if time.monotonic() - self._model_at > self.model_ttl_s:
            try:
                model = await current_model(self.client)
                await trained_model(self.client, model)  # verified once here, cached by digest
            except NoEmbeddingModel:
                model = None
            except ModelUnusable as exc:
                if str(exc) != self._unusable:
                    log.warning("semantic steps off: %s", exc)
                self._unusable, model = str(exc), None
            self._model, self._model_at = model, time.monotonic()
        return self._model

    async def available(self) -> bool:
        return await self._current() is not None

    def _source(self, node_id: str | None, text: str) -> Any:
        from services.embedding import Source

        return Source(node_id=node_id) if node_id is not None else Source(text=text, label=TEXT_LABEL)

    async def translate(
        self, *, head_id: str | None, text: str, relation: str, candidates: list[str] | None
    ) -> Hit | None:
        """Eq. 2 through ``translation_search``; the nearest allowed Task and its distance."""
        from services.embedding import ModelUnusable, UnknownRelation, translation_search
        from services.nodes.service import NodeNotFound

        model = await self._current()
        if model is None:
            return None
        try:
            result = await translation_search(
                self.client,
                source=self._source(head_id, text),
                relation=relation,
                target_label="Task",
                top_k=TOP_K,
                model=model,
            )
        except (UnknownRelation, NodeNotFound, ModelUnusable):
            return None
        allowed = None if candidates is None else set(candidates)
        hits = [h for h in result.hits if allowed is None or h.id in allowed]
        if not hits:
            return None
        best = min(hits, key=lambda h: (h.distance if h.distance is not None else float("inf"), h.id))
        return Hit(best.id, best.name or best.id, float(best.distance or 0.0), cosine=best.cosine)

    async def most_similar(self, *, node_id: str | None, text: str, candidates: list[str] | None) -> Hit | None:
        """Eq. 3 through ``maxprob_search``; the most similar allowed Task and its cosine."""
        from services.embedding import ModelUnusable, maxprob_search
        from services.nodes.service import NodeNotFound

        model = await self._current()
        if model is None:
            return None
        try:
            result = await maxprob_search(
                self.client,
                source=self._source(node_id, text),
                target_label="Task",
                top_k=TOP_K,
                threshold=0.0,
                model=model,
            )
        except (NodeNotFound, ModelUnusable):
            return None
        allowed = None if candidates is None else set(candidates)
        hits = [h for h in result.hits if allowed is None or h.id in allowed]
        if not hits:
            return None
        best = max(hits, key=lambda h: (h.score, h.id))
        return Hit(best.id, best.name or best.id, best.cosine)

    async def cosine(self, a: str, b: str) -> float | None:
        """SEM_D (Eq. 3) of two nodes, None without a model or an embedding."""
        from services.embedding import ModelUnusable, semantic_similarity
        from services.nodes.service import NodeNotFound

        model = await self._current()
        if model is None:
            return None
        try:
            return float(await semantic_similarity(self.client, a, b, model=model))
        except (NodeNotFound, ModelUnusable):
            return None
