"""One attempt at a job, on a worker: claim, train, evaluate, write back (Algorithm 2, Step 4).

Every step is guarded by the claim token written when the attempt took the job, so a
duplicate delivery does nothing and an attempt that lost the job (its heartbeat went
stale and the reconciler handed the job to another worker) cannot write a result.
"""

from __future__ import annotations

import json
import logging
import os
import re
import socket
import threading
import time
import uuid
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from services.core.settings import Settings
from services.graph.sync_client import SyncGraph
from services.jobs.bounds import stored_job_problems, wall_clock_limit
from services.jobs.models import JOB_ID_PATTERN
from services.jobs.outcome import AttemptOutcome
from services.jobs.resume import ATTEMPT_PREFIX, discard_checkpoints, resume_point
from services.jobs.spec import Budget, TrainingSpec
from services.policies.packaging import (
    PolicyEvaluation,
    PolicyMetrics,
    configuration_id_for,
    configuration_properties,
    policy_id_for_job,
    policy_properties,
)
from services.policies.store import ArtifactStore
from services.sim.config import EnvConfig

log = logging.getLogger(__name__)
MAX_ERROR_CHARS = 2_000


@dataclass
class AttemptState:
    """Shared between the training callback and the heartbeat thread."""

    started: float = field(default_factory=time.monotonic)
    wall_clock_s: float | None = None
    stop_reason: str | None = None
    """``cancelled`` (DELETE), ``lost_claim`` (re-queued elsewhere) or ``budget`` (wall clock)."""
    progress: dict[str, Any] = field(default_factory=dict)
    curve: list[dict[str, float]] = field(default_factory=list)
    curve_every: int = 1
    _last_curve: int = -1

    def report(self, progress: dict[str, Any]) -> bool:
        """The ProgressCallback hook: remember progress, say whether to go on."""
        self.progress = progress
        steps = int(progress["timesteps"])
        if self._last_curve < 0 or steps - self._last_curve >= self.curve_every:
            self._last_curve = steps
            self.curve.append(_curve_point(progress))
        if self.wall_clock_s is not None and time.monotonic() - self.started >= self.wall_clock_s:
            self.stop_reason = self.stop_reason or "budget"
        return self.stop_reason is None


def _curve_point(progress: dict[str, Any]) -> dict[str, float]:
    def num(key: str) -> float:
        value = progress.get(key)
        return float("nan") if value is None else float(value)

    return {
        "timesteps": num("timesteps"),
        "wall_s": num("elapsed_s"),
        "success_rate": num("success_rate"),
        "collision_rate": num("collision_rate"),
        "tolerance": num("tolerance"),
        "eval_success_rate": num("eval_success_rate"),
    }


def _json_safe(value: Any) -> Any:
    if isinstance(value, float) and (value != value or value in (float("inf"), float("-inf"))):
        return None
    return value


def progress_properties(progress: dict[str, Any]) -> dict[str, Any]:
    """Job properties from a ProgressCallback report (timesteps, success, ETA, curve point)."""
    if not progress:
        return {}
    eta = _json_safe(progress.get("eta_s"))
    return {
        "timesteps": int(progress["timesteps"]),
        "total_timesteps": int(progress["total_timesteps"]),
        "progress": float(progress["fraction"]),
        "success_rate": float(progress["success_rate"]),
        "collision_rate": float(progress["collision_rate"]),
        "eta_s": None if eta is None else float(eta),
        "curve_point_json": json.dumps({k: _json_safe(v) for k, v in _curve_point(progress).items()}),
    }


class Heartbeat(threading.Thread):
    """Writes progress + heartbeat every ``interval``; reads cancel requests and claim loss."""

    def __init__(self, graph: SyncGraph, job_id: str, claim: str, state: AttemptState, interval: float) -> None:
        super().__init__(name=f"heartbeat-{job_id}", daemon=True)
        self.graph, self.job_id, self.claim, self.state, self.interval = graph, job_id, claim, state, interval
        self._done = threading.Event()

    def beat(self) -> None:
        rows = self.graph.write_named(
            "jobs/heartbeat",
            id=self.job_id,
            claim=self.claim,
            now=time.time(),
            progress=progress_properties(self.state.progress),
        )
        if not rows:
            self.state.stop_reason = "lost_claim"
        elif rows[0]["cancel"]:
            self.state.stop_reason = self.state.stop_reason or "cancelled"

    def run(self) -> None:
        while not self._done.wait(self.interval):
            try:
                self.beat()
            except Exception:  # a Neo4j blip must not kill training; the next beat retries
                log.warning("heartbeat for %s failed", self.job_id, exc_info=True)

    def stop(self) -> None:
        self._done.set()
        self.join(timeout=self.interval + 5)


