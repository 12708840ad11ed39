"""The embedding trainer's Adam takes the same steps as torch.optim.Adam."""

from __future__ import annotations

import pytest
import torch

from services.embedding.optim import Adam


def _run(make: object, steps: int = 50) -> list[torch.Tensor]:
    torch.manual_seed(0)
    model = torch.nn.Sequential(torch.nn.Linear(6, 5), torch.nn.ReLU(), torch.nn.Linear(5, 3))
    optimiser = make(model.parameters())  # type: ignore[operator]
    x, y = torch.randn(32, 6), torch.randn(32, 3)
    for _ in range(steps):
        optimiser.zero_grad()
        torch.nn.functional.mse_loss(model(x), y).backward()
        optimiser.step()
    return [p.detach().clone() for p in model.parameters()]


@pytest.mark.parametrize("decay", [0.0, 0.01])
def test_same_steps_as_torch_adam_with_and_without_weight_decay(decay: float) -> None:
    ours = _run(lambda ps: Adam(ps, lr=0.01, weight_decay=decay))
    reference = _run(lambda ps: torch.optim.Adam(ps, lr=0.01, weight_decay=decay))
    for a, b in zip(ours, reference, strict=True):
        assert torch.allclose(a, b, atol=1e-6), (a - b).abs().max()


def test_parameters_without_a_gradient_are_left_alone() -> None:
    used, unused = torch.nn.Parameter(torch.ones(3)), torch.nn.Parameter(torch.ones(3))
    optimiser = Adam([used, unused], lr=0.1)
    (used * 2).sum().backward()
    optimiser.step()
    assert not torch.equal(used, torch.ones(3)) and torch.equal(unused.detach(), torch.ones(3))
