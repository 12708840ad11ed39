"""CSV uploads for ``POST /v1/ingest/csv``: the same semantics as JSON ingest, with
violations that name the file, the row and the column.

nodes.csv: ``id,label,<property>...``; edges.csv: ``source,target,type,<property>...``.
Cells are typed by the ontology: integers, floats, ``true``/``false``, and lists as
``a;b;c``. An empty cell leaves the property out.

Rows are streamed from the uploaded file (decoded incrementally as UTF-8) and reading
stops at the row limit, so an oversized upload is refused without being read whole.
"""

from __future__ import annotations

import codecs
import csv
import math
from collections.abc import Iterator
from typing import IO, Any

from pydantic import ValidationError

from services.core.limits import MAX_STRING_CHARS
from services.ingest.models import EdgeIn, IngestBatch, NodeIn
from services.ontology import Ontology, PropertySpec
from services.ontology.validation import pydantic_violations
from services.ontology.violations import BATCH_REJECTED, Loc, Violation, ViolationError, VType, too_long

NODE_COLUMNS = ("id", "label")
EDGE_COLUMNS = ("source", "target", "type")
FILES = {"nodes": "nodes.csv", "edges": "edges.csv"}
# Python's csv module refuses fields above this many characters (a csv.Error, reported as a
# violation); cells are bounded below it.
assert MAX_STRING_CHARS < csv.field_size_limit()


class TooManyRows(ValueError):
    def __init__(self, limit: int) -> None:
        super().__init__(f"the CSV files have more than {limit} data rows in total; the limit is {limit}")
        self.limit = limit


def _cell(value: str, spec: PropertySpec) -> Any:
    if spec.type == "string":
        return value
    if spec.type == "integer":
        return int(value)
    if spec.type == "float":
        return _finite(value)
    if spec.type == "boolean":
        lowered = value.strip().lower()
        if lowered not in ("true", "false"):
            raise ValueError("expected true or false")
        return lowered == "true"
    items = [item.strip() for item in value.split(";")]
    return items if spec.type == "string_list" else [_finite(item) for item in items]


def _finite(value: str) -> float:
    number = float(value)
    if not math.isfinite(number):
        raise ValueError("NaN and infinity are not storable numbers")
    return number


def _text_lines(raw: IO[bytes], file: str, violations: list[Violation]) -> Iterator[str]:
    """Decode ``raw`` incrementally as UTF-8 (BOM allowed); stop at the first bad byte."""
    decoder = codecs.getincrementaldecoder("utf-8-sig")(errors="strict")
    pending = ""
    offset = 0
    while True:
        chunk = raw.read(1 << 16)
        try:
            text = decoder.decode(chunk, final=not chunk)
        except UnicodeDecodeError as exc:
            violations.append(Violation((file,), f"not UTF-8: bad byte at offset {offset + exc.start}", VType.NOT_UTF8))
            return
        offset += len(chunk)
        pending += text
        lines = pending.splitlines(keepends=True)
        pending = lines.pop() if lines and not lines[-1].endswith(("\n", "\r")) else ""
        yield from lines
        if not chunk:
            if pending:
                yield pending
            return


def _rows(
    raw: IO[bytes], file: str, key_columns: tuple[str, ...], budget: list[int], violations: list[Violation]
) -> Iterator[tuple[int, dict[str, str]]]:
    """(1-based data row, cells) for each row; ``budget[0]`` counts down the row limit."""
    reader = csv.DictReader(_text_lines(raw, file, violations))
    try:
        before = len(violations)
        header = reader.fieldnames or []
        if len(violations) > before:
            return  # not UTF-8 within the header: nothing else to say about this file
        missing = [c for c in key_columns if c not in header]
        if missing:
            violations.append(
                Violation((file, "header"), f"missing column(s) {missing}; header is {header}", VType.MISSING_COLUMN)
            )
            return
        for number, row in enumerate(reader, 1):
            budget[0] -= 1
            if budget[0] < 0:
                raise TooManyRows(budget[1])
            if None in row:
                violations.append(
                    Violation((file, number), f"row {number} has more cells than the header", VType.BAD_ROW)
                )
            yield number, {k: v for k, v in row.items() if k is not None and v is not None}
    except csv.Error as exc:
        violations.append(Violation((file, reader.line_num), f"line {reader.line_num}: {exc}", VType.BAD_ROW))


