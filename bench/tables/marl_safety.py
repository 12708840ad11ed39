"""Docs table: the committed headline policy with and without the safety layer, against the
OMPL reference and the baselines on the same episodes, and each target met or missed.

Reads the committed policy's ``evaluation`` (``policies/ur5x4_contested/policy.json``,
which names its results JSON), ``policy_safety_*.json`` (``bench/bench_policy_safety.py``),
``learning_safe_*.json`` (``bench/bench_learning.py`` under the layer),
``ompl_reference.json``, the contested rows of ``baselines.json`` and, for the 3-seed
targets, the headline recipe's ``learning_contested_30min_s*.json``.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from bench.tables.common import load, table
from bench.tables.marl_common import (
    SEEDS_GLOB,
    baseline_label,
    headline_runs,
    learning_command,
    mean_spread,
    pct,
    stop_reason,
)

HEADLINE = "policies/ur5x4_contested"
HEADER = [
    "controller",
    "safety layer",
    "success",
    "collision episodes",
    "easy: success / collisions",
    "hard: success / collisions",
    "held-out 200: success / collisions",
]


def _grade(report: dict[str, Any], grade: str) -> str:
    g = report.get("by_difficulty", {}).get(grade)
    return "" if g is None else f"{pct(g['success_rate'])} / {pct(g['collision_rate'])} ({g['episodes']:.0f})"


def _row(name: str, layer: bool, report: dict[str, Any], holdout: dict[str, Any] | None) -> list[str]:
    return [
        name,
        "on" if layer else "off",
        pct(report["success_rate"]),
        pct(report["collision_rate"]),
        _grade(report, "easy"),
        _grade(report, "hard"),
        "" if holdout is None else f"{pct(holdout['success_rate'])} / {pct(holdout['collision_rate'])}",
    ]


def _learning_rows(results_dir: Path) -> tuple[list[list[str]], list[dict[str, Any]]]:
    rows, runs = [], []
    for path in sorted(results_dir.glob("learning_safe_*.json")):
        run = json.loads(path.read_text(encoding="utf-8"))
        runs.append({**run, "_name": path.stem})
        name = f"shared SAC under the layer, seed {run['seed']} (`{path.stem}`)"
        rows.append(_row(name, True, run["final_eval"], run.get("final_eval_holdout")))
        rows.append(_row(name, False, run["final_eval_other_layer"], None))
    return rows, runs


def _policy_rows(results_dir: Path) -> list[list[str]]:
    rows = []
    for path in sorted(results_dir.glob("policy_safety_*.json")):
        data = json.loads(path.read_text(encoding="utf-8"))
        trained = "under" if data.get("trained_under_layer") else "without"
        prediction = data["eval_with_layer"]["extra"]["safety_layer"]["prediction"]
        name = (
            f"shared SAC `{Path(data['policy']).name}` (trained {trained} the layer; {prediction} layer, `{path.stem}`)"
        )
        for tag, layer in (("with_layer", True), ("without_layer", False)):
            if f"eval_{tag}" in data:
                rows.append(_row(name, layer, data[f"eval_{tag}"], data.get(f"holdout_{tag}")))
    return rows


def _ompl_rows(results_dir: Path) -> tuple[list[list[str]], dict[str, Any] | None]:
    path = results_dir / "ompl_reference.json"
    if not path.is_file():
        return [], None
    data = json.loads(path.read_text(encoding="utf-8"))
    rows = []
    for key, layer in (("without_layer", False), ("with_layer", True)):
        s = data[key]["summary"]

        def cell(grade: str, summary: dict[str, Any] = s) -> str:
            g = summary.get(grade)
            if g is None:
                return ""
            return f"{pct(g['within_horizon_share'])} / {pct(g['collision_share'])} ({g['episodes']})"

        rows.append(
            [
                f"{baseline_label('ompl')} ({data['reference']['planner']}), within 75 steps",
                "on" if layer else "off",
                pct(s["all"]["within_horizon_share"]),
                pct(s["all"]["collision_share"]),
                cell("easy"),
                cell("hard"),
                "",
            ]
        )
    return rows, data


def _baseline_rows(results_dir: Path) -> list[list[str]]:
    rows = []
    for b in load(results_dir, "baselines")["rows"]:
        if b["env_config"]["target_distribution"] != "contested":
            continue
        layer = bool(b["extra"].get("safety_layer"))
        rows.append(_row(f"{baseline_label(b['controller'])} ({b['env_config']['action_mode']} mode)", layer, b, None))
    return rows


def _mark(ok: bool) -> str:
    return "**met**" if ok else "**missed**"


def _spread(runs: list[dict[str, Any]], key: str) -> str:
    """``success / collisions`` of the final evaluation ``key``, mean +- sd over the seeds."""
    reports = [r[key] for r in runs]
    success = mean_spread([r["success_rate"] for r in reports])
    return f"{success} success / {mean_spread([r['collision_rate'] for r in reports])} collisions"


def _seed_targets(seeds: list[dict[str, Any]]) -> list[str]:
    """The 3-seed and the CPU-budget targets, from the headline recipe's seeds."""
    if not seeds:
        return [
            "* 3 training seeds of the headline recipe: none recorded: **missed**",
            "* at most 60 CPU-min per seed, with the learning curve at 30 CPU-min: no run: **missed**",
        ]
    names = ", ".join(f"`{r['_name']}`" for r in seeds)
    layer = seeds[0]["train_config"]["safety"]["prediction"]
    cut = [r for r in seeds if r.get("stopped_by_sigterm")]
    lines = [
        f"* 3 training seeds of the headline recipe ({names}): {len(seeds)} "
        f"{sorted(int(r['seed']) for r in seeds)}; each final policy with the {layer} layer "
        f"{_spread(seeds, 'final_eval_other_layer')} "
        f"(held-out: {_spread(seeds, 'final_eval_holdout_other_layer')}), "
        f"without it {_spread(seeds, 'final_eval')}"
        + ("" if not cut else f"; {len(cut)} of them stopped by SIGTERM before their budget")
        + f": {_mark(len(seeds) >= 3 and not cut)}"
    ]
    at30 = [(r.get("curve_at_cpu_s") or {}).get("1800.0") if r["train_cpu_s"] >= 1800 else None for r in seeds]
    per_seed = "; ".join(
        f"seed {r['seed']} {r['train_cpu_s'] / 60:.1f} CPU-min, {r['train']['timesteps'] / 1000:.0f}k transitions "
        f"({r['train']['timesteps'] / r['train_cpu_s']:.0f} per CPU-s, stopped by {stop_reason(r)})"
        + (
            ""
            if a is None
            else f", at 30 CPU-min {pct(a['success_rate'])} / {pct(a['collision_rate'])} ({a['timesteps'] / 1000:.0f}k)"
        )
        for r, a in zip(seeds, at30, strict=True)
    )
    cpus = ", ".join(sorted({r["machine"]["cpu_model"] for r in seeds}))
    ok = all(r["train_cpu_s"] <= 3600 for r in seeds) and all(a is not None for a in at30)
    lines.append(
        f"* at most 60 CPU-min per seed, with the learning curve at 30 CPU-min (periodic evaluation, success / "
        f"collisions): {per_seed}; on {cpus}: {_mark(ok)}"
    )
    return lines


