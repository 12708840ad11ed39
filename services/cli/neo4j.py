"""``ikg neo4j start|stop|status``: the local embedded Neo4j 5.26 (see services/neo4j_local)."""

from __future__ import annotations

from collections.abc import Callable
from typing import TypeVar

import typer

from services.core.settings import get_settings
from services.neo4j_local import Neo4jLauncherError, launcher

app = typer.Typer(no_args_is_help=True)  # help: services/cli/commands.py

T = TypeVar("T")

EXIT_NOT_RUNNING = 3
"""``status`` exit code when Bolt does not answer (LSB convention for 'not running')."""


def _run(action: Callable[[], T]) -> T:
    try:
        return action()
    except Neo4jLauncherError as exc:
        message = str(exc)
        first, _, details = message.partition("\n")
        typer.echo(f"error: {first}", err=True)
        if details:
            typer.echo(details, err=True)
        raise typer.Exit(code=1) from None


@app.command()
def start(
    wait: bool = typer.Option(True, "--wait/--no-wait", help="Wait until Bolt answers."),
) -> None:
    """Build the launcher if needed and start Neo4j in the background (idempotent)."""
    settings = get_settings()
    pid = _run(lambda: launcher.start(settings, wait=wait))
    state = "answering" if wait else "starting"
    typer.echo(f"neo4j {state} on {launcher.bolt_uri(settings)} (pid {pid})")
    typer.echo(f"log: {launcher.log_file(settings)}")


@app.command()
def stop(
    timeout: float = typer.Option(60.0, "--timeout", help="Seconds to wait after SIGTERM."),
) -> None:
    """Shut Neo4j down cleanly (SIGTERM; SIGKILL only after --timeout)."""
    settings = get_settings()
    stopped = _run(lambda: launcher.stop(settings, timeout_s=timeout))
    typer.echo("neo4j stopped" if stopped else "neo4j was not running")


@app.command()
def status() -> None:
    """Show pid and whether Bolt answers; exit 3 if it does not."""
    settings = get_settings()
    st = _run(lambda: launcher.status(settings))
    typer.echo(f"running:   {st.running}")
    typer.echo(f"pid:       {st.pid if st.pid is not None else '-'}")
    typer.echo(f"bolt_uri:  {st.bolt_uri}")
    typer.echo(f"answering: {st.answering}")
    if not st.answering:
        raise typer.Exit(code=EXIT_NOT_RUNNING)


@app.command()
def build() -> None:
    """Build the Java launcher now (normally done by ``start`` when needed)."""
    target = _run(lambda: launcher.ensure_built(get_settings()))
    typer.echo(f"built: {target}")
