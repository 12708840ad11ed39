"""``POST /v1/query/semantic``: embedding search (Task_search_semantic and
Find_maxprob_task of Algorithm 1; Eq. 2 and Eq. 3)."""

from __future__ import annotations

from fastapi import APIRouter

from services.api.deps import ClientDep, ReadScope, SettingsDep
from services.api.json_body import JsonSchemaRoute
from services.api.openapi import beyond_schema
from services.embedding.errors import UnknownRelation
from services.embedding.models import SemanticHit, SemanticQuery, SemanticResult
from services.ontology.violations import Violation, ViolationError

router = APIRouter(prefix="/v1/query", tags=["embeddings"], dependencies=[ReadScope], route_class=JsonSchemaRoute)
NO_RELATION_VECTOR = "no_relation_vector"


def _check_limits(query: SemanticQuery, *, max_top_k: int, max_text: int, client: ClientDep) -> list[Violation]:
    ontology = client.queries.ontology
    violations = []
    if query.top_k > max_top_k:
        violations.append(Violation("body.top_k", f"at most {max_top_k}", "too_large"))
    if query.source.text is not None and len(query.source.text) > max_text:
        violations.append(Violation("body.source.text", f"at most {max_text} characters", "too_long"))
    if query.target_label not in ontology.labels:
        violations.append(Violation("body.target_label", f"unknown label {query.target_label!r}", "unknown_label"))
    if query.source.label is not None and query.source.label not in ontology.labels:
        violations.append(Violation("body.source.label", f"unknown label {query.source.label!r}", "unknown_label"))
    if query.relation is not None and query.relation not in ontology.relationships:
        violations.append(Violation("body.relation", f"unknown relationship type {query.relation!r}", "unknown_type"))
    return violations


@router.post(
    "/semantic",
    response_model=SemanticResult,
    summary="Semantic search over the graph embeddings (translation or cosine)",
    responses={
        404: {"description": "The source node id is not in the graph"},
        409: {
            "description": "No embedding model has been trained yet, or the current one is unusable (its weights "
            "are missing from the embedding store or do not verify); the problem says how to train one"
        },
        # Whether the model has a vector for a relation depends on the graph it was trained on.
        422: beyond_schema(
            "Unknown label or relationship type, a limit exceeded, or a relation the current model has no "
            "vector for; every violation listed",
            NO_RELATION_VECTOR,
        ),
        429: {"description": "Every worker for inductive embeddings is busy; see Retry-After"},
        504: {"description": "An inductive embedding ran past `IKG_EMBEDDING_INFERENCE_TIMEOUT_S`"},
    },
)
async def semantic_query(query: SemanticQuery, client: ClientDep, settings: SettingsDep) -> SemanticResult:
    """With `relation`: the targets t minimising ||h + e_relation - t|| (TransE, Eq. 2),
    e.g. a Component's tasks through HAS_PROPERTY. Without: the targets most cosine-similar
    to the source (Eq. 3). Each hit has its raw `cosine` in [-1, 1] and the `score`
    (1 + cos) / 2 in [0, 1]; `matched` tells whether the best hit's cosine reaches
    `threshold`, lambda on the raw cosine (default `IKG_SEMANTIC_LAMBDA`, the lambda of
    /v1/decompose too). A text source without a relation is compared on the text blocks of
    names (`features`, `IKG_SEMANTIC_TEXT_FEATURES`); with a relation, or a node added
    after training, it is embedded from its features and neighbours without retraining.
    The answer names the embedding version it used."""
    from services.embedding import lifecycle, search  # torch is imported on the first semantic query

    violations = _check_limits(
        query, max_top_k=settings.embedding_max_top_k, max_text=settings.embedding_max_text_length, client=client
    )
    if violations:
        raise ViolationError(violations)
    source = search.Source(node_id=query.source.id, text=query.source.text, label=query.source.label or "")
    threshold = query.threshold if query.threshold is not None else settings.semantic_lambda
    # NoEmbeddingModel and ModelUnusable are 409s (services/api/problems.py).
    try:
        model = await lifecycle.current_model(client)
        if query.relation is not None:
            result = await search.translation_search(
                client,
                source=source,
                relation=query.relation,
                target_label=query.target_label,
                top_k=query.top_k,
                exact=query.exact,
                model=model,
            )
        else:
            result = await search.maxprob_search(
                client,
                source=source,
                target_label=query.target_label,
                top_k=query.top_k,
                threshold=threshold,
                exact=query.exact,
                model=model,
            )
    except UnknownRelation as exc:
        raise ViolationError([Violation("body.relation", str(exc), NO_RELATION_VECTOR)], detail=str(exc)) from exc
    hits = [SemanticHit(id=h.id, name=h.name, score=h.score, cosine=h.cosine, distance=h.distance) for h in result.hits]
    return SemanticResult(
        method=result.method,
        embedding_version=result.version,
        relation=query.relation,
        target_label=query.target_label,
        threshold=threshold,
        matched=bool(hits) and hits[0].cosine >= threshold,
        source_inductive=result.source_inductive,
        features=result.features,
        results=hits,
    )
