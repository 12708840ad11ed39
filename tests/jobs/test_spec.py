"""Training specs: the canonical configuration hash and what a request may not set."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from pydantic import ValidationError

from services.core.settings import REPO_ROOT
from services.jobs.spec import Budget, TrainingSpec, config_hash
from services.sim.config import EnvConfig
from services.sim.scene import LayoutSpec


def test_hash_ignores_seed_provenance_and_explicit_default_layout() -> None:
    base = TrainingSpec(env={"n_arms": 4}).config_hash()
    env = TrainingSpec().env_config()
    assert config_hash(env.with_(seed=7, extra={"from": "graph"})) == base
    assert config_hash(env.with_(layout=LayoutSpec.compact(4))) == base
    assert TrainingSpec(env={"n_arms": 3}).config_hash() != base
    assert TrainingSpec(env={"tolerance": 0.05}).config_hash() != base


def test_committed_policy_hashes_like_the_default_spec() -> None:
    meta = json.loads((REPO_ROOT / "bench/results/policies/ur5x4/policy.json").read_text())
    assert config_hash(EnvConfig.from_dict(meta["env_config"])) == TrainingSpec().config_hash()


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
