"""A warm start of SAC from the demonstrations in its replay buffer.

Before the first environment step, the actor is fitted to the demonstrated actions by
behaviour cloning (the negative log-likelihood of each demonstrated action under the
actor's squashed Gaussian), and the twin critics are fitted to the demonstrations' soft
Bellman targets (Eq. 11, with the cloned actor choosing the next action), with the target
critics following by Polyak averaging (Algorithm 2 line 17). SAC then starts from a policy
that already moves like the planner and a critic that values it, instead of from a random
actor whose first updates follow a random critic. Ha et al. (CoRL 2020) put BiRRT
transitions in the buffer; fitting the networks to them first is what the small CPU budget
here needs on top (a behaviour-cloned start is the classic remedy for sparse-success RL from
demonstrations).

Only the rows written by the demonstrations (the first ``rows`` vector steps of the buffer)
are sampled.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np
import torch as th
import torch.nn.functional as F
from stable_baselines3 import SAC

ACTION_CLIP = 0.97
"""Demonstrated actions clipped to this magnitude before their log-likelihood is taken:
relabelled actions sit at exactly +-1 where the flange outran its speed limit, and the
tanh squashing puts +-1 at infinity."""


def demonstration_batch(model: SAC, rows: int, batch_size: int, rng: np.random.Generator) -> dict[str, th.Tensor]:
    """``batch_size`` transitions drawn from the first ``rows`` vector steps of the buffer."""
    buffer = model.replay_buffer
    assert buffer is not None
    row = rng.integers(0, rows, size=batch_size)
    slot = rng.integers(0, buffer.n_envs, size=batch_size)
    done = buffer.dones[row, slot] * (1.0 - buffer.timeouts[row, slot])
    arrays = {
        "obs": buffer.observations[row, slot],
        "next_obs": buffer.next_observations[row, slot],
        "actions": buffer.actions[row, slot],
        "rewards": buffer.rewards[row, slot][:, None],
        "dones": done[:, None],
    }
    return {k: th.as_tensor(np.asarray(v, dtype=np.float32), device=model.device) for k, v in arrays.items()}


def clone_step(model: SAC, batch: dict[str, th.Tensor]) -> float:
    """One behaviour-cloning step of the actor; returns its loss (mean NLL)."""
    actor = model.actor
    mean, log_std, kwargs = actor.get_action_dist_params(batch["obs"])
    dist = actor.action_dist.proba_distribution(mean, log_std, **kwargs)
    nll = -dist.log_prob(batch["actions"].clamp(-ACTION_CLIP, ACTION_CLIP)).mean()
    actor.optimizer.zero_grad()
    nll.backward()  # type: ignore[no-untyped-call]
    actor.optimizer.step()
    return float(nll.item())


def critic_step(model: SAC, batch: dict[str, th.Tensor]) -> float:
    """One soft policy-evaluation step of the twin critics (Eq. 11); returns its loss."""
    ent_coef = th.exp(model.log_ent_coef.detach()) if model.log_ent_coef is not None else model.ent_coef_tensor
    with th.no_grad():
        next_actions, next_log_prob = model.actor.action_log_prob(batch["next_obs"])
        next_q = th.min(th.cat(model.critic_target(batch["next_obs"], next_actions), dim=1), dim=1, keepdim=True)[0]
        next_q = next_q - ent_coef * next_log_prob.reshape(-1, 1)
        target = batch["rewards"] + (1.0 - batch["dones"]) * model.gamma * next_q
    current = model.critic(batch["obs"], batch["actions"])
    loss = 0.5 * sum(F.mse_loss(q, target) for q in current)
    assert isinstance(loss, th.Tensor)
    model.critic.optimizer.zero_grad()
    loss.backward()  # type: ignore[no-untyped-call]
    model.critic.optimizer.step()
    with th.no_grad():
        for param, target_param in zip(model.critic.parameters(), model.critic_target.parameters(), strict=True):
            target_param.mul_(1.0 - model.tau).add_(param, alpha=model.tau)
    return float(loss.item())


def warm_start(model: SAC, *, rows: int, steps: int, batch_size: int, seed: int) -> dict[str, Any]:
    """``steps`` joint steps of behaviour cloning (actor) and policy evaluation (critics) on
    the demonstrations in the first ``rows`` vector steps of ``model``'s buffer."""
    if rows <= 0 or steps <= 0:
        return {"steps": 0}
    rng = np.random.default_rng(seed)
    cpu0, wall0 = time.process_time(), time.perf_counter()
    model.policy.set_training_mode(True)
    first_nll = first_td = nll = td = float("nan")
    for i in range(steps):
        batch = demonstration_batch(model, rows, batch_size, rng)
        nll = clone_step(model, batch)
        td = critic_step(model, batch)
        if i == 0:
            first_nll, first_td = nll, td
    model.policy.set_training_mode(False)
    return {
        "steps": steps,
        "batch_size": batch_size,
        "demonstration_rows": rows,
        "actor_nll_first": first_nll,
        "actor_nll_last": nll,
        "critic_loss_first": first_td,
        "critic_loss_last": td,
        "cpu_s": time.process_time() - cpu0,
        "wall_s": time.perf_counter() - wall0,
    }
