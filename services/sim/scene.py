"""Layout spec and procedural multi-UR5 scene built with ``mujoco.MjSpec``.

The default layout is the paper's "4 UR5 robots in a compact workspace" (section 4):
bases on the corners of a 1 m square, i.e. neighbours 1 m apart, less than twice the
850 mm reach, so neighbouring workspaces overlap and collisions are a real risk.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Annotated, Any

import mujoco
import numpy as np
from annotated_types import Interval, MaxLen, MinLen

from services.core.dataclass_fields import check_fields
from services.sim.ur5 import ArmGeom, add_ur5

ENV_BIT = 1 << 30
"""Collision bit of the table and obstacles; arm i uses bit i (so at most 30 arms)."""
ALL_BITS = (1 << 31) - 1
MAX_ARMS = 30
MAX_OBSTACLES = 64
Coordinate = Annotated[float, Interval(ge=-50.0, le=50.0)]
"""A position in the cell (m, world frame): 30 bases 5 m apart stand on a 24 m circle."""
Point = tuple[Coordinate, Coordinate, Coordinate]
HalfSize = Annotated[float, Interval(gt=0.0, le=10.0)]
Yaw = Annotated[float, Interval(ge=-2 * math.pi, le=2 * math.pi)]
"""A base's rotation about world z (rad)."""


@dataclass(frozen=True)
class Obstacle:
    """A static box obstacle (centre and half sizes, metres, world frame)."""

    pos: Point
    half_size: tuple[HalfSize, HalfSize, HalfSize]

    def __post_init__(self) -> None:
        check_fields(self)


@dataclass(frozen=True)
class LayoutSpec:
    """Where the arms stand and what else is in the cell.

    Targets are not part of the layout: the environment samples them every episode.
    """

    base_positions: Annotated[tuple[Point, ...], MinLen(1), MaxLen(MAX_ARMS)]
    """Base (DH frame 0) position of each arm, world frame, metres."""
    base_yaws: Annotated[tuple[Yaw, ...], MaxLen(MAX_ARMS)]
    """Rotation of each base about world z, radians."""
    workspace_low: Point = (-1.5, -1.5, 0.0)
    """Lower corner of the box every target must lie in."""
    workspace_high: Point = (1.5, 1.5, 1.0)
    table: bool = True
    """A table top at z=0 the arms stand on (collisions with it are penalised)."""
    obstacles: Annotated[tuple[Obstacle, ...], MaxLen(MAX_OBSTACLES)] = field(default_factory=tuple)

    def __post_init__(self) -> None:
        check_fields(self)
        if len(self.base_positions) != len(self.base_yaws):
            raise ValueError("base_positions and base_yaws must have the same length")
        if not 1 <= len(self.base_positions) <= MAX_ARMS:
            raise ValueError(f"between 1 and {MAX_ARMS} arms are supported")

    @property
    def n_arms(self) -> int:
        return len(self.base_positions)

    @classmethod
    def compact(cls, n_arms: int = 4, spacing: float = 1.0) -> LayoutSpec:
        """Bases on a regular polygon with side ``spacing`` (4 arms: a 1 m square).

        Every base faces the cell centre with its x axis, so one policy sees the same
        geometry from every seat.
        """
        if n_arms == 1:
            return cls(base_positions=((0.0, 0.0, 0.0),), base_yaws=(0.0,))
        radius = spacing / (2.0 * math.sin(math.pi / n_arms))
        positions: list[tuple[float, float, float]] = []
        yaws: list[float] = []
        for i in range(n_arms):
            ang = 2.0 * math.pi * i / n_arms + math.pi / n_arms
            positions.append((radius * math.cos(ang), radius * math.sin(ang), 0.0))
            yaws.append(_wrap(ang + math.pi))
        return cls(base_positions=tuple(positions), base_yaws=tuple(yaws))

    @classmethod
    def randomised(
        cls,
        n_arms: int,
        rng: np.random.Generator,
        *,
        spacing: tuple[float, float] = (0.8, 1.2),
        jitter: float = 0.1,
        yaw_jitter: float = math.pi,
    ) -> LayoutSpec:
        """A layout drawn from ``rng``: :meth:`compact` with a neighbour spacing uniform in
        ``spacing``, every base moved up to ``jitter`` m along x and y and turned up to
        ``yaw_jitter`` rad from facing the centre (training on changing layouts)."""
        base = cls.compact(n_arms, spacing=float(rng.uniform(*spacing)))
        moves = rng.uniform(-jitter, jitter, size=(n_arms, 2))
        turns = rng.uniform(-yaw_jitter, yaw_jitter, size=n_arms)
        positions = tuple(
            (float(x + dx), float(y + dy), z) for (x, y, z), (dx, dy) in zip(base.base_positions, moves, strict=True)
        )
        yaws = tuple(_wrap(float(y + t)) for y, t in zip(base.base_yaws, turns, strict=True))
        return cls(base_positions=positions, base_yaws=yaws)

    def shuffled(self, seed: int, jitter: float = 0.1) -> LayoutSpec:
        """A perturbed copy: bases moved up to ``jitter`` m and rotated at random.

        Used to test the paper's *flexibility* property (a dynamic layout).
        """
        rng = np.random.default_rng(seed)
        order = rng.permutation(self.n_arms)
        positions = []
        for i in order:
            x, y, z = self.base_positions[int(i)]
            dx, dy = rng.uniform(-jitter, jitter, size=2)
            positions.append((float(x + dx), float(y + dy), z))
        yaws = tuple(float(y) for y in rng.uniform(-math.pi, math.pi, size=self.n_arms))
        return LayoutSpec(
            base_positions=tuple(positions),
            base_yaws=yaws,
            workspace_low=self.workspace_low,
            workspace_high=self.workspace_high,
            table=self.table,
            obstacles=self.obstacles,
        )

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> LayoutSpec:
        obstacles = tuple(
            Obstacle(pos=tuple(o["pos"]), half_size=tuple(o["half_size"])) for o in data.get("obstacles", ())
        )
        return cls(
            base_positions=tuple((float(p[0]), float(p[1]), float(p[2])) for p in data["base_positions"]),
            base_yaws=tuple(float(y) for y in data["base_yaws"]),
            workspace_low=tuple(data.get("workspace_low", (-1.5, -1.5, 0.0))),
            workspace_high=tuple(data.get("workspace_high", (1.5, 1.5, 1.0))),
            table=bool(data.get("table", True)),
            obstacles=obstacles,
        )

    @classmethod
    def load(cls, path: Path) -> LayoutSpec:
        return cls.from_dict(json.loads(Path(path).read_text()))


