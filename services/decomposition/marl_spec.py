"""The ``marl_spec``: the contract between the graph (``/v1/configure``) and the trainer.

It is the "input of MARL" of the paper's section 4, Step 2: the three-part reward
(group, individual, penalty), the observation (own state and neighbours within the
85 cm radius), the 6-DoF action space with the UR5's range and speed limits, the
agents and their layout, the target distribution, the horizon and a training budget.

Stable fields (integrators and the trainer rely on them): ``n_agents``,
``observation.radius_m``, ``action.dof``, ``reward.group``, ``reward.individual``,
``reward.penalty``. :func:`build_env_config` and :func:`build_train_config` turn a spec
into the trainer's ``EnvConfig`` and ``TrainConfig``; ``ikg marl train --spec`` uses them.
"""

from __future__ import annotations

import json
import math
from dataclasses import MISSING, fields
from pathlib import Path
from typing import Any, ClassVar, Literal, cast, get_args

from pydantic import BaseModel, ConfigDict, Field, StrictFloat, StrictInt, StrictStr

from services.core.dataclass_fields import interval, strict
from services.marl.config import TrainConfig
from services.ontology.model import get_ontology
from services.sim.config import ActionMode, EnvConfig
from services.sim.scene import Point, Yaw

SPEC_VERSION = 1
MAX_AGENTS = 30
Vec3 = tuple[StrictFloat, StrictFloat, StrictFloat]
BasePosition: Any = strict(Point)
"""A base position with the range of ``LayoutSpec.base_positions`` (one source)."""
BaseYaw: Any = strict(Yaw)


def default_of(cls: type, name: str) -> Any:
    """The default of a config dataclass field: a spec states none of its own."""
    f = next(f for f in fields(cls) if f.name == name)
    if f.default is MISSING:
        raise TypeError(f"{cls.__name__}.{name} has no plain default")
    return f.default


# The graph's action modes (the ontology's Configuration.action_mode vocabulary), in the
# order of the simulator's (``EnvConfig.action_mode``): one vocabulary, both directions.
_GRAPH_TERMS: tuple[str, ...] = get_ontology().labels["Configuration"].properties["action_mode"].enum or ()
GRAPH_ACTION_MODES: dict[str, ActionMode] = dict(zip(_GRAPH_TERMS, get_args(ActionMode), strict=True))
"""Configuration.action_mode (graph) -> EnvConfig.action_mode (simulator)."""
SIM_ACTION_MODES: dict[ActionMode, str] = {sim: graph for graph, sim in GRAPH_ACTION_MODES.items()}
"""EnvConfig.action_mode (simulator) -> Configuration.action_mode (graph)."""


class _Spec(BaseModel):
    model_config = ConfigDict(extra="forbid")


class ObservationSpec(_Spec):
    radius_m: StrictFloat = Field(
        gt=0.0, le=5.0, description="Neighbours within this radius are observed (paper: 0.85)."
    )
    own_state: list[StrictStr] = Field(
        default_factory=lambda: ["joint angles", "joint speeds", "flange position", "target offset"],
        max_length=16,
    )
    neighbours: StrictStr = "positions of the other arms' link points within radius_m"


class ActionSpec(_Spec):
    DEFAULT_MODE: ClassVar[ActionMode] = default_of(EnvConfig, "action_mode")
    """The trainer's default action mode (EnvConfig.action_mode)."""

    dof: StrictInt = Field(ge=1, le=12, description="Rotating joints driven by the policy (UR5: 6).")
    mode: ActionMode = Field(description="joint: joint speeds; task/cylindrical: flange velocities via the Jacobian.")
    joint_range_deg: StrictFloat = Field(gt=0.0, le=720.0, description="Motion range of each joint, +/- degrees.")
    max_speed_deg_s: StrictFloat = Field(gt=0.0, le=1_000.0, description="Maximum joint speed, +/- degrees per second.")
    payload_kg: StrictFloat | None = Field(default=None, ge=0.0)
    repeatability_mm: StrictFloat | None = Field(default=None, ge=0.0)
    reach_mm: StrictFloat | None = Field(default=None, gt=0.0)
    weight_kg: StrictFloat | None = Field(default=None, gt=0.0)


INDIVIDUAL_TERMS = ("w_progress", "w_reach", "w_precision")
"""The trainer's individual reward terms, each scaled by ``reward.individual``."""
GROUP_TERMS = ("w_group", "w_success")
"""The trainer's group reward terms, each scaled by ``reward.group``."""


