"""``ikg worker`` (a Celery worker on Redis) and ``ikg jobs reconcile``."""

from __future__ import annotations

import json

import typer

from services.cli.commands import summary

jobs_app = typer.Typer(no_args_is_help=True, help=summary("jobs"))


def register(app: typer.Typer) -> None:
    app.add_typer(jobs_app, name="jobs")

    @app.command(help=summary("worker"))
    def worker(
        queues: str = typer.Option("training,default", help="Comma-separated queues to consume."),
        concurrency: int = typer.Option(None, help="Pool processes; default IKG_WORKER_CONCURRENCY."),
        loglevel: str = typer.Option("INFO", help="Celery log level."),
        hostname: str = typer.Option("ikg@%h", help="Worker node name (unique per worker on a host)."),
        pool: str = typer.Option("prefork", help="prefork (default; a killed child is detected) or solo."),
    ) -> None:
        from celery.bin.celery import celery as celery_cli
        from click.exceptions import Exit

        from services.core.settings import get_settings
        from services.jobs.celery_app import WORKER_APP

        settings = get_settings()
        argv = [
            f"--app={WORKER_APP}",
            "worker",
            f"--queues={queues}",
            f"--concurrency={concurrency or settings.worker_concurrency}",
            f"--loglevel={loglevel}",
            f"--hostname={hostname}",
            f"--pool={pool}",
            "--prefetch-multiplier=1",
        ]
        # Celery loads the worker's app by name, as `celery -A workers.app worker` would.
        try:
            celery_cli.main(args=argv, prog_name="celery", standalone_mode=False)
        except Exit as exc:
            raise typer.Exit(exc.exit_code) from None

    @jobs_app.command("reconcile")
    def reconcile() -> None:
        """Re-queue jobs whose worker died and re-enqueue queued jobs Redis lost (one round)."""
        from services.core.settings import get_settings
        from services.jobs.celery_app import make_celery
        from services.jobs.reconciler import reconcile_once

        typer.echo(json.dumps(reconcile_once(make_celery(get_settings(), results=False)).to_dict()))
