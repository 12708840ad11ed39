"""The marl_spec contract: EnvConfig / TrainConfig built from it; the round trip through training."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest
from fastapi.testclient import TestClient
from typer.testing import CliRunner

from services.decomposition.marl_spec import MarlSpec, build_env_config, build_train_config, config_hash
from services.decomposition.models import PARAPHRASE_EXAMPLE

SPEC = {
    "resource": "resource:ur5",
    "n_agents": 3,
    "observation": {"radius_m": 0.85},
    "action": {"dof": 6, "mode": "joint", "joint_range_deg": 360.0, "max_speed_deg_s": 180.0},
    "reward": {"group": 2.0, "individual": 1.0, "penalty": 12.0},
    "layout": {"spacing_m": 1.2},
    "horizon": 50,
    "tolerance_m": 0.03,
    "budget": {"total_timesteps": 1000, "seed": 3},
}


def test_env_and_train_config_from_a_spec(tmp_path: Path) -> None:
    from services.sim.config import EnvConfig

    spec = MarlSpec.model_validate(SPEC)
    env = build_env_config(spec)
    base = EnvConfig()
    assert env.n_arms == 3 and env.action_mode == "joint" and env.obs_radius == 0.85
    assert env.horizon == 50 and env.tolerance == 0.03 and env.w_collision == 12.0
    assert env.w_group == 2.0 * base.w_group and env.w_success == 2.0 * base.w_success
    assert env.w_progress == base.w_progress
    layout = env.resolved_layout()
    assert layout.n_arms == 3
    assert env.extra["config_hash"] == config_hash(spec)
    train = build_train_config(spec, out_dir=tmp_path)
    assert train.total_timesteps == 1000 and train.seed == 3 and train.env.n_arms == 3


def test_hash_ignores_budget_and_provenance() -> None:
    a = MarlSpec.model_validate(SPEC)
    b = a.model_copy(update={"budget": a.budget.model_copy(update={"seed": 9}), "provenance": {"x": "y"}})
    c = a.model_copy(update={"n_agents": 4})
    assert config_hash(a) == config_hash(b) != config_hash(c)


@pytest.mark.slow
def test_round_trip_post_a_task_and_train_from_its_spec(dec_api: TestClient, tmp_path: Path) -> None:
    """POST /v1/configure, take marl_spec, train a tiny budget with `ikg marl train --spec`."""
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    from services.cli.main import app

    body = dec_api.post("/v1/configure", json=PARAPHRASE_EXAMPLE).json()
    body["marl_spec"]["budget"]["total_timesteps"] = 600
    path = tmp_path / "configure.json"
    path.write_text(json.dumps(body))
    out = tmp_path / "run"
    args = ["marl", "train", "--spec", str(path), "--out", str(out), "--no-tensorboard", "--target-success", "0"]
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 0, result.output
    summary = json.loads((out / "train_result.json").read_text())
    meta = json.loads(Path(summary["artifact_path"]).read_text())
    env = meta["env_config"]
    assert env["n_arms"] == 3 and env["obs_radius"] == body["marl_spec"]["observation"]["radius_m"]
    assert env["w_collision"] == body["marl_spec"]["reward"]["penalty"]
    assert env["extra"]["config_hash"] == body["config_hash"]
    assert meta["train_config"]["total_timesteps"] == 600
