"""Entry point of the ``ikg`` CLI. Each concern registers its own sub-app."""

from __future__ import annotations

import typer

app = typer.Typer(help="Industrial knowledge graph + MARL service.", no_args_is_help=True)


def _register() -> None:
    # Imported here so that `ikg --help` pays for them once; an ImportError is a broken
    # install and must surface, not silently drop a command group.
    from services.cli import decompose, embed, extraction, graph_commands, marl, neo4j, serve, sim

    app.add_typer(neo4j.app, name="neo4j", help="Run the local (embedded) Neo4j 5.26.")
    serve.register(app)
    graph_commands.register(app)
    extraction.register(app)
    app.add_typer(decompose.app, name="decompose", help="Task decomposition and configuration search (Algorithm 1).")
    app.add_typer(sim.app, name="sim", help="MuJoCo multi-UR5 scene tools.")
    app.add_typer(embed.app, name="embed", help="GCN + TransE graph embeddings: train, status, refresh, eval.")
    app.add_typer(marl.app, name="marl", help="Train and evaluate shared-parameter SAC.")


_register()

if __name__ == "__main__":
    app()