def _largest_scale(terms: tuple[str, ...]) -> float:
    """The largest factor on the trainer's default ``terms`` that keeps each within its
    ``EnvConfig`` range (so a spec in range always builds an environment)."""
    base = EnvConfig()
    return min(cast(float, interval(EnvConfig, t).le) / float(getattr(base, t)) for t in terms)


class RewardSpec(_Spec):
    DEFAULT_GROUP: ClassVar[float] = 1.0
    DEFAULT_INDIVIDUAL: ClassVar[float] = 1.0
    DEFAULT_PENALTY: ClassVar[float] = default_of(EnvConfig, "w_collision")
    """The trainer's per-step collision penalty (EnvConfig.w_collision)."""

    group: StrictFloat = Field(
        ge=0.0,
        le=_largest_scale(GROUP_TERMS),
        description="Weight of the reward paid when all agents reach their goals.",
    )
    individual: StrictFloat = Field(
        ge=0.0, le=_largest_scale(INDIVIDUAL_TERMS), description="Weight of the reward an agent gets for its own goal."
    )
    penalty: StrictFloat = Field(
        ge=0.0,
        le=interval(EnvConfig, "w_collision").le,
        description="Penalty per step while the system has a collision.",
    )
    objective: StrictStr | None = Field(default=None, max_length=32, description="success, time, cost or energy.")


class LayoutModel(_Spec):
    kind: Literal["polygon", "explicit"] = "polygon"
    spacing_m: StrictFloat = Field(
        default=1.0, gt=0.1, le=5.0, description="polygon: distance between neighbour bases."
    )
    base_positions: list[BasePosition] | None = Field(default=None, max_length=MAX_AGENTS)
    base_yaws: list[BaseYaw] | None = Field(default=None, max_length=MAX_AGENTS)
    name: StrictStr | None = Field(default=None, max_length=64, description="Layout name in the graph, e.g. square_1m.")


class TargetModel(_Spec):
    distribution: Literal["spread", "contested", "fixed"] = default_of(EnvConfig, "target_distribution")
    positions: list[Vec3] | None = Field(default=None, max_length=MAX_AGENTS)
    min_radius_m: StrictFloat = Field(default=default_of(EnvConfig, "target_min_radius"), ge=0.0, le=2.0)
    max_radius_m: StrictFloat = Field(default=default_of(EnvConfig, "target_max_radius"), gt=0.0, le=2.0)
    min_height_m: StrictFloat = Field(default=default_of(EnvConfig, "target_min_height"), ge=0.0, le=2.0)
    min_separation_m: StrictFloat = Field(default=default_of(EnvConfig, "target_min_separation"), ge=0.0, le=2.0)


class BudgetModel(_Spec):
    total_timesteps: StrictInt = Field(
        default=default_of(TrainConfig, "total_timesteps"), ge=100, le=100_000_000, description="Agent transitions."
    )
    seed: StrictInt = Field(default=default_of(TrainConfig, "seed"), ge=0, le=2**32 - 1)


class MarlSpec(_Spec):
    """What ``ikg marl train --spec`` and the training worker accept."""

    DEFAULT_HORIZON: ClassVar[int] = default_of(EnvConfig, "horizon")
    """The trainer's horizon (EnvConfig.horizon)."""
    DEFAULT_TOLERANCE_M: ClassVar[float] = default_of(EnvConfig, "tolerance")
    """The trainer's reach tolerance (EnvConfig.tolerance)."""

    version: StrictInt = SPEC_VERSION
    resource: StrictStr = Field(description="Graph id of the agents' Resource, e.g. resource:ur5.")
    n_agents: StrictInt = Field(ge=1, le=MAX_AGENTS)
    observation: ObservationSpec
    action: ActionSpec
    reward: RewardSpec
    layout: LayoutModel = Field(default_factory=LayoutModel)
    targets: TargetModel = Field(default_factory=TargetModel)
    horizon: StrictInt = Field(default=DEFAULT_HORIZON, ge=1, le=10_000, description="Control steps per episode.")
    tolerance_m: StrictFloat = Field(default=DEFAULT_TOLERANCE_M, gt=0.0, le=0.5)
    budget: BudgetModel = Field(default_factory=BudgetModel)
    provenance: dict[str, StrictStr] = Field(
        default_factory=dict, description="Field path -> graph node id, 'request' or 'default'."
    )


