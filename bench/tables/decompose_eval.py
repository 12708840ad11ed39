"""Docs table: precision / recall of decomposition and configuration exact-match, per method
set (rules only; + semantic; + max-prob) and per split (tuned on / held out)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from bench.tables.common import load, table

SPLITS = (("heldout", "held out"), ("tune", "tuned on"))
BEFORE = "decompose_eval_before_tuning"


def _rows(data: dict[str, Any], label: str) -> list[list[str]]:
    rows = []
    for split, split_label in SPLITS:
        for report in data["reports"]:
            s = report["summaries"][split]
            rows.append([
                label, split_label, report["method_set"], str(s["cases"]), f"{s['precision']:.3f}",
                f"{s['recall']:.3f}", f"**{s['config_exact_match']:.3f}** ({s['config_cases']})",
                f"{s['context_accuracy']:.3f}", f"{s['all_checks_passed']} / {s['cases']}",
            ])  # fmt: skip
    return rows


def _misses(report: dict[str, Any]) -> list[list[str]]:
    out = []
    for r in report["results"]:
        if r["split"] != "heldout" or (r["config_exact"] is not False and not r["checks_failed"]):
            continue
        wrong = [f"{k}: expected {v['expected']}, got {v['got']}" for k, v in r["config_mismatches"].items()]
        out.append(
            [r["name"], f"{r['false_negatives']} / {r['false_positives']}", "; ".join(wrong + r["checks_failed"])]
        )
    return out


def render(results_dir: Path) -> str:
    data = load(results_dir, "decompose_eval")
    rows = _rows(data, "now")
    if (results_dir / f"{BEFORE}.json").is_file():
        before = load(results_dir, BEFORE)
        rows += _rows(before, f"before tuning ({before['commit']})")
    header = [
        "Search",
        "Cases",
        "Method set",
        "n",
        "Precision",
        "Recall",
        "Config exact-match",
        "Context",
        "All checks",
    ]
    out = table(header, rows)
    full = data["reports"][-1]
    misses = _misses(full)
    if misses:
        out += f"\nHeld-out cases with a miss ({full['method_set']}):\n\n"
        out += table(["Case", "Missed / extra sub-tasks", "What was wrong"], misses)
    out += (
        f"\nReproduce: `.venv/bin/ikg decompose eval` (seeds like `ikg seed`, trains the embedding model if "
        f"stale; cases in `{data['cases_file']}`; embedding model version {data['embedding_model_version']}).\n"
    )
    return out
