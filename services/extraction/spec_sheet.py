"""Spec-sheet tables for ``POST /v1/ingest/csv`` (section 3.1.1: "the tabular knowledge
should be integrated and compressed"): one row per entity, columns mapped to ontology
properties by a small mapping file, units in the headers ("Payload (lb)", "Reach [m]")
or in the cells ("850 mm") normalised with pint to the unit the property names.

Mapping (YAML or JSON)::

    label: Resource
    id: "resource:{Model}"        # optional; default: resolution against the graph, else label:slug(name)
    columns: {Model: model, Name: name, "Payload (lb)": payload_kg, "Reach [m]": reach_mm}
    aliases: [Model]              # optional: columns whose values are also aliases
    defaults: {kind: robot}       # optional: properties every row gets

Every node records its provenance: the table as document, the row's character span,
the ``spec-sheet/1`` extractor and confidence 1.0.
"""

from __future__ import annotations

import csv
import io
import re
from typing import Any

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from services.core.patterns import linear
from services.core.settings import Settings
from services.extraction import units
from services.extraction.builder import ID_PREFIX, known_entity, slug
from services.extraction.resolution import ResolutionIndex
from services.graph.client import GraphClient
from services.ingest.models import NODE_ID_PATTERN, IngestBatch, NodeIn
from services.offload.pool import run_cpu
from services.ontology import Ontology, PropertySpec, get_ontology
from services.ontology.validation import Violation
from services.ontology.violations import ViolationError, owned_label, owned_property

EXTRACTOR = "spec-sheet/1"
FILE = "spec_sheet.csv"
# Headers, cells and id templates are client text: RE2, linear time (a header of 60k "("
# took seconds per request with a backtracking engine).
_HEADER_UNIT = linear(r"^(?P<name>.*?)\s*[\(\[](?P<unit>[^\)\]]+)[\)\]]\s*$")
_CELL = linear(r"^\s*(?P<num>[-+]?\d+(?:[.,]\d+)?)\s*(?P<unit>[^\d\s].*)?$")
_TEMPLATE = linear(r"\{([^{}]+)\}")


class SpecSheetMapping(BaseModel):
    model_config = ConfigDict(extra="forbid")

    label: str
    columns: dict[str, str] = Field(description="Header -> ontology property.")
    id: str | None = Field(default=None, description="Id template over headers, e.g. `resource:{Model}`.")
    aliases: list[str] = Field(default_factory=list)
    defaults: dict[str, Any] = Field(default_factory=dict)


def parse_mapping(text: str, ontology: Ontology) -> SpecSheetMapping:
    violations: list[Violation] = []
    try:
        data = yaml.safe_load(text)
        mapping = SpecSheetMapping.model_validate(data)
    except (yaml.YAMLError, ValidationError) as exc:
        raise ViolationError([Violation("mapping", f"not a spec-sheet mapping: {exc}", "bad_mapping")]) from exc
    spec = ontology.labels.get(mapping.label)
    if spec is None:
        violations.append(Violation("mapping.label", f"unknown label {mapping.label!r}", "unknown_label"))
    elif spec.owned:
        violations.append(owned_label(("mapping", "label"), mapping.label))
    else:
        for header, prop in mapping.columns.items():
            if prop not in spec.properties:
                violations.append(
                    Violation(
                        f"mapping.columns.{header}", f"{mapping.label} has no property {prop!r}", "unknown_property"
                    )
                )
            elif prop in spec.owned_properties:
                violations.append(owned_property(("mapping", "columns", header), prop, mapping.label))
        violations += [
            owned_property(("mapping", "defaults", prop), prop, mapping.label)
            for prop in mapping.defaults
            if prop in spec.owned_properties
        ]
    if violations:
        raise ViolationError(violations)
    return mapping


def header_unit(header: str) -> str | None:
    """``"Payload (lb)"`` -> ``"lb"`` (a pint expression), or None."""
    match = _HEADER_UNIT.match(header)
    return units.pint_unit(match["unit"]) if match else None


def _typed(raw: str, spec: PropertySpec, prop: str, unit_hint: str | None) -> Any:
    if spec.type in ("float", "integer"):
        match = _CELL.match(raw)
        if not match:
            raise ValueError(f"{raw!r} is not a number")
        value = float(match["num"].replace(",", "."))
        unit = units.pint_unit(match["unit"]) if match["unit"] else unit_hint
        target = units.property_unit(prop)
        if unit and target:
            converted = units.convert(value, unit, target)
            if converted is None:
                raise ValueError(f"unit {unit!r} does not fit {prop} ({target})")
            value = round(converted, 9)
        if spec.type == "integer":
            if value != int(value):
                raise ValueError(f"{raw!r} is not an integer")
            return int(value)
        return value
    if spec.type == "boolean":
        lowered = raw.strip().lower()
        if lowered not in ("true", "false", "yes", "no"):
            raise ValueError("expected true or false")
        return lowered in ("true", "yes")
    if spec.type == "string_list":
        return [x.strip() for x in raw.split(";") if x.strip()]
    if spec.type == "float_list":
        return [float(x) for x in raw.split(";")]
    return raw.strip()


def _row_spans(text: str) -> list[tuple[int, int]]:
    spans, pos = [], 0
    for line in text.splitlines(keepends=True):
        spans.append((pos, pos + len(line.rstrip("\r\n"))))
        pos += len(line)
    return spans


