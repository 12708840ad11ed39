"""Target distributions of the multi-UR5 task and how contested an episode is.

``spread``: targets uniform in each arm's reachable shell, far apart (30 cm): arm-arm
conflicts are rare, a hand-written controller does the job.

``contested``: targets in the *shared* region (reachable by the arm and by at least one
other arm), only ``contested_min_separation`` (about two flanges) apart, and a stated
share of episodes in which two straight flange-to-target paths cross, so one arm must
wait or detour for another. This is the paper's "compact workspace without collision"
(section 4) made hard, graded like Ha et al. (CoRL 2020) by how contested it is.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]
Difficulty = Literal["easy", "medium", "hard"]
DIFFICULTIES: tuple[Difficulty, ...] = ("easy", "medium", "hard")

PEDESTAL_CLEARANCE = 0.2
"""No target within this horizontal distance (m) of another arm's base axis."""
_MAX_SET_DRAWS = 200


@dataclass(frozen=True)
class TargetRules:
    """The geometric limits a target set must respect (read from ``EnvConfig``)."""

    distribution: Literal["spread", "contested"]
    min_radius: float
    max_radius: float
    min_height: float
    min_separation: float
    crossing_rate: float
    crossing_distance: float


def segment_distances(starts: FloatArray, ends: FloatArray) -> FloatArray:
    """Pairwise minimum distance between segments ``starts[i] -> ends[i]``, shape (N, N).

    The diagonal is ``inf``. Closed form over the clamped segment parameters (Ericson,
    *Real-Time Collision Detection*, 5.1.9), vectorised over the pairs.
    """
    n = len(starts)
    out = np.full((n, n), np.inf)
    for i in range(n):
        for j in range(i + 1, n):
            out[i, j] = out[j, i] = _segment_distance(starts[i], ends[i], starts[j], ends[j])
    return out


def _segment_distance(p1: FloatArray, q1: FloatArray, p2: FloatArray, q2: FloatArray) -> float:
    d1, d2, r = q1 - p1, q2 - p2, p1 - p2
    a, e, f = float(d1 @ d1), float(d2 @ d2), float(d2 @ r)
    eps = 1e-12
    if a <= eps and e <= eps:
        return float(np.linalg.norm(r))
    if a <= eps:
        s, t = 0.0, float(np.clip(f / e, 0.0, 1.0))
    else:
        c = float(d1 @ r)
        if e <= eps:
            s, t = float(np.clip(-c / a, 0.0, 1.0)), 0.0
        else:
            b = float(d1 @ d2)
            denom = a * e - b * b
            s = float(np.clip((b * f - c * e) / denom, 0.0, 1.0)) if denom > eps else 0.0
            t = (b * s + f) / e
            if t < 0.0:
                s, t = float(np.clip(-c / a, 0.0, 1.0)), 0.0
            elif t > 1.0:
                s, t = float(np.clip((b - c) / a, 0.0, 1.0)), 1.0
    return float(np.linalg.norm(p1 + d1 * s - (p2 + d2 * t)))


def crossing_pairs(starts: FloatArray, targets: FloatArray, crossing_distance: float) -> int:
    """Pairs of arms whose straight flange-to-target paths pass within ``crossing_distance``."""
    d = segment_distances(starts, targets)
    return int(np.count_nonzero(np.triu(d < crossing_distance, 1)))


def difficulty(starts: FloatArray, targets: FloatArray, crossing_distance: float) -> Difficulty:
    """``hard``: two straight paths cross; ``medium``: they come within twice that distance
    or two targets are within it of each other's ``2x`` band; ``easy``: neither."""
    if len(starts) < 2:
        return "easy"
    paths = segment_distances(starts, targets)
    if np.min(paths) < crossing_distance:
        return "hard"
    gaps = np.linalg.norm(targets[:, None] - targets[None, :], axis=2)
    np.fill_diagonal(gaps, np.inf)
    if np.min(paths) < 2 * crossing_distance or np.min(gaps) < 2 * crossing_distance:
        return "medium"
    return "easy"


