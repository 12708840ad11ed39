"""The deterministic actor as ONNX, so a robot-side controller needs neither this
package nor torch: ``action = tanh(mu(latent_pi(obs)))``, already in ``[-1, 1]``; the
artifact JSON's ``action_scaling`` says what +-1 means in the action mode, and its
``observation_layout`` how to build the observation. The export is the actor only: a
policy whose ``deployment.safety_layer`` is set is measured, and must be run, with that
layer between the actor and the arms (``services.marl.safety``, docs/marl.md).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch
from numpy.typing import NDArray
from stable_baselines3 import SAC
from torch import nn

from services.marl.artifact import load_policy_artifact

INPUT_NAME = "observation"
OUTPUT_NAME = "action"


class DeterministicActor(nn.Module):
    """SB3's SAC actor without sampling: the mean action squashed by tanh."""

    def __init__(self, model: SAC) -> None:
        super().__init__()
        actor = model.policy.actor
        self.features = actor.features_extractor
        self.latent_pi = actor.latent_pi
        self.mu = actor.mu

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        return torch.tanh(self.mu(self.latent_pi(self.features(obs))))


def export_onnx(policy: Path, out: Path) -> Path:
    """Write the actor of artifact ``policy`` to ``out`` (dynamic batch axis)."""
    model, _ = load_policy_artifact(policy)
    return export_model_onnx(model, out)


def export_model_onnx(model: SAC, out: Path) -> Path:
    """Write the actor of a loaded model to ``out`` (the worker exports at write-back)."""
    actor = DeterministicActor(model).eval()
    obs_dim = int(np.prod(model.observation_space.shape or (1,)))
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    dummy = torch.zeros(1, obs_dim, dtype=torch.float32)
    torch.onnx.export(
        actor,
        (dummy,),
        str(out),
        input_names=[INPUT_NAME],
        output_names=[OUTPUT_NAME],
        dynamic_axes={INPUT_NAME: {0: "batch"}, OUTPUT_NAME: {0: "batch"}},
        dynamo=False,
    )
    return out


def onnx_actions(path: Path, obs: NDArray[np.float32]) -> NDArray[np.float32]:
    """Run the exported actor with ONNX Runtime on a batch of observations."""
    import onnxruntime as ort

    session = ort.InferenceSession(str(path), providers=["CPUExecutionProvider"])
    result = session.run([OUTPUT_NAME], {INPUT_NAME: obs.astype(np.float32)})[0]
    return np.asarray(result, dtype=np.float32)
