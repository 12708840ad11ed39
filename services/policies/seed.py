"""Registers the committed policies with the configuration each was trained with and its evaluation.

Each policy directory under ``bench/results/policies`` holds the SB3 zip and its
``policy.json``: the environment it was trained in (``EnvConfig.from_dict`` gives a
field the record predates the value it was trained with, ``RECORDED_BEFORE``) and, for
the newer ones, the evaluation it was committed with (``bench/commit_policy.py``). An
older record takes its evaluation from the final evaluation of the benchmark run that
trained it. The zip's sha256 is checked against its metadata before it enters the
artifact store; a policy below the reuse thresholds is stored but not linked SOLVED_BY.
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
from services.graph.sync_client import SyncGraph
from services.policies.media import committed_media
from services.policies.packaging import (
    PolicyEvaluation,
    PolicyMetrics,
    configuration_id_for,
    configuration_properties,
    policy_properties,
)
from services.policies.store import ArtifactStore, sha256_bytes
from services.sim.config import EnvConfig

POLICIES_DIR = REPO_ROOT / "bench/results/policies"


@dataclass(frozen=True)
class CommittedPolicy:
    policy_id: str
    artifact_dir: Path
    training_json: Path
    """The benchmark result of the run that trained it (its learning curve; the final
    evaluation of a ``policy.json`` that records none)."""
    curve_png: Path
    task_id: str
    resource_ids: tuple[str, ...]
    label: str
    """What it was trained for, in words (the Case's name)."""


COMMITTED = (
    CommittedPolicy(
        policy_id="policy:ur5x4",
        artifact_dir=POLICIES_DIR / "ur5x4",
        training_json=REPO_ROOT / "bench/results/marl_archive/learning_4arms_task_13min.json",
        curve_png=REPO_ROOT / "bench/results/marl_archive/learning_curve_4arms_task.png",
        task_id="task:multi_robot_reaching",
        resource_ids=("resource:ur5",),
        label="4 UR5 reaching spread targets, compact 1 m square (trained shared SAC policy)",
    ),
    CommittedPolicy(
        policy_id="policy:ur5x4_contested",
        artifact_dir=POLICIES_DIR / "ur5x4_contested",
        training_json=REPO_ROOT / "bench/results/learning_contested_s0.json",
        curve_png=REPO_ROOT / "bench/results/learning_curve_contested_s0.png",
        task_id="task:multi_robot_reaching",
        resource_ids=("resource:ur5",),
        label="4 UR5 reaching contested targets under the safety layer, compact 1 m square (trained shared SAC policy)",
    ),
)


class SeedPolicyError(RuntimeError):
    pass


def recorded_evaluation(meta: dict[str, Any], training: dict[str, Any], env: EnvConfig) -> PolicyEvaluation:
    """The evaluation a committed policy carries: its ``policy.json``'s own, else the
    final evaluation of the run that trained it (on the environment it was trained in)."""
    ev = meta.get("evaluation") or training["final_eval"]
    return PolicyEvaluation(
        target_distribution=str(ev.get("target_distribution") or env.target_distribution),
        n_arms=int(ev.get("n_arms") or env.n_arms),
        episodes=int(ev["episodes"]),
        seed=int(ev["seed"]),
        success_rate=float(ev["success_rate"]),
        collision_rate=float(ev["collision_rate"]),
    )


def _metrics(meta: dict[str, Any], training: dict[str, Any], env: EnvConfig) -> PolicyMetrics:
    trained = int(meta["metrics"]["timesteps"])
    if int(training["train"]["timesteps"]) != trained or int(training["seed"]) != int(meta["seed"]):
        raise SeedPolicyError("the training JSON is not the run that produced this artifact")
    recorded = meta["metrics"]
    return PolicyMetrics(
        evaluation=recorded_evaluation(meta, training, env),
        train_success_rate=float(recorded.get("train_success_rate", recorded.get("success_rate", 0.0))),
        trained_steps=trained,
        wall_time_s=float(recorded["wall_time_s"]),
        seed=int(meta["seed"]),
    )


def marl_spec_of(env: EnvConfig, resource_id: str, *, seed: int) -> MarlSpec:
    """The marl_spec (the graph-side description) of the environment a policy was trained in.

    Only for the compact polygon layout the committed policies used; reward weights are
    expressed relative to the trainer's defaults, as :func:`build_env_config` reads them.
    It is what the reuse answer compares configurations by; the hash is the recorded
    environment's own (:meth:`EnvConfig.config_hash`), the configuration it really ran.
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
            distribution=env.target_distribution,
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
    training = json.loads(committed.training_json.read_text())
    env = EnvConfig.from_dict(meta["env_config"])
    if env.layout is not None:
        raise SeedPolicyError("only the compact layout is described as a marl_spec here")
    metrics = _metrics(meta, training, env)
    ev = metrics.evaluation
    solves = ev.meets(
        min_success=settings.decomposition_reuse_min_success, max_collision=settings.decomposition_reuse_max_collision
    )
    spec = marl_spec_of(env, committed.resource_ids[0], seed=int(meta["seed"]))
    digest = env.config_hash()
    source = f"committed artifact {committed.artifact_dir.relative_to(REPO_ROOT)}"
    rows = graph.write_named(
        "policies/register_policy",
        policy_id=committed.policy_id,
        policy=policy_properties(
            name=f"Shared SAC policy, {env.n_arms} UR5, {env.target_distribution} targets (committed)",
            env=env,
            config_hash=digest,
            sha256=sha256,
            metrics=metrics,
            versions=meta.get("versions") or {},
            curve=list(training["train"].get("eval_curve") or []),
            curve_sha256=curve_sha,
            job_id=None,
            task_id=committed.task_id,
            source=source,
        )
        | committed_media(store, committed.artifact_dir),
        solves=solves,
        configuration_id=configuration_id_for(digest),
        configuration=configuration_properties(env, digest, source=source, spec_json=spec.model_dump_json()),
        task_id=committed.task_id,
        resource_ids=list(committed.resource_ids),
    )
    if solves:  # a Case records a configuration that solves its task
        graph.write_named(
            "policies/register_case",
            configuration_id=configuration_id_for(digest),
            case_id=committed.policy_id.replace("policy:", "case:policy_"),
            case={
                "name": committed.label,
                "description": (
                    f"Trained policy {committed.policy_id}: {100 * ev.success_rate:.0f}% success, "
                    f"{100 * ev.collision_rate:.0f}% collisions over {ev.episodes} evaluation episodes "
                    f"({ev.target_distribution} targets)."
                ),
                "success_rate": ev.success_rate,
                "collision_rate": ev.collision_rate,
                "target_distribution": ev.target_distribution,
                "recorded_at": str(meta.get("created_at", ""))[:10],
                "source": source,
            },
            task_id=committed.task_id,
        )
    return {**rows[0], "solves": solves}


def register_committed(settings: Settings) -> list[dict[str, Any]]:
    graph = SyncGraph(settings)
    try:
        return [register(c, settings=settings, graph=graph) for c in COMMITTED]
    finally:
        graph.close()
