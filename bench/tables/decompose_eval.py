"""Docs table: precision/recall of decomposition and configuration exact-match rate."""

from __future__ import annotations

from pathlib import Path

try:  # run as bench/readme_tables.py (bench/ on sys.path) or imported from the repo root
    from tables.common import load, table
except ImportError:
    from bench.tables.common import load, table


def render(results_dir: Path) -> str:
    data = load(results_dir, "decompose_eval")
    rows = [
        ["Task cases", str(data["cases"])],
        ["Decomposition precision (sub-tasks, micro-averaged)", f"{data['precision']:.3f}"],
        ["Decomposition recall", f"{data['recall']:.3f}"],
        ["Configuration exact-match rate", f"{data['config_exact_match']:.3f} ({data['config_cases']} cases)"],
        ["configure status (200 / 422) as expected", f"{data['status_accuracy']:.3f}"],
        ["Cases passing every check", f"{data['all_checks_passed']} / {data['cases']}"],
        ["Search methods that found sub-tasks", ", ".join(data["methods_seen"])],
    ]
    out = table(["Figure", "Value"], rows)
    misses = [r for r in data["results"] if r["checks_failed"] or r["config_exact"] is False or r["false_negatives"]]
    if misses:
        out += "\nCases with a miss:\n\n"
        out += table(
            ["Case", "Missed sub-tasks / extra", "Failed checks"],
            [[r["name"], f"{r['false_negatives']} / {r['false_positives']}",
              "; ".join(r["checks_failed"] + [f"{k}: {v}" for k, v in r["config_mismatches"].items()]) or "-"]
             for r in misses],
        )  # fmt: skip
    out += f"\nReproduce: `.venv/bin/ikg decompose eval` (cases in `{data['cases_file']}`).\n"
    return out
