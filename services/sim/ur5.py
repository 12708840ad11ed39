"""UR5 (CB3) kinematics and MjSpec builder, written from Universal Robots' published data.

Sources (facts only, no model files copied):

* DH parameters and link masses: Universal Robots, "DH parameters for calculations of
  kinematics and dynamics", UR5 column (d1=0.089159, a2=-0.425, a3=-0.39225,
  d4=0.10915, d5=0.09465, d6=0.0823 m; alpha = [pi/2, 0, 0, pi/2, -pi/2, 0];
  masses 3.7, 8.393, 2.33, 1.219, 1.219, 0.1879 kg and their centres of mass).
* UR5 technical specification (also the paper's section 4 action space): 6 rotating
  joints, +-360 deg range, +-180 deg/s, 850 mm reach, 5 kg payload, 18.4 kg.
* Max joint torques (UR support FAQ, "max joint torques", CB3 UR5): 150 Nm for the
  base/shoulder/elbow size-3 joints, 28 Nm for the size-1 wrist joints.
* Shoulder offset 135.85 mm and elbow offset 119.7 mm (UR5 dimension drawing), used only
  to place the collision capsules beside the DH line where the real links are.

The body chain is built so that body ``i`` carries joint ``i`` on its local z axis and
sits at DH frame ``i-1``. Its child sits at ``Trans_z(d_i) Trans_x(a_i) Rot_x(alpha_i)``.
Hence the model's joint angles are the real robot's joint angles (UR's zero pose, the arm
stretched horizontally), and the flange site equals UR's DH forward kinematics exactly.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]

JOINT_NAMES: tuple[str, ...] = (
    "shoulder_pan",
    "shoulder_lift",
    "elbow",
    "wrist_1",
    "wrist_2",
    "wrist_3",
)
"""UR's joint names; arm i's joints are ``ur5_{i}/<name>``."""

DH_D: tuple[float, ...] = (0.089159, 0.0, 0.0, 0.10915, 0.09465, 0.0823)
DH_A: tuple[float, ...] = (0.0, -0.425, -0.39225, 0.0, 0.0, 0.0)
DH_ALPHA: tuple[float, ...] = (math.pi / 2, 0.0, 0.0, math.pi / 2, -math.pi / 2, 0.0)

LINK_MASSES: tuple[float, ...] = (3.7, 8.393, 2.33, 1.219, 1.219, 0.1879)
"""Published UR5 link masses (kg); with the ~4 kg base and cable this is UR's 18.4 kg."""
LINK_COMS: tuple[tuple[float, float, float], ...] = (
    (0.0, -0.02561, 0.00193),
    (0.2125, 0.0, 0.11336),
    (0.15, 0.0, 0.0265),
    (0.0, -0.0018, 0.01634),
    (0.0, 0.0018, 0.01634),
    (0.0, 0.0, -0.001159),
)
"""Published centres of mass, expressed in DH link frame i (after the link transform)."""

REACH = 0.85
"""Published reach (m)."""
PAYLOAD = 5.0
MAX_JOINT_SPEED = math.pi
"""180 deg/s, every joint (UR5 specification)."""
JOINT_RANGE = 2.0 * math.pi
"""+-360 deg, every joint."""
MAX_TORQUE: tuple[float, ...] = (150.0, 150.0, 150.0, 28.0, 28.0, 28.0)
SHOULDER_OFFSET = 0.13585
ELBOW_OFFSET = 0.1197

HOME_Q: tuple[float, ...] = (0.0, -math.pi / 2, math.pi / 2, -math.pi / 2, -math.pi / 2, 0.0)
"""Upper arm vertical, forearm horizontal, flange pointing down: UR's usual home."""

# Velocity-servo gains (N m s / rad). Time constant I/kv ~ 10-30 ms per joint, which the
# implicit-fast integrator keeps stable at a 10 ms physics step.
SERVO_KV: tuple[float, ...] = (120.0, 120.0, 60.0, 8.0, 8.0, 4.0)
ARMATURE: tuple[float, ...] = (0.2, 0.2, 0.1, 0.02, 0.02, 0.02)