def worker_name() -> str:
    return f"{socket.gethostname()}:{os.getpid()}"


def _dead_claim(job: dict[str, Any]) -> str | None:
    """The claim of a running attempt on this host whose process is gone (a killed child)."""
    host, _, pid = str(job.get("worker") or "").rpartition(":")
    if job.get("status") != "running" or host != socket.gethostname() or not pid.isdigit():
        return None
    try:
        os.kill(int(pid), 0)
    except ProcessLookupError:
        return str(job.get("claim") or "") or None
    except PermissionError:
        return None
    return None


OnPolicy = Callable[[AttemptOutcome], None]
_JOB_ID = re.compile(JOB_ID_PATTERN)


class InvalidJobId(ValueError):
    """A job id outside ``JOB_ID_PATTERN``: it never becomes part of a path."""


def job_run_dir(settings: Settings, job_id: str) -> Path:
    """``<runs_dir>/job_<hex>``: built only from an id that matches ``JOB_ID_PATTERN`` (no
    ``/``, no ``..``), and checked to stay inside the runs directory."""
    if not _JOB_ID.fullmatch(job_id):
        raise InvalidJobId(f"job id {job_id[:120]!r} does not match {JOB_ID_PATTERN}")
    root = settings.job_runs_dir.resolve()
    path = (root / job_id.replace(":", "_")).resolve()
    if path.parent != root:
        raise InvalidJobId(f"job id {job_id[:120]!r} leaves the runs directory")
    return path


def refusal(job_id: str, job: dict[str, Any], settings: Settings) -> str:
    """Why this job may not start ('' if it may): an invalid id, an invalid record, a cap."""
    if not _JOB_ID.fullmatch(job_id):
        return f"refused: the job id does not match {JOB_ID_PATTERN}"
    problems = stored_job_problems(job, settings)
    return f"refused before training: {'; '.join(problems)}"[:MAX_ERROR_CHARS] if problems else ""


def exhausted_error(settings: Settings) -> str:
    return (
        f"gave up: the job was started {settings.job_max_attempts} time(s) (IKG_JOB_MAX_ATTEMPTS) "
        "and no attempt finished; each ended with its worker lost (killed, out of memory, host down)"
    )


def run_job(job_id: str, *, settings: Settings, graph: SyncGraph, on_policy: OnPolicy | None = None) -> AttemptOutcome:
    """Run one delivery of a job; return what it ended with (``to_dict()`` is the Celery result).

    ``on_policy`` gets the write-back outcome (job, policy, configuration and linked node
    ids) once the Policy is in the graph; the worker uses it to queue the complement."""
    rows = graph.read_named("jobs/get_job", id=job_id)
    if not rows:
        return AttemptOutcome(job_id, "missing")
    claim = uuid.uuid4().hex
    now = time.time()
    refused = refusal(job_id, rows[0]["job"], settings)
    attempt_dir = Path() if refused else job_run_dir(settings, job_id) / f"{ATTEMPT_PREFIX}{claim[:8]}"
    claimed = graph.write_named(
        "jobs/claim_job",
        id=job_id,
        claim=claim,
        worker=worker_name(),
        now=now,
        stale_before=now - settings.job_stale_after_s,
        takeover_claim=_dead_claim(rows[0]["job"]) or "",
        checkpoint_path=str(attempt_dir),
        max_attempts=settings.job_max_attempts,
        exhausted_error=exhausted_error(settings),
        refusal=refused,
    )
    if not claimed:
        return AttemptOutcome(job_id, "duplicate", state=rows[0]["job"].get("status"))
    job = claimed[0]["job"]
    if claimed[0]["outcome"] != "running":  # cancelled, refused or out of attempts: no work
        return AttemptOutcome(job_id, claimed[0]["outcome"], error=job.get("error"))
    if job.get("kind") == "noop":
        graph.write_named("jobs/finish_job", id=job_id, claim=claim, status="succeeded", now=time.time(), props={})
        return AttemptOutcome(job_id, "succeeded")
    # The heartbeat runs until the very end (training, evaluation and write-back), so a
    # slow evaluation on a busy host is not mistaken for a dead worker.
    state = AttemptState()
    heartbeat = Heartbeat(graph, job_id, claim, state, settings.job_heartbeat_s)
    heartbeat.start()
    try:
        outcome = _train(job, claim=claim, state=state, attempt_dir=attempt_dir, settings=settings, graph=graph)
        if outcome.succeeded and on_policy is not None:
            on_policy(outcome)
        return outcome
    except Exception as exc:
        log.exception("job %s failed", job_id)
        error = f"{type(exc).__name__}: {exc}"[:MAX_ERROR_CHARS]
        graph.write_named(
            "jobs/finish_job", id=job_id, claim=claim, status="failed", now=time.time(), props={"error": error}
        )
        return AttemptOutcome(job_id, "failed", error=error)
    finally:
        heartbeat.stop()


