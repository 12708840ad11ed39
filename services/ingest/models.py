"""Request and response schemas of ``POST /v1/ingest``."""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, ConfigDict, Field

from services.core.limits import MAX_NAME_CHARS, MAX_PROPERTIES

NODE_ID_PATTERN = r"^[A-Za-z0-9][A-Za-z0-9_.:/\-]{0,199}$"


class NodeIn(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True)

    id: str = Field(pattern=NODE_ID_PATTERN, description="Unique across the whole graph.")
    label: str = Field(max_length=MAX_NAME_CHARS, description="A label of the ontology, e.g. `Resource`.")
    properties: dict[str, Any] = Field(default_factory=dict, max_length=MAX_PROPERTIES)


class EdgeIn(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True)

    source: str = Field(pattern=NODE_ID_PATTERN)
    target: str = Field(pattern=NODE_ID_PATTERN)
    type: str = Field(
        max_length=MAX_NAME_CHARS, description="A relationship type of the ontology, e.g. `HAS_COMPONENT`."
    )
    properties: dict[str, Any] = Field(default_factory=dict, max_length=MAX_PROPERTIES)


class IngestBatch(BaseModel):
    model_config = ConfigDict(
        extra="forbid",
        strict=True,
        json_schema_extra={
            "examples": [
                {
                    "nodes": [
                        {
                            "id": "resource:ur5",
                            "label": "Resource",
                            "properties": {"name": "UR5", "dof": 6, "payload_kg": 5.0, "reach_mm": 850.0},
                        },
                        {
                            "id": "component:ur5:wrist_1",
                            "label": "Component",
                            "properties": {"name": "wrist 1", "kind": "joint", "joint_index": 3},
                        },
                    ],
                    "edges": [
                        {
                            "source": "resource:ur5",
                            "target": "component:ur5:wrist_1",
                            "type": "HAS_COMPONENT",
                            "properties": {"weight": 1.0},
                        }
                    ],
                }
            ]
        },
    )

    nodes: list[NodeIn] = Field(default_factory=list)
    edges: list[EdgeIn] = Field(default_factory=list)

    @property
    def size(self) -> int:
        return len(self.nodes) + len(self.edges)


class WriteCounts(BaseModel):
    created: int = 0
    updated: int = 0
    unchanged: int = 0

    def add(self, row: dict[str, Any]) -> None:
        self.created += int(row.get("created", 0))
        self.updated += int(row.get("updated", 0))
        self.unchanged += int(row.get("unchanged", 0))


class IngestResult(BaseModel):
    model_config = ConfigDict(
        json_schema_extra={
            "examples": [
                {
                    "nodes": {"created": 2, "updated": 0, "unchanged": 0},
                    "edges": {"created": 1, "updated": 0, "unchanged": 0},
                }
            ]
        }
    )

    nodes: WriteCounts = Field(default_factory=WriteCounts)
    edges: WriteCounts = Field(default_factory=WriteCounts)
