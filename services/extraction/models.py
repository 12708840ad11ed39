"""What the extraction produces, with provenance on every item (section 3.1.1, Figure 3)."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field, StrictBool, StrictStr

from services.ingest.models import NODE_ID_PATTERN, IngestBatch, IngestResult

NOT_BLANK = r"[^\t\n\v\f\r \u00a0\u1680\u2000-\u200a\u2028\u2029\u202f\u205f\u3000\ufeff]"
"""A document holds at least one character that is not white space. Spelled out as
JSON Schema's (ECMA-262's) white space, which Python's ``\\s`` is not quite, so the
schema's pattern and the service's check (``re.search``) agree on every character."""

OPEN_VOCAB_EXTRACTOR = "open-vocab/1"
"""The ``extractor`` of a mention the open vocabulary found (services.extraction.open_vocab):
here, so that the attribute extractor can tell such mentions apart without importing it."""


class TextDocument(BaseModel):
    model_config = ConfigDict(extra="forbid")

    id: StrictStr = Field(pattern=NODE_ID_PATTERN, description="Unique within the request; recorded as provenance.")
    # Not blank (checked with the length limit by check_documents, which words the message).
    text: StrictStr = Field(description="Plain text or Markdown.", json_schema_extra={"pattern": NOT_BLANK})
    source: StrictStr | None = Field(default=None, description="Where the document came from (file, URL, author).")


class TextIngestRequest(BaseModel):
    model_config = ConfigDict(
        extra="forbid",
        json_schema_extra={
            "examples": [
                {
                    "documents": [
                        {
                            "id": "doc-1",
                            "text": "The UR5 has a payload of 5 kg. The gripper picks the battery module.",
                        }
                    ],
                    "dry_run": True,
                }
            ]
        },
    )

    documents: list[TextDocument] = Field(min_length=1)
    dry_run: StrictBool = Field(default=False, description="Return what would be written without writing it.")


class Mention(BaseModel):
    """A named-entity mention: an IKG label and canonical name for a character span."""

    document_id: str
    start: int
    end: int
    text: str
    label: str
    name: str
    kind: str | None = None
    node_id: str | None = Field(default=None, description="Set when the term corpus entry is a graph node.")
    generic: bool = Field(default=False, description='A class word ("robot") rather than a named thing.')
    confidence: float
    extractor: str


class Relation(BaseModel):
    """A typed edge between two mentions of one sentence (indices into the mentions)."""

    document_id: str
    source: int
    target: int
    type: str
    start: int
    end: int
    trigger: str
    confidence: float
    extractor: str
    quantity: int | None = None


class Attribute(BaseModel):
    """A property value of a mention, from a number with a unit, normalised to SI."""

    document_id: str
    mention: int
    property: str
    value: float
    value_si: float | None = None
    unit_si: str | None = None
    text: str
    start: int
    end: int
    confidence: float
    extractor: str


class TermProposal(BaseModel):
    """A candidate term no gazetteer lists and no label fits well enough: reported for
    review, never written or merged."""

    document_id: str
    start: int
    end: int
    text: str
    label: str | None = Field(default=None, description="The closest ontology label, if any was scored.")
    confidence: float = 0.0
    scores: dict[str, float] = Field(default_factory=dict, description="Similarity to the closest labels.")


class DocumentExtraction(BaseModel):
    document_id: str
    mentions: list[Mention] = Field(default_factory=list)
    term_proposals: list[TermProposal] = Field(default_factory=list)
    relations: list[Relation] = Field(default_factory=list)
    attributes: list[Attribute] = Field(default_factory=list)
    tokens: int = 0


class MergeDecision(BaseModel):
    """Entity resolution of one extracted entity against the graph (or the batch)."""

    entity: str = Field(description="Id the extracted entity would get as a new node.")
    candidate: str = Field(description="Id of the existing node it resembles.")
    score: float
    applied: bool = Field(description="True above the merge threshold: the entity became the existing node.")
    reasons: dict[str, float] = Field(default_factory=dict)


class Conflict(BaseModel):
    node_id: str
    property: str
    existing: float | int | str | bool | list[float] | list[str]
    new: float | int | str | bool | list[float] | list[str]
    document_id: str
    action: str = Field(description="`refused` (nothing written) or `flagged` (kept as a separate node).")


class TextIngestResponse(BaseModel):
    dry_run: bool
    documents: int
    extractions: list[DocumentExtraction]
    batch: IngestBatch
    merges: list[MergeDecision] = Field(default_factory=list)
    proposals: list[MergeDecision] = Field(default_factory=list)
    term_proposals: list[TermProposal] = Field(
        default_factory=list, description="Open-vocabulary candidates no label fits well enough: not written."
    )
    conflicts: list[Conflict] = Field(default_factory=list)
    result: IngestResult | None = Field(default=None, description="Write counts; null on a dry run.")
