"""Request and response models of ``/v1/decompose`` and ``/v1/configure``.

Every count, string length and list length is bounded here, so an oversized task is a
422 before any graph work starts.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, StrictFloat, StrictInt, StrictStr

from services.core.settings import Settings
from services.decomposition.marl_spec import BasePosition, MarlSpec

MAX_RESOURCES = 16
MAX_AGENTS = 30
MAX_OBJECTS = 32
MAX_CONSTRAINTS = 16
MAX_NAME = 200
MAX_DESCRIPTION = 2_000

Vec3 = tuple[StrictFloat, StrictFloat, StrictFloat]

PAPER_EXAMPLE: dict[str, Any] = {
    "name": "Multi-robot reaching",
    "description": "4 UR5 robots perform their corresponding target pose without collision in a compact workspace",
    "resources": [{"name": "UR5", "count": 4}],
}
PARAPHRASE_EXAMPLE: dict[str, Any] = {
    "name": "Three-arm reaching cell",
    "description": "three UR5 arms reach their goals in a tight shared cell without hitting each other",
    "resources": [{"name": "UR5", "count": 3}],
}
UNKNOWN_EXAMPLE: dict[str, Any] = {
    "name": "Weld a frame",
    "description": "two KUKA KR16 robots weld a steel frame",
    "resources": [{"name": "KUKA KR16", "count": 2}],
}


class ResourceRequest(BaseModel):
    model_config = ConfigDict(extra="forbid")

    name: StrictStr = Field(
        min_length=1, max_length=100, description="Name, model or alias of a Resource node, e.g. UR5."
    )
    count: StrictInt | None = Field(
        default=None,
        ge=1,
        le=MAX_AGENTS,
        description="How many take part; default: the count the description gives, or 1.",
    )


class LayoutRequest(BaseModel):
    """Optional layout override; without it the layout comes from the graph."""

    model_config = ConfigDict(extra="forbid")

    spacing_m: StrictFloat | None = Field(default=None, gt=0.1, le=5.0, description="Side of the base polygon (m).")
    base_positions: list[BasePosition] | None = Field(
        default=None, max_length=MAX_AGENTS, description="Explicit base positions (m), one per agent."
    )


class Thresholds(BaseModel):
    """Per-request overrides of Algorithm 1's thresholds; omitted ones use the settings."""

    model_config = ConfigDict(extra="forbid")

    lambda_maxprob: StrictFloat | None = Field(
        default=None, ge=-1.0, le=1.0, description="lambda: least cosine of a semantic or max-prob sub-task."
    )
    semantic_max_distance: StrictFloat | None = Field(default=None, ge=0.0, le=100.0, description="Eq. 2 cut-off.")
    rho: StrictFloat | None = Field(default=None, ge=-2.0, le=2.0, description="rho (Conflict, Eq. 4).")
    damping: StrictFloat | None = Field(default=None, gt=0.0, lt=1.0, description="d (PageRank, Eq. 5).")
    reuse_min_success: StrictFloat | None = Field(
        default=None, ge=0.0, le=1.0, description="Least evaluated success rate of a reused policy."
    )
    reuse_max_collision: StrictFloat | None = Field(
        default=None, ge=0.0, le=1.0, description="Most evaluated collision rate of a reused policy."
    )


class ResolvedThresholds(BaseModel):
    lambda_maxprob: float
    semantic_max_distance: float
    rho: float
    damping: float
    str_d_scale: float
    reuse_min_success: float
    reuse_max_collision: float

    @classmethod
    def resolve(cls, settings: Settings, overrides: Thresholds | None) -> ResolvedThresholds:
        """Settings hold the one default of each threshold; a request may override any."""
        base = cls(
            lambda_maxprob=settings.semantic_lambda,
            semantic_max_distance=settings.decomposition_semantic_max_distance,
            rho=settings.decomposition_rho,
            damping=settings.decomposition_damping,
            str_d_scale=settings.decomposition_str_d_scale,
            reuse_min_success=settings.decomposition_reuse_min_success,
            reuse_max_collision=settings.decomposition_reuse_max_collision,
        )
        if overrides is None:
            return base
        return base.model_copy(update=overrides.model_dump(exclude_none=True))


class TaskRequest(BaseModel):
    """A manufacturing task. Only ``name``, ``description`` and ``resources`` are needed."""

    model_config = ConfigDict(
        extra="forbid",
        json_schema_extra={"examples": [PAPER_EXAMPLE, PARAPHRASE_EXAMPLE]},
    )

    name: StrictStr = Field(min_length=1, max_length=MAX_NAME)
    description: StrictStr = Field(default="", max_length=MAX_DESCRIPTION)
    resources: list[ResourceRequest] = Field(default_factory=list, max_length=MAX_RESOURCES)
    objects: list[StrictStr] = Field(
        default_factory=list, max_length=MAX_OBJECTS, description="Names of the objects the task handles."
    )
    constraints: list[StrictStr] = Field(default_factory=list, max_length=MAX_CONSTRAINTS)
    targets: list[Vec3] | None = Field(
        default=None, max_length=MAX_AGENTS, description="Fixed target positions (m), one per agent."
    )
    layout: LayoutRequest | None = None
    thresholds: Thresholds | None = None


