"""From extractions to an ingest batch: group mentions into entities, resolve them
against the graph, detect conflicting values, and attach provenance to every node and
edge (section 3.1.1, Figure 3: entity resolution, disambiguation and quality check
before the knowledge is stored).

Pure: it reads the known nodes it is given and writes nothing, so a dry run and a real
run plan exactly the same batch.
"""

from __future__ import annotations

import hashlib
import re
from collections import defaultdict
from dataclasses import dataclass, field
from typing import Any, Literal

from services.extraction.models import Attribute, Conflict, DocumentExtraction, MergeDecision, TextDocument
from services.extraction.open_vocab import EXTRACTOR as OPEN_VOCAB_EXTRACTOR
from services.extraction.resolution import KnownEntity, ResolutionIndex
from services.extraction.terms import content_words
from services.ingest.models import EdgeIn, IngestBatch, NodeIn
from services.ontology import Ontology

ID_PREFIX = {
    "Resource": "resource",
    "Component": "component",
    "ObjectEntity": "object",
    "Task": "task",
    "TaskFunction": "function",
    "EnvironmentFactor": "env",
    "ObjectTemplate": "template",
    "TaskSpace": "space",
    "Constraint": "constraint",
}
MAX_SPANS = 200
MAX_ALIASES = 20
_SLUG = re.compile(r"[^a-z0-9]+")


def slug(text: str) -> str:
    return _SLUG.sub("_", text.lower()).strip("_")[:80] or "x"


def known_entity(row: dict[str, Any], embedding_property: str) -> KnownEntity | None:
    props = row.get("properties") or {}
    name = props.get("name")
    if not name or not row.get("label"):
        return None
    emb = props.get(embedding_property)
    return KnownEntity(
        id=row["id"],
        label=row["label"],
        names=(name, *(props.get("aliases") or [])),
        description=props.get("description") or "",
        embedding=tuple(float(x) for x in emb) if isinstance(emb, list) and emb else None,
    )


@dataclass
class _Entity:
    key: str
    label: str
    name: str
    kind: str | None
    node_id: str | None = None
    surfaces: set[str] = field(default_factory=set)
    spans: list[str] = field(default_factory=list)
    documents: list[str] = field(default_factory=list)
    context: set[str] = field(default_factory=set)
    confidence: float = 0.0
    attributes: dict[str, tuple[Any, str]] = field(default_factory=dict)
    """property -> (value, document id)"""
    open_vocabulary: bool = True
    """Every mention came from the open-vocabulary extractor: resolution only proposes."""


@dataclass
class Plan:
    batch: IngestBatch
    merges: list[MergeDecision]
    proposals: list[MergeDecision]
    conflicts: list[Conflict]


def _differs(old: Any, new: Any) -> bool:
    if isinstance(old, int | float) and isinstance(new, int | float):
        return abs(float(old) - float(new)) > 1e-6 * max(1.0, abs(float(old)))
    return bool(old != new)


