"""Tiny-budget training smoke tests: artifact, cancel, callbacks, demonstrations,
flexibility, CLI, ONNX export."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import torch
from stable_baselines3.common.buffers import NStepReplayBuffer, ReplayBuffer
from typer.testing import CliRunner

from services.cli.marl import app
from services.marl.artifact import commit_policy, evaluation_record, load_policy_artifact
from services.marl.callbacks import ProgressCallback, TeamEpisodeMonitor, ToleranceCurriculum
from services.marl.config import CurriculumMetric, EvalConfig, SafetyConfig, TrainConfig
from services.marl.demonstrations import add_demonstrations
from services.marl.evaluate import decision_timing, evaluate
from services.marl.onnx_export import export_onnx, onnx_actions
from services.marl.train import BEST_DIR, TrainResult, make_model, train
from services.marl.vec_env import AgentSlotVecEnv
from services.sim.config import EnvConfig
from services.sim.env import MultiUR5Env


def tiny(out: Path, **kw: object) -> TrainConfig:
    base = TrainConfig(
        env=EnvConfig().with_(n_arms=2, horizon=20),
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
    assert meta["action_scaling"]["mode"] == "task"
    assert meta["action_scaling"]["unit_per_1"] == meta["env_config"]["max_flange_speed"]
    fields = {f["name"]: f for f in meta["observation_layout"]["fields"]}
    assert fields["neighbours"]["stop"] == meta["observation_space"]["shape"][0]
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


class _FakeVecEnv:
    """Just what the monitor and curriculum read: a settable tolerance."""

    def __init__(self) -> None:
        self.tolerance = 0.1

    def get_attr(self, name: str, indices: object = None) -> list[float]:
        return [getattr(self, name)]

    def env_method(self, name: str, value: float, indices: object = None) -> list[None]:
        self.tolerance = value
        return [None]


def _curriculum(metric: CurriculumMetric) -> tuple[ToleranceCurriculum, TeamEpisodeMonitor, _FakeVecEnv]:
    """A curriculum under its monitor, wired to a fake env, started at 10 cm."""
    curriculum = ToleranceCurriculum(start=0.1, final=0.02, factor=0.5, threshold=0.75, metric=metric)
    monitor = TeamEpisodeMonitor(4, every=1, callback=curriculum)
    venv = _FakeVecEnv()
    quiet = type("L", (), {"record": lambda self, *a, **k: None})()
    model = type("M", (), {"num_timesteps": 0, "get_env": lambda self: venv, "logger": quiet})()
    for cb in (monitor, curriculum):
        cb.model = model  # type: ignore[assignment]
    curriculum._on_training_start()
    return curriculum, monitor, venv


def test_monitor_feeds_its_curriculum_child_and_windows_per_tolerance() -> None:
    curriculum, monitor, venv = _curriculum("success")
    assert curriculum.parent is monitor
    for ok in (True, False, True):
        monitor.locals = {"dones": np.array([True]), "infos": [{"team_success": ok, "reached": ok}]}
        monitor._on_step()
        assert venv.tolerance == 0.1  # the window is not full before the fourth episode ...
    monitor.locals = {"dones": np.array([True]), "infos": [{"team_success": True}]}
    monitor._on_step()  # ... then 3 of the last 4 at 10 cm: shrink to 5 cm
    assert venv.tolerance == pytest.approx(0.05)
    assert monitor.success_rate == 0.0 and not monitor.full  # new tolerance, new window
    assert [t for _, t in curriculum.history] == [0.1, 0.05]


def test_reach_metric_shrinks_the_tolerance_while_the_team_still_fails() -> None:
    _, monitor, venv = _curriculum("reach")
    # Three of four arms reach, one fails: the team never succeeds, reach is 0.75.
    arms = [{"team_success": False, "reached": True}] * 3 + [{"team_success": False, "reached": False}]
    for k in range(4):
        assert venv.tolerance == 0.1, k  # not before the window is full
        monitor.locals = {"dones": np.array([True]), "infos": arms}
        monitor._on_step()
    assert not any(e.success for e in monitor.episodes)
    assert venv.tolerance == pytest.approx(0.05)


def test_demonstrations_fill_the_replay_buffer_with_successful_episodes() -> None:
    cfg = EnvConfig(n_arms=2, target_distribution="spread")
    env = MultiUR5Env(cfg)
    buffer = ReplayBuffer(5_000, env.observation_space("ur5_0"), env.action_space("ur5_0"), n_envs=2)
    info = add_demonstrations(buffer, cfg, controller="cylindrical", episodes=2, seed=0)
    assert info["episodes_stored"] == 2
    assert buffer.size() * 2 == info["transitions"]
    rewards = buffer.rewards[: buffer.size()]
    assert rewards.max() > 5.0  # the success bonus is in there


def test_onnx_export_matches_torch(trained: TrainResult, tmp_path: Path) -> None:
    path = export_onnx(trained.artifact_path, tmp_path / "actor.onnx")
    model, _ = load_policy_artifact(trained.artifact_path)
    obs = np.random.default_rng(0).normal(size=(1000, model.observation_space.shape[0])).astype(np.float32)
    torch_actions, _ = model.predict(obs, deterministic=True)
    assert np.max(np.abs(onnx_actions(path, obs) - torch_actions)) < 1e-5


def test_cli_export_onnx(trained: TrainResult, tmp_path: Path) -> None:
    res = CliRunner().invoke(
        app, ["export", "--policy", str(trained.artifact_path), "--onnx", str(tmp_path / "a.onnx")]
    )
    assert res.exit_code == 0, res.output
    assert (tmp_path / "a.onnx").stat().st_size > 1000
    assert json.loads(res.stdout)["safety_layer"] is None  # trained and deployed without the layer


def test_cli_options_come_from_the_dataclasses() -> None:
    from services.cli.marl import train_config_from

    assert train_config_from({}) == TrainConfig()
    changed = train_config_from({"n_arms": 3, "batch_size": 64, "target_distribution": "spread"})
    assert changed.env.n_arms == 3 and changed.batch_size == 64
    assert changed.env.target_distribution == "spread"
    res = CliRunner().invoke(app, ["train", "--help"], env={"COLUMNS": "300"})
    assert f"(default: {TrainConfig().batch_size})" in res.output
    assert f"(default: {EnvConfig().action_mode})" in res.output
    res = CliRunner().invoke(app, ["baseline", "--help"], env={"COLUMNS": "300"})
    assert f"(default: {EvalConfig().seed})" in res.output


def test_cli_baseline_records_mode_and_config() -> None:
    res = CliRunner().invoke(app, ["baseline", "--kind", "cylindrical", "--arms", "2", "--episodes", "2", "--json"])
    assert res.exit_code == 0, res.output
    data = json.loads(res.output)
    assert data["env_config"]["action_mode"] == "cylindrical"
    assert data["env_config"]["target_distribution"] == EnvConfig().target_distribution
    assert data["seed"] == EvalConfig().seed


def test_cli_eval_json(trained: TrainResult) -> None:
    threads = torch.get_num_threads()
    torch.set_num_threads(2)  # what a training or a caller may have left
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
    assert torch.get_num_threads() == EvalConfig().torch_threads == 1  # evaluated as deployed
    torch.set_num_threads(threads)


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


def test_training_with_arm_counts_drawn_per_episode(tmp_path: Path) -> None:
    """``min_arms``: 2 or 3 arms per episode on randomised layouts, demonstrations included
    (counted by the playing arms' transitions); the policy then runs on 4 arms."""
    env = EnvConfig().with_(n_arms=3, min_arms=2, layout_randomisation=True, target_distribution="spread")
    result = train(tiny(tmp_path / "run", env=env, demo_episodes=1, demo_controller="cylindrical"))
    demos = result.demonstrations
    assert demos is not None and demos["episodes_stored"] == 1 and demos["transitions"] > 0
    stored = result.stored_transitions
    assert stored is not None and 0 < stored < result.timesteps + demos["transitions"]  # idle slots stored nothing
    report = evaluate(result.artifact_path, n_arms=4, episodes=2, seed=10_000)
    assert len(report.to_dict()["per_arm_reach_rate"]) == 4


def test_n_step_returns_use_sb3s_n_step_buffer_and_train(tmp_path: Path) -> None:
    cfg = tiny(tmp_path, n_steps=3, total_timesteps=300, checkpoint_every=0, tensorboard=False)
    venv = AgentSlotVecEnv(MultiUR5Env(cfg.env.with_(seed=0)), seed=0)
    buffer = make_model(cfg, venv).replay_buffer
    assert isinstance(buffer, NStepReplayBuffer) and buffer.n_steps == 3 and buffer.gamma == cfg.gamma
    assert train(cfg).timesteps >= 300
    with pytest.raises(ValueError, match="n_steps"):
        make_model(cfg.with_(env=cfg.env.with_(layout_randomisation=True, min_arms=1)), venv)


def test_cli_rejects_an_unknown_demonstration_controller_before_any_work(tmp_path: Path) -> None:
    result = CliRunner().invoke(app, ["train", "--demo-controller", "nope", "--out", str(tmp_path / "run")])
    assert result.exit_code == 2
    assert "planned" in result.output and "nope" in result.output
    assert not (tmp_path / "run").exists()


def test_a_policy_trained_under_the_safety_layer_is_evaluated_under_it(tmp_path: Path) -> None:
    result = train(tiny(tmp_path / "safe", safety_layer=True, safety=SafetyConfig(clearance=0.03)))
    meta = json.loads(Path(result.artifact_path).read_text())
    assert meta["deployment"]["safety_layer"]["clearance"] == 0.03
    deployed = evaluate(result.artifact_path, episodes=2)
    assert deployed.extra["safety_layer"]["clearance"] == 0.03
    assert deployed.extra["safety_stats"]["steps"] > 0
    assert evaluate(result.artifact_path, episodes=2, safety=None).extra["safety_layer"] is None
    res = CliRunner().invoke(
        app, ["eval", "--policy", str(result.artifact_path), "--episodes", "1", "--no-safety-layer", "--json"]
    )
    assert res.exit_code == 0, res.output
    assert json.loads(res.output)["extra"]["safety_layer"] is None
    res = CliRunner().invoke(
        app, ["eval", "--policy", str(result.artifact_path), "--episodes", "1", "--safety-clearance", "0.05", "--json"]
    )
    assert json.loads(res.output)["extra"]["safety_layer"]["clearance"] == 0.05


def test_a_policy_without_a_recorded_layer_runs_without_one_unless_asked(trained: TrainResult) -> None:
    meta = json.loads(Path(trained.artifact_path).read_text())
    assert meta["deployment"] == {"safety_layer": None}
    assert evaluate(trained.artifact_path, episodes=1).extra["safety_layer"] is None
    res = CliRunner().invoke(
        app, ["eval", "--policy", str(trained.artifact_path), "--episodes", "1", "--safety-layer", "--json"]
    )
    assert json.loads(res.output)["extra"]["safety_layer"] == SafetyConfig().to_dict()


def test_cli_baseline_ompl_is_labelled_centralised_and_privileged_and_takes_the_layer() -> None:
    res = CliRunner().invoke(
        app, ["baseline", "--kind", "ompl", "--episodes", "1", "--seed", "10006", "--safety-layer", "--json"]
    )
    assert res.exit_code == 0, res.output
    data = json.loads(res.output)
    assert data["env_config"]["action_mode"] == "joint"
    assert data["extra"]["privileged"] and data["extra"]["centralised"]
    assert data["extra"]["safety_layer"] == SafetyConfig().to_dict()
    assert data["extra"]["planning"]["all"]["episodes"] == 1


def test_ompl_demonstrations_are_relabelled_for_a_task_mode_policy() -> None:
    cfg = EnvConfig(n_arms=2, target_distribution="spread")
    venv = AgentSlotVecEnv(MultiUR5Env(cfg), seed=0)
    model = make_model(tiny(Path("var/unused"), env=cfg, tensorboard=False), venv)
    assert model.replay_buffer is not None
    out = add_demonstrations(model.replay_buffer, cfg, controller="ompl", episodes=1, seed=10_000)
    assert out["action_mode"] == "joint" and out["relabelled_to"] == "task"
    assert out["episodes_stored"] == 1
    stored = model.replay_buffer.actions[: model.replay_buffer.pos]
    assert stored.shape[-1] == 3 and np.abs(stored).max() <= 1.0


def test_a_committed_policy_carries_its_evaluation_and_deployment(trained: TrainResult, tmp_path: Path) -> None:
    report = evaluate(trained.artifact_path, episodes=2, safety=SafetyConfig()).to_dict()
    record = evaluation_record(report, holdout=None, results_json="results.json")
    assert record["target_distribution"] == "contested" and record["n_arms"] == 2
    assert {"episodes", "seed", "success_rate", "collision_rate"} <= set(record)
    out = commit_policy(trained.artifact_path, tmp_path / "committed", record)
    meta = json.loads(out.read_text())
    assert meta["evaluation"] == record
    assert meta["deployment"]["safety_layer"] == SafetyConfig().to_dict()
    _, loaded = load_policy_artifact(out)  # the zip's digest still holds
    assert evaluate(out, episodes=1).extra["safety_layer"] == SafetyConfig().to_dict()


def test_the_deployed_look_ahead_is_the_recorded_prediction(trained: TrainResult, tmp_path: Path) -> None:
    """A policy committed with the kinematic layer runs under it everywhere the deployment is
    read: the evaluation, the decision timing and the ONNX export's report, all from the
    one recorded ``SafetyConfig.prediction``."""
    kinematic = SafetyConfig(prediction="kinematic")
    report = evaluate(trained.artifact_path, episodes=1, safety=kinematic).to_dict()
    record = evaluation_record(report, holdout=None, results_json="results.json")
    out = commit_policy(trained.artifact_path, tmp_path / "committed", record)
    assert json.loads(out.read_text())["deployment"]["safety_layer"] == kinematic.to_dict()
    assert evaluate(out, episodes=1).extra["safety_layer"] == kinematic.to_dict()
    assert evaluate(out, episodes=1, safety=None).extra["safety_layer"] is None
    assert decision_timing(out, seed=10_000, steps=5)["prediction"] == "kinematic"
    res = CliRunner().invoke(app, ["export", "--policy", str(out.parent), "--onnx", str(tmp_path / "a.onnx")])
    assert res.exit_code == 0, res.output
    assert json.loads(res.stdout)["safety_layer"] == kinematic.to_dict()


def test_each_periodic_eval_writes_the_curve_and_the_best_artifact(tmp_path: Path) -> None:
    """A run stopped at any point leaves ``eval_curve.json`` and the best policy so far."""
    cfg = tiny(
        tmp_path,
        total_timesteps=600,
        eval_every=200,
        eval_episodes=1,
        target_success_rate=None,
        checkpoint_every=0,
        tensorboard=False,
    )
    result = train(cfg)
    rows = json.loads((tmp_path / "eval_curve.json").read_text())
    assert rows == result.eval_curve and len(rows) == 3
    best = tmp_path / BEST_DIR / "policy.json"
    meta = json.loads(best.read_text())
    scores = [r["success_rate"] - r["collision_rate"] for r in rows]
    assert meta["metrics"]["periodic_eval"]["success_rate"] - meta["metrics"]["periodic_eval"]["collision_rate"] == max(
        scores
    )
    assert meta["metrics"]["periodic_eval"]["timesteps"] == rows[scores.index(max(scores))]["timesteps"]
    assert evaluate(best, episodes=1, seed=10_000).episodes == 1
