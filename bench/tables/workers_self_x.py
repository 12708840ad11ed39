"""Docs table: configure -> trained and stored policy (phases), and reuse of it, same run."""

from __future__ import annotations

from pathlib import Path

from bench.tables.common import load, table


def _s(value: float | None) -> str:
    return "n/a" if value is None else f"{value:.1f} s"


def render(results_dir: Path) -> str:
    data = load(results_dir, "self_x_loop")
    command = f"`.venv/bin/python {data['command'].removeprefix('python ')}`"
    retrain, reuse = data["retrain"], data["reuse"]
    phases = retrain["phases_s"]
    rows = [
        [
            f"`POST /v1/configure` (paper's 4-UR5 task, `train: true`, {data['budget_timesteps']:,} timesteps) "
            "until the job shows `succeeded`",
            f"**{retrain['configure_to_succeeded_s']:.1f} s**",
            command,
        ],
        ["… the configure request itself (Algorithm 1, job queued)", _s(retrain["configure_request_s"]), "same run"],
        ["… queue wait (created → claimed by the worker)", _s(phases["queue_wait_s"]), "same run"],
        [f"… training ({retrain['trained_steps']:,} agent transitions)", _s(phases["train_s"]), "same run"],
        [f"… evaluation ({data['eval_episodes']} deterministic episodes)", _s(phases["eval_s"]), "same run"],
        ["… write-back (artifact store, curve, Policy + links in one transaction)", _s(phases["writeback_s"]),
         "same run"],
        [f"The identical request again: reuse (median of {reuse['n']})",
         f"**{1000 * reuse['median_s']:.0f} ms** (p95 {1000 * reuse['p95_s']:.0f} ms)", "same run"],
        ["Retrain / reuse", f"**{data['retrain_vs_reuse_ratio']:.0f}×**", "same run"],
    ]  # fmt: skip
    load_avg = data["machine"]["loadavg_at_start"][0]
    committed = load(results_dir / "policies" / "ur5x4", "policy")["metrics"]
    note = (
        f"\nThe tiny budget learns nothing useful (success {100 * retrain['success_rate']:.0f} %): it measures the "
        f"pipeline, not learning. The committed policy `policy:ur5x4` took {committed['wall_time_s'] / 60:.0f} "
        f"minutes of training ({committed['timesteps']:,} transitions, "
        "`bench/results/policies/ur5x4/policy.json`); "
        f"load average {load_avg:.1f} on {data['machine']['nproc']} cores at the start.\n"
    )
    return table(["Self-X loop", "Measured", "Reproduce"], rows) + note