def dh_transform(theta: float, d: float, a: float, alpha: float) -> FloatArray:
    """Standard DH link transform ``Rot_z(theta) Trans_z(d) Trans_x(a) Rot_x(alpha)``."""
    ct, st = math.cos(theta), math.sin(theta)
    ca, sa = math.cos(alpha), math.sin(alpha)
    return np.array(
        [
            [ct, -st * ca, st * sa, a * ct],
            [st, ct * ca, -ct * sa, a * st],
            [0.0, sa, ca, d],
            [0.0, 0.0, 0.0, 1.0],
        ]
    )


def dh_fk(q: FloatArray | list[float] | tuple[float, ...]) -> FloatArray:
    """UR's forward kinematics: base frame to tool flange, a 4x4 homogeneous matrix."""
    t = np.eye(4)
    for i in range(6):
        t = t @ dh_transform(float(q[i]), DH_D[i], DH_A[i], DH_ALPHA[i])
    return t


def _quat_x(angle: float) -> list[float]:
    return [math.cos(angle / 2), math.sin(angle / 2), 0.0, 0.0]


def _quat_z(angle: float) -> list[float]:
    return [math.cos(angle / 2), 0.0, 0.0, math.sin(angle / 2)]


@dataclass(frozen=True)
class ArmGeom:
    """Collision bitmasks of one arm: it collides with everything except itself."""

    contype: int
    conaffinity: int


def _capsule(
    body: mujoco.MjsBody,
    name: str,
    p0: tuple[float, float, float],
    p1: tuple[float, float, float],
    radius: float,
    masks: ArmGeom,
    rgba: tuple[float, float, float, float],
) -> None:
    body.add_geom(
        name=name,
        type=mujoco.mjtGeom.mjGEOM_CAPSULE,
        fromto=[*p0, *p1],
        size=[radius, 0.0, 0.0],
        contype=masks.contype,
        conaffinity=masks.conaffinity,
        rgba=list(rgba),
        mass=0.0,
        density=0.0,
    )


