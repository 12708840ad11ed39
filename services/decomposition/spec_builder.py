"""Formats the integrated configuration set as the input of MARL (section 4, Step 2).

Each field of the ``marl_spec`` comes from the most specific source that has it, and
``provenance`` says which: the request, the task's ENVIRONMENT / REQUIREMENT pathway,
the chosen Configuration node, the Resource's technical specifications, or a default.
Without any stored configuration (the paper's fallback, "it will go directly to Section
3.2") the spec is built from the resource's specifications and the defaults, and the
defaulted fields are listed.
"""

from __future__ import annotations

import math
from typing import Any, Literal

from services.core.patterns import linear
from services.decomposition.configuration import Pathway
from services.decomposition.marl_spec import (
    GRAPH_ACTION_MODES,
    ActionSpec,
    LayoutModel,
    MarlSpec,
    ObservationSpec,
    RewardSpec,
    TargetModel,
)
from services.decomposition.models import CandidateConfig, TaskRequest

DEFAULT = "default"
_LAYOUT_SIZE = linear(r"(\d+(?:\.\d+)?)\s*m\b")  # a layout name may come from a client


class _Fields:
    def __init__(self) -> None:
        self.provenance: dict[str, str] = {}

    def take(self, name: str, *options: tuple[Any, str]) -> Any:
        """The first option whose value is not None; record where it came from."""
        for value, source in options:
            if value is not None:
                self.provenance[name] = source
                return value
        raise ValueError(f"no value for {name}")

    @property
    def defaults(self) -> list[str]:
        return sorted(k for k, v in self.provenance.items() if v == DEFAULT)


def _spacing_of(layout_name: str | None) -> float | None:
    match = _LAYOUT_SIZE.search((layout_name or "").replace("_", " "))
    return float(match.group(1)) if match else None


def build_spec(
    *,
    task: TaskRequest,
    resource_id: str,
    resource: dict[str, Any],
    n_agents: int,
    base: CandidateConfig | None,
    path: Pathway,
) -> tuple[MarlSpec, list[str]]:
    """The marl_spec built on the integrated configuration set's ``base`` (None: the
    fallback), and the fields that are defaults."""
    props: dict[str, Any] = dict(base.properties) if base else {}
    src = base.node.id if base else DEFAULT
    f = _Fields()
    f.provenance["n_agents"] = "request"
    reward = RewardSpec(
        group=f.take("reward.group", (props.get("reward_group_weight"), src), (RewardSpec.DEFAULT_GROUP, DEFAULT)),
        individual=f.take(
            "reward.individual", (props.get("reward_individual_weight"), src), (RewardSpec.DEFAULT_INDIVIDUAL, DEFAULT)
        ),
        penalty=f.take("reward.penalty", (props.get("collision_penalty"), src), (RewardSpec.DEFAULT_PENALTY, DEFAULT)),
        objective=props.get("objective"),
    )
    reach_mm = resource.get("reach_mm")
    observation = ObservationSpec(
        radius_m=f.take(
            "observation.radius_m",
            (path.observation[1] if path.observation else None, path.observation[0] if path.observation else ""),
            (props.get("observation_radius_m"), src),
            (None if reach_mm is None else float(reach_mm) / 1000.0, resource_id),
        )
    )
    action = ActionSpec(
        dof=f.take("action.dof", (resource.get("dof"), resource_id)),
        mode=f.take(
            "action.mode",
            (GRAPH_ACTION_MODES.get(str(props.get("action_mode"))), src),
            (ActionSpec.DEFAULT_MODE, DEFAULT),
        ),
        joint_range_deg=f.take("action.joint_range_deg", (resource.get("joint_range_deg"), resource_id)),
        max_speed_deg_s=f.take("action.max_speed_deg_s", (resource.get("max_speed_deg_s"), resource_id)),
        payload_kg=resource.get("payload_kg"),
        repeatability_mm=resource.get("repeatability_mm"),
        reach_mm=reach_mm,
        weight_kg=resource.get("weight_kg"),
    )
    layout = _layout(task, path, props, src, f)
    targets = _targets(task, path, f, 0.85 if reach_mm is None else float(reach_mm) / 1000.0)
    spec = MarlSpec(
        resource=resource_id,
        n_agents=n_agents,
        observation=observation,
        action=action,
        reward=reward,
        layout=layout,
        targets=targets,
        horizon=f.take("horizon", (props.get("horizon"), src), (MarlSpec.DEFAULT_HORIZON, DEFAULT)),
        tolerance_m=f.take("tolerance_m", (props.get("tolerance_m"), src), (MarlSpec.DEFAULT_TOLERANCE_M, DEFAULT)),
        provenance={},
    )
    f.provenance["budget"] = DEFAULT
    return spec.model_copy(update={"provenance": dict(sorted(f.provenance.items()))}), f.defaults


def _layout(task: TaskRequest, path: Pathway, props: dict[str, Any], src: str, f: _Fields) -> LayoutModel:
    if task.layout is not None and task.layout.base_positions:
        f.provenance["layout"] = "request"
        return LayoutModel(kind="explicit", base_positions=task.layout.base_positions)
    if task.layout is not None and task.layout.spacing_m is not None:
        f.provenance["layout"] = "request"
        return LayoutModel(spacing_m=task.layout.spacing_m)
    if path.layout is not None:
        node_id, lp = path.layout
        spacing = lp.get("value") if lp.get("unit") == "m" else _spacing_of(lp.get("value_text"))
        if spacing is not None:
            f.provenance["layout"] = node_id
            return LayoutModel(spacing_m=float(spacing), name=lp.get("value_text"))
    spacing = _spacing_of(props.get("layout"))
    if spacing is not None:
        f.provenance["layout"] = src
        return LayoutModel(spacing_m=spacing, name=props.get("layout"))
    f.provenance["layout"] = DEFAULT
    return LayoutModel()


def target_distribution(task: TaskRequest, path: Pathway) -> Literal["spread", "contested", "fixed"]:
    """The targets the request's policy is trained and judged on: its own (fixed), or drawn
    in a workspace the arms share (contested), else spread around each arm."""
    if task.targets:
        return "fixed"
    return "contested" if path.workspace is not None else "spread"


def _targets(task: TaskRequest, path: Pathway, f: _Fields, reach_m: float) -> TargetModel:
    distribution = target_distribution(task, path)
    if distribution == "fixed":
        f.provenance["targets"] = "request"
        return TargetModel(distribution="fixed", positions=task.targets)
    if path.target_region is not None:
        node_id, region = path.target_region
        low, high = region["bounds_min_m"], region["bounds_max_m"]
        f.provenance["targets"] = node_id
        return TargetModel(
            distribution=distribution,
            min_radius_m=max(0.0, float(low[0])),
            max_radius_m=min(reach_m, max(float(low[0]) + 0.05, math.hypot(float(high[0]), float(high[1])))),
            min_height_m=float(low[2]),
        )
    f.provenance["targets"] = DEFAULT
    return TargetModel(distribution=distribution)
