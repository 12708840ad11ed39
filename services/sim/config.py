"""Typed configuration of the multi-UR5 environment (filled from the graph later).

The reward weights implement the paper's three-part reward (section 4, Step 2):
an individual term, a group term and a penalty term. Every field's range is part of its
annotation (``services.core.dataclass_fields``): requests, the CLI and ``__post_init__``
all read it there, so no configuration outside it is ever built.
"""

from __future__ import annotations

import hashlib
import json
import math
from dataclasses import asdict, dataclass, field, replace
from typing import Annotated, Any, Literal

import numpy as np
from annotated_types import Interval

from services.core.dataclass_fields import check_fields
from services.sim.scene import MAX_ARMS, LayoutSpec
from services.sim.targets import TargetRules

ActionMode = Literal["joint", "task", "cylindrical"]
TargetDistribution = Literal["spread", "contested"]
Weight = Annotated[float, Interval(ge=0.0, le=1_000.0)]
"""A reward or penalty weight."""
Metres = Annotated[float, Interval(ge=0.0, le=2.0)]
"""A distance inside the cell (the UR5 reaches 0.85 m)."""
Spacing = Annotated[float, Interval(gt=0.1, le=5.0)]
"""Distance between neighbouring bases (m)."""
Seed = Annotated[int, Interval(ge=0, le=2**32 - 1)]
"""What numpy and SB3 accept as a seed."""

RECORDED_BEFORE: dict[str, Any] = {"target_distribution": "spread"}
"""Fields whose default changed after policies were recorded, with the value a record
without the field was trained with (``from_dict`` fills it in): the first committed
policies were trained on ``spread`` targets, before ``target_distribution`` existed."""


