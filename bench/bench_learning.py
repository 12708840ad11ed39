"""Learning benchmark: one training seed, then the final deterministic evaluation.

Trains shared-parameter SAC under a budget, then evaluates the deterministic policy on
``EvalConfig`` episodes (seeds never used in training) on both target distributions,
and with ``--flex`` on other arm counts and unseen layouts, graded by difficulty.

The budget is **process CPU time** (``--budget-cpu-s``): on an idle 2-core machine one
single-threaded run per core has CPU time = wall clock, while on a shared machine wall
clock measures the neighbours. Wall clock is recorded too. The options are generated
from ``TrainConfig`` / ``EnvConfig`` / ``EvalConfig``, like ``ikg marl train``.

    .venv/bin/python bench/bench_learning.py --seed 0 --demo-episodes 50 \\
        --budget-cpu-s 1740 --out var/runs/contested_s0 \\
        --json bench/results/learning_contested_s0.json

Every run records the machine (CPU model, cores, load): a CPU-time budget buys a
different number of transitions on another CPU, so the transitions are recorded too.
The final evaluation runs as the policy is deployed (with the safety layer it records, if
any) and again the other way (with the ``--safety-*`` layer, if it was trained without),
on the ``EvalConfig`` episodes and on its held-out range; the decision time per step of
the policy and of that layer is measured on the same machine.
"""

from __future__ import annotations

import inspect
import json
import signal
import time
from pathlib import Path
from typing import Any

import typer

from services.cli.dataclass_options import OptionGroup, with_options
from services.cli.marl import ENV_OPTIONS, SAFETY_OPTIONS, TRAIN_OPTIONS, train_config_from
from services.marl.callbacks import ProgressCallback
from services.marl.config import EvalConfig, TrainConfig
from services.marl.evaluate import decision_timing, evaluate, machine
from services.marl.train import train
from services.sim.config import EnvConfig
from services.sim.scene import LayoutSpec

FINAL_EVAL_OPTIONS = OptionGroup(EvalConfig, prefix="final_")
"""``--final-episodes`` / ``--final-seed`` of the final evaluation (``EvalConfig``)."""
FLEX_ARMS = (2, 3, 5, 8)
UNSEEN_LAYOUTS = (101, 102, 103)
"""Shuffle seeds of the 4-arm layouts never used in training (``LayoutSpec.shuffled``)."""


CURVE_CPU_S = (600.0, 1200.0, 1800.0, 3600.0)
"""CPU seconds at which the learning curve is read for the tables (10, 20, 30 and 60 min)."""


def at_cpu(rows: list[dict[str, float]], cpu_s: float) -> dict[str, float] | None:
    """The last periodic evaluation at or before ``cpu_s`` of training CPU time."""
    before = [r for r in rows if r.get("cpu_s", float("inf")) <= cpu_s]
    return before[-1] if before else None


def first_at(rows: list[dict[str, float]], key: str, level: float) -> dict[str, float] | None:
    for row in rows:
        if row.get(key, 0.0) >= level:
            return row
    return None


def _kw(name: str, default: Any, annotation: Any) -> inspect.Parameter:
    return inspect.Parameter(name, inspect.Parameter.KEYWORD_ONLY, default=default, annotation=annotation)


EXTRA = [
    _kw("budget_cpu_s", typer.Option(1740.0, help="Process CPU-time budget (s)."), float),
    _kw("budget_wall_s", typer.Option(None, help="Optional wall-clock cap (s)."), float | None),
    _kw("json_out", typer.Option(None, "--json", help="Result JSON path."), Path | None),
    _kw("flex", typer.Option(False, help="Also 2/3/5/8 arms and unseen layouts."), bool),
]


def flexibility(policy: Path, ev: EvalConfig, distribution: str, trained_arms: int) -> list[dict[str, Any]]:
    """The policy, unchanged, on other arm counts (the headline's 4 included when it was
    trained on another count) and on unseen 4-arm layouts."""
    rows = []
    overrides = {"target_distribution": distribution}
    for n in sorted({*FLEX_ARMS, EnvConfig().n_arms} - {trained_arms}):
        rows.append(evaluate(policy, n_arms=n, episodes=ev.episodes, seed=ev.seed, env_overrides=overrides).to_dict())
    for s in UNSEEN_LAYOUTS:
        layout = LayoutSpec.compact(4).shuffled(s)
        rows.append(
            evaluate(
                policy,
                n_arms=4,
                episodes=ev.episodes,
                seed=ev.seed,
                layout=layout,
                layout_name=f"shuffled:{s}",
                env_overrides=overrides,
            ).to_dict()
        )
    return rows


