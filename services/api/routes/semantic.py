"""``POST /v1/query/semantic``: embedding search (Task_search_semantic and
Find_maxprob_task of Algorithm 1; Eq. 2 and Eq. 3)."""

from __future__ import annotations

from fastapi import APIRouter
from fastapi.responses import JSONResponse

from services.api.deps import ClientDep, ReadScope, SettingsDep
from services.api.json_body import JsonSchemaRoute
from services.api.openapi import beyond_schema
from services.api.problems import problem
from services.embedding.models import SemanticHit, SemanticQuery, SemanticResult

router = APIRouter(prefix="/v1/query", tags=["embeddings"], dependencies=[ReadScope], route_class=JsonSchemaRoute)
NO_RELATION_VECTOR = "no_relation_vector"
TRAIN_HINT = "No embedding model exists yet. Train one with `ikg embed train` (or the embedding refresh job)."


def no_model_problem(detail: str = TRAIN_HINT) -> JSONResponse:
    return problem(409, "No embedding model", detail, type_="/problems/no-embedding-model")


def unusable_model_problem(exc: Exception) -> JSONResponse:
    return problem(
        409,
        "Embedding model unusable",
        f"{exc}. Retrain with `ikg embed train` (a model node the service did not write can be deleted).",
        type_="/problems/embedding-model-unusable",
    )


def _violation(path: str, message: str, kind: str) -> dict[str, str]:
    return {"path": path, "message": message, "type": kind}


def _check_limits(query: SemanticQuery, *, max_top_k: int, max_text: int, client: ClientDep) -> list[dict[str, str]]:
    ontology = client.queries.ontology
    violations = []
    if query.top_k > max_top_k:
        violations.append(_violation("body.top_k", f"at most {max_top_k}", "too_large"))
    if query.source.text is not None and len(query.source.text) > max_text:
        violations.append(_violation("body.source.text", f"at most {max_text} characters", "too_long"))
    if query.target_label not in ontology.labels:
        violations.append(_violation("body.target_label", f"unknown label {query.target_label!r}", "unknown_label"))
    if query.source.label is not None and query.source.label not in ontology.labels:
        violations.append(_violation("body.source.label", f"unknown label {query.source.label!r}", "unknown_label"))
    if query.relation is not None and query.relation not in ontology.relationships:
        violations.append(_violation("body.relation", f"unknown relationship type {query.relation!r}", "unknown_type"))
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
async def semantic_query(
    query: SemanticQuery, client: ClientDep, settings: SettingsDep
) -> SemanticResult | JSONResponse:
    """With `relation`: the targets t minimising ||h + e_relation - t|| (TransE, Eq. 2),
    e.g. a Component's tasks through HAS_PROPERTY. Without: the targets most cosine-similar
    to the source (Eq. 3). Scores are (1 + cos) / 2 in [0, 1]; `matched` compares the best
    with `threshold` (default from the server's settings). A text source, or a node added
    after training, is embedded from its features and neighbours without retraining.
    The answer names the embedding version it used."""
    from services.embedding import artifacts, lifecycle, search, store  # torch is imported on the first semantic query

    violations = _check_limits(
        query, max_top_k=settings.embedding_max_top_k, max_text=settings.embedding_max_text_length, client=client
    )
    if violations:
        return problem(422, "Invalid request", f"{len(violations)} violation(s)", violations=violations)
    source = search.Source(node_id=query.source.id, text=query.source.text, label=query.source.label or "")
    threshold = query.threshold if query.threshold is not None else settings.embedding_threshold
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
    except store.NoEmbeddingModel:
        return no_model_problem()
    except artifacts.ModelUnusable as exc:
        return unusable_model_problem(exc)
    except search.UnknownRelation as exc:
        return problem(
            422,
            "Invalid request",
            str(exc),
            violations=[_violation("body.relation", str(exc), NO_RELATION_VECTOR)],
        )
    hits = [SemanticHit(id=h.id, name=h.name, score=h.score, distance=h.distance) for h in result.hits]
    return SemanticResult(
        method=result.method,
        embedding_version=result.version,
        relation=query.relation,
        target_label=query.target_label,
        threshold=threshold,
        matched=bool(hits) and hits[0].score >= threshold,
        source_inductive=result.source_inductive,
        results=hits,
    )
