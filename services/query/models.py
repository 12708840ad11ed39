"""The rule language: structural conditions (a path of labels and relationship types)
and feature conditions (typed property comparisons), as in section 3.1.2."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from services.core.limits import MAX_NAME_CHARS, MAX_QUERY_LIST_ITEMS, MAX_STRING_CHARS
from services.ingest.models import NODE_ID_PATTERN
from services.nodes.models import NodeOut

Operator = Literal["=", "!=", "<", "<=", ">", ">=", "in", "contains", "starts_with"]
MAX_HOPS = 4
Name = Annotated[str, Field(max_length=MAX_NAME_CHARS)]
Scalar = Annotated[str, Field(max_length=MAX_STRING_CHARS)] | int | float | bool
Value = Scalar | Annotated[list[Scalar], Field(max_length=MAX_QUERY_LIST_ITEMS)]


class Condition(BaseModel):
    """A feature condition on a typed property of the ontology."""

    model_config = ConfigDict(extra="forbid", strict=True)

    property: Name = Field(description="A property declared for the label (or relationship type).")
    op: Operator = "="
    value: Value = Field(description="Type-checked against the property; a list for `in`.")


class NodePattern(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True)

    label: Name | None = Field(default=None, description="An ontology label; any label if omitted.")
    id: str | None = Field(default=None, pattern=NODE_ID_PATTERN, description="Pin this position to one node id.")
    where: list[Condition] = Field(default_factory=list, max_length=16)


class Hop(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True)

    types: list[Name] = Field(default_factory=list, max_length=8, description="Relationship types; any if empty.")
    direction: Literal["out", "in", "both"] = "out"
    where: list[Condition] = Field(default_factory=list, max_length=16, description="On edge properties.")
    node: NodePattern = Field(default_factory=NodePattern)


class RuleQuery(BaseModel):
    model_config = ConfigDict(
        extra="forbid",
        strict=True,
        json_schema_extra={
            "examples": [
                {
                    "start": {
                        "label": "Component",
                        "where": [{"property": "name", "op": "starts_with", "value": "wrist"}],
                    },
                    "hops": [{"types": ["HAS_PROPERTY"], "direction": "out", "node": {"label": "Task"}}],
                    "limit": 20,
                },
                {
                    "start": {
                        "label": "Resource",
                        "where": [
                            {"property": "payload_kg", "op": ">=", "value": 5},
                            {"property": "reach_mm", "op": ">", "value": 800},
                        ],
                    },
                    "hops": [],
                },
            ]
        },
    )

    start: NodePattern
    hops: list[Hop] = Field(default_factory=list, max_length=MAX_HOPS)
    limit: int = Field(default=100, ge=1, le=1000)
    explain: bool = Field(default=False, description="Also return the compiled Cypher and its parameters.")


class Match(BaseModel):
    nodes: list[NodeOut] = Field(description="One node per position of the path: start, then each hop.")


class RuleQueryResult(BaseModel):
    matches: list[Match]
    count: int
    cypher: str | None = None
    parameters: dict[str, Any] | None = None