def _entities(
    documents: list[TextDocument], extractions: list[DocumentExtraction]
) -> tuple[dict[str, _Entity], dict[tuple[str, int], str]]:
    """Mentions -> entities (one per canonical name and label, or per graph node).

    An environment factor with a value is one requirement, not one factor: "temperature
    below 40 °C" and "temperature 15-35 °C" stay two nodes."""
    texts = {d.id: d.text for d in documents}
    entities: dict[str, _Entity] = {}
    owner: dict[tuple[str, int], str] = {}
    for ex in extractions:
        valued: dict[int, list[Attribute]] = defaultdict(list)
        for a in ex.attributes:
            if ex.mentions[a.mention].label == "EnvironmentFactor":
                valued[a.mention].append(a)
        for i, m in enumerate(ex.mentions):
            name = m.name
            if i in valued:
                attrs = valued[i]
                end = max(a.end for a in attrs)
                phrase = " ".join(texts[ex.document_id][m.start : end].split())
                name = phrase if len(phrase) <= 80 else f"{m.name} {attrs[0].text}"
            key = m.node_id or f"{m.label}|{name.lower()}"
            entity = entities.get(key)
            if entity is None:
                entity = entities[key] = _Entity(key, m.label, name, m.kind, m.node_id)
            entity.surfaces.add(m.text)
            entity.open_vocabulary &= m.extractor == OPEN_VOCAB_EXTRACTOR
            if len(entity.spans) < MAX_SPANS:
                entity.spans.append(f"{m.document_id}#{m.start}-{m.end}")
            if m.document_id not in entity.documents:
                entity.documents.append(m.document_id)
            if len(entity.spans) < MAX_SPANS:  # spans, and context words, of the first mentions suffice
                entity.spans.append(f"{m.document_id}#{m.start}-{m.end}")
                text = texts[ex.document_id]
                entity.context |= content_words(text[max(0, m.start - 80) : m.end + 80])
            entity.confidence = max(entity.confidence, m.confidence)
            owner[(ex.document_id, i)] = key
        for a in ex.attributes:
            entity = entities[owner[(ex.document_id, a.mention)]]
            value: Any = int(a.value) if a.property == "dof" else a.value
            entity.attributes.setdefault(a.property, (value, a.document_id))
            if ex.mentions[a.mention].label == "EnvironmentFactor":
                entity.attributes.setdefault("unit", (a.unit_si or "", a.document_id))
                entity.attributes.setdefault("value_text", (a.text, a.document_id))
    return entities, owner


def plan_batch(
    documents: list[TextDocument],
    extractions: list[DocumentExtraction],
    known_rows: list[dict[str, Any]],
    ontology: Ontology,
    *,
    merge_threshold: float,
    proposal_threshold: float,
    conflict_policy: Literal["flag", "refuse"],
    embedding_property: str = "embedding",
    extractor: str = "spacy-rules/1",
) -> Plan:
    known = {row["id"]: row for row in known_rows}
    index = ResolutionIndex.build(e for row in known_rows if (e := known_entity(row, embedding_property)))
    entities, owner = _entities(documents, extractions)
    ids: dict[str, str] = {}
    merges: list[MergeDecision] = []
    proposals: list[MergeDecision] = []
    conflicts: list[Conflict] = []
    sources = {d.id: d.source for d in documents if d.source}
    nodes: list[NodeIn] = []
    taken: set[str] = set()

    for key, entity in entities.items():
        new_id = _fresh_id(entity, known, taken)
        target: str | None = entity.node_id if entity.node_id in known else None
        if target is None:
            found = [
                c
                for surface in sorted({entity.name, *entity.surfaces})
                for c in index.candidates(surface, entity.label, context=frozenset(entity.context))
            ]
            best = max(found, key=lambda c: (c.score, c.entity.id), default=None)
            if best is not None and best.score >= proposal_threshold:
                decision = MergeDecision(
                    entity=new_id,
                    candidate=best.entity.id,
                    score=best.score,
                    # A term no gazetteer lists is never merged silently: at most proposed.
                    applied=best.score >= merge_threshold and not entity.open_vocabulary,
                    reasons=best.reasons,
                )
                (merges if decision.applied else proposals).append(decision)
                if decision.applied:
                    target = best.entity.id
        existing = (known.get(target) or {}).get("properties", {}) if target else {}
        clashes = [
            Conflict(node_id=target, property=p, existing=existing[p], new=v, document_id=doc, action="refused")
            for p, (v, doc) in entity.attributes.items()
            if target and p in existing and p not in ("unit", "value_text") and _differs(existing[p], v)
        ]
        if clashes:
            if conflict_policy == "flag":
                clashes = [c.model_copy(update={"action": "flagged"}) for c in clashes]
                target, existing = None, {}  # kept apart: the quality report lists the contradiction
            conflicts.extend(clashes)
        node_id = target or new_id
        taken.add(node_id)
        ids[key] = node_id
        nodes.append(_node(node_id, entity, existing, ontology, sources, extractor))

    edges = _edges(extractions, owner, ids, ontology)
    # The same node reached twice (two entities merged into one existing node): one row.
    merged_nodes: dict[str, NodeIn] = {}
    for node in nodes:
        if node.id in merged_nodes:
            merged_nodes[node.id].properties = _union(merged_nodes[node.id].properties, node.properties)
        else:
            merged_nodes[node.id] = node
    return Plan(IngestBatch(nodes=list(merged_nodes.values()), edges=edges), merges, proposals, conflicts)


