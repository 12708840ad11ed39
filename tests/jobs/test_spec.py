"""Training specs: the canonical configuration hash and what a request may not set."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from pydantic import ValidationError

from services.core.settings import REPO_ROOT
from services.jobs.spec import Budget, TrainingSpec
from services.sim.config import EnvConfig
from services.sim.scene import LayoutSpec


def test_hash_ignores_seed_provenance_and_explicit_default_layout() -> None:
    base = TrainingSpec(env={"n_arms": 4}).config_hash()
    env = TrainingSpec().env_config()
    assert env.with_(seed=7, extra={"from": "graph"}).config_hash() == base
    assert env.with_(layout=LayoutSpec.compact(4)).config_hash() == base
    assert TrainingSpec(env={"n_arms": 3}).config_hash() != base
    assert TrainingSpec(env={"tolerance": 0.05}).config_hash() != base


def test_a_record_older_than_target_distribution_keeps_the_spread_targets_it_was_trained_on() -> None:
    """policy.json of ur5x4 predates ``target_distribution``: it was trained on spread
    targets, so it hashes like the default spec on spread targets, not like today's default."""
    meta = json.loads((REPO_ROOT / "bench/results/policies/ur5x4/policy.json").read_text())
    assert "target_distribution" not in meta["env_config"]
    recorded = EnvConfig.from_dict(meta["env_config"])
    assert recorded.target_distribution == "spread"
    assert recorded.config_hash() == TrainingSpec(env={"target_distribution": "spread"}).config_hash()
    assert recorded.config_hash() != TrainingSpec().config_hash()


def test_a_newer_record_keeps_its_own_distribution() -> None:
    meta = json.loads((REPO_ROOT / "bench/results/policies/ur5x4_contested/policy.json").read_text())
    assert EnvConfig.from_dict(meta["env_config"]).target_distribution == "contested"


@pytest.mark.parametrize(
    "spec",
    [
        {"train": {"out_dir": "/tmp/x"}},
        {"train": {"init_policy": "/tmp/evil.zip"}},
        {"train": {"device": "cuda"}},
        {"env": {"seed": 1}},
        {"env": {"n_arms": "four"}},
        {"env": {"action_mode": "teleport"}},
        {"surprise": 1},
        {"evaluation": {"episodes": 0}},
        {"evaluation": {"holdout_episodes": 5}},
        {"final_eval_episodes": 20},
    ],
)
def test_rejected(spec: dict) -> None:
    with pytest.raises(ValidationError):
        TrainingSpec.model_validate(spec)


def test_train_config_applies_budget_and_worker_paths(tmp_path: Path) -> None:
    spec = TrainingSpec(env={"n_arms": 2}, train={"batch_size": 64})
    cfg = spec.train_config(out_dir=tmp_path, seed=5, budget=Budget(timesteps=123), torch_threads=1)
    assert (cfg.total_timesteps, cfg.seed, cfg.batch_size, cfg.out_dir, cfg.env.n_arms) == (123, 5, 64, tmp_path, 2)
    assert cfg.init_policy is None


def test_every_algorithm_2_option_is_settable_and_only_worker_fields_are_not() -> None:
    from dataclasses import fields

    from services.jobs.spec import TRAIN_FIELDS, TRAIN_NOT_SETTABLE
    from services.marl.config import TrainConfig

    assert {"n_steps", "curriculum_metric", "demo_episodes", "demo_controller", "safety_layer"} <= TRAIN_FIELDS
    assert TRAIN_FIELDS | TRAIN_NOT_SETTABLE == {f.name for f in fields(TrainConfig)}
    spec = TrainingSpec(train={"n_steps": 3, "curriculum_metric": "reach", "demo_episodes": 2})
    cfg = spec.train_config(out_dir=Path(), seed=0, budget=Budget(), torch_threads=1)
    assert (cfg.n_steps, cfg.curriculum_metric, cfg.demo_episodes) == (3, "reach", 2)


def test_the_final_evaluation_is_evalconfig() -> None:
    from services.marl.config import EvalConfig

    assert TrainingSpec().eval_config() == EvalConfig()
    assert TrainingSpec(evaluation={"episodes": 7}).eval_config() == EvalConfig(episodes=7)
