"""Checks an ingest batch against the ontology.

Two passes: :func:`validate_batch` needs no database (labels, types, properties,
endpoint pairs inside the batch, duplicates); :func:`validate_references` runs inside
the write transaction with the labels of referenced nodes that already exist, so a
dangling reference or a disallowed endpoint pair is caught before anything is written.

Both refuse what the ontology's ``owned`` section reserves for the service (Job, Policy
and EmbeddingModel nodes and every edge touching one, owned properties and relationship
types): every ingest path goes through here, so none can forge the service's own state.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any

from pydantic import BaseModel

from services.ingest.models import EdgeIn, IngestBatch, NodeIn
from services.ontology import Ontology
from services.ontology.validation import label_model, relationship_model, validate_properties_many
from services.ontology.violations import (
    Violation,
    VType,
    owned_endpoint,
    owned_label,
    owned_property,
    owned_relationship,
    unknown_label,
    unknown_type,
)


@dataclass
class PreparedBatch:
    """A validated batch, grouped for ``UNWIND``: rows per label and per relationship type."""

    node_rows: dict[str, list[dict[str, Any]]] = field(default_factory=dict)
    edge_rows: dict[str, list[dict[str, Any]]] = field(default_factory=dict)
    batch_labels: dict[str, str] = field(default_factory=dict)
    external_ids: set[str] = field(default_factory=set)
    """Edge endpoints that are not nodes of this batch: they must already exist."""


NodesChecked = Callable[[PreparedBatch, bool], None]
"""Called between the passes with the batch so far (its node rows final and sorted) and
whether the nodes had violations."""


def validate_batch(
    batch: IngestBatch, ontology: Ontology, on_nodes: NodesChecked | None = None
) -> tuple[PreparedBatch, list[Violation]]:
    """Both passes; ``on_nodes`` lets the caller write the nodes while the edges are checked.
    The edge pass only adds to ``edge_rows`` and ``external_ids`` after that call."""
    prepared = PreparedBatch()
    violations: list[Violation] = []
    first_seen = _node_pass(batch, ontology, prepared, violations)
    _lock_order(prepared.node_rows, key=lambda row: row["id"])
    if on_nodes is not None:
        on_nodes(prepared, bool(violations))
    _edge_pass(batch, ontology, prepared, violations, first_seen)
    _lock_order(prepared.edge_rows, key=lambda row: (row["source"], row["target"]))
    return prepared, violations


def _node_pass(
    batch: IngestBatch, ontology: Ontology, prepared: PreparedBatch, violations: list[Violation]
) -> dict[str, int]:
    """Duplicates and labels per node, then the properties of each label in one call."""
    first_seen: dict[str, int] = {}
    by_label: dict[str, list[int]] = {}
    for i, node in enumerate(batch.nodes):
        if node.id in first_seen:
            message = f"duplicate id {node.id!r} (first at nodes[{first_seen[node.id]}])"
            violations.append(Violation(("nodes", i, "id"), message, VType.DUPLICATE))
            continue
        first_seen[node.id] = i
        if node.label not in ontology.labels:
            violations.append(unknown_label(("nodes", i, "label"), node.label, ontology.labels))
            continue
        # Kept for the edge pass even when refused, so edges to the node are named too.
        prepared.batch_labels[node.id] = node.label
        if ontology.label(node.label).owned:
            violations.append(owned_label(("nodes", i, "label"), node.label))
            continue
        by_label.setdefault(node.label, []).append(i)
    nodes = batch.nodes
    for label, indexes in by_label.items():
        rows = prepared.node_rows.setdefault(label, [])
        items = [nodes[i] for i in indexes]
        model = label_model(label, ontology)
        owned = ontology.label(label).owned_properties
        for i, props in _valid_properties(model, owned, label, "nodes", indexes, items, ontology, violations):
            rows.append({"id": nodes[i].id, "props": props})
    return first_seen


def _edge_pass(
    batch: IngestBatch,
    ontology: Ontology,
    prepared: PreparedBatch,
    violations: list[Violation],
    first_seen: dict[str, int],
) -> None:
    """Duplicates, types and endpoint labels per edge, then the properties of each type in one call."""
    seen_edges: dict[tuple[str, str, str], int] = {}
    by_type: dict[str, list[int]] = {}
    batch_labels = prepared.batch_labels
    for i, edge in enumerate(batch.edges):
        loc = ("edges", i)
        key = (edge.source, edge.type, edge.target)
        if key in seen_edges:
            violations.append(
                Violation(loc, f"duplicate edge {key} (first at edges[{seen_edges[key]}])", VType.DUPLICATE)
            )
            continue
        seen_edges[key] = i
        if edge.type not in ontology.relationships:
            violations.append(unknown_type((*loc, "type"), edge.type, ontology.relationships))
            continue
        spec = ontology.relationship(edge.type)
        if spec.owned:
            violations.append(owned_relationship((*loc, "type"), edge.type))
            continue
        by_type.setdefault(edge.type, []).append(i)
        for end, node_id, allowed in (
            ("source", edge.source, spec.from_labels),
            ("target", edge.target, spec.to_labels),
        ):
            label = batch_labels.get(node_id)
            if label is None and node_id not in first_seen:
                prepared.external_ids.add(node_id)
            elif label is not None and ontology.label(label).owned:
                violations.append(owned_endpoint((*loc, end), edge.type, node_id, label))
            elif label is not None and label not in allowed:
                violations.append(_endpoint_violation((*loc, end), edge.type, end, node_id, label, allowed))
    edges = batch.edges
    for rel_type, indexes in by_type.items():
        rows = prepared.edge_rows.setdefault(rel_type, [])
        model = relationship_model(rel_type, ontology)
        owned = ontology.relationship(rel_type).owned_properties
        items = [edges[i] for i in indexes]
        for i, props in _valid_properties(model, owned, rel_type, "edges", indexes, items, ontology, violations):
            rows.append({"source": edges[i].source, "target": edges[i].target, "props": props})


def _valid_properties(
    model: type[BaseModel],
    owned: frozenset[str],
    owner: str,
    section: str,
    indexes: list[int],
    items: Sequence[NodeIn | EdgeIn],
    ontology: Ontology,
    violations: list[Violation],
) -> Iterator[tuple[int, dict[str, Any]]]:
    """``(batch index, normalised properties)`` of the items of one label or type whose
    properties are valid, checked in one call; the others' violations go to ``violations``.
    A property in ``owned`` (the service's alone) is refused by name; the rest of that
    item is still checked, so the client sees every problem at once."""
    locs = [(section, i, "properties") for i in indexes]
    given = [item.properties for item in items]
    refused: set[int] = set()
    for position, (i, props) in enumerate(zip(indexes, given, strict=True)):
        if not owned.isdisjoint(props):
            violations.extend(owned_property((section, i, "properties", k), k, owner) for k in props if k in owned)
            given[position] = {k: v for k, v in props.items() if k not in owned}
            refused.add(i)
    checked = validate_properties_many(model, given, locs, ontology)
    for i, (props, errors) in zip(indexes, checked, strict=True):
        violations.extend(errors)
        if not errors and i not in refused:
            yield i, props


def _lock_order(groups: dict[str, list[dict[str, Any]]], key: Callable[[dict[str, Any]], Any]) -> None:
    """Rows sorted by id: concurrent batches over the same ids then take Neo4j's locks in
    the same order whatever order the client sent, so one waits for the other instead of
    both deadlocking (two ingests of the same items in opposite orders)."""
    for rows in groups.values():
        rows.sort(key=key)


def validate_references(
    batch: IngestBatch,
    ontology: Ontology,
    prepared: PreparedBatch,
    existing_labels: dict[str, str],
) -> list[Violation]:
    """Second pass, with the labels of nodes already in the graph."""
    violations: list[Violation] = []
    for i, node in enumerate(batch.nodes):
        current = existing_labels.get(node.id)
        if current is not None and node.label in ontology.labels and current != node.label:
            violations.append(
                Violation(
                    ("nodes", i, "label"),
                    f"node {node.id!r} already exists with label {current!r}; a label cannot change",
                    VType.LABEL_CONFLICT,
                )
            )
    seen: set[tuple[str, str, str]] = set()
    for i, edge in enumerate(batch.edges):
        key = (edge.source, edge.type, edge.target)
        if edge.type not in ontology.relationships or key in seen or ontology.relationship(edge.type).owned:
            continue  # unknown or owned types and duplicates are already reported by validate_batch
        seen.add(key)
        spec = ontology.relationship(edge.type)
        for end, node_id, allowed in (
            ("source", edge.source, spec.from_labels),
            ("target", edge.target, spec.to_labels),
        ):
            if node_id not in prepared.external_ids:
                continue
            label = existing_labels.get(node_id)
            if label is None:
                violations.append(
                    Violation(
                        ("edges", i, end),
                        f"dangling reference: no node {node_id!r} in the batch or the graph",
                        VType.DANGLING_REFERENCE,
                    )
                )
            elif label in ontology.labels and ontology.label(label).owned:
                violations.append(owned_endpoint(("edges", i, end), edge.type, node_id, label))
            elif label not in allowed:
                violations.append(_endpoint_violation(("edges", i, end), edge.type, end, node_id, label, allowed))
    return violations


def _endpoint_violation(
    loc: tuple[str | int, ...], rel_type: str, end: str, node_id: str, label: str, allowed: frozenset[str]
) -> Violation:
    return Violation(
        loc,
        f"{rel_type} does not allow a {label} {end} ({node_id!r}); allowed {end} labels: {sorted(allowed)}",
        VType.ENDPOINT_NOT_ALLOWED,
    )
