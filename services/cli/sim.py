"""``ikg sim``: export the multi-UR5 scene as MJCF and render it to a PNG."""

from __future__ import annotations

import os
from pathlib import Path

import typer

app = typer.Typer(no_args_is_help=True)  # help: services/cli/commands.py


def _layout(arms: int, layout: Path | None, shuffle_seed: int | None):  # type: ignore[no-untyped-def]
    from services.sim.scene import LayoutSpec

    spec = LayoutSpec.load(layout) if layout is not None else LayoutSpec.compact(arms)
    if layout is not None and spec.n_arms != arms:
        raise typer.BadParameter(f"layout file has {spec.n_arms} arms, --arms says {arms}")
    if shuffle_seed is not None:
        spec = spec.shuffled(shuffle_seed)
    return spec


@app.command("export")
def export(
    out: Path = typer.Option(..., "--out", help="Where to write the MJCF (scene.xml)."),
    arms: int = typer.Option(4, "--arms", min=1, max=30, help="Number of UR5 arms."),
    layout: Path | None = typer.Option(None, "--layout", help="LayoutSpec JSON file."),
    shuffle_seed: int | None = typer.Option(None, help="Perturb the layout with this seed."),
) -> None:
    """Write the procedural scene (built with mujoco.MjSpec) as MJCF."""
    from services.sim.scene import export_xml

    path = export_xml(_layout(arms, layout, shuffle_seed), out)
    typer.echo(f"wrote {path}")


@app.command("render")
def render(
    out: Path = typer.Option(Path("scene.png"), "--out", help="PNG to write."),
    arms: int = typer.Option(4, "--arms", min=1, max=30),
    layout: Path | None = typer.Option(None, "--layout", help="LayoutSpec JSON file."),
    seed: int = typer.Option(0, "--seed", help="Seed of the sampled start pose and targets."),
    width: int = typer.Option(960),
    height: int = typer.Option(720),
) -> None:
    """Render the scene after a seeded reset through MuJoCo's offscreen renderer."""
    os.environ.setdefault("MUJOCO_GL", "egl")
    from services.sim.config import EnvConfig
    from services.sim.env import MultiUR5Env
    from services.sim.render import GLUnavailableError, render_env_png

    env = MultiUR5Env(EnvConfig(n_arms=arms, layout=_layout(arms, layout, None)))
    env.reset(seed=seed)
    try:
        path = render_env_png(env, out, width=width, height=height)
    except GLUnavailableError as exc:
        typer.echo(f"cannot render: {exc}", err=True)
        raise typer.Exit(code=2) from exc
    typer.echo(f"wrote {path}")
