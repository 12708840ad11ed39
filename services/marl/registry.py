"""Every controller kind the evaluation harness runs, by name: the hand-written baselines
(``services.marl.baselines``), the look-ahead planner (``services.marl.planner``, which
builds on the baselines) and the OMPL reference (``services.marl.motion``). Kept apart
from the controllers so the planner and the baselines do not import each other."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, get_args

from services.marl.baselines import (
    CartesianPController,
    CylindricalPController,
    PrioritisedController,
    ScriptedIKController,
)
from services.marl.config import Controller
from services.marl.planner import PlannedController
from services.sim.config import ActionMode
from services.sim.env import MultiUR5Env

BASELINE_MODES: dict[str, ActionMode] = {
    "scripted": "joint",
    "cartesian": "task",
    "cylindrical": "cylindrical",
    "prioritised": "cylindrical",
    "planned": "cylindrical",
    "ompl": "joint",
}
"""Baseline kind -> the action mode it commands."""


def _ompl(env: MultiUR5Env) -> Any:
    """The OMPL reference (``services.marl.motion.reference``), imported on use: it loads OMPL."""
    from services.marl.motion.reference import OmplReferenceController

    return OmplReferenceController(env)


BASELINES: dict[str, Callable[[MultiUR5Env], Any]] = {
    "scripted": ScriptedIKController,
    "cartesian": CartesianPController,
    "cylindrical": CylindricalPController,
    "prioritised": PrioritisedController,
    "planned": PlannedController,
    "ompl": _ompl,
}
"""Baseline kind -> controller factory."""
if set(BASELINES) != set(get_args(Controller)) or set(BASELINE_MODES) != set(BASELINES):
    raise ImportError(f"services.marl.config.Controller is {get_args(Controller)}; the registry has {list(BASELINES)}")
PRIVILEGED: frozenset[str] = frozenset({"planned", "ompl"})
"""Kinds that see the simulator's future or every arm's state: references, not baselines."""
CENTRALISED: frozenset[str] = frozenset({"planned", "ompl"})
"""Kinds that decide for every arm at once."""
