"""``ikg decompose``: analytics refresh, one-off runs and the evaluation of Algorithm 1."""

from __future__ import annotations

import asyncio
import json
import sys
from pathlib import Path
from typing import TYPE_CHECKING

import typer

from services.core.results import describe, result_path
from services.core.settings import REPO_ROOT
from services.decomposition.semantic import METHOD_SETS

if TYPE_CHECKING:
    from services.core.settings import Settings
    from services.decomposition.analytics import RefreshReport

app = typer.Typer(no_args_is_help=True)  # help: services/cli/commands.py
DEFAULT_CASES = REPO_ROOT / "tests" / "data" / "decomposition_cases.yaml"
EVAL_NAME = "decompose_eval"


@app.command("refresh")
def refresh_cmd(backend: str = typer.Option("igraph", help="igraph | networkx")) -> None:
    """Recompute PageRank (Eq. 5) and Louvain (Eq. 6) on the whole IKG; cache them on the nodes."""
    from services.core.settings import get_settings

    if backend not in ("igraph", "networkx"):
        raise typer.BadParameter("backend must be igraph or networkx")
    report = refresh_analytics(get_settings(), backend)
    typer.echo(json.dumps(report.__dict__))


def refresh_analytics(settings: Settings, backend: str = "igraph") -> RefreshReport:
    """The analytics refresh as ``ikg decompose refresh`` and ``ikg seed`` run it."""
    from services.decomposition import analytics
    from services.graph.client import GraphClient

    async def run() -> RefreshReport:
        client = GraphClient(settings)
        try:
            return await analytics.refresh(client, damping=settings.decomposition_damping, backend=backend)  # type: ignore[arg-type]
        finally:
            await client.close()

    return asyncio.run(run())


@app.command("run")
def run_cmd(
    task: Path = typer.Argument(..., help="A task request as JSON (the body of POST /v1/configure)."),
    decompose_only: bool = typer.Option(False, "--decompose", help="Only decompose."),
) -> None:
    """Decompose and configure one task against the configured Neo4j; print the JSON answer."""
    from services.core.settings import get_settings
    from services.decomposition.models import TaskRequest
    from services.decomposition.semantic_index import semantic_index
    from services.decomposition.service import NothingToSimulate, configure, decompose
    from services.graph.client import GraphClient

    settings = get_settings()
    request = TaskRequest.model_validate_json(task.read_text(encoding="utf-8"))

    async def run() -> str:
        client = GraphClient(settings)
        try:
            index = semantic_index(client)
            if decompose_only:
                return (await decompose(client, request, settings, index)).model_dump_json(indent=2)
            return (await configure(client, request, settings, index)).model_dump_json(indent=2)
        except NothingToSimulate as exc:
            return json.dumps({"status": 422, "violations": [v.as_dict() for v in exc.violations]}, indent=2)
        finally:
            await client.close()

    typer.echo(asyncio.run(run()))


@app.command("eval")
def eval_cmd(
    cases: Path = typer.Option(DEFAULT_CASES, help="Task cases with expected answers (YAML)."),
    seed: bool = typer.Option(
        True,
        help="Seed as `ikg seed` does first (schema/seed/ and the committed policies; idempotent), "
        "train the embeddings if stale, refresh the analytics.",
    ),
    methods: list[str] = typer.Option(
        list(METHOD_SETS),
        "--methods",
        help="Method sets to run, each over every case: " + ", ".join(METHOD_SETS),
    ),
    split: str = typer.Option("all", help="Run the cases of one split only: tune, heldout or all."),
    out: Path | None = typer.Option(None, help=f"Write the report JSON here; {describe(EVAL_NAME)}."),
    update_results: bool = typer.Option(False, help="Replace the committed result the docs read."),
    verbose: bool = typer.Option(False, "--verbose", "-v", help="One line per case (last method set)."),
) -> None:
    """Precision and recall of decomposition and the configuration exact-match rate, per
    method set (rules only; + semantic; + max-prob) and per split (tune, held-out)."""
    from services.core.settings import get_settings
    from services.decomposition import analytics
    from services.decomposition.embedding_index import GraphEmbeddingIndex
    from services.decomposition.evaluation import SPLITS, Report, evaluate, load_cases
    from services.decomposition.semantic_index import ensure_embeddings
    from services.graph.client import GraphClient
    from services.seed.default import seed_default

    unknown = sorted(set(methods) - set(METHOD_SETS))
    if unknown:
        raise typer.BadParameter(f"unknown method set(s) {unknown}; choose from {list(METHOD_SETS)}")
    if split not in ("all", *SPLITS):
        raise typer.BadParameter(f"split must be all, {' or '.join(SPLITS)}")
    settings = get_settings().model_copy(update={"decomposition_cache_ttl_s": 0.0})
    loaded = [c for c in load_cases(cases) if split in ("all", c.split)]
    if seed:
        seed_default(settings)

    async def run() -> tuple[list[Report], int | None]:
        client = GraphClient(settings)
        try:
            version = None
            if seed:
                version = await ensure_embeddings(client, settings)
                await analytics.refresh(client, damping=settings.decomposition_damping)
            index = GraphEmbeddingIndex(client)  # every step: each method set restricts it itself
            reports = []
            for method_set in (m for m in METHOD_SETS if m in methods):
                with typer.progressbar(length=len(loaded), label=f"{method_set:<24}", file=sys.stderr) as bar:
                    report = await evaluate(
                        client, loaded, settings, index, method_set=method_set, progress=lambda _: bar.update(1)
                    )
                reports.append(report)
            return reports, version
        finally:
            await client.close()

    reports, version = asyncio.run(run())
    out = out or result_path(EVAL_NAME, update_results=update_results, var_dir=settings.var_dir)
    out.parent.mkdir(parents=True, exist_ok=True)
    payload = {
        "command": "ikg decompose eval",
        "cases_file": str(cases.resolve().relative_to(REPO_ROOT)),
        "seeded_like_make_run": seed,
        "split": split,
        "embedding_model_version": version,
        "reports": [r.model_dump(mode="json") for r in reports],
    }
    out.write_text(json.dumps(payload, indent=2) + "\n", encoding="utf-8")
    if verbose and reports:
        for r in reports[-1].results:
            flag = "ok " if not r.checks_failed and r.config_exact is not False else "MISS"
            typer.echo(
                f"{flag} {r.split:<7} {r.name:<44} tp={r.true_positives} fp={r.false_positives} "
                f"fn={r.false_negatives} config={r.configuration} {r.checks_failed} {r.config_mismatches}"
            )
    for report in reports:
        for split, s in report.summaries.items():
            typer.echo(
                f"{report.method_set:<24} {split:<8} cases {s.cases:>3}  precision {s.precision:.3f}  "
                f"recall {s.recall:.3f}  config exact-match {s.config_exact_match:.3f} ({s.config_cases})  "
                f"context {s.context_accuracy:.3f}  status {s.status_accuracy:.3f}  "
                f"all checks {s.all_checks_passed}/{s.cases}"
            )
