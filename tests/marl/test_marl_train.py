"""Tiny-budget training smoke tests: artifact, cancel, flexibility, CLI."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from services.cli.marl import app
from services.marl.artifact import load_policy_artifact
from services.marl.callbacks import EpisodeStats, ProgressCallback
from services.marl.config import TrainConfig, default_env
from services.marl.evaluate import evaluate
from services.marl.train import TrainResult, train


def tiny(out: Path, **kw: object) -> TrainConfig:
    base = TrainConfig(
        env=default_env().with_(n_arms=2, horizon=20),
        total_timesteps=400,
        seed=3,
        out_dir=out,
        learning_starts=100,
        batch_size=32,
        buffer_size=2_000,
        net_arch=(32, 32),
        checkpoint_every=200,
        report_every=50,
        success_window=2,
    )
    return base.with_(**kw)


@pytest.fixture(scope="module")
def trained(tmp_path_factory: pytest.TempPathFactory) -> TrainResult:
    reports: list[dict[str, float]] = []

    def report(p: dict[str, float]) -> bool:
        reports.append(p)
        return True

    out = tmp_path_factory.mktemp("run")
    result = train(tiny(out), callback=ProgressCallback(report, every=100))
    assert reports and reports[-1]["timesteps"] >= 300
    assert {"eta_s", "success_rate", "fraction", "tolerance"} <= set(reports[-1])
    return result


def test_train_writes_artifact_with_metadata(trained: TrainResult) -> None:
    assert trained.timesteps == 400 and not trained.cancelled
    model, meta = load_policy_artifact(trained.artifact_path)
    assert meta["seed"] == 3
    assert meta["observation_space"]["shape"] == list(model.observation_space.shape)
    assert meta["action_space"]["shape"] == [3]
    assert len(meta["sha256"]) == 64
    assert {"torch", "stable_baselines3", "mujoco"} <= set(meta["versions"])
    assert TrainConfig.from_dict(meta["train_config"]).to_dict() == meta["train_config"]
    out = Path(trained.artifact_path).parent
    assert (out / "checkpoints").is_dir() and any((out / "checkpoints").iterdir())
    assert (out / "tb").is_dir()
    assert trained.curve_png is not None and trained.curve_png.exists()


def test_tampered_artifact_is_refused(trained: TrainResult, tmp_path: Path) -> None:
    src = Path(trained.artifact_path)
    for suffix in (".json", ".zip"):
        (tmp_path / f"policy{suffix}").write_bytes(src.with_suffix(suffix).read_bytes())
    with (tmp_path / "policy.zip").open("ab") as fh:
        fh.write(b"x")
    with pytest.raises(ValueError, match="sha256"):
        load_policy_artifact(tmp_path / "policy.json")


def test_eval_on_other_arm_counts_without_retraining(trained: TrainResult) -> None:
    for n in (1, 3):
        report = evaluate(trained.artifact_path, n_arms=n, episodes=2, seed=10_000)
        data = report.to_dict()
        assert len(data["per_arm_reach_rate"]) == n
        for key in ("success_rate", "collision_rate", "mean_steps_to_reach"):
            assert key in data
        assert 0.0 <= data["success_rate"] <= 1.0


def test_eval_is_deterministic(trained: TrainResult) -> None:
    a = evaluate(trained.artifact_path, n_arms=2, episodes=2, seed=10_000)
    b = evaluate(trained.artifact_path, n_arms=2, episodes=2, seed=10_000)
    assert a.mean_final_distance == b.mean_final_distance


def test_progress_callback_cancels_cleanly(tmp_path: Path) -> None:
    result = train(
        tiny(tmp_path, total_timesteps=2_000, checkpoint_every=0, tensorboard=False),
        callback=ProgressCallback(lambda p: p["timesteps"] < 200, every=100),
    )
    assert result.cancelled
    assert result.timesteps < 400
    assert Path(result.artifact_path).exists()


def test_episode_stats_rates() -> None:
    stats = EpisodeStats(window=4)
    for ok in (True, False, True, True):
        stats.record([{"team_success": ok, "team_collision": not ok, "reached": ok}])
    assert stats.full
    assert stats.success_rate == pytest.approx(0.75)
    assert stats.collision_rate == pytest.approx(0.25)


def test_cli_eval_json(trained: TrainResult) -> None:
    res = CliRunner().invoke(
        app,
        [
            "eval",
            "--policy",
            str(trained.artifact_path),
            "--arms",
            "2",
            "--episodes",
            "2",
            "--json",
        ],
    )
    assert res.exit_code == 0, res.output
    data = json.loads(res.output)
    assert {"success_rate", "collision_rate", "per_arm_reach_rate", "mean_steps_to_reach"} <= set(data)


def test_cli_train_smoke(tmp_path: Path) -> None:
    res = CliRunner().invoke(
        app,
        [
            "train",
            "--arms",
            "2",
            "--timesteps",
            "300",
            "--seed",
            "1",
            "--out",
            str(tmp_path / "r"),
            "--no-tensorboard",
            "--batch-size",
            "32",
        ],
    )
    assert res.exit_code == 0, res.output
    summary = json.loads((tmp_path / "r" / "train_result.json").read_text())
    assert summary["timesteps"] == 300


def test_periodic_eval_drives_early_stop(tmp_path: Path) -> None:
    result = train(
        tiny(
            tmp_path,
            total_timesteps=2_000,
            eval_every=200,
            eval_episodes=1,
            target_success_rate=0.0,
            max_collision_rate=1.0,
            checkpoint_every=0,
            tensorboard=False,
        )
    )
    assert result.stopped_early
    assert result.timesteps == 200
    assert result.eval_success_rate is not None
    assert len(result.eval_curve) == 1
