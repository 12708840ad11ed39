"""``ikg seed`` and ``ikg ontology docs``: graph content from the command line."""

from __future__ import annotations

import asyncio
from pathlib import Path

import typer

from services.cli.commands import summary
from services.core.settings import REPO_ROOT
from services.seed.default import default_seed_files

__all__ = ["default_seed_files", "register"]


def register(app: typer.Typer) -> None:
    ontology_app = typer.Typer(no_args_is_help=True, help=summary("ontology"))
    app.add_typer(ontology_app, name="ontology")

    @app.command(help=summary("seed"))
    def seed(
        files: list[Path] = typer.Argument(None, help="Batch files (YAML/JSON); default: every file in schema/seed/."),
        reset: bool = typer.Option(False, help="Delete every IKG node first."),
        embed: bool = typer.Option(
            True, "--embed/--no-embed", help="Then train the embedding model (Algorithm 1's semantic steps need it)."
        ),
        analytics: bool = typer.Option(
            True,
            "--analytics/--no-analytics",
            help="Then refresh PageRank (Eq. 5) and Louvain (Eq. 6), which conflict fusion (Eq. 13) reads.",
        ),
    ) -> None:
        from services.core.settings import get_settings
        from services.seed.default import seed_default
        from services.seed.loader import SeedError, seed_files

        policies: list[dict[str, object]] = []
        try:
            if files:
                results = asyncio.run(seed_files(files, reset=reset))
            else:
                seeded = seed_default(get_settings(), reset=reset)
                results, policies = seeded.files, seeded.policies
        except SeedError as exc:
            typer.echo(f"error: {exc}", err=True)
            raise typer.Exit(1) from exc
        for path, result in results:
            n, e = result.nodes, result.edges
            typer.echo(
                f"{path.name}: nodes {n.created} created, {n.updated} updated, {n.unchanged} unchanged; "
                f"edges {e.created} created, {e.updated} updated, {e.unchanged} unchanged"
            )
        for row in policies:
            links = "SOLVED_BY links" if row.get("solves") else "below the reuse thresholds: no SOLVED_BY links"
            typer.echo(f"policy {row['id']}: registered (artifact in the store, {links})")
        if embed:
            from services.cli.embed import ensure_trained

            ensure_trained(get_settings())
        if analytics:
            from services.cli.decompose import refresh_analytics

            report = refresh_analytics(get_settings())
            typer.echo(f"analytics: PageRank and {report.communities} communities over {report.nodes} nodes")

    @ontology_app.command("docs")
    def docs(out: Path = typer.Option(REPO_ROOT / "docs" / "ontology.md", help="Where to write the page.")) -> None:
        """Write the human-readable ontology page."""
        from services.ontology import get_ontology
        from services.ontology.docs import render_markdown

        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(render_markdown(get_ontology()) + "\n", encoding="utf-8")
        typer.echo(f"wrote {out}")
