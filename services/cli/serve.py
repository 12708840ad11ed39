"""``ikg serve``: run the API with uvicorn."""

from __future__ import annotations

import os
import secrets

import typer

from services.cli.commands import summary


def register(app: typer.Typer) -> None:
    @app.command(help=summary("serve"))
    def serve(
        host: str = typer.Option(None, help="Bind address (default IKG_API_HOST)."),
        port: int = typer.Option(None, help="Port (default IKG_API_PORT)."),
        workers: int = typer.Option(1, help="Uvicorn worker processes."),
    ) -> None:
        import uvicorn

        from services.core.settings import get_settings

        try:
            settings = get_settings()
        except ValueError as exc:
            typer.echo(f"error: {exc}", err=True)
            raise typer.Exit(1) from exc
        if not settings.api_key_scopes:
            if settings.env != "dev":
                typer.echo("error: no API keys configured; set IKG_API_KEYS='key:write,...'", err=True)
                raise typer.Exit(1)
            # Dev convenience (also for `docker compose up`): a fresh write key, printed once.
            key = f"dev-{secrets.token_urlsafe(18)}"
            os.environ["IKG_API_KEYS"] = f"{key}:write"
            get_settings.cache_clear()
            settings = get_settings()
            typer.echo(f"No IKG_API_KEYS set; generated dev API key (write scope): {key}")
        uvicorn.run(
            "services.api.app:create_app",
            factory=True,
            host=host or settings.api_host,
            port=port or settings.api_port,
            workers=workers,
            log_level="info",
            access_log=False,
        )