def _wrap(angle: float) -> float:
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def arm_masks(index: int) -> ArmGeom:
    """Arm ``index`` collides with every other arm and the environment, not with itself."""
    bit = 1 << index
    return ArmGeom(contype=bit, conaffinity=ALL_BITS & ~bit)


def build_spec(layout: LayoutSpec, *, timestep: float = 0.01) -> mujoco.MjSpec:
    """The scene as an ``MjSpec``: table, obstacles, N arms and one target site per arm."""
    spec = mujoco.MjSpec()
    spec.modelname = f"multi_ur5_{layout.n_arms}"
    spec.compiler.degree = False
    spec.option.timestep = timestep
    # Implicit-fast integrates the velocity servos' damping implicitly: stable at 10 ms.
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    spec.visual.global_.offwidth = 1280
    spec.visual.global_.offheight = 960
    world = spec.worldbody
    world.add_light(pos=[0.0, 0.0, 3.0], dir=[0.0, 0.0, -1.0], diffuse=[0.8, 0.8, 0.8])
    world.add_camera(name="overview", pos=[1.8, -1.8, 1.7], xyaxes=[1, 1, 0, -0.4, 0.4, 0.8])
    env_masks = {"contype": ENV_BIT, "conaffinity": ALL_BITS & ~ENV_BIT}
    if layout.table:
        lo, hi = layout.workspace_low, layout.workspace_high
        world.add_geom(
            name="table",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            pos=[(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, -0.02],
            size=[(hi[0] - lo[0]) / 2, (hi[1] - lo[1]) / 2, 0.02],
            rgba=[0.55, 0.45, 0.35, 1.0],
            **env_masks,
        )
    for k, obs in enumerate(layout.obstacles):
        world.add_geom(
            name=f"obstacle_{k}",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            pos=list(obs.pos),
            size=list(obs.half_size),
            rgba=[0.6, 0.2, 0.2, 1.0],
            **env_masks,
        )
    for i in range(layout.n_arms):
        add_ur5(spec, i, layout.base_positions[i], layout.base_yaws[i], arm_masks(i))
        world.add_site(
            name=f"target_{i}",
            pos=[0.0, 0.0, 0.5],
            size=[0.02, 0.0, 0.0],
            rgba=[0.1, 0.8, 0.2, 0.6],
            group=2,
        )
    return spec


def export_xml(layout: LayoutSpec, path: Path) -> Path:
    """Write the MJCF of the scene (``ikg sim export``)."""
    spec = build_spec(layout)
    spec.compile()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(spec.to_xml())
    return path
