"""Time-parametrisation of a piecewise-linear joint path at the UR5's joint limits (ruckig).

Each segment between two waypoints is a ruckig trajectory from rest to rest with phase
synchronisation, which keeps it on the straight joint-space line the planner checked,
time-optimal under the speed (180 deg/s), acceleration and jerk limits.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import ruckig
from numpy.typing import NDArray

from services.sim.ur5 import MAX_JOINT_SPEED

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class JointTrajectory:
    """Positions and speeds sampled every ``dt`` from ``t = 0`` (rows), ``duration`` long."""

    dt: float
    duration: float
    positions: FloatArray
    velocities: FloatArray

    def at_step(self, k: int) -> tuple[FloatArray, FloatArray]:
        """Reference position and speed at ``t = k * dt`` (held at the end)."""
        i = min(max(k, 0), len(self.positions) - 1)
        return self.positions[i], self.velocities[i]


def parametrise(
    waypoints: FloatArray,
    *,
    dt: float,
    max_velocity: float = MAX_JOINT_SPEED,
    max_acceleration: float,
    max_jerk: float,
) -> JointTrajectory:
    """Rest-to-rest ruckig segments through ``waypoints`` (rows), sampled every ``dt``."""
    waypoints = np.asarray(waypoints, dtype=np.float64)
    dofs = waypoints.shape[1]
    segments: list[ruckig.Trajectory] = []
    for a, b in zip(waypoints[:-1], waypoints[1:], strict=True):
        if np.max(np.abs(b - a)) < 1e-9:
            continue
        inp = ruckig.InputParameter(dofs)
        inp.current_position, inp.target_position = a.tolist(), b.tolist()
        inp.current_velocity = inp.current_acceleration = [0.0] * dofs
        inp.target_velocity = inp.target_acceleration = [0.0] * dofs
        inp.max_velocity = [max_velocity] * dofs
        inp.max_acceleration = [max_acceleration] * dofs
        inp.max_jerk = [max_jerk] * dofs
        inp.synchronization = ruckig.Synchronization.Phase
        traj = ruckig.Trajectory(dofs)
        result = ruckig.Ruckig(dofs).calculate(inp, traj)
        if result not in (ruckig.Result.Working, ruckig.Result.Finished):
            raise ValueError(f"ruckig could not time the segment: {result}")
        segments.append(traj)
    starts = np.cumsum([0.0] + [s.duration for s in segments])
    duration = float(starts[-1])
    times = np.arange(0.0, duration + dt, dt)
    pos = np.empty((len(times), dofs))
    vel = np.zeros((len(times), dofs))
    for row, t in enumerate(times):
        if not segments or t >= duration:
            pos[row] = waypoints[-1]
            continue
        s = int(np.searchsorted(starts, t, side="right") - 1)
        p, v, _ = segments[s].at_time(float(t - starts[s]))
        pos[row], vel[row] = p, v
    return JointTrajectory(dt=dt, duration=duration, positions=pos, velocities=vel)
