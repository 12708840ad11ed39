"""``GET /v1/embeddings``: the status of the current embedding model."""

from __future__ import annotations

from fastapi import APIRouter

from services.api.deps import ClientDep, ReadScope
from services.api.json_body import JsonSchemaRoute
from services.embedding.errors import ModelRecordInvalid, ModelUnusable, NoEmbeddingModel
from services.embedding.models import EmbeddingModelOut, EmbeddingStatusOut

router = APIRouter(prefix="/v1/embeddings", tags=["embeddings"], dependencies=[ReadScope], route_class=JsonSchemaRoute)


@router.get(
    "",
    response_model=EmbeddingStatusOut,
    summary="Current embedding model: version, when trained, metrics, nodes newer than it",
)
async def embedding_status(client: ClientDep) -> EmbeddingStatusOut:
    """`model` is null before the first training; `usable` says whether its weights are in
    the embedding store and verify (else `detail` says why); `stale_nodes` counts the nodes whose
    embedding is missing or out of date (added, edited, or with edges added or removed
    since it was computed) until `ikg embed refresh` runs."""
    from services.embedding import lifecycle, store  # torch is imported on first use

    try:
        st = await lifecycle.status(client)
    except (NoEmbeddingModel, ModelRecordInvalid) as exc:
        return EmbeddingStatusOut(model=None, stale_nodes=await store.stale_count(client, version=-1), detail=str(exc))
    m = st.model
    try:
        await lifecycle.trained_model(client, m)
        usable, detail = True, None
    except ModelUnusable as exc:
        usable, detail = False, str(exc)
    return EmbeddingStatusOut(
        model=EmbeddingModelOut(
            id=m.id,
            version=m.version,
            trained_at=m.trained_at,
            train_seconds=m.train_seconds,
            n_nodes=m.n_nodes,
            n_edges=m.n_edges,
            dim=m.dim,
            snapshot_hash=m.snapshot_hash,
            relation_types=m.relation_types,
            params=m.params,
            metrics=m.metrics,
        ),
        stale_nodes=st.stale_nodes,
        usable=usable,
        detail=detail,
    )
