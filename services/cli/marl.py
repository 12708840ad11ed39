"""``ikg marl``: train, evaluate, benchmark and export shared-parameter SAC (Algorithm 2).

The options of ``train``, ``eval`` and ``baseline`` are generated from ``TrainConfig``,
``EnvConfig`` and ``EvalConfig`` (``services.cli.dataclass_options``): every default
and its help text live in those dataclasses.
"""

from __future__ import annotations

import dataclasses
import inspect
import json
import os
from pathlib import Path
from typing import Any

import typer

from services.cli.dataclass_options import OptionGroup, with_options
from services.marl.config import EvalConfig, SafetyConfig, TrainConfig
from services.marl.registry import BASELINE_MODES
from services.sim.config import EnvConfig

app = typer.Typer(no_args_is_help=True)  # help: services/cli/commands.py

ENV_OPTIONS = OptionGroup(
    EnvConfig,
    skip=frozenset({"layout", "seed", "extra"}),
    flags={"n_arms": "--arms"},
)
"""Environment options shared by ``train`` and ``baseline``."""
EVAL_ENV_OPTIONS = dataclasses.replace(ENV_OPTIONS, default_from="the policy artifact's")
"""The same options for ``eval``, where a left-out option keeps the artifact's recorded value."""
TRAIN_OPTIONS = OptionGroup(
    TrainConfig,
    skip=frozenset({"env", "safety"}),
    flags={
        "out_dir": "--out",
        "total_timesteps": "--timesteps",
        "torch_threads": "--threads",
        "target_success_rate": "--target-success",
    },
)
EVAL_OPTIONS = OptionGroup(EvalConfig)
SAFETY_OPTIONS = OptionGroup(SafetyConfig, prefix="safety_", skip=frozenset({"scales"}))
"""``--safety-clearance`` etc.: the safety layer's settings (``SafetyConfig``)."""


def _param(name: str, default: Any, annotation: Any) -> inspect.Parameter:
    return inspect.Parameter(name, inspect.Parameter.KEYWORD_ONLY, default=default, annotation=annotation)


def train_config_from(values: dict[str, Any], base: TrainConfig | None = None) -> TrainConfig:
    """``base`` (default ``TrainConfig()``) with the options the user set applied."""
    from services.marl.registry import BASELINES

    base = base or TrainConfig()
    if values.get("demo_controller") not in (None, *BASELINES):
        raise typer.BadParameter(
            f"{values['demo_controller']!r} is not one of {', '.join(BASELINES)}", param_hint="--demo-controller"
        )
    try:
        env = base.env.with_(**ENV_OPTIONS.changes(values))
        safety = dataclasses.replace(base.safety, **SAFETY_OPTIONS.changes(values))
        return base.with_(env=env, safety=safety, **TRAIN_OPTIONS.changes(values))
    except ValueError as exc:  # a range or a cross-field rule of the dataclasses
        raise typer.BadParameter(str(exc)) from exc


def _echo_json(data: dict[str, Any], as_json: bool) -> None:
    typer.echo(json.dumps(data, default=str) if as_json else json.dumps(data, indent=2, default=str))


_TRAIN_EXTRA = [
    _param(
        "spec",
        typer.Option(
            None,
            "--spec",
            help="A marl_spec (or a whole /v1/configure answer) as JSON; it sets the arms, layout, "
            "targets, rewards, observation radius, action mode and limits, horizon, seed and budget. "
            "Options given as well override it.",
        ),
        Path | None,
    ),
]


@app.command("train")
@with_options(TRAIN_OPTIONS, ENV_OPTIONS, SAFETY_OPTIONS, extra=_TRAIN_EXTRA)
def train_cmd(**values: Any) -> None:
    """Train one SAC on all agents' transitions; write the artifact under --out."""
    from tqdm import tqdm

    from services.marl.callbacks import ProgressCallback
    from services.marl.train import train

    base = None
    if values["spec"] is not None:
        from services.decomposition.marl_spec import build_train_config, load_spec

        base = build_train_config(load_spec(values["spec"]), out_dir=TrainConfig().out_dir)
    cfg = train_config_from(values, base)
    bar = tqdm(total=cfg.total_timesteps, unit="tr", dynamic_ncols=True)

    def report(p: dict[str, Any]) -> bool:
        bar.n = p["timesteps"]
        bar.set_postfix(
            succ=f"{p['success_rate']:.2f}",
            coll=f"{p['collision_rate']:.2f}",
            tol=f"{100 * p['tolerance']:.1f}cm",
        )
        bar.refresh()
        return True

    result = train(cfg, callback=ProgressCallback(report, total_timesteps=cfg.total_timesteps))
    bar.close()
    summary = result.to_dict()
    summary.pop("curve")
    summary["train_config"] = cfg.to_dict()
    (Path(cfg.out_dir) / "train_result.json").write_text(json.dumps(summary, indent=2, default=str))
    typer.echo(json.dumps(summary, indent=2, default=str))


_EVAL_EXTRA = [
    _param("policy", typer.Option(..., "--policy", help="Artifact dir, .json or .zip."), Path),
    _param("shuffle_seed", typer.Option(None, help="Evaluate on a shuffled layout."), int | None),
    _param(
        "render",
        typer.Option(None, help="PNG of the last episode's final poses; a path ending in .gif: the whole episode."),
        Path | None,
    ),
    _param(
        "safety_layer",
        typer.Option(
            None,
            "--safety-layer/--no-safety-layer",
            help="Run under the safety layer (the --safety-* settings) or without one "
            "(default: as the artifact's deployment records).",
        ),
        bool | None,
    ),
    _param("as_json", typer.Option(False, "--json", help="Print one JSON object."), bool),
]


