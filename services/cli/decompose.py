"""``ikg decompose``: analytics refresh, one-off runs and the evaluation of Algorithm 1."""

from __future__ import annotations

import asyncio
import json
from pathlib import Path

import typer

from services.core.settings import REPO_ROOT

app = typer.Typer(no_args_is_help=True)  # help: services/cli/commands.py
DEFAULT_CASES = REPO_ROOT / "tests" / "data" / "decomposition_cases.yaml"
DEFAULT_EVAL_OUT = REPO_ROOT / "bench" / "results" / "decompose_eval.json"


@app.command("refresh")
def refresh_cmd(backend: str = typer.Option("igraph", help="igraph | networkx")) -> None:
    """Recompute PageRank (Eq. 5) and Louvain (Eq. 6) on the whole IKG; cache them on the nodes."""
    from services.core.settings import get_settings
    from services.decomposition import analytics
    from services.graph.client import GraphClient

    if backend not in ("igraph", "networkx"):
        raise typer.BadParameter("backend must be igraph or networkx")
    settings = get_settings()

    async def run() -> analytics.RefreshReport:
        client = GraphClient(settings)
        try:
            return await analytics.refresh(client, damping=settings.decomposition_damping, backend=backend)  # type: ignore[arg-type]
        finally:
            await client.close()

    report = asyncio.run(run())
    typer.echo(json.dumps(report.__dict__))


@app.command("run")
def run_cmd(
    task: Path = typer.Argument(..., help="A task request as JSON (the body of POST /v1/configure)."),
    decompose_only: bool = typer.Option(False, "--decompose", help="Only decompose."),
) -> None:
    """Decompose and configure one task against the configured Neo4j; print the JSON answer."""
    from services.core.settings import get_settings
    from services.decomposition.models import TaskRequest
    from services.decomposition.semantic_index import cli_semantic_index
    from services.decomposition.service import NothingToSimulate, configure, decompose
    from services.graph.client import GraphClient

    settings = get_settings()
    request = TaskRequest.model_validate_json(task.read_text(encoding="utf-8"))

    async def run() -> str:
        client = GraphClient(settings)
        try:
            index = await cli_semantic_index(client)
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
        True, help="Load schema/seed/ first (idempotent), train the embeddings if stale, refresh the analytics."
    ),
    out: Path | None = typer.Option(DEFAULT_EVAL_OUT, help="Write the report JSON here."),
    verbose: bool = typer.Option(False, "--verbose", "-v", help="One line per case."),
) -> None:
    """Precision and recall of decomposition and the exact-match rate of configurations."""
    from services.cli.graph_commands import default_seed_files
    from services.core.settings import get_settings
    from services.decomposition import analytics
    from services.decomposition.evaluation import evaluate, load_cases
    from services.decomposition.semantic_index import cli_semantic_index, ensure_embeddings
    from services.graph.client import GraphClient
    from services.seed.loader import seed_files

    settings = get_settings().model_copy(update={"decomposition_cache_ttl_s": 0.0})
    loaded = load_cases(cases)

    async def run() -> str:
        if seed:
            await seed_files(default_seed_files(), settings=settings)
        client = GraphClient(settings)
        try:
            if seed:
                await ensure_embeddings(client, settings)
                await analytics.refresh(client, damping=settings.decomposition_damping)
            index = await cli_semantic_index(client)
            report = await evaluate(client, loaded, settings, index)
            return report.model_dump_json(indent=2)
        finally:
            await client.close()

    text = asyncio.run(run())
    data = json.loads(text)
    if out is not None:
        out.parent.mkdir(parents=True, exist_ok=True)
        payload = {"command": "ikg decompose eval", "cases_file": str(cases.relative_to(REPO_ROOT)), **data}
        out.write_text(json.dumps(payload, indent=2) + "\n", encoding="utf-8")
    if verbose:
        for r in data["results"]:
            flag = "ok " if not r["checks_failed"] and r["config_exact"] is not False else "MISS"
            typer.echo(
                f"{flag} {r['name']:<42} tp={r['true_positives']} fp={r['false_positives']} "
                f"fn={r['false_negatives']} config={r['config_exact']} {r['checks_failed']} {r['config_mismatches']}"
            )
    typer.echo(
        f"cases {data['cases']}  precision {data['precision']:.3f}  recall {data['recall']:.3f}  "
        f"config exact-match {data['config_exact_match']:.3f} ({data['config_cases']} cases)  "
        f"status accuracy {data['status_accuracy']:.3f}  "
        f"all checks passed {data['all_checks_passed']}/{data['cases']}  "
        f"methods {','.join(data['methods_seen'])}"
    )