def parse_spec_sheet(
    text: str,
    mapping: SpecSheetMapping,
    ontology: Ontology,
    *,
    document_id: str = FILE,
    known_rows: list[dict[str, Any]] | None = None,
    merge_threshold: float = 0.9,
    conflict_policy: str = "flag",
) -> IngestBatch:
    """One node per row; raise :class:`ViolationError` with ``spec_sheet.csv[row].header`` paths."""
    spec = ontology.label(mapping.label)
    reader = csv.DictReader(io.StringIO(text))
    headers = reader.fieldnames or []
    violations = [
        Violation(f"{FILE}.header", f"mapped column {h!r} is not in the header {headers}", "missing_column")
        for h in mapping.columns
        if h not in headers
    ]
    if violations:
        raise ViolationError(violations)
    index = ResolutionIndex.build(
        e for r in known_rows or [] if r.get("label") == mapping.label and (e := known_entity(r, "embedding"))
    )
    spans = _row_spans(text)
    known = {r["id"]: r for r in known_rows or []}
    nodes: list[NodeIn] = []
    for i, row in enumerate(reader, 1):
        where = f"{FILE}[{i}]"
        props: dict[str, Any] = dict(mapping.defaults)
        for header, prop in mapping.columns.items():
            raw = row.get(header) or ""
            if not raw.strip():
                continue
            try:
                props[prop] = _typed(raw, spec.properties[prop], prop, header_unit(header))
            except ValueError as exc:
                violations.append(Violation(f"{where}.{header}", f"row {i}, column {header!r}: {exc}", "csv_cell"))
        aliases = [row[h].strip() for h in mapping.aliases if row.get(h) and row[h].strip() != props.get("name")]
        if aliases:
            props["aliases"] = list(dict.fromkeys([*props.get("aliases", []), *aliases]))
        start, end = spans[reader.line_num - 1] if reader.line_num - 1 < len(spans) else (0, 0)
        props.update(
            provenance_documents=[document_id],
            provenance_spans=[f"{document_id}#{start}-{end}"],
            extractor=EXTRACTOR,
            confidence=1.0,
        )
        node_id = _row_id(mapping, row, props, index, merge_threshold)
        existing = (known.get(node_id) or {}).get("properties") or {} if node_id else {}
        clashes = [p for p in mapping.columns.values() if p in props and p in existing and props[p] != existing[p]]
        if clashes and conflict_policy == "refuse":
            violations += [
                Violation(
                    f"{where}.{p}",
                    f"{node_id}.{p} is {existing[p]!r} in the graph; row {i} says {props[p]!r}",
                    "conflict",
                )
                for p in clashes
            ]
            continue
        if clashes:  # flagged: kept apart as its own node; GET /v1/quality lists the contradiction
            node_id, existing = f"{node_id}:{slug(document_id)}_row{i}", {}
        if existing.get("name") and existing["name"] != props.get("name"):
            props["aliases"] = list(
                dict.fromkeys([*(existing.get("aliases") or []), *props.get("aliases", []), str(props.get("name"))])
            )
            props["name"] = existing["name"]
        for key in ("provenance_documents", "provenance_spans"):
            props[key] = list(dict.fromkeys([*(existing.get(key) or []), *props[key]]))
        if node_id is None or not re.match(NODE_ID_PATTERN, node_id):
            violations.append(Violation(f"{where}.id", f"row {i}: no valid id (got {node_id!r})", "bad_id"))
            continue
        nodes.append(NodeIn(id=node_id, label=mapping.label, properties=props))
    if violations:
        raise ViolationError(violations)
    return IngestBatch(nodes=nodes)


def _row_id(
    mapping: SpecSheetMapping, row: dict[str, str], props: dict[str, Any], index: ResolutionIndex, threshold: float
) -> str | None:
    if mapping.id:
        try:
            return str(_TEMPLATE.sub(lambda m: slug(row[m.group(1)]), mapping.id))
        except KeyError:
            return None
    name = props.get("name")
    if not isinstance(name, str) or not name:
        return None
    best = next(iter(index.candidates(name, mapping.label)), None)
    if best is not None and best.score >= threshold:
        return best.entity.id
    return f"{ID_PREFIX.get(mapping.label, mapping.label.lower())}:{slug(name)}"


def plan_spec_sheet(
    sheet_text: str, mapping_text: str, known_rows: list[dict[str, Any]], settings: Settings
) -> IngestBatch | list[Violation]:
    """The CPU part, run in a pool worker: the batch, or every violation."""
    ontology = get_ontology()
    try:
        mapping = parse_mapping(mapping_text, ontology)
        return parse_spec_sheet(
            sheet_text,
            mapping,
            ontology,
            known_rows=known_rows,
            merge_threshold=settings.extraction_merge_threshold,
            conflict_policy=settings.extraction_conflict_policy,
        )
    except ViolationError as exc:
        return exc.violations


async def spec_sheet_batch(client: GraphClient, sheet_text: str, mapping_text: str | None) -> IngestBatch:
    """The ``spec_sheet`` + ``mapping`` parts of ``POST /v1/ingest/csv`` as an ingest batch;
    the parsing runs in the process's pool (the API) under the document time bound."""
    if mapping_text is None:
        raise ViolationError([Violation("mapping", "a spec_sheet upload needs a mapping file", "missing_mapping")])
    settings = client.settings
    known = await client.read_named(
        "extraction/known_entities",
        limit=settings.extraction_max_known_entities,
        owned_labels=sorted(client.queries.ontology.owned_labels),
    )
    planned = await run_cpu(
        plan_spec_sheet,
        sheet_text,
        mapping_text,
        known,
        settings,
        timeout_s=settings.extraction_document_timeout_s,
        first_stage="spec_sheet",
        budget_s=settings.extraction_budget_s(),
    )
    if isinstance(planned, list):
        raise ViolationError(planned)
    return planned
