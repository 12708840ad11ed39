"""Which :class:`SemanticIndex` the service uses: the graph embeddings of
:mod:`services.embedding` (the API makes one per app at start-up)."""

from __future__ import annotations

from collections.abc import Callable

from services.core.settings import Settings
from services.decomposition.embedding_index import GraphEmbeddingIndex
from services.decomposition.semantic import SemanticIndex, index_for
from services.graph.client import GraphClient

Progress = Callable[[int, float], None]
"""(epoch, mean loss), as ``services.embedding.train.Progress`` (not imported: it pulls in torch)."""


def semantic_index(client: GraphClient) -> SemanticIndex:
    """The index over the graph embeddings (it finds nothing while no model exists), with
    the search steps ``IKG_DECOMPOSITION_METHODS`` allows. Stateless: the API keeps one per
    app, a command-line run makes its own."""
    return index_for(client.settings.decomposition_methods, GraphEmbeddingIndex(client))


async def ensure_embeddings(client: GraphClient, settings: Settings, *, progress: Progress | None = None) -> int:
    """Train the embedding model (seeded, default hyper-parameters) unless a usable current
    one covers every node; returns the model version. ``progress`` is called after each
    training epoch with (epoch, loss), and not at all when no training was needed."""
    from services.embedding import ModelUnusable, NoEmbeddingModel, status, train_model, trained_model

    try:
        st = await status(client)
        await trained_model(client, st.model)
        if st.stale_nodes == 0:
            return int(st.model.version)
    except (NoEmbeddingModel, ModelUnusable):
        pass
    return int((await train_model(client, settings, progress=progress)).version)