def _targets(headline: dict[str, Any] | None, seeds: list[dict[str, Any]], ompl: dict[str, Any] | None) -> str:
    if headline is None:
        return "\nNo headline policy is committed yet.\n"
    ev, hold = headline["eval"], headline["holdout"]
    lines = ["\n**Targets** (the committed headline policy, as deployed; the seeds of its recipe):\n"]
    held = "not measured" if hold is None else pct(hold["collision_rate"])
    worst = max(ev["collision_rate"], 1.0 if hold is None else hold["collision_rate"])
    lines.append(
        f"* collision episodes at most 1 %: {pct(ev['collision_rate'])} on the evaluation episodes, "
        f"{held} on the held-out 200: {_mark(worst <= 0.01)}"
    )
    within = None if ompl is None else ompl["without_layer"]["summary"]["all"]["within_horizon_share"]
    ok = ev["success_rate"] >= 0.9 and hold is not None and hold["success_rate"] >= 0.9
    ref = "" if within is None else f", OMPL within the horizon {pct(within)}"
    if within is not None:
        ok = ok and ev["success_rate"] >= within - 0.05
    lines.append(
        f"* success at least 90 % and within 5 points of OMPL: {pct(ev['success_rate'])} "
        f"(held-out {'not measured' if hold is None else pct(hold['success_rate'])}){ref}: {_mark(ok)}"
    )
    lines += _seed_targets(seeds)
    timing = headline.get("decision_time")
    if timing is not None:
        p, layer, both = timing["policy_ms"], timing["safety_layer_ms"], timing["decision_ms"]
        lines.append(
            f"* a decision for all {timing['arms']} arms in at most 2 ms, as deployed (policy plus its "
            f"{timing['prediction']} safety layer): {both['cpu_p50']:.2f} ms p50, "
            f"{both['cpu_p95']:.2f} ms p95 of thread CPU time ({both['wall_p50']:.2f} / {both['wall_p95']:.2f} ms "
            f"wall on the shared machine); the policy alone {p['cpu_p50']:.2f} / {p['cpu_p95']:.2f} ms, the layer's "
            f"check {layer['cpu_p50']:.2f} / {layer['cpu_p95']:.2f} ms: {_mark(both['cpu_p95'] <= 2.0)}"
            + (
                ""
                if ompl is None
                else f"; OMPL plans for {ompl['without_layer']['summary']['all']['planning_s_p50']:.2f} CPU-s p50 "
                "per episode before the first step"
            )
        )
    return "\n".join(lines) + "\n"


