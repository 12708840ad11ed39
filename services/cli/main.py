"""Entry point of the ``ikg`` CLI. Each concern registers its own sub-app, loaded lazily.

The command table is :data:`services.cli.commands.COMMANDS`; :class:`LazyGroup` lists it
for ``ikg --help`` without importing anything, and imports a command's module only
when that command is resolved (run, or asked for its own help).
"""

from __future__ import annotations

import importlib

import typer
from typer import _click as click  # typer vendors click: its Command and Context are these
from typer.core import TyperCommand, TyperGroup

from services.cli.commands import COMMANDS


def load(name: str) -> click.Command:
    """The real click command of a top-level ``ikg`` command (imports its module)."""
    entry = COMMANDS[name]
    module = importlib.import_module(entry.module)
    if hasattr(module, "app"):
        command = typer.main.get_command(module.app)
    else:
        holder = typer.Typer()
        module.register(holder)
        command = typer.main.get_group(holder).commands[name]
    command.name = name
    command.help = command.help or entry.summary
    command.short_help = entry.summary
    return command


class LazyGroup(TyperGroup):
    """Lists the command table; loads a command only when it is resolved."""

    def list_commands(self, ctx: click.Context) -> list[str]:
        return list(COMMANDS)

    def get_command(self, ctx: click.Context, cmd_name: str) -> click.Command | None:
        if cmd_name not in COMMANDS:
            return None
        # A stand-in with the one-line help: enough for the command list of `ikg --help`.
        summary = COMMANDS[cmd_name].summary
        return TyperCommand(cmd_name, help=summary, short_help=summary)

    def resolve_command(
        self, ctx: click.Context, args: list[str]
    ) -> tuple[str | None, click.Command | None, list[str]]:
        name, command, rest = super().resolve_command(ctx, args)
        if name is None or command is None:
            return name, command, rest
        return name, load(name), rest


app = typer.Typer(cls=LazyGroup, help="Industrial knowledge graph + MARL service.", no_args_is_help=True)


@app.callback()
def _root() -> None:
    # A callback makes the app a group even though its commands are resolved lazily.
    return None


if __name__ == "__main__":
    app()