def _safety_from(values: dict[str, Any], recorded: dict[str, Any] | None) -> SafetyConfig | None:
    """The layer asked for: ``--safety-layer`` with the ``--safety-*`` settings over the
    recorded (or default) ones, ``--no-safety-layer`` none, neither the recorded one."""
    on = values.get("safety_layer")
    changes = SAFETY_OPTIONS.changes(values)
    if on is False or (on is None and recorded is None and not changes):
        return None
    base = SafetyConfig.from_dict(recorded) if recorded else SafetyConfig()
    return dataclasses.replace(base, **changes)


@app.command("eval")
@with_options(EVAL_OPTIONS, EVAL_ENV_OPTIONS, SAFETY_OPTIONS, extra=_EVAL_EXTRA)
def eval_cmd(**values: Any) -> None:
    """Deterministic evaluation on seeded episodes never used in training.

    Environment options override the artifact's recorded environment (e.g.
    ``--target-distribution spread`` or ``--arms 5``).
    """
    if values["render"] is not None:
        os.environ.setdefault("MUJOCO_GL", "egl")
    from services.marl.artifact import load_policy_artifact
    from services.marl.evaluate import evaluate
    from services.marl.safety import deployed_safety
    from services.sim.scene import LayoutSpec

    ev = EvalConfig(**EVAL_OPTIONS.changes(values))
    meta = load_policy_artifact(values["policy"])[1]
    safety = _safety_from(values, deployed_safety(meta))
    overrides = EVAL_ENV_OPTIONS.changes(values)
    arms = overrides.pop("n_arms", None)
    shuffle = values["shuffle_seed"]
    layout = None
    if shuffle is not None:
        n = arms if arms is not None else int(meta["env_config"]["n_arms"])
        layout = LayoutSpec.compact(n).shuffled(shuffle)
        arms = n
    # --render x.gif records the whole last episode; any other path gets its final poses.
    gif = values["render"] is not None and Path(values["render"]).suffix.lower() == ".gif"
    report = evaluate(
        values["policy"],
        n_arms=arms,
        episodes=ev.episodes,
        seed=ev.seed,
        layout=layout,
        layout_name="compact" if layout is None else f"shuffled:{shuffle}",
        env_overrides=overrides or None,
        safety=safety,
        torch_threads=ev.torch_threads,
        render_png=None if gif else values["render"],
        render_gif=values["render"] if gif else None,
    )
    data = report.to_dict()
    if values["as_json"]:
        typer.echo(json.dumps(data))
        return
    for key in ("success_rate", "collision_rate", "mean_reach_rate", "success_rate_5cm"):
        typer.echo(f"{key:>20}: {data[key]:.3f}")
    typer.echo(f"{'per_arm_reach_rate':>20}: {data['per_arm_reach_rate']}")
    typer.echo(f"{'mean_steps_to_reach':>20}: {data['mean_steps_to_reach']}")
    typer.echo(f"{'safety_layer':>20}: {data['extra']['safety_layer']}")


_BASELINE_EXTRA = [
    _param(
        "kind",
        typer.Option(
            "prioritised",
            help="One of: " + ", ".join(f"{kind} ({mode} mode)" for kind, mode in BASELINE_MODES.items()) + ".",
        ),
        str,
    ),
    _param(
        "safety_layer",
        typer.Option(False, "--safety-layer/--no-safety-layer", help="Run under the safety layer."),
        bool,
    ),
    _param("as_json", typer.Option(False, "--json", help="Print one JSON object."), bool),
]


@app.command("baseline")
@with_options(EVAL_OPTIONS, ENV_OPTIONS, SAFETY_OPTIONS, extra=_BASELINE_EXTRA)
def baseline_cmd(**values: Any) -> None:
    """Evaluate a hand-written controller in the same harness as the policy.

    Each kind commands its own action mode (recorded with the whole env config).
    """
    from services.marl.evaluate import baseline_report
    from services.marl.registry import BASELINES
    from services.marl.safety import install_safety_layer
    from services.sim.env import MultiUR5Env

    kind = values["kind"]
    if kind not in BASELINES:
        raise typer.BadParameter(f"kind must be one of {', '.join(BASELINES)}")
    changes = ENV_OPTIONS.changes(values)
    if changes.get("action_mode", BASELINE_MODES[kind]) != BASELINE_MODES[kind]:
        raise typer.BadParameter(f"the {kind} baseline commands action mode {BASELINE_MODES[kind]}")
    env = MultiUR5Env(EnvConfig(**{**changes, "action_mode": BASELINE_MODES[kind]}))
    layer = install_safety_layer(env, _safety_from(values, None))
    ev = EvalConfig(**EVAL_OPTIONS.changes(values))
    report = baseline_report(env, kind, ev, layer)
    _echo_json(report.to_dict(), values["as_json"])


@app.command("export")
def export_cmd(
    policy: Path = typer.Option(..., "--policy", help="Artifact dir, .json or .zip."),
    onnx: Path = typer.Option(..., "--onnx", help="Where to write the actor as ONNX."),
) -> None:
    """Write the deterministic actor as ONNX (observation -> action in [-1, 1]).

    Prints the safety layer the policy is deployed with (its artifact's
    ``deployment.safety_layer``, every setting resolved), which a robot-side controller
    must run between the actor and the arms; ``null`` when it is deployed without one.
    """
    from services.marl.artifact import resolve_artifact
    from services.marl.onnx_export import export_onnx
    from services.marl.safety import deployed_safety

    path = export_onnx(policy, onnx)
    recorded = deployed_safety(json.loads(resolve_artifact(policy)[1].read_text(encoding="utf-8")))
    layer = None if recorded is None else SafetyConfig.from_dict(recorded).to_dict()
    typer.echo(json.dumps({"onnx": str(path), "safety_layer": layer}))