def _headline(results_dir: Path) -> dict[str, Any] | None:
    meta_path = results_dir / HEADLINE / "policy.json"
    if not meta_path.is_file():
        return None
    meta = json.loads(meta_path.read_text(encoding="utf-8"))
    source = meta.get("evaluation", {}).get("results_json")
    if source is None:
        return None
    data = json.loads((results_dir / source).read_text(encoding="utf-8"))
    if data.get("benchmark") == "policy_safety":
        return {
            "eval": data["eval_with_layer"],
            "holdout": data.get("holdout_with_layer"),
            "decision_time": data.get("decision_time"),
        }
    return {"eval": data["final_eval"], "holdout": data["final_eval_holdout"], "decision_time": data["decision_time"]}


def render(results_dir: Path) -> str:
    learned, runs = _learning_rows(results_dir)
    ompl_rows, ompl = _ompl_rows(results_dir)
    rows = learned + _policy_rows(results_dir) + ompl_rows + _baseline_rows(results_dir)
    text = table(HEADER, rows)
    text += (
        "\n100 deterministic episodes from seed 10000 (4 arms, contested targets, 75 steps), and 200 held-out "
        "episodes from seed 40000; the per-difficulty cells give the episode count in brackets. Reproduce:\n\n"
        "```bash\n"
    )
    commands = [learning_command(r, r["_name"]) for r in runs]
    for path in sorted(results_dir.glob("policy_safety_*.json")):
        commands.append(".venv/bin/" + json.loads(path.read_text(encoding="utf-8"))["command"])
    if ompl is not None:
        commands.append(".venv/bin/" + ompl["command"])
    commands.append(".venv/bin/python bench/bench_baselines.py --distributions contested --layer both")
    text += "\n".join(commands) + "\n```\n"
    return text + _targets(_headline(results_dir), headline_runs(results_dir, SEEDS_GLOB), ompl)
