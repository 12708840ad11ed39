"""Adam (Kingma and Ba, 2015) for the embedding trainer, in a few tensor operations.

Why not ``torch.optim.Adam``: building any ``torch.optim`` optimiser imports
``torch._dynamo`` (about 2 CPU-seconds, measured with bytecode cached), which was a
quarter of what training the embedding costs ``ikg seed`` on the seed graph
(``bench/bench_seed.py``). The update is the textbook one with bias correction and
L2 weight decay added to the gradient, as ``torch.optim.Adam`` does with its defaults
(``tests/embedding/test_optim.py`` checks that they agree).
"""

from __future__ import annotations

from collections.abc import Iterable

import torch


class Adam:
    def __init__(
        self,
        params: Iterable[torch.nn.Parameter],
        *,
        lr: float,
        betas: tuple[float, float] = (0.9, 0.999),
        eps: float = 1e-8,
        weight_decay: float = 0.0,
    ) -> None:
        self.params = [p for p in params if p.requires_grad]
        self.lr, self.betas, self.eps, self.weight_decay = lr, betas, eps, weight_decay
        self.step_count = 0
        self.first = [torch.zeros_like(p) for p in self.params]
        self.second = [torch.zeros_like(p) for p in self.params]

    def zero_grad(self) -> None:
        for p in self.params:
            p.grad = None

    @torch.no_grad()
    def step(self) -> None:
        self.step_count += 1
        beta1, beta2 = self.betas
        correction1 = 1.0 - beta1**self.step_count
        correction2 = 1.0 - beta2**self.step_count
        for p, m, v in zip(self.params, self.first, self.second, strict=True):
            if p.grad is None:
                continue
            grad = p.grad if self.weight_decay == 0.0 else p.grad + self.weight_decay * p
            m.mul_(beta1).add_(grad, alpha=1.0 - beta1)
            v.mul_(beta2).addcmul_(grad, grad, value=1.0 - beta2)
            denominator = (v / correction2).sqrt_().add_(self.eps)
            p.addcdiv_(m, denominator, value=-self.lr / correction1)