class GraphRef(BaseModel):
    id: str
    label: str
    name: str


class PathStep(BaseModel):
    """One hop of an explanation path: ``node`` reached over ``via`` (None for the start)."""

    node: GraphRef
    via: str | None = None


ComponentKind = Literal["resource_component", "object", "mention"]
Method = Literal["rule", "semantic", "maxprob"]


class Component(BaseModel):
    key: str = Field(description="Stable key of the component inside this answer.")
    kind: ComponentKind
    text: str = Field(description="What the component is called in the task or the graph.")
    node: GraphRef | None = Field(default=None, description="The graph node, if the graph knows it.")
    source: str = Field(description="Where it came from: a resource id, request.objects[i] or the description.")


class ResolvedResource(BaseModel):
    name: str
    count: int
    node: GraphRef | None
    match: Literal["exact", "alias", "fuzzy", "none"]
    simulatable: bool = Field(description="The simulator can model it (a 6-joint robot arm of known specs).")


class KnownTask(BaseModel):
    """A top-level Task of the graph that the posted task resembles (its context)."""

    node: GraphRef
    score: float
    evidence: list[str]
    instance: bool = Field(
        description="The task names something of this Task besides its sub-tasks and the resources (its "
        "objects, spaces, constraints, functions, environment or the Task itself): its recorded cases "
        "describe the request as a whole."
    )


class SubTask(BaseModel):
    component: str = Field(description="Key of the component it belongs to.")
    task: GraphRef
    method: Method
    score: float = Field(
        description="rule: 1 (precise) or the fuzzy match; semantic: cos(h + e, t); maxprob: cosine. "
        "An embedding sub-task's cosine is at least lambda."
    )
    path: list[PathStep]


class Unresolved(BaseModel):
    component: str
    reason: str
    best: GraphRef | None = None
    best_score: float | None = None


class DecomposeResult(BaseModel):
    task: str
    thresholds: ResolvedThresholds
    resources: list[ResolvedResource]
    context: list[KnownTask]
    components: list[Component]
    subtasks: list[SubTask]
    unresolved: list[Unresolved]
    unresolved_resources: list[str]
    semantic_available: bool = Field(description="False when the graph has no embeddings yet.")


class CandidateConfig(BaseModel):
    """A Configuration node found for a sub-task, with the pathway that led to it."""

    node: GraphRef
    subtasks: list[str]
    properties: dict[str, float | int | str | bool | None]
    n_agents: int | None
    success_rate: float | None
    fit: float = Field(description="How well it fits the request (agent count, resource, case success).")
    pagerank: float | None = None
    community: int | None = None
    path: list[PathStep]


class ConflictReport(BaseModel):
    a: str
    b: str
    str_d: float | None
    sem_d: float | None
    phi: float | None
    rho: float
    recorded: bool = Field(description="The graph records a CONFLICTS_WITH edge or a shared blocking constraint.")
    resolution: Literal["fused", "unfusable"]
    kept: str | None
    reason: str


class RejectedPolicy(BaseModel):
    """A stored policy that does not answer the request, and why."""

    id: str
    reasons: list[str] = Field(description="Each rule of the reuse decision it fails, in words.")
    similarity: float | None = Field(description="How close its configuration is (1.0: the same config_hash).")
    similarity_method: str = Field(description="config_hash, embedding (Eq. 3) or spec_vector.")
    success_rate: float | None = Field(description="Its evaluated success rate (None: no evaluation recorded).")
    collision_rate: float | None = None


class ReuseDecision(BaseModel):
    policy: GraphRef | None = Field(description="The stored policy reused, if one answers the request.")
    similarity: float | None
    success_rate: float | None
    collision_rate: float | None = None
    method: str
    candidates: int = Field(description="Stored policies considered.")
    rejected: list[RejectedPolicy] = Field(
        default_factory=list, description="The policies considered and not reused, most similar first, with why."
    )


class ConfigureResult(BaseModel):
    decomposition: DecomposeResult
    configurations: list[CandidateConfig]
    base: GraphRef | None = Field(description="The Configuration the marl_spec is built from (None: the fallback).")
    conflicts: list[ConflictReport]
    marl_spec: MarlSpec
    defaults: list[str] = Field(description="Fields of marl_spec that come from defaults, not from the graph.")
    fallback: bool = Field(description="No stored configuration matched: built from the resource's specifications.")
    reuse: ReuseDecision
    training_needed: bool
    config_hash: str