def _typed_properties(
    row: dict[str, str],
    skip: tuple[str, ...],
    specs: dict[str, PropertySpec] | None,
    loc: Loc,
    violations: list[Violation],
) -> dict[str, Any]:
    props: dict[str, Any] = {}
    for column, raw in row.items():
        if column in skip or raw == "":
            continue
        if len(raw) > MAX_STRING_CHARS:
            violations.append(too_long((*loc, column), "the cell", MAX_STRING_CHARS))
            continue
        spec = specs.get(column) if specs is not None else None
        if spec is None:
            props[column] = raw  # the ontology validation reports the unknown property
            continue
        try:
            props[column] = _cell(raw, spec)
        except ValueError as exc:
            violations.append(
                Violation((*loc, column), f"{raw[:80]!r} is not a valid {spec.type}: {exc}", VType.CSV_CELL)
            )
    return props


def parse_csv(
    nodes_csv: IO[bytes] | None,
    edges_csv: IO[bytes] | None,
    ontology: Ontology,
    *,
    max_rows: int,
) -> IngestBatch:
    """Build an :class:`IngestBatch`; raise :class:`ViolationError` on cells that do not parse
    and :class:`TooManyRows` as soon as the files hold more than ``max_rows`` data rows."""
    violations: list[Violation] = []
    nodes: list[NodeIn] = []
    edges: list[EdgeIn] = []
    budget = [max_rows, max_rows]
    if nodes_csv is not None:
        for number, row in _rows(nodes_csv, FILES["nodes"], NODE_COLUMNS, budget, violations):
            loc: Loc = (FILES["nodes"], number)
            label_spec = ontology.labels.get(row["label"])
            specs = label_spec.properties if label_spec else None
            props = _typed_properties(row, NODE_COLUMNS, specs, loc, violations)
            try:
                nodes.append(NodeIn(id=row["id"], label=row["label"], properties=props))
            except ValidationError as exc:
                violations.extend(pydantic_violations(exc, loc))
    if edges_csv is not None:
        for number, row in _rows(edges_csv, FILES["edges"], EDGE_COLUMNS, budget, violations):
            loc = (FILES["edges"], number)
            rel_spec = ontology.relationships.get(row["type"])
            specs = rel_spec.properties if rel_spec else None
            props = _typed_properties(row, EDGE_COLUMNS, specs, loc, violations)
            try:
                edges.append(EdgeIn(source=row["source"], target=row["target"], type=row["type"], properties=props))
            except ValidationError as exc:
                violations.extend(pydantic_violations(exc, loc))
    if violations:
        raise ViolationError(
            violations, title=BATCH_REJECTED, detail=f"{len(violations)} violation(s); nothing was written"
        )
    return IngestBatch(nodes=nodes, edges=edges)


def to_csv_locations(error: ViolationError) -> ViolationError:
    """Locate batch violations in the files: ``nodes[2].properties.mass_kg`` becomes
    ``nodes.csv[3].mass_kg`` (1-based data rows) and the message names row and column."""
    out = []
    for v in error.violations:
        loc = v.loc
        if len(loc) < 2 or loc[0] not in FILES or not isinstance(loc[1], int):
            out.append(v)
            continue
        rest = loc[2:]
        if rest[:1] == ("properties",):
            rest = rest[1:]
        row = loc[1] + 1
        column = f", column {rest[0]!r}" if rest and isinstance(rest[0], str) else ""
        out.append(Violation((FILES[str(loc[0])], row, *rest), f"row {row}{column}: {v.message}", v.type))
    return ViolationError(out, title=error.title, detail=error.detail)
