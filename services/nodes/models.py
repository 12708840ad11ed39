"""Public schemas of the node endpoints."""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, Field

_UR5: dict[str, Any] = {
    "id": "resource:ur5",
    "label": "Resource",
    "properties": {"id": "resource:ur5", "name": "UR5", "dof": 6, "payload_kg": 5.0, "reach_mm": 850.0},
}


class NodeOut(BaseModel):
    model_config = {"json_schema_extra": {"examples": [_UR5]}}

    id: str
    label: str
    properties: dict[str, Any]


class NodeHit(NodeOut):
    score: float | None = Field(default=None, description="Full-text relevance when `q` was given.")


class NodePage(BaseModel):
    model_config = {
        "json_schema_extra": {"examples": [{"items": [{**_UR5, "score": 2.1}], "next_cursor": "eyJza2lwIjogMjB9"}]}
    }

    items: list[NodeHit]
    next_cursor: str | None = Field(description="Pass as `cursor` to get the next page; null on the last page.")


class Neighbor(NodeOut):
    distance: int = Field(description="Hops from the start node along the allowed types (1..3).")


class EdgeOut(BaseModel):
    source: str
    target: str
    type: str
    properties: dict[str, Any]


class Neighborhood(BaseModel):
    model_config = {
        "json_schema_extra": {
            "examples": [
                {
                    "node": _UR5,
                    "neighbors": [
                        {
                            "id": "component:ur5:wrist_1",
                            "label": "Component",
                            "properties": {"id": "component:ur5:wrist_1", "name": "wrist 1"},
                            "distance": 1,
                        }
                    ],
                    "neighbors_truncated": False,
                    "edges": [
                        {
                            "source": "resource:ur5",
                            "target": "component:ur5:wrist_1",
                            "type": "HAS_COMPONENT",
                            "properties": {"weight": 1.0},
                        }
                    ],
                    "edges_truncated": False,
                }
            ]
        }
    }

    node: NodeOut
    neighbors: list[Neighbor] = Field(description="The nearest nodes first (by distance, then id), at most `limit`.")
    neighbors_truncated: bool = Field(
        default=False, description="More nodes than `limit` lie within `depth` hops; the nearest are returned."
    )
    edges: list[EdgeOut] = Field(description="Edges among the node and its neighbours, at most `edge_limit`.")
    edges_truncated: bool = Field(default=False, description="More edges than `edge_limit` connect them.")
