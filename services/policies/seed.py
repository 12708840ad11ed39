"""Registers the committed 4-arm policy, so a fresh graph answers the paper's example by reuse.

The policy (``bench/results/policies/ur5x4``) was trained by ``bench/bench_learning.py``;
its metrics are the final 100-episode evaluation that run wrote, and its learning curve
the PNG of the same run. The zip's sha256 is checked against its metadata before it
enters the artifact store.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from services.core.settings import REPO_ROOT, Settings
from services.decomposition.marl_spec import (
    ActionSpec,
    BudgetModel,
    LayoutModel,
    MarlSpec,
    ObservationSpec,
    RewardSpec,
    TargetModel,
)
from services.decomposition.marl_spec import config_hash as spec_hash
from services.graph.sync_client import SyncGraph
from services.policies.media import committed_media
from services.policies.packaging import (
    PolicyMetrics,
    configuration_id_for,
    configuration_properties,
    policy_properties,
)
from services.policies.store import ArtifactStore, sha256_bytes
from services.sim.config import EnvConfig


@dataclass(frozen=True)
class CommittedPolicy:
    policy_id: str
    artifact_dir: Path
    results_json: Path
    """The benchmark result of the run that trained it (final evaluation, eval curve)."""
    curve_png: Path
    task_id: str
    resource_ids: tuple[str, ...]


COMMITTED = (
    CommittedPolicy(
        policy_id="policy:ur5x4",
        artifact_dir=REPO_ROOT / "bench/results/policies/ur5x4",
        results_json=REPO_ROOT / "bench/results/marl_archive/learning_4arms_task_13min.json",
        curve_png=REPO_ROOT / "bench/results/marl_archive/learning_curve_4arms_task.png",
        task_id="task:multi_robot_reaching",
        resource_ids=("resource:ur5",),
    ),
)


class SeedPolicyError(RuntimeError):
    pass


def _metrics(meta: dict[str, Any], results: dict[str, Any]) -> tuple[PolicyMetrics, list[dict[str, float]]]:
    trained = int(meta["metrics"]["timesteps"])
    if int(results["train"]["timesteps"]) != trained or int(results["seed"]) != int(meta["seed"]):
        raise SeedPolicyError("the results JSON is not the run that produced this artifact")
    final = results["final_eval"]
    metrics = PolicyMetrics(
        success_rate=float(final["success_rate"]),
        collision_rate=float(final["collision_rate"]),
        eval_episodes=int(final["episodes"]),
        train_success_rate=float(meta["metrics"]["train_success_rate"]),
        trained_steps=trained,
        wall_time_s=float(meta["metrics"]["wall_time_s"]),
        seed=int(meta["seed"]),
    )
    return metrics, list(results["train"].get("eval_curve") or [])


def marl_spec_of(env: EnvConfig, resource_id: str, *, seed: int) -> MarlSpec:
    """The marl_spec (the graph-side description) of the environment a policy was trained in.

    Only for the compact polygon layout the committed policy used; reward weights are
    expressed relative to the trainer's defaults, as :func:`build_env_config` reads them.
    """
    base = EnvConfig()
    return MarlSpec(
        resource=resource_id,
        n_agents=env.n_arms,
        observation=ObservationSpec(radius_m=env.obs_radius),
        action=ActionSpec(dof=6, mode=env.action_mode, joint_range_deg=360.0, max_speed_deg_s=180.0),
        reward=RewardSpec(
            group=env.w_group / base.w_group, individual=env.w_progress / base.w_progress, penalty=env.w_collision
        ),
        layout=LayoutModel(kind="polygon", spacing_m=1.0, name="square_1m" if env.n_arms == 4 else None),
        targets=TargetModel(
            min_radius_m=env.target_min_radius,
            max_radius_m=env.target_max_radius,
            min_height_m=env.target_min_height,
            min_separation_m=env.target_min_separation,
        ),
        horizon=env.horizon,
        tolerance_m=env.tolerance,
        budget=BudgetModel(seed=seed),
        provenance={"*": "trained policy artifact"},
    )


def register(committed: CommittedPolicy, *, settings: Settings, graph: SyncGraph) -> dict[str, Any]:
    meta_bytes = (committed.artifact_dir / "policy.json").read_bytes()
    meta = json.loads(meta_bytes)
    data = (committed.artifact_dir / meta["zip"]).read_bytes()
    sha256 = sha256_bytes(data)
    if sha256 != meta["sha256"]:
        raise SeedPolicyError(f"{committed.artifact_dir}: zip does not match the sha256 in its metadata")
    store = ArtifactStore.from_settings(settings)
    store.put_bytes(data, "zip")
    store.put_bytes(meta_bytes, "json")
    curve_sha = store.put_file(committed.curve_png, "png") if committed.curve_png.is_file() else None
    metrics, curve = _metrics(meta, json.loads(committed.results_json.read_text()))
    env = EnvConfig.from_dict(meta["env_config"])
    if env.layout is not None:
        raise SeedPolicyError("only the compact layout is described as a marl_spec here")
    spec = marl_spec_of(env, committed.resource_ids[0], seed=int(meta["seed"]))
    digest = spec_hash(spec)
    source = f"committed artifact {committed.artifact_dir.relative_to(REPO_ROOT)}"
    rows = graph.write_named(
        "policies/register_policy",
        policy_id=committed.policy_id,
        policy=policy_properties(
            name=f"Shared SAC policy, {env.n_arms} UR5 (committed)",
            env=env,
            config_hash=digest,
            sha256=sha256,
            metrics=metrics,
            versions=meta.get("versions") or {},
            curve=curve,
            curve_sha256=curve_sha,
            job_id=None,
            source=source,
        )
        | committed_media(store, committed.artifact_dir),
        configuration_id=configuration_id_for(digest),
        configuration=configuration_properties(env, digest, source=source, spec_json=spec.model_dump_json()),
        task_id=committed.task_id,
        resource_ids=list(committed.resource_ids),
    )
    graph.write_named(
        "policies/register_case",
        configuration_id=configuration_id_for(digest),
        case_id=committed.policy_id.replace("policy:", "case:policy_"),
        case={
            "name": f"{env.n_arms} UR5 reaching, compact 1 m square (trained shared SAC policy)",
            "description": (
                f"Trained policy {committed.policy_id}: {100 * metrics.success_rate:.0f}% success, "
                f"{100 * metrics.collision_rate:.0f}% collisions over {metrics.eval_episodes} evaluation episodes."
            ),
            "success_rate": metrics.success_rate,
            "collision_rate": metrics.collision_rate,
            "recorded_at": str(meta.get("created_at", ""))[:10],
            "source": source,
        },
        task_id=committed.task_id,
    )
    return rows[0]


def register_committed(settings: Settings) -> list[dict[str, Any]]:
    graph = SyncGraph(settings)
    try:
        return [register(c, settings=settings, graph=graph) for c in COMMITTED]
    finally:
        graph.close()
