"""Docs table: extraction throughput (blank pipeline) and resolution time against graph size."""

from __future__ import annotations

from pathlib import Path

from bench.tables.common import load, table


def render(results_dir: Path) -> str:
    tp = load(results_dir, "extraction_throughput")
    base = tp["baseline"]
    out = table(
        ["Pipeline", "Documents", "Tokens", "Docs/s", "Tokens/s"],
        [
            [tp["pipeline"], str(tp["documents"]), str(tp["tokens"]), f"{tp['docs_per_s']:.1f}",
             f"{tp['tokens_per_s']:.0f}"],
            [f"baseline: {base['what']}", str(tp["documents"]), str(tp["tokens"]), f"{base['docs_per_s']:.1f}",
             f"{base['tokens_per_s']:.0f}"],
        ],
    )  # fmt: skip
    out += (
        f"\nThe rules keep {100 * tp['ratio_to_baseline']:.1f} % of the bare tokenizer's speed (same run; machine "
        f"load average {tp['machine']['loadavg_at_start'][0]} on {tp['machine']['nproc']} cores). "
        f"Reproduce: `{tp['command']}`.\n\n"
    )
    res = load(results_dir, "extraction_resolution")
    out += table(
        ["Stored names", "Queries", "Index build (s)", "Resolve all (s)", "Per query (ms)", "Accuracy",
         "Brute force per query (ms)", "Brute force all (s, extrapolated)", "Speed-up"],
        [[f"{r['names']:,}", f"{r['queries']:,}", f"{r['index_build_s']:.3f}", f"{r['resolve_total_s']:.3f}",
          f"{r['per_query_ms']:.3f}", f"{r['accuracy']:.3f}", f"{r['brute_force_per_query_ms']:.2f}",
          f"{r['brute_force_total_s_extrapolated']:.1f}", f"{r['speedup_vs_brute_force']:.0f}x"]
         for r in res["rows"]],
    )  # fmt: skip
    out += (
        f"\nWorkload: {res['workload']}. Total resolution time grows as N^{res['growth_exponent']:.2f} over the sizes "
        f"({res['growth_note']}). Reproduce: `{res['command']}`.\n"
    )
    return out