def _train(
    job: dict[str, Any], *, claim: str, state: AttemptState, attempt_dir: Path, settings: Settings, graph: SyncGraph
) -> AttemptOutcome:
    from services.marl.callbacks import ProgressCallback
    from services.marl.checkpoint import config_digest
    from services.marl.train import train

    job_id = str(job["id"])
    spec = TrainingSpec.model_validate_json(job["spec_json"])
    budget = Budget.model_validate_json(job.get("budget_json") or "{}")
    config = spec.train_config(
        out_dir=attempt_dir, seed=int(job.get("seed") or 0), budget=budget, torch_threads=settings.worker_torch_threads
    )
    state.wall_clock_s = wall_clock_limit(budget, settings)
    state.curve_every = max(1, config.total_timesteps // 100)
    t0 = time.perf_counter()
    callback = ProgressCallback(
        state.report, total_timesteps=config.total_timesteps, every=max(1, 5 * config.env.n_arms)
    )
    resume = resume_point(attempt_dir.parent, digest=config_digest(config.to_dict()))
    graph.write_named(
        "jobs/heartbeat",
        id=job_id,
        claim=claim,
        now=time.time(),
        progress={"resumed_from_timesteps": 0 if resume is None else resume.timesteps},
    )
    result = train(config, callback=callback, resume=resume)
    train_s = time.perf_counter() - t0
    if state.stop_reason == "lost_claim":
        return AttemptOutcome(job_id, "lost_claim")
    done = {**progress_properties(state.progress), "train_s": train_s, "timesteps": result.timesteps}
    if state.stop_reason == "cancelled":
        graph.write_named("jobs/finish_job", id=job_id, claim=claim, status="cancelled", now=time.time(), props=done)
        return AttemptOutcome(job_id, "cancelled", checkpoint=str(result.artifact_path))
    return _evaluate_and_write_back(
        job, spec=spec, claim=claim, result=result, state=state, done=done, settings=settings, graph=graph
    )


@dataclass(frozen=True)
class Evaluated:
    """The trained policy in the store and its final evaluation (``EvalConfig``)."""

    sha256: str
    model: Any
    evaluation: PolicyEvaluation
    episode_gif: Path | None
    seconds: float


def _store_and_evaluate(spec: TrainingSpec, artifact_path: Path, store: ArtifactStore) -> Evaluated:
    """Store the artifact, then evaluate the stored bytes under the layer they are deployed with."""
    from services.marl.artifact import resolve_artifact
    from services.marl.evaluate import LastEpisodeGif, PolicyController, run_episodes, use_eval_threads
    from services.marl.safety import deployed_safety, install_safety_layer
    from services.policies.loader import load_model
    from services.policies.media import EPISODE_FILE
    from services.sim.env import MultiUR5Env

    zip_path, json_path = resolve_artifact(artifact_path)
    sha256 = store.put_file(zip_path, "zip")
    store.put_file(json_path, "json")
    t0 = time.perf_counter()
    use_eval_threads()  # as deployed, whatever threads the training used
    env_cfg = spec.env_config()
    model = load_model(store, sha256)
    env = MultiUR5Env(env_cfg.with_(seed=None))
    install_safety_layer(env, deployed_safety(json.loads(json_path.read_text())))
    config = spec.eval_config()
    episode = LastEpisodeGif(config.episodes, artifact_path.parent / EPISODE_FILE)
    report = run_episodes(
        env,
        PolicyController(model, env.possible_agents),
        episodes=config.episodes,
        seed=config.seed,
        on_step=episode.on_step,
        on_episode_end=episode.on_episode_end,
    )
    evaluation = PolicyEvaluation(
        target_distribution=env_cfg.target_distribution,
        n_arms=env_cfg.n_arms,
        episodes=report.episodes,
        seed=config.seed,
        success_rate=report.success_rate,
        collision_rate=report.collision_rate,
    )
    return Evaluated(sha256, model, evaluation, episode.written, time.perf_counter() - t0)


def _evaluate_and_write_back(
    job: dict[str, Any],
    *,
    spec: TrainingSpec,
    claim: str,
    result: Any,
    state: AttemptState,
    done: dict[str, Any],
    settings: Settings,
    graph: SyncGraph,
) -> AttemptOutcome:
    """Evaluate, then write the Policy, its Configuration and links in one transaction that
    also finishes the job (Step 4); an attempt that lost its claim writes nothing."""
    job_id = str(job["id"])
    store = ArtifactStore.from_settings(settings)
    evaluated = _store_and_evaluate(spec, Path(result.artifact_path), store)
    t_wb = time.perf_counter()
    env_cfg = spec.env_config()
    config_hash = str(job.get("config_hash") or spec.config_hash())
    policy_id = policy_id_for_job(job_id)
    configuration_id = str(job.get("configuration_id") or configuration_id_for(config_hash))
    source = f"training job {job_id}"
    rows = graph.write_named(
        "policies/write_back",
        job_id=job_id,
        claim=claim,
        policy_id=policy_id,
        policy=_policy_record(job, env_cfg, config_hash, result, state, evaluated, store, source),
        solves=evaluated.evaluation.meets(
            min_success=settings.decomposition_reuse_min_success,
            max_collision=settings.decomposition_reuse_max_collision,
        ),
        configuration_id=configuration_id,
        configuration=configuration_properties(
            env_cfg, config_hash, source=source, spec_json=job.get("marl_spec_json")
        ),
        task_id=job.get("task_id") or "",
        resource_ids=list(job.get("resource_ids") or []),
        now=time.time(),
        # writeback_s covers storing the files and preparing the write; the one graph
        # transaction that follows is what makes the job succeeded.
        job={**done, "eval_s": evaluated.seconds, "writeback_s": time.perf_counter() - t_wb},
    )
    if not rows:
        return AttemptOutcome(job_id, "lost_claim")
    discard_checkpoints(job_run_dir(settings, job_id))
    linked = [n for n in (job.get("task_id"), *(job.get("resource_ids") or [])) if n]
    return AttemptOutcome(
        job_id,
        "succeeded",
        policy_id=policy_id,
        configuration_id=configuration_id,
        new_node_ids=(policy_id, configuration_id, job_id, *linked),
    )


def _policy_record(
    job: dict[str, Any],
    env_cfg: EnvConfig,
    config_hash: str,
    result: Any,
    state: AttemptState,
    evaluated: Evaluated,
    store: ArtifactStore,
    source: str,
) -> dict[str, Any]:
    """The Policy node's properties: metrics, provenance, curve and media (Step 4 packaging)."""
    from services.marl.artifact import versions
    from services.marl.plots import plot_learning_curves
    from services.policies.media import store_media

    job_id = str(job["id"])
    work_dir = Path(result.artifact_path).parent
    curve_png = plot_learning_curves(
        {f"{env_cfg.n_arms} arms (train, stochastic)": state.curve}, work_dir / "job_curve.png", title=job_id
    )
    metrics = PolicyMetrics(
        evaluation=evaluated.evaluation,
        train_success_rate=result.success_rate,
        trained_steps=result.timesteps,
        wall_time_s=result.wall_time_s,
        seed=int(job.get("seed") or 0),
    )
    media = store_media(store, model=evaluated.model, episode_gif=evaluated.episode_gif, work_dir=work_dir)
    return (
        policy_properties(
            name=f"Shared SAC policy, {env_cfg.n_arms} UR5 ({job_id})",
            env=env_cfg,
            config_hash=config_hash,
            sha256=evaluated.sha256,
            metrics=metrics,
            versions=versions(),
            curve=state.curve,
            curve_sha256=store.put_file(curve_png, "png"),
            job_id=job_id,
            task_id=job.get("task_id"),
            source=source,
        )
        | media
    )