def _fresh_id(entity: _Entity, known: dict[str, Any], taken: set[str]) -> str:
    base = f"{ID_PREFIX.get(entity.label, entity.label.lower())}:{slug(entity.name)}"
    candidate = base
    if candidate in known or (candidate in taken):
        digest = hashlib.sha256(("|".join(sorted(entity.documents)) + entity.key).encode()).hexdigest()[:8]
        candidate = f"{base}:x{digest}"
    return candidate


def _union(a: dict[str, Any], b: dict[str, Any]) -> dict[str, Any]:
    out = dict(a)
    for k, v in b.items():
        if isinstance(v, list) and isinstance(out.get(k), list):
            out[k] = list(dict.fromkeys([*out[k], *v]))
        else:
            out.setdefault(k, v)
    return out


def _node(
    node_id: str,
    entity: _Entity,
    existing: dict[str, Any],
    ontology: Ontology,
    sources: dict[str, str],
    extractor: str,
) -> NodeIn:
    allowed = ontology.label(entity.label).properties
    name = existing.get("name") or entity.name
    aliases = [*(existing.get("aliases") or [])]
    for surface in sorted(entity.surfaces | ({entity.name} if entity.name != name else set())):
        if surface.lower() != str(name).lower() and surface not in aliases and len(aliases) < MAX_ALIASES:
            aliases.append(surface)
    props: dict[str, Any] = {"name": name}
    if aliases:
        props["aliases"] = aliases
    if entity.kind and "kind" in allowed and "kind" not in existing:
        kind_spec = allowed["kind"]
        if not kind_spec.enum or entity.kind in kind_spec.enum:
            props["kind"] = entity.kind
    props["provenance_documents"] = list(
        dict.fromkeys([*(existing.get("provenance_documents") or []), *entity.documents])
    )
    props["provenance_spans"] = list(dict.fromkeys([*(existing.get("provenance_spans") or []), *entity.spans]))[
        -MAX_SPANS:
    ]
    props["extractor"] = existing.get("extractor") or extractor
    props["confidence"] = round(max(entity.confidence, float(existing.get("confidence") or 0.0)), 4)
    doc_sources = [sources[d] for d in entity.documents if d in sources]
    if doc_sources and "source" not in existing:
        props["source"] = "; ".join(dict.fromkeys(doc_sources))
    for prop, (value, _doc) in entity.attributes.items():
        if prop in allowed and prop not in existing:
            props[prop] = value
    return NodeIn(id=node_id, label=entity.label, properties=props)


def _edges(
    extractions: list[DocumentExtraction],
    owner: dict[tuple[str, int], str],
    ids: dict[str, str],
    ontology: Ontology,
) -> list[EdgeIn]:
    best: dict[tuple[str, str, str], EdgeIn] = {}
    for ex in extractions:
        for rel in ex.relations:
            source = ids[owner[(ex.document_id, rel.source)]]
            target = ids[owner[(ex.document_id, rel.target)]]
            if source == target:
                continue
            props: dict[str, Any] = {
                "confidence": rel.confidence,
                "extractor": rel.extractor,
                "provenance_document": rel.document_id,
                "provenance_span": f"{rel.start}-{rel.end}",
            }
            if rel.quantity is not None and "quantity" in ontology.relationship(rel.type).properties:
                props["quantity"] = rel.quantity
            key = (source, rel.type, target)
            if key not in best or best[key].properties["confidence"] < rel.confidence:
                best[key] = EdgeIn(source=source, target=target, type=rel.type, properties=props)
    return list(best.values())