@dataclass(frozen=True)
class EnvConfig:
    """Every knob of :class:`services.sim.env.MultiUR5Env`."""

    n_arms: Annotated[int, Interval(ge=1, le=MAX_ARMS)] = 4
    """Number of UR5 agents ``ur5_0 .. ur5_{N-1}``."""
    layout: LayoutSpec | None = None
    """Base poses, table and obstacles; ``None`` means ``LayoutSpec.compact(n_arms)``."""
    action_mode: ActionMode = "task"
    """``task`` learned fastest (docs/marl.md). ``joint``: 6 normalised joint speeds
    (+-1 = +-180 deg/s). ``task``: 3 normalised
    flange velocities in the arm's base frame, mapped to joint speeds through the
    Jacobian (damped least squares) and clipped to the 180 deg/s joint limit.
    ``cylindrical``: the same, but the 3 flange velocities are radial, azimuthal (as a
    pan rate, +-1 = +-180 deg/s) and vertical in the base's cylindrical frame, so a
    straight command never drives the flange through the singular pan axis."""
    control_hz: Annotated[float, Interval(ge=1.0, le=200.0)] = 25.0
    """Policy rate; physics runs ``round(1 / (control_hz * physics_dt))`` substeps."""
    physics_dt: Annotated[float, Interval(ge=0.001, le=0.05)] = 0.01
    """MuJoCo timestep (s), implicit-fast integrator."""
    horizon: Annotated[int, Interval(ge=1, le=10_000)] = 75
    """Control steps before truncation (75 at 25 Hz = 3 s)."""
    tolerance: Annotated[float, Interval(gt=0.0, le=0.5)] = 0.02
    """An arm has *reached* when its flange is within this distance (m) of its target."""
    hold_steps: Annotated[int, Interval(ge=1, le=100)] = 3
    """All arms must stay within tolerance this many consecutive steps for success."""
    w_progress: Weight = 20.0
    """Individual term: reward per metre of distance reduction in one step."""
    w_reach: Weight = 0.5
    """Individual term: bonus per step while within tolerance."""
    w_precision: Weight = 1.0
    """Individual term: extra bonus ``1 - d / tolerance`` while within tolerance, so
    converging on the target pays more than hovering at the edge of the tolerance."""
    w_group: Weight = 1.0
    """Group term: bonus to every agent per step while all arms are within tolerance."""
    w_success: Weight = 5.0
    """Group term: bonus to every agent on the step the team succeeds."""
    w_collision: Weight = 10.0
    """Penalty term: per step an arm is in contact with another arm, the table or an
    obstacle."""
    w_proximity: Weight = 1.0
    """Penalty term: scaled by ``1 - d / proximity_radius`` when another arm's link
    points are closer than ``proximity_radius`` (keeps arms apart before contact)."""
    proximity_radius: Annotated[float, Interval(ge=0.0, le=1.0)] = 0.2
    """Centre-line distance (m) under which the proximity penalty starts."""
    w_action: Weight = 0.02
    """Effort penalty times the mean squared normalised action."""
    collision_termination: bool = True
    """End the episode (terminated) on any collision."""
    max_flange_speed: Annotated[float, Interval(gt=0.0, le=5.0)] = 0.6
    """Task mode: flange speed (m/s) that a normalised action of 1 commands."""
    dls_damping: Annotated[float, Interval(gt=0.0, le=1.0)] = 0.05
    """Task mode: damping of the damped-least-squares Jacobian inverse."""
    obs_radius: Annotated[float, Interval(gt=0.0, le=5.0)] = 0.85
    """Other arms' link points within this distance of the shoulder are observed
    (the paper's 85 cm observation radius)."""
    n_neighbour_points: Annotated[int, Interval(ge=0, le=64)] = 16
    """Fixed number of observed neighbour points (padded), so one policy fits any N."""
    n_neighbour_arms: Annotated[int, Interval(ge=0, le=MAX_ARMS - 1)] = 0
    """Slots for the arms with the nearest bases: their flange, target and flange
    velocity (``services.sim.observation.ARM_FIELDS``), zero padded. 0: off, the
    observation of the policies trained before it existed."""
    right_of_way: bool = False
    """With ``n_neighbour_arms``: rank the arms at random each episode (a right of way).
    Each neighbour-arm slot then also says +1 if that arm ranks above the observer, -1
    below, and the proximity penalty of an arm counts only the arms above it, so the
    lower-ranked arm of a pair is the one that keeps clear: a convention one shared
    policy can learn to yield by (the planner's demonstrations follow it)."""
    target_distribution: TargetDistribution = "contested"
    """``contested``: targets in the region shared with another arm, only
    ``contested_min_separation`` apart, ``crossing_rate`` of the episodes with crossing
    straight paths. ``spread``: uniform in each arm's shell, ``target_min_separation``
    apart (arm-arm conflicts are rare)."""
    target_min_separation: Metres = 0.3
    """``spread``: minimum distance (m) between the targets of different arms."""
    contested_min_separation: Metres = 0.12
    """``contested``: minimum target distance (m), just above what two flanges need."""
    crossing_rate: Annotated[float, Interval(ge=0.0, le=1.0)] = 0.5
    """``contested``: share of episodes in which two straight flange-to-target paths
    cross (the others have none), so one arm must wait or detour."""
    crossing_distance: Annotated[float, Interval(ge=0.0, le=1.0)] = 0.1
    """Two straight flange-to-target paths *cross* when they pass closer than this (m);
    also grades episodes easy / medium / hard."""
    target_min_radius: Metres = 0.3
    """Minimum target distance from the arm's shoulder (m)."""
    target_max_radius: Annotated[float, Interval(gt=0.0, le=2.0)] = 0.75
    """Maximum target distance from the arm's shoulder (m), inside the 850 mm reach."""
    target_min_height: Metres = 0.1
    """Minimum target height above the table (m)."""
    init_noise: Annotated[float, Interval(ge=0.0, le=math.pi)] = 0.15
    """Uniform noise (rad) on the initial joint angles (pan gets 3x this)."""
    layout_randomisation: bool = False
    """Draw a new layout at every reset (``LayoutSpec.randomised``): the compact polygon
    with a random neighbour spacing, each base moved and turned at random. The paper's
    flexibility when the layout changes; ignored when ``layout`` is given."""
    min_arms: Annotated[int, Interval(ge=1, le=MAX_ARMS)] | None = None
    """With ``layout_randomisation``: draw each episode's arm count uniformly from
    ``min_arms`` to ``n_arms`` (agents ``ur5_0`` up to the count play, the rest sit the
    episode out). ``None``: always ``n_arms``."""
    layout_spacing_min: Spacing = 0.8
    """Smallest neighbour spacing (m) of a randomised layout."""
    layout_spacing_max: Spacing = 1.2
    """Largest neighbour spacing (m) of a randomised layout."""
    layout_jitter: Annotated[float, Interval(ge=0.0, le=1.0)] = 0.1
    """Largest base displacement (m, each horizontal axis) of a randomised layout."""
    layout_yaw_jitter: Annotated[float, Interval(ge=0.0, le=math.pi)] = math.pi
    """Largest base rotation (rad) away from facing the cell centre (pi: any yaw)."""
    seed: Seed | None = None
    """Seed used by the first ``reset()`` without an explicit seed."""
    extra: dict[str, Any] = field(default_factory=dict)
    """Free-form provenance (e.g. the graph configuration id); not used by the env."""

    def __post_init__(self) -> None:
        check_fields(self)
        if self.target_min_radius >= self.target_max_radius:
            raise ValueError(
                f"target_min_radius ({self.target_min_radius}) must be below "
                f"target_max_radius ({self.target_max_radius})"
            )
        if self.layout_spacing_min > self.layout_spacing_max:
            raise ValueError(
                f"layout_spacing_min ({self.layout_spacing_min}) must be at most layout_spacing_max "
                f"({self.layout_spacing_max})"
            )
        if self.min_arms is not None and self.min_arms > self.n_arms:
            raise ValueError(f"min_arms ({self.min_arms}) must be at most n_arms ({self.n_arms})")
        if self.layout is not None and self.layout.n_arms != self.n_arms:
            raise ValueError(f"layout has {self.layout.n_arms} arms, n_arms is {self.n_arms}")

    @property
    def substeps(self) -> int:
        return max(1, round(1.0 / (self.control_hz * self.physics_dt)))

    def resolved_layout(self) -> LayoutSpec:
        layout = self.layout if self.layout is not None else LayoutSpec.compact(self.n_arms)
        if layout.n_arms != self.n_arms:
            raise ValueError(f"layout has {layout.n_arms} arms, config says {self.n_arms}")
        return layout

    def random_layout(self, rng: np.random.Generator) -> LayoutSpec:
        n_arms = self.n_arms
        if self.min_arms is not None:
            if not 1 <= self.min_arms <= self.n_arms:
                raise ValueError(f"min_arms must be in 1..n_arms ({self.n_arms}), not {self.min_arms}")
            n_arms = int(rng.integers(self.min_arms, self.n_arms + 1))
        return LayoutSpec.randomised(
            n_arms,
            rng,
            spacing=(self.layout_spacing_min, self.layout_spacing_max),
            jitter=self.layout_jitter,
            yaw_jitter=self.layout_yaw_jitter,
        )

    def target_rules(self) -> TargetRules:
        contested = self.target_distribution == "contested"
        return TargetRules(
            distribution=self.target_distribution,
            min_radius=self.target_min_radius,
            max_radius=self.target_max_radius,
            min_height=self.target_min_height,
            min_separation=self.contested_min_separation if contested else self.target_min_separation,
            crossing_rate=self.crossing_rate,
            crossing_distance=self.crossing_distance,
        )

    def with_(self, **changes: Any) -> EnvConfig:
        return replace(self, **changes)

    def to_dict(self) -> dict[str, Any]:
        data = asdict(self)
        data["layout"] = None if self.layout is None else self.layout.to_dict()
        return data

    def config_hash(self) -> str:
        """sha256 of the configuration that changes behaviour: equal hashes are equivalent tasks.

        The one configuration hash of the service (the marl_spec's, the job's and the
        stored Policy's). The seed and free-form provenance (``extra``) are left out and
        the layout is resolved (``None`` is the compact layout), so the same task trained
        with another seed, or found through another path in the graph, hashes the same.
        """
        data = self.with_(seed=None, extra={}, layout=self.resolved_layout()).to_dict()
        text = json.dumps(data, sort_keys=True, separators=(",", ":"), default=str)
        return hashlib.sha256(text.encode()).hexdigest()

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> EnvConfig:
        """A recorded configuration (a policy's ``env_config``); fields it predates take
        the value it was trained with (:data:`RECORDED_BEFORE`), unknown ones are dropped."""
        data = {**RECORDED_BEFORE, **data}
        layout = data.pop("layout", None)
        known = {f for f in cls.__dataclass_fields__}
        kwargs = {k: v for k, v in data.items() if k in known}
        return cls(layout=None if layout is None else LayoutSpec.from_dict(layout), **kwargs)
