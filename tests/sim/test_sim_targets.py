"""Target distributions: the contested sampler's stated crossing rate, separation and
shared region; the segment-distance geometry that defines a crossing."""

from __future__ import annotations

import numpy as np
import pytest

from services.sim.config import EnvConfig
from services.sim.env import MultiUR5Env
from services.sim.targets import crossing_pairs, difficulty, segment_distances

EPISODES = 120


def _crossing_share(env: MultiUR5Env) -> float:
    crossing = 0
    for seed in range(EPISODES):
        env.reset(seed=seed)
        crossing += crossing_pairs(env._start_flanges, env.targets, env.config.crossing_distance) > 0
    return crossing / EPISODES


@pytest.mark.parametrize("rate", [0.0, 0.5, 1.0])
def test_contested_sampler_produces_crossing_episodes_at_its_stated_rate(rate: float) -> None:
    env = MultiUR5Env(EnvConfig(target_distribution="contested", crossing_rate=rate))
    share = _crossing_share(env)
    sigma = np.sqrt(max(rate * (1 - rate), 1e-9) / EPISODES)
    assert abs(share - rate) <= 3 * sigma + 1e-9


def test_spread_rarely_crosses_and_contested_is_harder() -> None:
    spread = MultiUR5Env(EnvConfig(target_distribution="spread"))
    assert _crossing_share(spread) < 0.1
    grades = {"spread": [], "contested": []}
    for dist in grades:
        env = MultiUR5Env(EnvConfig(target_distribution=dist))  # type: ignore[arg-type]
        for seed in range(40):
            env.reset(seed=seed)
            grades[dist].append(env.difficulty())
    assert grades["contested"].count("hard") > grades["spread"].count("hard")


def test_contested_targets_are_shared_separated_and_reachable() -> None:
    cfg = EnvConfig(target_distribution="contested")
    env = MultiUR5Env(cfg)
    for seed in range(30):
        env.reset(seed=seed)
        t = env.targets
        own = np.linalg.norm(t - env.shoulder, axis=1)
        assert np.all((own >= cfg.target_min_radius - 1e-9) & (own <= cfg.target_max_radius + 1e-9))
        assert np.all(t[:, 2] >= cfg.target_min_height - 1e-9)
        gaps = np.linalg.norm(t[:, None] - t[None, :], axis=2) + np.eye(4) * 9
        assert gaps.min() >= cfg.contested_min_separation - 1e-9
        for i in range(4):
            others = np.delete(env.shoulder, i, axis=0)
            assert np.linalg.norm(others - t[i], axis=1).min() <= cfg.target_max_radius + 1e-9


def test_segment_distance_cases() -> None:
    starts = np.array([[0.0, 0.0, 0.0], [0.5, -0.5, 0.1], [5.0, 5.0, 5.0]])
    ends = np.array([[1.0, 0.0, 0.0], [0.5, 0.5, 0.1], [6.0, 5.0, 5.0]])
    d = segment_distances(starts, ends)
    assert d[0, 1] == pytest.approx(0.1)  # an X, 10 cm apart vertically
    assert d[0, 2] == pytest.approx(np.linalg.norm([4.0, 5.0, 5.0]))  # end point to start point
    assert np.isinf(d[0, 0])
    assert crossing_pairs(starts, ends, 0.11) == 1
    assert difficulty(starts[:2], ends[:2], 0.11) == "hard"
    assert difficulty(starts[:2], ends[:2], 0.06) == "medium"
    assert difficulty(starts[:2], ends[:2], 0.04) == "easy"
