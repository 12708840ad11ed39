"""The safety layer: two arms sent into each other stop short of contact, for any controller."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from services.marl.baselines import CylindricalPController
from services.marl.config import SafetyConfig
from services.marl.evaluate import run_episodes
from services.marl.motion.clearance import ClearanceChecker
from services.marl.safety import SafetyLayer, deployed_safety, install_safety_layer
from services.sim.config import EnvConfig
from services.sim.env import _READY_FLANGE_ANGLE, MultiUR5Env, action_size
from services.sim.scene import LayoutSpec


def _head_on() -> MultiUR5Env:
    layout = LayoutSpec(base_positions=((-0.45, 0.0, 0.0), (0.45, 0.0, 0.0)), base_yaws=(0.0, math.pi))
    return MultiUR5Env(EnvConfig(n_arms=2, layout=layout, action_mode="cylindrical", horizon=60))


def _towards_each_other(env: MultiUR5Env) -> CylindricalPController:
    """Both arms at the ready pose with one target between them, and a controller that
    knows nothing of the other arm."""
    env.reset(seed=0)
    for i in range(2):
        env.data.qpos[env.qadr[i][0]] = -_READY_FLANGE_ANGLE
    mujoco.mj_forward(env.model, env.data)
    env.targets[:] = np.array([0.0, 0.0, 0.35])
    env.model.site_pos[env.target_ids] = env.targets
    return CylindricalPController(env)


def _drive_together(env: MultiUR5Env) -> list[dict[str, dict[str, float]]]:
    """Both arms sent to one point between them by a controller that knows nothing of the other."""
    ctrl = _towards_each_other(env)
    infos = []
    while env.agents:
        _, _, _, _, info = env.step(ctrl(env.observe()))
        infos.append(info)
    return infos


def test_without_the_layer_the_arms_collide() -> None:
    infos = _drive_together(_head_on())
    assert infos[-1]["ur5_0"]["team_collision"]


@pytest.mark.parametrize("prediction", ["rollout", "kinematic"])
def test_the_layer_stops_the_yielding_arm_before_contact_and_keeps_the_clearance(prediction: str) -> None:
    env = _head_on()
    layer = install_safety_layer(env, SafetyConfig(clearance=0.02, prediction=prediction))  # type: ignore[arg-type]
    assert isinstance(layer, SafetyLayer) and env.action_filter is layer
    checker = ClearanceChecker(env, 0.02)
    gaps = []
    infos = []
    ctrl = _towards_each_other(env)
    while env.agents:
        _, _, _, _, info = env.step(ctrl(env.observe()))
        infos.append(info)
        gaps.append(checker.pairs(env.data.qpos).get((0, 1), 0.02))
    assert not any(i["ur5_0"]["team_collision"] for i in infos)
    assert len(infos) == 60  # held apart until the horizon
    assert min(gaps) > 0.0
    stats = layer.stats.summary()
    assert stats["interventions"] > 0 and stats["stopped_arm_steps"] > 0


def test_the_layer_leaves_free_motion_alone() -> None:
    """Spread targets on a 2-arm cell: the same actions and the same episode with or without it."""
    cfg = EnvConfig(n_arms=2, target_distribution="spread", action_mode="cylindrical")
    plain, guarded = MultiUR5Env(cfg), MultiUR5Env(cfg)
    layer = install_safety_layer(guarded, SafetyConfig())
    a = run_episodes(plain, CylindricalPController(plain), episodes=3, seed=10_000)
    b = run_episodes(guarded, CylindricalPController(guarded), episodes=3, seed=10_000)
    assert layer is not None and layer.stats.interventions == 0
    assert (a.success_rate, a.mean_episode_steps, a.mean_final_distance) == (
        b.success_rate,
        b.mean_episode_steps,
        b.mean_final_distance,
    )


def test_index_priority_stops_the_higher_index_arm() -> None:
    env = _head_on()
    layer = install_safety_layer(env, SafetyConfig(priority="index"))
    assert layer is not None
    assert layer._yielding(0, 1) == (1, 0)


def test_the_layer_is_removed_and_read_from_an_artifact() -> None:
    env = _head_on()
    install_safety_layer(env, SafetyConfig().to_dict())
    assert env.action_filter is not None
    install_safety_layer(env, None)
    assert env.action_filter is None
    assert deployed_safety({"deployment": {"safety_layer": None}}) is None
    assert deployed_safety({}) is None  # artifacts from before the layer existed
    recorded = SafetyConfig(clearance=0.03).to_dict()
    assert SafetyConfig.from_dict(deployed_safety({"deployment": {"safety_layer": recorded}}) or {}).clearance == 0.03


def test_the_kinematic_prediction_follows_the_rollout_as_the_arms_close() -> None:
    """On the head-on approach, the closest distance predicted from the commanded joint
    velocities' forward kinematics is within 2 mm of the simulator's roll-out while the
    arms are apart, and never farther (so never less safe): from rest
    it ignores the servos' lag, and in contact it ignores the contact forces."""
    env = _head_on()
    ctrl = _towards_each_other(env)
    rollout = SafetyLayer(env, SafetyConfig(clearance=0.15))  # pairs within 15 cm report their distance
    kinematic = SafetyLayer(env, SafetyConfig(clearance=0.15, prediction="kinematic"))
    rolled, kin = [], []
    while env.agents:
        act = np.stack([ctrl(env.observe())[a] for a in env.possible_agents])
        rolled.append(rollout._predictor()(act).get((0, 1), np.inf))
        kin.append(kinematic._predictor()(act).get((0, 1), np.inf))
        _, _, term, _, _ = env.step({a: act[i] for i, a in enumerate(env.possible_agents)})
        if any(term.values()):
            break
    r, k = np.array(rolled), np.array(kin)
    separated = np.isfinite(r) & (r > 0.0)
    separated[0] = False  # from rest: the servos' lag
    assert separated.sum() >= 3
    assert np.abs(r - k)[separated].max() < 0.002, (r, k)
    assert np.all(k[np.isfinite(r)] <= r[np.isfinite(r)] + 0.002), (r, k)
    assert kinematic.stats.predictions == rollout.stats.predictions


def test_the_screen_reports_the_clearance_checkers_distances() -> None:
    """The layer takes the pairs inside the clearance from the wider screen's contacts
    instead of a second check: the margin decides which pairs are reported, not their
    distance. Checked on every step of the head-on approach."""
    env = _head_on()
    ctrl = _towards_each_other(env)
    clearance, screen = ClearanceChecker(env, 0.05), ClearanceChecker(env, 0.3)
    close_steps = 0
    while env.agents:
        exact = clearance.pairs(env.data.qpos)
        screened = {p: d for p, d in screen.pairs(env.data.qpos).items() if d < 0.05}
        assert screened.keys() == exact.keys()
        assert all(abs(screened[p] - exact[p]) < 1e-9 for p in exact)
        close_steps += bool(exact)
        env.step(ctrl(env.observe()))
    assert close_steps >= 3


def test_one_velocity_map_serves_every_command_of_a_configuration() -> None:
    """``joint_velocity_map`` taken once gives, for each command the layer tries, the joint
    velocities a step would command (in every action mode)."""
    rng = np.random.default_rng(0)
    for mode in ("cylindrical", "task", "joint"):
        env = MultiUR5Env(EnvConfig(n_arms=2, action_mode=mode))
        env.reset(seed=1)
        velocities = env.joint_velocity_map()
        for _ in range(3):
            act = rng.uniform(-1, 1, size=(2, action_size(mode)))
            np.testing.assert_array_equal(velocities(act), env.joint_velocities(act))
