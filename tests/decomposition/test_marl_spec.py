"""The marl_spec contract: EnvConfig / TrainConfig built from it; the round trip through training."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest
from fastapi.testclient import TestClient
from typer.testing import CliRunner

from services.decomposition.marl_spec import (
    MarlSpec,
    ObservationSpec,
    RewardSpec,
    build_env_config,
    build_train_config,
    config_hash,
)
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


CONFIGURATION_FIELDS = {
    "n_agents": (MarlSpec, "n_agents"),
    "horizon": (MarlSpec, "horizon"),
    "tolerance_m": (MarlSpec, "tolerance_m"),
    "observation_radius_m": (ObservationSpec, "radius_m"),
    "reward_individual_weight": (RewardSpec, "individual"),
    "reward_group_weight": (RewardSpec, "group"),
    "collision_penalty": (RewardSpec, "penalty"),
}
"""A Configuration node's property -> the marl_spec field spec_builder fills from it."""


def _bounds(metadata: list[object]) -> dict[str, float]:
    names = {"ge": "minimum", "gt": "exclusive_minimum", "le": "maximum"}
    return {names[k]: float(getattr(m, k)) for m in metadata for k in names if hasattr(m, k)}


@pytest.mark.parametrize("prop", sorted(CONFIGURATION_FIELDS))
def test_the_ontology_admits_only_configurations_that_build_a_spec(prop: str) -> None:
    """What ingest accepts for a Configuration is what the marl_spec accepts: a stored value
    outside it would make /v1/configure fail on a graph the service itself validated."""
    from services.ontology import get_ontology

    spec = get_ontology().labels["Configuration"].properties[prop]
    model, field = CONFIGURATION_FIELDS[prop]
    stated = {k: getattr(spec, k) for k in ("minimum", "exclusive_minimum", "maximum") if getattr(spec, k) is not None}
    assert stated == _bounds(model.model_fields[field].metadata)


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


def test_one_hash_the_spec_the_job_and_the_environment_share() -> None:
    """The marl_spec's hash is the hash of the environment it trains in, and a job made
    from that spec (``POST /v1/jobs`` with ``marl_spec``) carries the same one."""
    from services.jobs.models import JobCreate
    from services.jobs.spec import TrainingSpec, env_fields

    for update in (
        {},
        {"n_agents": 1},
        {"targets": {"distribution": "spread"}},
        {"action": {**SPEC["action"], "mode": "cylindrical"}},
    ):
        spec = MarlSpec.model_validate({**SPEC, **update})
        assert config_hash(spec) == build_env_config(spec).config_hash()
        assert TrainingSpec(env=env_fields(spec)).config_hash() == config_hash(spec)
        job = JobCreate.model_validate({"marl_spec": spec.model_dump(mode="json")})
        assert job.spec.config_hash() == config_hash(spec)
        assert (job.budget.timesteps, job.seed, job.resource_ids) == (1000, 3, ["resource:ur5"])


def test_a_job_takes_the_environment_once() -> None:
    from pydantic import ValidationError

    from services.jobs.models import JobCreate

    with pytest.raises(ValidationError, match="given twice"):
        JobCreate.model_validate({"marl_spec": SPEC, "spec": {"env": {"n_arms": 2}}})
    job = JobCreate.model_validate({"marl_spec": SPEC, "budget": {"timesteps": 50}, "seed": 1})
    assert (job.budget.timesteps, job.seed) == (50, 1)


def test_spec_defaults_are_the_trainers() -> None:
    """A spec states no default of its own: each is EnvConfig's or TrainConfig's."""
    from services.decomposition.marl_spec import ActionSpec, BudgetModel, RewardSpec, TargetModel
    from services.marl.config import TrainConfig
    from services.sim.config import EnvConfig

    env, train = EnvConfig(), TrainConfig()
    assert (MarlSpec.DEFAULT_HORIZON, MarlSpec.DEFAULT_TOLERANCE_M) == (env.horizon, env.tolerance)
    assert (ActionSpec.DEFAULT_MODE, RewardSpec.DEFAULT_PENALTY) == (env.action_mode, env.w_collision)
    t = TargetModel()
    assert (t.distribution, t.min_radius_m, t.max_radius_m, t.min_height_m, t.min_separation_m) == (
        env.target_distribution,
        env.target_min_radius,
        env.target_max_radius,
        env.target_min_height,
        env.target_min_separation,
    )
    assert (BudgetModel().total_timesteps, BudgetModel().seed) == (train.total_timesteps, train.seed)


def test_one_action_mode_vocabulary_from_the_ontology() -> None:
    """Graph -> simulator -> graph is the identity, over exactly the ontology's terms."""
    from typing import get_args

    from services.decomposition.marl_spec import GRAPH_ACTION_MODES, SIM_ACTION_MODES
    from services.ontology.model import get_ontology
    from services.sim.config import ActionMode

    terms = get_ontology().labels["Configuration"].properties["action_mode"].enum
    assert set(GRAPH_ACTION_MODES) == set(terms or ()) and set(SIM_ACTION_MODES) == set(get_args(ActionMode))
    assert all(GRAPH_ACTION_MODES[SIM_ACTION_MODES[mode]] == mode for mode in SIM_ACTION_MODES)
    assert SIM_ACTION_MODES["cylindrical"] == "cylindrical" and SIM_ACTION_MODES["task"] == "task_space"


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