def config_hash(spec: MarlSpec) -> str:
    """The configuration hash of a spec: :meth:`EnvConfig.config_hash` of the environment
    it trains in, the same hash a job and the Policy it writes carry."""
    return _env_config(spec).config_hash()


def spec_vector(spec: MarlSpec) -> list[float]:
    """A numeric summary of a spec, for similarity between specs without graph embeddings."""
    return [
        float(spec.n_agents),
        spec.observation.radius_m,
        float(spec.action.dof),
        spec.action.joint_range_deg / 360.0,
        spec.action.max_speed_deg_s / 180.0,
        spec.reward.group,
        spec.reward.individual,
        spec.reward.penalty / 10.0,
        spec.layout.spacing_m,
        spec.tolerance_m * 50.0,
        spec.horizon / 100.0,
        float(get_args(ActionMode).index(spec.action.mode)),
    ]


def _layout(spec: MarlSpec) -> Any:
    from services.sim.scene import LayoutSpec

    if spec.layout.kind == "explicit" and spec.layout.base_positions:
        positions = tuple(tuple(p) for p in spec.layout.base_positions)
        yaws = spec.layout.base_yaws or [math.atan2(-p[1], -p[0]) if (p[0] or p[1]) else 0.0 for p in positions]
        return LayoutSpec(base_positions=positions, base_yaws=tuple(yaws))  # type: ignore[arg-type]
    return LayoutSpec.compact(spec.n_agents, spacing=spec.layout.spacing_m)


def _reward_fields(spec: MarlSpec, base: Any) -> dict[str, float]:
    """Group and individual weights scale the trainer's measured reward terms; the penalty
    is the per-step collision penalty itself (the seed's 10 equals the trainer's default)."""
    return {
        **{term: getattr(base, term) * spec.reward.individual for term in INDIVIDUAL_TERMS},
        **{term: getattr(base, term) * spec.reward.group for term in GROUP_TERMS},
        "w_collision": spec.reward.penalty,
    }


def build_env_config(spec: MarlSpec) -> EnvConfig:
    """The simulator configuration of a spec (arms, layout, targets, rewards, limits),
    with the spec and its hash as provenance in ``extra``."""
    env = _env_config(spec)
    extra = {**env.extra, "marl_spec": spec.model_dump(mode="json"), "config_hash": env.config_hash()}
    return env.with_(extra=extra)


def _env_config(spec: MarlSpec) -> EnvConfig:
    base = EnvConfig()
    known = {f.name for f in fields(EnvConfig)}
    values: dict[str, Any] = {
        "n_arms": spec.n_agents,
        "layout": _layout(spec),
        "action_mode": spec.action.mode,
        "horizon": spec.horizon,
        "tolerance": spec.tolerance_m,
        "obs_radius": spec.observation.radius_m,
        "target_min_radius": spec.targets.min_radius_m,
        "target_max_radius": spec.targets.max_radius_m,
        "target_min_height": spec.targets.min_height_m,
        "target_min_separation": spec.targets.min_separation_m,
        **_reward_fields(spec, base),
    }
    if spec.targets.distribution in ("spread", "contested"):
        values["target_distribution"] = spec.targets.distribution
    extra: dict[str, Any] = {}
    if spec.targets.positions:
        values["fixed_targets"] = tuple(tuple(p) for p in spec.targets.positions)
    for name in [k for k in values if k not in known]:
        extra[f"unsupported:{name}"] = values.pop(name)
    return EnvConfig(**values, extra=extra)


def build_train_config(spec: MarlSpec, *, out_dir: Path, **overrides: Any) -> TrainConfig:
    """The trainer configuration of a spec: its env, budget and seed, other knobs default."""
    return TrainConfig(
        env=build_env_config(spec),
        total_timesteps=spec.budget.total_timesteps,
        seed=spec.budget.seed,
        out_dir=out_dir,
        **overrides,
    )


def load_spec(path: Path) -> MarlSpec:
    """A spec file: the ``marl_spec`` object itself, or a whole ``/v1/configure`` answer."""
    data = json.loads(path.read_text(encoding="utf-8"))
    if isinstance(data, dict) and "marl_spec" in data:
        data = data["marl_spec"]
    return MarlSpec.model_validate(data)
