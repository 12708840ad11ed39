"""Step 4 packaging: a trained policy's artifact, metrics and provenance as graph properties.

The worker stores the files (zip, metadata JSON, learning-curve PNG) in the artifact
store and writes the Policy node with what :func:`policy_properties` returns, plus the
Configuration it was trained with (:func:`configuration_properties`), in one
transaction (``cypher/policies/write_back.cypher``).
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from datetime import UTC, datetime
from typing import Any

from services.decomposition.marl_spec import SIM_ACTION_MODES
from services.sim.config import EnvConfig

ALGORITHM = "SAC (stable-baselines3), parameters shared by all agents"
MAX_CURVE_POINTS = 200


@dataclass(frozen=True)
class PolicyEvaluation:
    """The deterministic evaluation behind reuse (``EvalConfig`` episodes and seed, on the
    configuration the policy answers, deployed as it is deployed)."""

    target_distribution: str
    n_arms: int
    episodes: int
    seed: int
    success_rate: float
    """Episodes in which every arm reached its target within tolerance and held it."""
    collision_rate: float

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    def meets(self, *, min_success: float, max_collision: float) -> bool:
        """Good enough to be reused, and so to be linked SOLVED_BY."""
        return self.success_rate >= min_success and self.collision_rate <= max_collision


@dataclass(frozen=True)
class PolicyMetrics:
    evaluation: PolicyEvaluation
    train_success_rate: float
    trained_steps: int
    wall_time_s: float
    seed: int


def policy_id_for_job(job_id: str) -> str:
    """One job produces at most one policy, so a redelivered write-back merges into it."""
    return "policy:" + job_id.removeprefix("job:")


def configuration_id_for(config_hash: str) -> str:
    return f"configuration:{config_hash[:24]}"


def thin_curve(points: list[dict[str, float]], limit: int = MAX_CURVE_POINTS) -> list[dict[str, float]]:
    if len(points) <= limit:
        return points
    step = len(points) / limit
    kept = [points[int(i * step)] for i in range(limit - 1)]
    return [*kept, points[-1]]


def policy_properties(
    *,
    name: str,
    env: EnvConfig,
    config_hash: str,
    sha256: str,
    metrics: PolicyMetrics,
    versions: dict[str, str],
    curve: list[dict[str, float]],
    curve_sha256: str | None,
    job_id: str | None,
    task_id: str | None,
    source: str,
) -> dict[str, Any]:
    ev = metrics.evaluation
    props: dict[str, Any] = {
        "name": name,
        "description": (
            f"Shared SAC policy for {env.n_arms} UR5 arms ({env.action_mode} actions, "
            f"{100 * env.tolerance:.0f} cm tolerance): {100 * ev.success_rate:.0f}% success, "
            f"{100 * ev.collision_rate:.0f}% collisions over {ev.episodes} evaluation episodes "
            f"({ev.target_distribution} targets)."
        ),
        "algorithm": ALGORITHM,
        "artifact_uri": f"sha256:{sha256}",
        "sha256": sha256,
        "success_rate": ev.success_rate,
        "collision_rate": ev.collision_rate,
        "eval_episodes": ev.episodes,
        "eval_seed": ev.seed,
        "eval_target_distribution": ev.target_distribution,
        "eval_n_arms": ev.n_arms,
        "train_success_rate": metrics.train_success_rate,
        "trained_steps": metrics.trained_steps,
        "wall_time_s": metrics.wall_time_s,
        "seed": metrics.seed,
        "n_agents": env.n_arms,
        "action_mode": env.action_mode,
        "config_hash": config_hash,
        "versions_json": json.dumps(versions, sort_keys=True),
        "curve_json": json.dumps(thin_curve(curve)),
        "created_at": datetime.now(UTC).isoformat(),
        "source": source,
    }
    if curve_sha256 is not None:
        props["curve_sha256"] = curve_sha256
    if job_id is not None:
        props["job_id"] = job_id
    if task_id:
        props["task_id"] = task_id
    return props


def configuration_properties(
    env: EnvConfig, config_hash: str, *, source: str, spec_json: str | None = None
) -> dict[str, Any]:
    """A Configuration node for a trained spec (section 3.3 knowledge complement).

    Properties use the graph's vocabulary, the one Find_configuration reads: reward
    weights relative to the trainer's measured defaults, the collision penalty per step,
    the named layout. ``spec_json`` is the ``marl_spec`` the policy was trained for (what
    the reuse lookup compares); without one, the environment configuration."""
    base = EnvConfig()
    props: dict[str, Any] = {
        "name": f"{env.n_arms} UR5 reaching, {env.action_mode} actions, {100 * env.tolerance:.0f} cm tolerance",
        "description": "MARL configuration a policy was trained with (section 3.3 knowledge complement).",
        "n_agents": env.n_arms,
        "action_mode": SIM_ACTION_MODES[env.action_mode],
        "observation_radius_m": env.obs_radius,
        "tolerance_m": env.tolerance,
        "horizon": env.horizon,
        "reward_individual_weight": env.w_progress / base.w_progress,
        "reward_group_weight": env.w_group / base.w_group,
        "collision_penalty": env.w_collision,
        "spec_json": spec_json if spec_json is not None else json.dumps(env.to_dict(), sort_keys=True),
        "config_hash": config_hash,
        "source": source,
    }
    if env.layout is None and env.n_arms == 4:
        props["layout"] = "square_1m"  # LayoutSpec.compact(4): bases on a 1 m square
    return props
