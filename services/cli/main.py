"""Entry point of the ``ikg`` CLI. Each concern registers its own sub-app."""

from __future__ import annotations

import typer

app = typer.Typer(help="Industrial knowledge graph + MARL service.", no_args_is_help=True)


def _register() -> None:
    # Imported lazily so `ikg --help` stays fast and one broken optional part
    # (e.g. no GL for rendering) does not break the rest of the CLI.
    from services.cli import graph_commands, neo4j, serve

    app.add_typer(neo4j.app, name="neo4j", help="Run the local (embedded) Neo4j 5.26.")
    serve.register(app)
    graph_commands.register(app)
    from services.cli import extraction

    extraction.register(app)
    from services.cli import decompose

    app.add_typer(decompose.app, name="decompose", help="Task decomposition and configuration search (Algorithm 1).")
    try:
        from services.cli import sim

        app.add_typer(sim.app, name="sim", help="MuJoCo multi-UR5 scene tools.")
    except ImportError:  # pragma: no cover - sim lands in its own issue
        pass
    from services.cli import embed

    app.add_typer(embed.app, name="embed", help="GCN + TransE graph embeddings: train, status, refresh, eval.")
    try:
        from services.cli import marl

        app.add_typer(marl.app, name="marl", help="Train and evaluate shared-parameter SAC.")
    except ImportError:  # pragma: no cover
        pass


_register()

if __name__ == "__main__":
    app()
