"""Which :class:`SemanticIndex` the service uses: the graph embeddings when present."""

from __future__ import annotations

from typing import Any

from services.decomposition.semantic import NoEmbeddings, SemanticIndex
from services.graph.client import GraphClient


def semantic_index(app: Any, client: GraphClient) -> SemanticIndex:
    """The index kept on the app (built once), or one that finds nothing."""
    index = getattr(app.state, "semantic_index", None)
    if index is None:
        index = NoEmbeddings()
        app.state.semantic_index = index
    return index  # type: ignore[no-any-return]


async def cli_semantic_index(client: GraphClient) -> SemanticIndex:
    """The index for command-line runs (no app)."""
    return NoEmbeddings()
