"""``ikg extract text|eval`` and ``ikg quality``: knowledge extraction and the quality
check from the command line (the same service functions as the API)."""

from __future__ import annotations

import asyncio
import json
from pathlib import Path
from typing import Any

import typer

from services.cli.commands import summary
from services.core.results import describe, result_path

EVAL_NAME = "extraction_eval"


def _read_text(path: Path) -> str:
    try:
        return path.read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        raise typer.BadParameter(f"{path} is not UTF-8 text", param_hint="FILES") from exc


def _fmt(score: dict[str, Any]) -> str:
    counts = f"(tp {score['tp']}, fp {score['fp']}, fn {score['fn']})"
    return f"P {score['precision']:.3f}  R {score['recall']:.3f}  F1 {score['f1']:.3f}  {counts}"


def register(app: typer.Typer) -> None:
    extract_app = typer.Typer(no_args_is_help=True, help=summary("extract"))
    app.add_typer(extract_app, name="extract")

    @extract_app.command("text")
    def text(
        files: list[Path] = typer.Argument(
            ...,
            exists=True,
            dir_okay=False,
            readable=True,
            help="Text or Markdown files; each file is one document (id = file stem).",
        ),
        dry_run: bool = typer.Option(True, "--dry-run/--write", help="Only show what would be written (default)."),
    ) -> None:
        """Extract from files and ingest (``--write``) or print the planned batch (``--dry-run``)."""
        from services.core.settings import get_settings
        from services.extraction.models import TextDocument, TextIngestRequest, TextIngestResponse
        from services.extraction.service import ingest_text
        from services.graph.client import GraphClient, GraphUnavailable
        from services.ontology.violations import ViolationError

        documents = [TextDocument(id=p.stem, text=_read_text(p), source=str(p)) for p in files]

        async def run() -> Any:
            client = GraphClient(get_settings())
            try:
                return await ingest_text(client, TextIngestRequest(documents=documents, dry_run=dry_run))
            finally:
                await client.close()

        try:
            response = asyncio.run(run())
        except ViolationError as exc:
            for v in exc.violations:
                typer.echo(f"error: {v.path}: {v.message}", err=True)
            raise typer.Exit(1) from exc
        except GraphUnavailable as exc:
            typer.echo(f"error: {exc}", err=True)
            raise typer.Exit(1) from exc
        typer.echo(
            TextIngestResponse.model_validate_json(response.body).model_dump_json(indent=2, exclude={"extractions"})
        )

    @extract_app.command("eval")
    def evaluate(
        out: Path | None = typer.Option(None, help=f"Where to write the figures as JSON; {describe(EVAL_NAME)}."),
        update_results: bool = typer.Option(False, help="Replace the committed result the docs read."),
        show_errors: bool = typer.Option(False, help="List every missed and spurious item."),
    ) -> None:
        """Entity, relation and attribute P/R/F1 on every corpus set, and resolution accuracy."""
        from services.core.settings import get_settings
        from services.extraction.evaluation import evaluate as run_eval

        settings = get_settings()
        report = run_eval(model=settings.extraction_spacy_model, merge_threshold=settings.extraction_merge_threshold)
        typer.echo(f"pipeline: {report['pipeline']}")
        runs = [("", report["halves"])]
        if report["open_vocabulary"] is not None:
            runs.append((" + open vocabulary", report["open_vocabulary"]["halves"]))
        for suffix, half, figures in ((s, h, f) for s, halves in runs for h, f in halves.items()):
            typer.echo(f"{half}{suffix} ({figures['documents']} documents, {figures['tokens']} tokens)")
            for part in ("entities", "relations", "attributes"):
                typer.echo(f"  {part:<10} {_fmt(figures[part])}")
            typer.echo(f"  attribute accuracy {figures['attribute_accuracy']:.3f}")
            if show_errors:
                for part, errors in figures["errors"].items():
                    for kind, items in errors.items():
                        for item in items:
                            typer.echo(f"    {part} {kind}: {item}")
        res = report["resolution"]
        typer.echo(
            f"resolution accuracy {res['accuracy']:.3f} ({res['correct']}/{res['variants']} name variants, "
            f"merge threshold {res['merge_threshold']})"
        )
        if show_errors:
            for item in res["errors"]:
                typer.echo(f"    resolution: {item}")
        out = out or result_path(EVAL_NAME, update_results=update_results, var_dir=settings.var_dir)
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(json.dumps({"command": "ikg extract eval", **report}, indent=2) + "\n", encoding="utf-8")
        typer.echo(f"wrote {out}")

    @app.command(help=summary("quality"))
    def quality(as_json: bool = typer.Option(False, "--json", help="Print the machine-readable report.")) -> None:
        from services.core.settings import get_settings
        from services.graph.client import GraphClient, GraphUnavailable
        from services.quality.service import quality_report

        async def run() -> Any:
            client = GraphClient(get_settings())
            try:
                return await quality_report(client)
            finally:
                await client.close()

        try:
            report = asyncio.run(run())
        except GraphUnavailable as exc:
            typer.echo(f"error: {exc}", err=True)
            raise typer.Exit(1) from exc
        if as_json:
            typer.echo(report.model_dump_json(indent=2))
            return
        typer.echo(report.text)
        for issue in report.issues:
            typer.echo(f"  [{issue.severity}] {issue.check}/{issue.kind}: {issue.message}")
