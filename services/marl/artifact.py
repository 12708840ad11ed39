"""Policy artifact: the SB3 zip plus JSON metadata (paper section 4, Step 4 packaging).

The metadata carries the configuration, observation/action spec, metrics, seed,
library versions and the zip's sha256, so the graph's Policy node can point at a file
whose integrity is checked on load.
"""

from __future__ import annotations

import hashlib
import json
import platform
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import gymnasium as gym
import mujoco
import numpy as np
import pettingzoo
import stable_baselines3
import torch
from stable_baselines3 import SAC

from services.sim.config import EnvConfig
from services.sim.observation import POSITION_SCALE, layout_table
from services.sim.ur5 import MAX_JOINT_SPEED

FORMAT_VERSION = 3
"""2: adds ``observation_layout`` and ``action_scaling``; 3: adds ``deployment`` (the
safety layer the policy runs under, or ``None``; records without it run without one)."""


def sha256_file(path: Path) -> str:
    digest = hashlib.sha256()
    with Path(path).open("rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 20), b""):
            digest.update(chunk)
    return digest.hexdigest()


def versions() -> dict[str, str]:
    return {
        "python": platform.python_version(),
        "torch": torch.__version__,
        "stable_baselines3": stable_baselines3.__version__,
        "mujoco": mujoco.__version__,
        "gymnasium": gym.__version__,
        "pettingzoo": pettingzoo.__version__,
        "numpy": np.__version__,
    }


def _space(space: gym.spaces.Space[Any]) -> dict[str, Any]:
    assert isinstance(space, gym.spaces.Box)
    return {
        "type": "Box",
        "shape": list(space.shape),
        "low": float(np.min(space.low)),
        "high": float(np.max(space.high)),
        "dtype": str(space.dtype),
    }


def action_scaling(env_config: dict[str, Any]) -> dict[str, Any]:
    """What an action component of +-1 commands in the artifact's action mode."""
    cfg = EnvConfig.from_dict(env_config)
    if cfg.action_mode == "joint":
        return {"mode": "joint", "components": ["qdot_1..6"], "unit_per_1": MAX_JOINT_SPEED, "unit": "rad/s"}
    if cfg.action_mode == "task":
        return {
            "mode": "task",
            "components": ["vx", "vy", "vz"],
            "frame": "arm base",
            "unit_per_1": cfg.max_flange_speed,
            "unit": "m/s",
            "to_joints": f"damped least squares, damping {cfg.dls_damping}, joint speeds "
            f"scaled down together to at most {MAX_JOINT_SPEED:.4f} rad/s",
        }
    return {
        "mode": "cylindrical",
        "components": ["radial", "pan_rate", "vertical"],
        "frame": "arm base, cylindrical",
        "unit_per_1": {"radial": cfg.max_flange_speed, "pan_rate": MAX_JOINT_SPEED, "vertical": cfg.max_flange_speed},
        "unit": {"radial": "m/s", "pan_rate": "rad/s", "vertical": "m/s"},
        "to_joints": f"damped least squares, damping {cfg.dls_damping}",
    }


def observation_layout(env_config: dict[str, Any]) -> dict[str, Any]:
    """The observation's named slices and units (``services.sim.observation``)."""
    cfg = EnvConfig.from_dict(env_config)
    return {
        "frame": "the arm's own base frame",
        "position_scale_m": POSITION_SCALE,
        "observation_radius_m": cfg.obs_radius,
        "fields": layout_table(cfg.n_neighbour_points, cfg.n_neighbour_arms, cfg.right_of_way),
    }


def save_policy_artifact(
    model: SAC,
    out_dir: Path,
    *,
    train_config: dict[str, Any],
    env_config: dict[str, Any],
    metrics: dict[str, Any],
    seed: int,
    name: str = "policy",
    deployment: dict[str, Any] | None = None,
) -> Path:
    """Write ``<name>.zip`` and ``<name>.json`` into ``out_dir``; return the JSON path."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    zip_path = out_dir / f"{name}.zip"
    model.save(zip_path)
    meta = {
        "format_version": FORMAT_VERSION,
        "algorithm": "SAC (stable-baselines3), parameters shared by all agents",
        "zip": zip_path.name,
        "sha256": sha256_file(zip_path),
        "size_bytes": zip_path.stat().st_size,
        "seed": seed,
        "train_config": train_config,
        "env_config": env_config,
        "observation_space": _space(model.observation_space),
        "action_space": _space(model.action_space),
        "observation_layout": observation_layout(env_config),
        "action_scaling": action_scaling(env_config),
        "metrics": metrics,
        "deployment": deployment or {"safety_layer": None},
        "versions": versions(),
        "created_at": datetime.now(UTC).isoformat(),
    }
    json_path = out_dir / f"{name}.json"
    json_path.write_text(json.dumps(meta, indent=2, default=str))
    return json_path


def resolve_artifact(path: Path) -> tuple[Path, Path]:
    """Accept the run dir, the JSON or the zip; return ``(zip_path, json_path)``."""
    path = Path(path)
    if path.is_dir():
        path = path / "policy.json"
    json_path = path.with_suffix(".json")
    zip_path = path.with_suffix(".zip")
    if not json_path.exists() or not zip_path.exists():
        raise FileNotFoundError(f"policy artifact not found: {zip_path} + {json_path}")
    return zip_path, json_path


def load_policy_artifact(path: Path, *, device: str = "cpu") -> tuple[SAC, dict[str, Any]]:
    """Load the model after checking the zip's sha256 against the metadata."""
    zip_path, json_path = resolve_artifact(path)
    meta: dict[str, Any] = json.loads(json_path.read_text())
    actual = sha256_file(zip_path)
    if actual != meta.get("sha256"):
        raise ValueError(f"sha256 mismatch for {zip_path}: {actual} != {meta.get('sha256')}")
    model = SAC.load(zip_path, device=device)
    return model, meta


def evaluation_record(report: dict[str, Any], *, holdout: dict[str, Any] | None, results_json: str) -> dict[str, Any]:
    """The ``evaluation`` a committed policy carries: what the seed registers with it (the
    configuration it was measured on, the episodes, the rates, the layer it ran under)."""

    def rates(r: dict[str, Any]) -> dict[str, Any]:
        return {
            "episodes": int(r["episodes"]),
            "seed": int(r["seed"]),
            "success_rate": float(r["success_rate"]),
            "collision_rate": float(r["collision_rate"]),
        }

    return {
        "target_distribution": report["env_config"]["target_distribution"],
        "n_arms": int(report["n_arms"]),
        **rates(report),
        "safety_layer": report.get("extra", {}).get("safety_layer"),
        "by_difficulty": report.get("by_difficulty", {}),
        "holdout": None if holdout is None else rates(holdout),
        "results_json": results_json,
    }


def commit_policy(source: Path, target_dir: Path, evaluation: dict[str, Any]) -> Path:
    """Copy an artifact to ``target_dir`` (zip checked against its sha256) with ``evaluation``
    added to its JSON and its deployment set to the safety layer it was evaluated under
    (a policy trained without the layer can be deployed with it); the zip is unchanged,
    so the digest still holds."""
    zip_path, json_path = resolve_artifact(source)
    meta: dict[str, Any] = json.loads(json_path.read_text())
    if sha256_file(zip_path) != meta.get("sha256"):
        raise ValueError(f"sha256 mismatch for {zip_path}")
    target_dir = Path(target_dir)
    target_dir.mkdir(parents=True, exist_ok=True)
    (target_dir / "policy.zip").write_bytes(zip_path.read_bytes())
    meta["zip"] = "policy.zip"
    meta["evaluation"] = evaluation
    meta["deployment"] = {**meta.get("deployment", {}), "safety_layer": evaluation["safety_layer"]}
    out = target_dir / "policy.json"
    out.write_text(json.dumps(meta, indent=2, default=str))
    return out
