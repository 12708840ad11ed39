"""The named observation layout is the one the environment writes."""

from __future__ import annotations

import numpy as np

from services.sim.config import EnvConfig
from services.sim.env import MultiUR5Env, obs_size
from services.sim.observation import OBS, OWN_OBS, POSITION_SCALE, layout_table


def test_layout_slices_match_the_observation() -> None:
    env = MultiUR5Env(EnvConfig(n_arms=2))
    obs, _ = env.reset(seed=1)
    x = obs["ur5_0"]
    assert x.shape == (obs_size(env.config),)
    assert np.allclose(x[OBS["sin_q"]] ** 2 + x[OBS["cos_q"]] ** 2, 1.0, atol=1e-5)
    assert np.allclose(x[OBS["delta"]], x[OBS["target"]] - x[OBS["flange"]], atol=1e-5)
    dist = env._distances()[0] / POSITION_SCALE
    assert x[OBS["distance"]][0] == np.float32(dist)
    assert x[OBS["time_left"]][0] == 1.0
    rows = layout_table(env.config.n_neighbour_points)
    assert rows[-1]["start"] == OWN_OBS and rows[-1]["stop"] == x.shape[0]
    assert [r["stop"] for r in rows[:-1]] == [r["start"] for r in rows[1:]]
