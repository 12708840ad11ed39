"""``ikg marl``: train, evaluate and benchmark shared-parameter SAC (Algorithm 2)."""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import typer

app = typer.Typer(no_args_is_help=True, help="Train and evaluate shared-parameter SAC.")


@app.command("train")
def train_cmd(
    out: Path = typer.Option(..., "--out", help="Run directory, e.g. runs/<name>."),
    arms: int = typer.Option(4, "--arms", min=1, max=30),
    timesteps: int = typer.Option(400_000, "--timesteps", help="Agent transitions."),
    seed: int = typer.Option(0, "--seed"),
    action_mode: str = typer.Option("task", help="joint | task (Cartesian, learned fastest) | cylindrical"),
    target_success: float = typer.Option(0.97, help="Early-stop rolling success (<=0: off)."),
    curriculum: bool = typer.Option(True, help="Shrink the tolerance from 10 cm."),
    init_policy: Path | None = typer.Option(None, help="Artifact to fine-tune from."),
    threads: int = typer.Option(1, help="torch.set_num_threads"),
    batch_size: int = typer.Option(512),
    train_freq: int = typer.Option(1, help="Vector steps per update phase."),
    gradient_steps: int = typer.Option(1),
    tensorboard: bool = typer.Option(True),
    spec: Path | None = typer.Option(
        None,
        "--spec",
        help="A marl_spec (or a whole /v1/configure answer) as JSON; it sets the arms, layout, targets, "
        "rewards, observation radius, action mode and limits, horizon, seed and budget.",
    ),
) -> None:
    """Train one SAC on all agents' transitions; write the artifact under --out."""
    from tqdm import tqdm

    from services.marl.callbacks import ProgressCallback
    from services.marl.config import TrainConfig, default_env
    from services.marl.train import train

    if action_mode not in ("joint", "task", "cylindrical"):
        raise typer.BadParameter("action mode must be joint, task or cylindrical")
    common = {
        "target_success_rate": target_success if target_success > 0 else None,
        "curriculum": curriculum,
        "init_policy": init_policy,
        "torch_threads": threads,
        "batch_size": batch_size,
        "train_freq": train_freq,
        "gradient_steps": gradient_steps,
        "tensorboard": tensorboard,
    }
    if spec is not None:
        from services.decomposition.marl_spec import build_train_config, load_spec

        cfg = build_train_config(load_spec(spec), out_dir=out, **common)
        timesteps = cfg.total_timesteps
    else:
        cfg = TrainConfig(
            env=default_env().with_(n_arms=arms, action_mode=action_mode),
            total_timesteps=timesteps,
            seed=seed,
            out_dir=out,
            **common,  # type: ignore[arg-type]
        )
    bar = tqdm(total=timesteps, unit="tr", dynamic_ncols=True)

    def report(p: dict[str, Any]) -> bool:
        bar.n = p["timesteps"]
        bar.set_postfix(
            succ=f"{p['success_rate']:.2f}",
            coll=f"{p['collision_rate']:.2f}",
            tol=f"{100 * p['tolerance']:.1f}cm",
        )
        bar.refresh()
        return True

    result = train(cfg, callback=ProgressCallback(report, total_timesteps=timesteps, every=1000))
    bar.close()
    summary = result.to_dict()
    summary.pop("curve")
    (Path(out) / "train_result.json").write_text(json.dumps(summary, indent=2))
    typer.echo(json.dumps(summary, indent=2))


@app.command("eval")
def eval_cmd(
    policy: Path = typer.Option(..., "--policy", help="Artifact dir, .json or .zip."),
    arms: int = typer.Option(4, "--arms", min=1, max=30),
    episodes: int = typer.Option(100, "--episodes", min=1),
    seed: int = typer.Option(10_000, "--seed", help="First evaluation seed."),
    tolerance: float | None = typer.Option(None, help="Override the reach tolerance (m)."),
    shuffle_seed: int | None = typer.Option(None, help="Evaluate on a shuffled layout."),
    render: Path | None = typer.Option(None, help="PNG of the last episode's final poses."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON object."),
) -> None:
    """Deterministic evaluation on seeded episodes never used in training."""
    if render is not None:
        os.environ.setdefault("MUJOCO_GL", "egl")
    from services.marl.evaluate import evaluate
    from services.sim.scene import LayoutSpec

    layout = None if shuffle_seed is None else LayoutSpec.compact(arms).shuffled(shuffle_seed)
    report = evaluate(
        policy,
        n_arms=arms,
        episodes=episodes,
        seed=seed,
        layout=layout,
        layout_name="compact" if layout is None else f"shuffled:{shuffle_seed}",
        tolerance=tolerance,
        render_png=render,
    )
    data = report.to_dict()
    if as_json:
        typer.echo(json.dumps(data))
        return
    for key in ("success_rate", "collision_rate", "mean_reach_rate", "success_rate_5cm"):
        typer.echo(f"{key:>20}: {data[key]:.3f}")
    typer.echo(f"{'per_arm_reach_rate':>20}: {data['per_arm_reach_rate']}")
    typer.echo(f"{'mean_steps_to_reach':>20}: {data['mean_steps_to_reach']}")


@app.command("baseline")
def baseline_cmd(
    arms: int = typer.Option(4, "--arms", min=1, max=30),
    episodes: int = typer.Option(100, "--episodes", min=1),
    seed: int = typer.Option(10_000, "--seed"),
    kind: str = typer.Option("scripted", help="scripted (joint IK) | pcontrol (task space)"),
    as_json: bool = typer.Option(False, "--json"),
) -> None:
    """Evaluate a hand-written controller in the same harness as the policy."""
    from services.marl.baselines import ScriptedIKController, TaskSpacePController
    from services.marl.config import default_env
    from services.marl.evaluate import run_episodes
    from services.sim.env import MultiUR5Env

    if kind == "scripted":
        env = MultiUR5Env(default_env().with_(n_arms=arms, action_mode="joint"))
        ctrl: Any = ScriptedIKController(env)
    elif kind == "pcontrol":
        env = MultiUR5Env(default_env().with_(n_arms=arms))
        ctrl = TaskSpacePController(env)
    else:
        raise typer.BadParameter("kind must be scripted or pcontrol")
    report = run_episodes(env, ctrl, episodes=episodes, seed=seed, controller_name=kind)
    typer.echo(json.dumps(report.to_dict()) if as_json else json.dumps(report.to_dict(), indent=2))
