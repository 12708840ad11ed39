"""Request and response schemas of ``POST /v1/query/semantic`` and ``GET /v1/embeddings``."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, StrictBool, StrictFloat, StrictInt, StrictStr, model_validator

HARD_MAX_TEXT = 100_000
"""Absolute cap checked by the schema; the configured limit (settings) is checked first in the route."""


class SemanticSource(BaseModel):
    """Where the search starts: an IKG node (``id``) or a bare text (``text``, e.g. the
    name of an object never seen before), exactly one of them."""

    # The rule of `_exactly_one`, stated in the schema: a node id, or a text with its label.
    model_config = ConfigDict(
        extra="forbid",
        json_schema_extra={
            "oneOf": [
                {
                    "required": ["id"],
                    "properties": {"id": {"type": "string"}, "text": {"type": "null"}, "label": {"type": "null"}},
                },
                {"required": ["text"], "properties": {"text": {"type": "string"}, "id": {"type": "null"}}},
            ]
        },
    )

    id: StrictStr | None = Field(default=None, min_length=1, max_length=512, description="An IKG node id.")
    text: StrictStr | None = Field(
        default=None, min_length=1, max_length=HARD_MAX_TEXT, description="Free text, embedded inductively."
    )
    label: StrictStr | None = Field(
        default=None, description="Ontology label of the text (a feature of its embedding)."
    )

    @model_validator(mode="after")
    def _exactly_one(self) -> SemanticSource:
        if (self.id is None) == (self.text is None):
            raise ValueError("give exactly one of `id` or `text`")
        if self.id is not None and self.label is not None:
            raise ValueError("`label` only goes with `text` (a node has its own label)")
        return self


class SemanticQuery(BaseModel):
    model_config = ConfigDict(
        extra="forbid",
        json_schema_extra={
            "examples": [
                {
                    "source": {"id": "component:tool:nutrunner"},
                    "relation": "HAS_PROPERTY",
                    "target_label": "Task",
                    "top_k": 5,
                },
                {"source": {"text": "lithium battery module", "label": "ObjectEntity"}, "target_label": "ObjectEntity"},
            ]
        },
    )

    source: SemanticSource
    relation: StrictStr | None = Field(
        default=None,
        description="With a relationship type: Task_search_semantic, argmin ||h + e_r - t|| (Eq. 2). "
        "Without: Find_maxprob_task, best cosine (Eq. 3).",
    )
    target_label: StrictStr = Field(description="Ontology label of the candidates.")
    top_k: StrictInt = Field(
        default=10, ge=1, le=10_000, description="How many ranked targets (bounded by the server)."
    )
    threshold: StrictFloat | None = Field(
        default=None,
        ge=-1.0,
        le=1.0,
        description="lambda on the raw cosine: `matched` tells whether the best hit's cosine reaches it "
        "(default: the server's IKG_SEMANTIC_LAMBDA, also /v1/decompose's lambda).",
    )
    exact: StrictBool = Field(default=False, description="Brute force over the label instead of the vector index.")


class SemanticHit(BaseModel):
    id: str
    name: str | None
    score: float = Field(description="Cosine score (1 + cos) / 2 in [0, 1], the ranking.")
    cosine: float = Field(description="The raw cosine in [-1, 1], the scale lambda (`threshold`) is on.")
    distance: float | None = Field(default=None, description="||h + e_r - t|| for a translation search.")


class SemanticResult(BaseModel):
    method: Literal["translation", "cosine"]
    embedding_version: int
    relation: str | None
    target_label: str
    threshold: float
    matched: bool = Field(description="The best hit's cosine reaches the threshold.")
    source_inductive: bool = Field(
        description="The source was embedded on the fly (text or a node newer than the model)."
    )
    features: Literal["embedding", "text"] = Field(
        default="embedding",
        description="What source and targets were compared on: the trained embeddings, or (a text source "
        "without a relation, IKG_SEMANTIC_TEXT_FEATURES=text) the text blocks of their names.",
    )
    results: list[SemanticHit]


class EmbeddingModelOut(BaseModel):
    id: str
    version: int
    trained_at: str
    train_seconds: float
    n_nodes: int
    n_edges: int
    dim: int
    snapshot_hash: str
    relation_types: list[str]
    params: dict[str, Any]
    metrics: dict[str, Any]


class EmbeddingStatusOut(BaseModel):
    model: EmbeddingModelOut | None = Field(description="The current model; null before the first training.")
    stale_nodes: int = Field(
        description=(
            "Nodes whose embedding is missing or out of date: added, edited, or with edges"
            " added or removed since it was computed."
        )
    )
    usable: bool = Field(
        default=False,
        description="True when the current model's weights are in the embedding store and verify against its sha256.",
    )
    detail: str | None = Field(default=None, description="Why there is no usable model, when there is none.")
