"""The UR5 model matches UR's DH forward kinematics and published limits."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from services.sim.env import READY_Q
from services.sim.scene import LayoutSpec, build_spec
from services.sim.ur5 import JOINT_NAMES, LINK_MASSES, MAX_JOINT_SPEED, dh_fk


@pytest.fixture(scope="module")
def scene() -> tuple[mujoco.MjModel, LayoutSpec]:
    layout = LayoutSpec.compact(3).shuffled(seed=7)
    return build_spec(layout).compile(), layout


def test_flange_equals_dh_forward_kinematics(scene: tuple[mujoco.MjModel, LayoutSpec]) -> None:
    model, layout = scene
    data = mujoco.MjData(model)
    rng = np.random.default_rng(0)
    for arm in range(layout.n_arms):
        yaw = layout.base_yaws[arm]
        rot = np.array([[math.cos(yaw), -math.sin(yaw), 0], [math.sin(yaw), math.cos(yaw), 0], [0, 0, 1]])
        base = np.array(layout.base_positions[arm])
        qadr = [model.jnt_qposadr[model.joint(f"ur5_{arm}/{j}").id] for j in JOINT_NAMES]
        for _ in range(100):
            q = rng.uniform(-2 * math.pi, 2 * math.pi, size=6)
            data.qpos[:] = 0.0
            data.qpos[qadr] = q
            mujoco.mj_kinematics(model, data)
            expected = base + rot @ dh_fk(q)[:3, 3]
            got = data.site(f"ur5_{arm}/flange").xpos
            assert np.linalg.norm(got - expected) < 1e-3


def test_dh_zero_pose_is_stretched_arm() -> None:
    # UR's zero pose: arm horizontal along -x, flange at a2+a3 = -0.817 m, y = -(d4+d6).
    p = dh_fk(np.zeros(6))[:3, 3]
    assert p == pytest.approx([-0.81725, -0.19145, 0.089159 - 0.09465], abs=1e-6)


def test_names_limits_and_masses(scene: tuple[mujoco.MjModel, LayoutSpec]) -> None:
    model, layout = scene
    for arm in range(layout.n_arms):
        for name in JOINT_NAMES:
            jid = model.joint(f"ur5_{arm}/{name}").id
            assert model.jnt_range[jid] == pytest.approx([-2 * math.pi, 2 * math.pi])
            act = model.actuator(f"ur5_{arm}/{name}")
            assert model.actuator_ctrlrange[act.id] == pytest.approx([-math.pi, math.pi])
        model.site(f"ur5_{arm}/flange")
        model.site(f"target_{arm}")
        links = [model.body(f"ur5_{arm}/link_{k}").id for k in range(1, 7)]
        assert model.body_mass[links] == pytest.approx(LINK_MASSES)


def test_servo_respects_180_deg_per_s(scene: tuple[mujoco.MjModel, LayoutSpec]) -> None:
    model, _ = scene
    data = mujoco.MjData(model)
    for arm in range(3):
        for k, name in enumerate(JOINT_NAMES):
            data.qpos[model.jnt_qposadr[model.joint(f"ur5_{arm}/{name}").id]] = READY_Q[k]
    pan = [model.actuator(f"ur5_{a}/shoulder_pan").id for a in range(3)]
    wrist = [model.actuator(f"ur5_{a}/wrist_3").id for a in range(3)]
    data.ctrl[pan + wrist] = 10.0  # beyond the range: clipped to 180 deg/s
    peak = 0.0
    for _ in range(100):
        mujoco.mj_step(model, data)
        assert data.ncon == 0
        peak = max(peak, float(np.max(np.abs(data.qvel))))
    assert peak <= MAX_JOINT_SPEED * 1.02
    assert peak >= MAX_JOINT_SPEED * 0.95