def final_evaluations(policy: Path, cfg: TrainConfig, ev: EvalConfig) -> dict[str, Any]:
    """As deployed and the other way (with / without the safety layer ``cfg.safety``), on
    the evaluation episodes and on the held-out range."""
    layer = cfg.safety if cfg.safety_layer else None
    other = None if cfg.safety_layer else cfg.safety
    dist = {"target_distribution": cfg.env.target_distribution}
    ranges = {"": (ev.seed, ev.episodes), "holdout": (ev.holdout_seed, ev.holdout_episodes)}
    out: dict[str, Any] = {}
    for prefix, (seed, episodes) in ranges.items():
        for name, safety in (("deployed", layer), ("other_layer", other)):
            key = "_".join(k for k in (prefix, name) if k)
            out[key] = evaluate(policy, episodes=episodes, seed=seed, env_overrides=dist, safety=safety).to_dict()
            print(key, out[key]["success_rate"], out[key]["collision_rate"], flush=True)
    return out


class StopRequest:
    """SIGTERM's handler: the run stops at its next progress report (every 5,000
    transitions), then evaluates and writes its result as if its budget had run out."""

    def __init__(self) -> None:
        self.requested = False

    def __call__(self, signum: int, frame: object) -> None:
        print(f"signal {signum}: stopping at the next progress report", flush=True)
        self.requested = True


@with_options(TRAIN_OPTIONS, ENV_OPTIONS, SAFETY_OPTIONS, FINAL_EVAL_OPTIONS, extra=EXTRA)
def main(**values: Any) -> None:
    cfg: TrainConfig = train_config_from(values)
    ev = EvalConfig(**FINAL_EVAL_OPTIONS.changes(values))
    host = machine()
    print(json.dumps(host), flush=True)
    cpu0, wall0 = time.process_time(), time.perf_counter()
    budget_wall = values["budget_wall_s"]
    stop = StopRequest()
    signal.signal(signal.SIGTERM, stop)

    def report(prog: dict[str, Any]) -> bool:
        cpu = time.process_time() - cpu0
        keys = ("timesteps", "success_rate", "collision_rate", "tolerance", "eval_success_rate")
        print(json.dumps({"cpu_s": round(cpu, 1), **{k: prog[k] for k in keys}}), flush=True)
        wall_ok = budget_wall is None or time.perf_counter() - wall0 < budget_wall
        return cpu < values["budget_cpu_s"] and wall_ok and not stop.requested

    result = train(cfg, callback=ProgressCallback(report, every=5_000))
    cpu_s, wall_s = time.process_time() - cpu0, time.perf_counter() - wall0
    evals = final_evaluations(result.artifact_path, cfg, ev)
    finals = {cfg.env.target_distribution: evals["deployed"]}
    at90 = first_at(result.eval_curve, "success_rate", 0.9)
    out: dict[str, Any] = {
        "benchmark": "learning",
        "seed": cfg.seed,
        "train_config": cfg.to_dict(),
        "eval_config": ev.to_dict(),
        "budget": {"cpu_s": values["budget_cpu_s"], "wall_s": budget_wall},
        "train": {k: v for k, v in result.to_dict().items() if k != "curve"},
        "train_cpu_s": cpu_s,
        "train_wall_s": wall_s,
        "budget_stopped": result.cancelled and not stop.requested,
        "stopped_by_sigterm": stop.requested,
        "steps_to_90pct_eval_success": None if at90 is None else at90["timesteps"],
        "wall_s_to_90pct_eval_success": None if at90 is None else at90["wall_s"],
        "cpu_s_to_90pct_eval_success": None if at90 is None else at90["cpu_s"],
        "final_eval": finals[cfg.env.target_distribution],
        "final_eval_by_distribution": finals,
        "final_eval_other_layer": evals["other_layer"],
        "final_eval_holdout": evals["holdout_deployed"],
        "final_eval_holdout_other_layer": evals["holdout_other_layer"],
        "safety_layer": cfg.safety.to_dict() if cfg.safety_layer else None,
        "decision_time": decision_timing(result.artifact_path, seed=ev.seed, safety=cfg.safety),
        "machine": {**host, "load_after": machine()["load_average"]},
        "curve_at_cpu_s": {str(t): at_cpu(result.eval_curve, t) for t in CURVE_CPU_S},
    }
    print(json.dumps({d: (r["success_rate"], r["collision_rate"]) for d, r in finals.items()}), flush=True)
    if values["flex"]:
        out["flexibility"] = flexibility(result.artifact_path, ev, cfg.env.target_distribution, cfg.env.n_arms)
        for row in out["flexibility"]:
            print(row["n_arms"], row["layout"], row["success_rate"], row["collision_rate"], flush=True)
    if values["json_out"] is not None:
        path: Path = values["json_out"]
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(out, indent=2, default=str))


if __name__ == "__main__":
    typer.run(main)