def sample_targets(
    rng: np.random.Generator,
    rules: TargetRules,
    *,
    shoulders: FloatArray,
    base_positions: FloatArray,
    flanges: FloatArray,
    workspace_low: FloatArray,
    workspace_high: FloatArray,
) -> FloatArray:
    """One target per arm under ``rules``.

    ``contested``: with probability ``crossing_rate`` the set is redrawn until two
    straight paths (from the current flanges) cross; otherwise each target is drawn so
    that its path crosses none already placed. Crossings are common in the shared
    region, so a whole-set redraw would rarely find a crossing-free set of four; the
    per-target rule makes the share of crossing episodes the stated rate.
    """
    if rules.distribution == "spread" or len(shoulders) < 2:
        return _draw_set(rng, rules, shoulders, base_positions, workspace_low, workspace_high)
    if not rng.uniform() < rules.crossing_rate:
        return _draw_set(rng, rules, shoulders, base_positions, workspace_low, workspace_high, avoid_from=flanges)
    targets = _draw_set(rng, rules, shoulders, base_positions, workspace_low, workspace_high)
    for _ in range(_MAX_SET_DRAWS):
        if crossing_pairs(flanges, targets, rules.crossing_distance) > 0:
            break
        targets = _draw_set(rng, rules, shoulders, base_positions, workspace_low, workspace_high)
    return targets


def _draw_set(
    rng: np.random.Generator,
    rules: TargetRules,
    shoulders: FloatArray,
    base_positions: FloatArray,
    lo: FloatArray,
    hi: FloatArray,
    avoid_from: FloatArray | None = None,
) -> FloatArray:
    """Targets one arm at a time; with ``avoid_from`` (the flanges), a target whose
    straight path crosses an earlier arm's path is rejected."""
    n = len(shoulders)
    targets = np.zeros((n, 3))
    for i in range(n):
        others = np.delete(np.arange(n), i)
        for _ in range(400):
            p = _shell_point(rng, shoulders[i], rules)
            if not _admissible(p, i, others, targets, rules, shoulders, base_positions, lo, hi):
                continue
            if avoid_from is not None and _crosses_earlier(avoid_from, targets, i, p, rules.crossing_distance):
                continue
            targets[i] = p
            break
        else:  # pragma: no cover - extremely crowded custom layouts
            targets[i] = shoulders[i] + np.array([0.0, 0.0, rules.min_radius])
    return targets


def _crosses_earlier(flanges: FloatArray, targets: FloatArray, i: int, p: FloatArray, distance: float) -> bool:
    return any(_segment_distance(flanges[i], p, flanges[j], targets[j]) < distance for j in range(i))


def _shell_point(rng: np.random.Generator, centre: FloatArray, rules: TargetRules) -> FloatArray:
    direction = rng.normal(size=3)
    direction /= np.linalg.norm(direction)
    return np.asarray(centre + rng.uniform(rules.min_radius, rules.max_radius) * direction)


def _admissible(
    p: FloatArray,
    i: int,
    others: NDArray[np.int64],
    targets: FloatArray,
    rules: TargetRules,
    shoulders: FloatArray,
    base_positions: FloatArray,
    lo: FloatArray,
    hi: FloatArray,
) -> bool:
    if p[2] < base_positions[i, 2] + rules.min_height or np.any(p < lo) or np.any(p > hi):
        return False
    if others.size:
        pedestal = np.linalg.norm(base_positions[others, :2] - p[:2], axis=1)
        if np.min(pedestal) < PEDESTAL_CLEARANCE:
            return False
        if rules.distribution == "contested":
            reach = np.linalg.norm(shoulders[others] - p, axis=1)
            if np.min(reach) > rules.max_radius:
                return False  # not in the region shared with another arm
    if i and np.min(np.linalg.norm(targets[:i] - p, axis=1)) < rules.min_separation:
        return False
    return True