def add_ur5(
    spec: mujoco.MjSpec,
    index: int,
    base_pos: tuple[float, float, float],
    base_yaw: float,
    masks: ArmGeom,
) -> None:
    """Add arm ``ur5_{index}`` (bodies, joints, velocity servos, flange site) to ``spec``.

    The base pedestal is a static world geom, so it never "contacts" the table it stands
    on, yet other arms can still hit it.
    """
    prefix = f"ur5_{index}/"
    grey = (0.75, 0.77, 0.8, 1.0)
    blue = (0.2, 0.45, 0.8, 1.0)
    world = spec.worldbody
    base = world.add_body(name=prefix + "base", pos=list(base_pos), quat=_quat_z(base_yaw))
    base.add_geom(
        name=prefix + "base_geom",
        type=mujoco.mjtGeom.mjGEOM_CYLINDER,
        pos=[0.0, 0.0, 0.03],
        size=[0.075, 0.03, 0.0],
        contype=masks.contype,
        conaffinity=masks.conaffinity,
        rgba=list(grey),
        mass=0.0,
        density=0.0,
    )
    parent = base
    pos: tuple[float, float, float] = (0.0, 0.0, 0.0)
    quat = [1.0, 0.0, 0.0, 0.0]
    for i, jname in enumerate(JOINT_NAMES):
        body = parent.add_body(name=prefix + f"link_{i + 1}", pos=list(pos), quat=quat)
        body.gravcomp = 1.0  # UR's controller compensates gravity; servos only track speed
        # Published CoM is in DH frame i; bring it into this body's frame.
        fixed = dh_transform(0.0, DH_D[i], DH_A[i], DH_ALPHA[i])
        com = fixed @ np.array([*LINK_COMS[i], 1.0])
        body.explicitinertial = True
        body.mass = LINK_MASSES[i]
        body.ipos = com[:3].tolist()
        length = max(abs(DH_A[i]), abs(DH_D[i]), 0.05)
        radius = 0.05
        ixx = LINK_MASSES[i] * (3 * radius**2 + length**2) / 12.0
        body.inertia = [ixx, ixx, LINK_MASSES[i] * radius**2 / 2.0]
        body.add_joint(
            name=prefix + jname,
            type=mujoco.mjtJoint.mjJNT_HINGE,
            axis=[0.0, 0.0, 1.0],
            range=[-JOINT_RANGE, JOINT_RANGE],
            limited=mujoco.mjtLimited.mjLIMITED_TRUE,
            armature=ARMATURE[i],
            damping=0.0,
        )
        _add_link_geoms(body, i, prefix, masks, blue if i in (1, 2) else grey)
        act = spec.add_actuator(name=prefix + jname, target=prefix + jname, trntype=mujoco.mjtTrn.mjTRN_JOINT)
        act.set_to_velocity(kv=SERVO_KV[i])
        act.ctrlrange = [-MAX_JOINT_SPEED, MAX_JOINT_SPEED]
        act.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
        act.forcerange = [-MAX_TORQUE[i], MAX_TORQUE[i]]
        act.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
        pos = (DH_A[i], 0.0, DH_D[i])
        quat = _quat_x(DH_ALPHA[i])
        parent = body
    # Flange: DH frame 6 = last body's frame moved by Trans_z(d6) (a6 = alpha6 = 0).
    parent.add_site(name=prefix + "flange", pos=list(pos), size=[0.012, 0.0, 0.0], rgba=[0.9, 0.5, 0.1, 1.0])


def _add_link_geoms(
    body: mujoco.MjsBody,
    i: int,
    prefix: str,
    masks: ArmGeom,
    rgba: tuple[float, float, float, float],
) -> None:
    """Capsules beside the DH line where the real links are (cheap contacts)."""
    name = prefix + f"link_{i + 1}_geom"
    so, eo = SHOULDER_OFFSET, SHOULDER_OFFSET - ELBOW_OFFSET
    if i == 0:  # shoulder housing around the pan axis
        _capsule(body, name, (0.0, 0.0, 0.07), (0.0, 0.0, DH_D[0]), 0.065, masks, rgba)
    elif i == 1:  # upper arm, offset along the lift axis by the shoulder offset
        _capsule(body, name + "_j", (0.0, 0.0, 0.0), (0.0, 0.0, so), 0.06, masks, rgba)
        _capsule(body, name, (0.0, 0.0, so), (DH_A[1], 0.0, so), 0.055, masks, rgba)
    elif i == 2:  # forearm
        _capsule(body, name + "_j", (0.0, 0.0, eo), (0.0, 0.0, so), 0.05, masks, rgba)
        _capsule(body, name, (0.0, 0.0, eo), (DH_A[2], 0.0, eo), 0.045, masks, rgba)
    elif i == 3:  # wrist 1 housing up to the wrist-2 axis
        _capsule(body, name, (0.0, 0.0, eo), (0.0, 0.0, DH_D[3]), 0.042, masks, rgba)
    elif i == 4:  # wrist 2 housing up to the wrist-3 axis
        _capsule(body, name, (0.0, 0.0, -0.03), (0.0, 0.0, DH_D[4]), 0.04, masks, rgba)
    else:  # wrist 3 and tool flange
        body.add_geom(
            name=name,
            type=mujoco.mjtGeom.mjGEOM_CYLINDER,
            fromto=[0.0, 0.0, 0.0, 0.0, 0.0, DH_D[5]],
            size=[0.04, 0.0, 0.0],
            contype=masks.contype,
            conaffinity=masks.conaffinity,
            rgba=list(rgba),
            mass=0.0,
            density=0.0,
        )
