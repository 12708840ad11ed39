"""``POST /v1/ingest/text``: documents in, validated, resolved, provenance-carrying
graph data out, through the same transactional ingest as ``POST /v1/ingest``."""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

from services.core.settings import Settings
from services.extraction.builder import Plan, plan_batch
from services.extraction.models import NOT_BLANK, Conflict, TextDocument, TextIngestRequest, TextIngestResponse
from services.graph.client import GraphClient
from services.ingest import writer
from services.ingest.models import IngestBatch, IngestResult
from services.ingest.validation import validate_batch
from services.offload.pool import run_cpu, stage
from services.ontology import Ontology, get_ontology
from services.ontology.validation import Violation
from services.ontology.violations import ViolationError


class TooManyDocuments(ValueError):
    def __init__(self, count: int, limit: int) -> None:
        super().__init__(f"{count} documents; the limit is {limit}")
        self.count = count
        self.limit = limit


def check_documents(documents: list[TextDocument], settings: Settings) -> list[Violation]:
    """Limits first, before any work: count (413, raised), then every per-document problem."""
    if len(documents) > settings.extraction_max_documents:
        raise TooManyDocuments(len(documents), settings.extraction_max_documents)
    violations: list[Violation] = []
    if not documents:
        violations.append(Violation("documents", "at least one document is required", "too_short"))
    first: dict[str, int] = {}
    for i, doc in enumerate(documents):
        if doc.id in first:
            violations.append(
                Violation(
                    f"documents[{i}].id", f"duplicate id {doc.id!r} (first at documents[{first[doc.id]}])", "duplicate"
                )
            )
        first.setdefault(doc.id, i)
        if len(doc.text) > settings.extraction_max_document_chars:
            violations.append(
                Violation(
                    f"documents[{i}].text",
                    f"{len(doc.text)} characters; the limit is {settings.extraction_max_document_chars}",
                    "too_long",
                )
            )
        elif not re.search(NOT_BLANK, doc.text):
            violations.append(Violation(f"documents[{i}].text", "empty or whitespace-only document", "empty"))
    return violations


def plan_documents(
    documents: list[TextDocument], known_rows: list[dict[str, Any]], settings: Settings, ontology: Ontology
) -> tuple[Plan, list[Any]]:
    """CPU part (spaCy + resolution), one pool stage per document (each has its own time bound)."""
    from services.extraction.open_vocab import typer_for
    from services.extraction.pipeline import EXTRACTOR, extract_doc, load_nlp, matcher_for

    stage("term corpus", settings.extraction_corpus_timeout_s)
    nlp = load_nlp(settings.extraction_spacy_model)
    graph_rows = [
        {"id": r["id"], "label": r["label"], **{k: r["properties"].get(k) for k in ("name", "aliases", "description")}}
        for r in known_rows
    ]
    matcher = matcher_for(nlp, ontology, graph_rows)
    # Loading MiniLM and calibrating the typer (once per worker) has its own bound.
    stage("open-vocabulary typer", settings.extraction_corpus_timeout_s)
    typer = typer_for(settings.extraction_open_vocabulary)
    extractions = []
    for i, document in enumerate(documents):
        stage(f"documents[{i}]")
        extractions.append(extract_doc(nlp(document.text), document.id, matcher, typer))
    stage("resolution")
    plan = plan_batch(
        documents,
        extractions,
        known_rows,
        ontology,
        merge_threshold=settings.extraction_merge_threshold,
        proposal_threshold=settings.extraction_proposal_threshold,
        conflict_policy=settings.extraction_conflict_policy,
        embedding_property=settings.extraction_embedding_property,
        extractor=EXTRACTOR,
    )
    return plan, extractions


@dataclass
class PlannedText:
    """What a worker process hands back: the violations, or the batch to write and the
    answer already rendered as JSON (a large answer is never re-encoded on the event loop)."""

    violations: list[Violation]
    batch: IngestBatch | None = None
    body: bytes = b""


def plan_text(
    documents: list[TextDocument], known_rows: list[dict[str, Any]], settings: Settings, dry_run: bool
) -> PlannedText:
    """Everything of ``POST /v1/ingest/text`` that needs a CPU, run in a pool worker."""
    ontology = get_ontology()
    plan, extractions = plan_documents(documents, known_rows, settings, ontology)
    refused = [c for c in plan.conflicts if c.action == "refused"]
    if refused:
        return PlannedText(conflict_violations(refused, documents))
    if dry_run:
        _, problems = validate_batch(plan.batch, ontology)
        if problems:
            return PlannedText(problems)
    response = TextIngestResponse(
        dry_run=dry_run,
        documents=len(documents),
        extractions=extractions,
        batch=plan.batch,
        merges=plan.merges,
        proposals=plan.proposals,
        term_proposals=[t for ex in extractions for t in ex.term_proposals],
        conflicts=plan.conflicts,
    )
    return PlannedText([], None if dry_run else plan.batch, response.model_dump_json(exclude={"result"}).encode())


@dataclass
class TextAnswer:
    """The JSON of a :class:`TextIngestResponse` and the write's result (``None`` on a dry run)."""

    body: bytes
    result: IngestResult | None


def with_result(body: bytes, result: IngestResult | None) -> TextAnswer:
    """The rendered answer (an object without ``result``) with its ``result`` member added."""
    value = result.model_dump_json().encode() if result is not None else b"null"
    return TextAnswer(body[:-1] + b',"result":' + value + b"}", result)


def conflict_violations(conflicts: list[Conflict], documents: list[TextDocument]) -> list[Violation]:
    position = {d.id: i for i, d in enumerate(documents)}
    return [
        Violation(
            f"documents[{position.get(c.document_id, 0)}].text",
            f"{c.node_id}.{c.property} is {c.existing!r} in the graph; the document says {c.new!r}",
            "conflict",
        )
        for c in conflicts
    ]


async def known_entities(client: GraphClient) -> list[dict[str, Any]]:
    """The graph's nodes the extraction may resolve to: none of the labels the service owns."""
    return await client.read_named(
        "extraction/known_entities",
        limit=client.settings.extraction_max_known_entities,
        owned_labels=sorted(client.queries.ontology.owned_labels),
    )


async def ingest_text(client: GraphClient, request: TextIngestRequest) -> TextAnswer:
    """The answer of ``POST /v1/ingest/text`` (a :class:`TextIngestResponse` as JSON). The CPU
    work runs in the process's pool (the API) under the per-document time bound."""
    settings = client.settings
    violations = check_documents(request.documents, settings)
    if violations:
        raise ViolationError(violations)
    known = await known_entities(client)
    planned = await run_cpu(
        plan_text,
        request.documents,
        known,
        settings,
        request.dry_run,
        timeout_s=settings.extraction_document_timeout_s,
        first_stage="the request",
        budget_s=settings.extraction_budget_s(len(request.documents)),
    )
    if planned.violations:
        raise ViolationError(planned.violations)
    result = None
    if not request.dry_run:
        assert planned.batch is not None
        result = await writer.ingest(client, planned.batch)
    return with_result(planned.body, result)
