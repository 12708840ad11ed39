"""The paper's three-part reward (section 4, Step 2), one function per term.

*Individual* (own progress and precision), *group* (the team is at its targets) and
*penalty* (contacts, near misses, effort). Every function returns one value per arm;
the environment adds them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from services.sim.config import EnvConfig

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]


def individual_reward(cfg: EnvConfig, *, tolerance: float, prev_dist: FloatArray, dist: FloatArray) -> FloatArray:
    """Progress toward the own target, a bonus within tolerance and a graded precision
    bonus ``1 - d / tol`` (converging pays more than hovering at the tolerance's edge)."""
    progress = cfg.w_progress * (prev_dist - dist)
    reach = cfg.w_reach * (dist < tolerance)
    precision = cfg.w_precision * np.clip(1.0 - dist / tolerance, 0.0, 1.0)
    return np.asarray(progress + reach + precision)


def group_reward(cfg: EnvConfig, n: int, *, all_reached: bool, success: bool) -> FloatArray:
    """The same bonus to every agent while all arms are within tolerance, and on success."""
    value = (cfg.w_group if all_reached else 0.0) + (cfg.w_success if success else 0.0)
    return np.full(n, value)


def penalty(cfg: EnvConfig, *, collided: BoolArray, min_clearance: FloatArray, action: FloatArray) -> FloatArray:
    """Contact with another arm, the table or an obstacle; another arm's links within
    ``proximity_radius``; effort (mean squared normalised action). Returned positive."""
    contact = cfg.w_collision * collided
    closeness = np.clip(1.0 - min_clearance / cfg.proximity_radius, 0.0, 1.0)
    effort = cfg.w_action * np.mean(action**2, axis=1)
    return np.asarray(contact + cfg.w_proximity * closeness + effort)


@dataclass(frozen=True)
class RewardTerms:
    individual: FloatArray
    group: FloatArray
    penalty: FloatArray

    def total(self) -> FloatArray:
        return np.asarray(self.individual + self.group - self.penalty)


def reward_terms(
    cfg: EnvConfig,
    *,
    tolerance: float,
    prev_dist: FloatArray,
    dist: FloatArray,
    all_reached: bool,
    success: bool,
    collided: BoolArray,
    min_clearance: FloatArray,
    action: FloatArray,
) -> RewardTerms:
    """The three terms for one step."""
    return RewardTerms(
        individual=individual_reward(cfg, tolerance=tolerance, prev_dist=prev_dist, dist=dist),
        group=group_reward(cfg, len(dist), all_reached=all_reached, success=success),
        penalty=penalty(cfg, collided=collided, min_clearance=min_clearance, action=action),
    )
