"""Typed training configuration: every hyper-parameter of Algorithm 2 in one place."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any, Literal

from services.sim.config import EnvConfig

CurriculumMetric = Literal["success", "reach"]
Priority = Literal["progress", "index"]
Prediction = Literal["rollout", "kinematic"]

RECORDED_BEFORE: dict[str, Any] = {"curriculum_metric": "success"}
"""Fields whose default changed after results were recorded, with the value a record
without the field ran with (``from_dict`` fills it in, so old runs stay reproducible)."""


@dataclass(frozen=True)
class SafetyConfig:
    """The speed and separation monitoring rule."""

    clearance: float = 0.02
    """Protective separation (m) between the capsules of two arms."""
    lookahead_steps: int = 2
    """Control steps (40 ms each at 25 Hz) over which the held commands are rolled out."""
    scales: tuple[float, ...] = (0.5, 0.0)
    """Speed factors tried in turn on the arm that yields (the last one, 0, stops it)."""
    priority: Priority = "progress"
    """Which arm of a pair yields: ``progress``, the one farther from its target (the
    other is finishing); ``index``, the one with the higher index."""
    table: bool = True
    """Also slow down an arm whose command is predicted to touch the table or an obstacle."""
    screen_distance: float = 0.3
    """No roll-out while every pair is farther apart than this (m): at 180 deg/s a UR5's
    elbow moves under 0.15 m in the two-step look-ahead, so two arms close at most twice that."""
    prediction: Prediction = "rollout"
    """How the look-ahead is predicted: ``rollout``, the held commands stepped through the
    simulator on a snapshot (actuator lag and contacts included); ``kinematic``, forward
    kinematics of the commanded joint velocities integrated over the look-ahead, with no
    physics step (cheaper; assumes the servos track their set points)."""

    def to_dict(self) -> dict[str, Any]:
        return {**asdict(self), "scales": list(self.scales)}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> SafetyConfig:
        known = {k: v for k, v in data.items() if k in cls.__dataclass_fields__}
        if "scales" in known:
            known["scales"] = tuple(float(s) for s in known["scales"])
        return cls(**known)


@dataclass(frozen=True)
class EvalConfig:
    """The final, deterministic evaluation of a policy or a baseline."""

    episodes: int = 100
    """Seeded episodes per evaluation."""
    seed: int = 10_000
    """First evaluation seed (episodes use ``seed, seed + 1, ...``); far from the
    training stream and from the periodic evaluation's ``TrainConfig.eval_seed``."""
    holdout_episodes: int = 200
    """Episodes of the second, held-out evaluation range."""
    holdout_seed: int = 40_000
    """First seed of the held-out range: never used in training, by the periodic
    evaluation, the demonstrations (training seed + 1,000,000) or the first range."""
    torch_threads: int = 1
    """``torch.set_num_threads`` of an evaluation, as the policy is deployed: one batched
    forward pass of a 128x128 actor gains nothing from a second thread, and on a shared
    machine the second thread only contends."""

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass(frozen=True)
class TrainConfig:
    """Hyper-parameters of shared-parameter SAC training (Algorithm 2)."""

    env: EnvConfig = field(default_factory=EnvConfig)
    """Environment configuration (its defaults live in ``EnvConfig``); ``env.n_arms`` is
    the number of agent slots."""
    total_timesteps: int = 400_000
    """Budget in agent transitions (SB3 counts one per agent per vector step)."""
    seed: int = 0
    """Seeds SB3, torch, the replay sampling and the training env."""
    out_dir: Path = Path("var/runs/default")
    """Run directory: TensorBoard logs, checkpoints, the final artifact, the curve."""
    learning_rate: float = 1e-3
    """Adam step size for actor, critics and temperature (lambda_Q, lambda_pi, lambda)."""
    buffer_size: int = 500_000
    """Replay buffer D capacity, in transitions (Algorithm 2 line 3)."""
    batch_size: int = 512
    """Transitions per gradient step; larger because one step covers N agents' data."""
    gamma: float = 0.95
    """Discount; short horizon task so a short effective horizon (~20 steps)."""
    n_steps: int = 1
    """n-step returns (SB3's ``NStepReplayBuffer``): each update bootstraps ``n_steps``
    transitions ahead, so the value of waiting for another arm reaches back faster."""
    tau: float = 0.01
    """Target-network Polyak factor (Algorithm 2 line 17)."""
    train_freq: int = 1
    """Vector steps (each N transitions) between update phases."""
    gradient_steps: int = 1
    """Gradient steps per update phase (Algorithm 2 line 13)."""
    learning_starts: int = 2_000
    """Transitions collected with random actions before the first update."""
    net_arch: tuple[int, ...] = (128, 128)
    """Hidden layers of the actor and of each of the twin critics."""
    ent_coef: str = "auto"
    """``auto``: temperature alpha tuned by Eq. 9 towards ``target_entropy``."""
    target_entropy: float | None = None
    """Entropy threshold H_0 of Eq. 8; ``None`` means SB3's ``-dim(A)``."""
    torch_threads: int = 1
    """``torch.set_num_threads``; 1 was fastest for these small nets on 2 cores."""
    device: str = "cpu"
    """Torch device; ``auto`` picks a GPU when present."""
    curriculum: bool = True
    """Shrink the reach tolerance from ``curriculum_start_tolerance`` to ``env.tolerance``."""
    curriculum_start_tolerance: float = 0.10
    """First tolerance of the curriculum (m)."""
    curriculum_factor: float = 0.7
    """Tolerance multiplier applied each time the success threshold is met."""
    curriculum_threshold: float = 0.8
    """Rolling rate (of ``curriculum_metric``) at which the tolerance shrinks."""
    curriculum_metric: CurriculumMetric = "reach"
    """What the curriculum watches: ``reach`` (the share of arms within tolerance when the
    episode ends) or ``success`` (team episodes; the default before). On ``contested``
    targets the team rate stalls below the threshold while crossings are unsolved, and
    the tolerance stalled with it (7 cm after 400k transitions); precision is each arm's
    own skill, so ``reach`` lets it shrink."""
    success_window: int = 50
    """Team episodes in the rolling success / collision statistics."""
    target_success_rate: float | None = 0.97
    """Stop early once a periodic evaluation reaches this success rate (with collisions at
    most ``max_collision_rate``); ``None`` or above 1: never."""
    eval_every: int = 20_000
    """Transitions between deterministic evaluations at the final tolerance (0: off)."""
    eval_episodes: int = 20
    """Episodes per periodic evaluation (fixed seeds from ``eval_seed``)."""
    eval_seed: int = 20_000
    """First seed of the periodic evaluation (the final one uses ``EvalConfig.seed``)."""
    max_collision_rate: float = 0.05
    """Early stop also requires the periodic evaluation's collision rate at most this."""
    checkpoint_every: int = 100_000
    """Transitions between checkpoints (0 disables)."""
    tensorboard: bool = True
    """Write TensorBoard logs under ``out_dir/tb``."""
    report_every: int = 2_000
    """Transitions between progress reports."""
    init_policy: Path | None = None
    """Optional artifact to fine-tune from (e.g. train on 2 arms, continue on 4)."""
    demo_episodes: int = 0
    """Successful baseline episodes put in the replay buffer before learning (0: off)."""
    demo_controller: str = "prioritised"
    """Baseline that produces the demonstrations (one of ``services.marl.baselines``)."""
    warm_start_steps: int = 0
    """Gradient steps fitting the actor (behaviour cloning) and the critics (soft policy
    evaluation) to the demonstrations before learning (``services.marl.warm_start``; 0: off)."""
    safety_layer: bool = False
    """Train under the speed and separation monitoring layer (``services.marl.safety``,
    settings in ``safety``) and record it as the policy's deployment, so every evaluation
    of the artifact applies it too."""
    safety: SafetyConfig = field(default_factory=SafetyConfig)
    """The layer's settings (used with ``safety_layer``)."""

    @property
    def n_arms(self) -> int:
        return self.env.n_arms

    def deployment(self) -> dict[str, Any]:
        """How the trained policy is to be run (recorded in its artifact)."""
        return {"safety_layer": self.safety.to_dict() if self.safety_layer else None}

    def with_(self, **changes: Any) -> TrainConfig:
        return replace(self, **changes)

    def to_dict(self) -> dict[str, Any]:
        data = asdict(self)
        data["env"] = self.env.to_dict()
        data["out_dir"] = str(self.out_dir)
        data["init_policy"] = None if self.init_policy is None else str(self.init_policy)
        data["net_arch"] = list(self.net_arch)
        data["safety"] = self.safety.to_dict()
        return data

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> TrainConfig:
        data = {**RECORDED_BEFORE, **data}
        env = EnvConfig.from_dict(data.pop("env"))
        known = set(cls.__dataclass_fields__)
        kwargs: dict[str, Any] = {k: v for k, v in data.items() if k in known}
        kwargs["out_dir"] = Path(kwargs.get("out_dir", "var/runs/default"))
        if kwargs.get("init_policy"):
            kwargs["init_policy"] = Path(kwargs["init_policy"])
        if "net_arch" in kwargs:
            kwargs["net_arch"] = tuple(kwargs["net_arch"])
        if isinstance(kwargs.get("safety"), dict):
            kwargs["safety"] = SafetyConfig.from_dict(kwargs["safety"])
        return cls(env=env, **kwargs)
