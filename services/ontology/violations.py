"""The one place that names a violation type and words its message.

A :class:`Violation` is located by a structured path (a tuple of keys and indexes such
as ``("nodes", 3, "properties", "mass_kg")``), rendered as ``nodes[3].properties.mass_kg``
only when it is sent to a client. Code that needs a position reads the tuple; nothing
re-parses the rendered string.

Every 422 of the API carries these (see :class:`ViolationError`), so a client can fix a
whole request in one round trip.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from enum import StrEnum

from services.core.dataclass_fields import CROSS_FIELD

PathPart = str | int
Loc = tuple[PathPart, ...]


class VType(StrEnum):
    """Violation types of our own checks (pydantic's own types, e.g. ``int_type``, pass through)."""

    UNKNOWN_LABEL = "unknown_label"
    UNKNOWN_TYPE = "unknown_type"
    UNKNOWN_PROPERTY = "unknown_property"
    NULL_VALUE = "null_value"
    NOT_FINITE = "not_finite"
    OUT_OF_RANGE = "out_of_range"
    DUPLICATE = "duplicate"
    ENDPOINT_NOT_ALLOWED = "endpoint_not_allowed"
    DANGLING_REFERENCE = "dangling_reference"
    LABEL_CONFLICT = "label_conflict"
    BAD_OPERATOR = "bad_operator"
    IMPOSSIBLE_PATH = "impossible_path"
    BAD_CURSOR = "bad_cursor"
    MISSING_COLUMN = "missing_column"
    BAD_ROW = "bad_row"
    CSV_CELL = "csv_cell"
    NOT_UTF8 = "not_utf8"
    TOO_LONG = "too_long"
    TOO_MANY_ROWS = "too_many_rows"
    SERVICE_OWNED = "service_owned"
    CROSS_FIELD = CROSS_FIELD


def render_path(loc: Sequence[PathPart]) -> str:
    """``("nodes", 3, "id")`` -> ``nodes[3].id``."""
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += f".{part}" if out else part
    return out


@dataclass(frozen=True)
class Violation:
    """One problem in a request, at a structured location."""

    loc: Loc | str
    message: str
    type: str = "value_error"

    def __post_init__(self) -> None:
        if isinstance(self.loc, str):  # an already rendered path: one opaque part
            object.__setattr__(self, "loc", (self.loc,))

    @property
    def path(self) -> str:
        return render_path(self.loc)

    def as_dict(self) -> dict[str, str]:
        return {"path": self.path, "message": self.message, "type": str(self.type)}

    def under(self, *prefix: PathPart) -> Violation:
        return Violation((*prefix, *self.loc), self.message, self.type)


class ViolationError(ValueError):
    """The request breaks a rule; nothing was done. The API answers 422 with every violation."""

    def __init__(self, violations: Iterable[Violation], *, title: str = "Invalid request", detail: str = "") -> None:
        self.violations = list(violations)
        self.title = title
        self.detail = detail or f"{len(self.violations)} violation(s)"
        super().__init__(self.detail)


BATCH_REJECTED = "Batch violates the ontology"
RULE_QUERY_INVALID = "Invalid rule query"


# ------------------------------------------------------------------ messages, one per type


def unknown_label(loc: Loc, label: object, allowed: Iterable[str]) -> Violation:
    return Violation(loc, f"unknown label {label!r}; allowed: {sorted(allowed)}", VType.UNKNOWN_LABEL)


def unknown_type(loc: Loc, rel_type: object, allowed: Iterable[str]) -> Violation:
    return Violation(loc, f"unknown relationship type {rel_type!r}; allowed: {sorted(allowed)}", VType.UNKNOWN_TYPE)


def unknown_property(loc: Loc, name: str, owner: str, allowed: Iterable[str]) -> Violation:
    return Violation(loc, f"unknown property {name!r} for {owner}; allowed: {sorted(allowed)}", VType.UNKNOWN_PROPERTY)


def null_value(loc: Loc) -> Violation:
    return Violation(loc, "null is not a storable value; omit the property", VType.NULL_VALUE)


def not_finite(loc: Loc) -> Violation:
    return Violation(loc, "NaN and infinity are not storable numbers", VType.NOT_FINITE)


def out_of_range(loc: Loc, low: int, high: int) -> Violation:
    return Violation(loc, f"integer outside the 64-bit range [{low}, {high}]", VType.OUT_OF_RANGE)


def bad_cursor(loc: Loc, why: str = "cursor is not one this service issued") -> Violation:
    return Violation(loc, why, VType.BAD_CURSOR)


def too_long(loc: Loc, what: str, limit: int) -> Violation:
    return Violation(loc, f"{what} is longer than {limit}", VType.TOO_LONG)


# The ontology's ``owned`` section: what only the service writes (jobs, policies, models,
# hashes, analytics). One type for all, so a client can filter them.


def owned_label(loc: Loc, label: str) -> Violation:
    return Violation(
        loc, f"{label} nodes are managed by the service; no ingest may create or change them", VType.SERVICE_OWNED
    )


def owned_property(loc: Loc, name: str, owner: str) -> Violation:
    return Violation(loc, f"{owner}.{name} is managed by the service; no ingest may set it", VType.SERVICE_OWNED)


def owned_relationship(loc: Loc, rel_type: str) -> Violation:
    return Violation(
        loc, f"{rel_type} relationships are managed by the service; no ingest may create them", VType.SERVICE_OWNED
    )


def owned_endpoint(loc: Loc, rel_type: str, node_id: str, label: str) -> Violation:
    return Violation(
        loc,
        f"{rel_type} to {label} {node_id!r}: relationships of service-managed {label} nodes are managed by the "
        "service; no ingest may create them",
        VType.SERVICE_OWNED,
    )
