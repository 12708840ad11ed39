"""Typed training configuration: every hyper-parameter of Algorithm 2 in one place."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Annotated, Any, Literal

from annotated_types import Interval, MaxLen, MinLen
from pydantic import StringConstraints

from services.core.dataclass_fields import check_fields
from services.sim.config import EnvConfig, Seed
from services.sim.observation import obs_size_for

CurriculumMetric = Literal["success", "reach"]
Priority = Literal["progress", "index"]
Prediction = Literal["rollout", "kinematic"]
Controller = Literal["scripted", "cartesian", "cylindrical", "prioritised", "planned", "ompl"]
"""Every controller kind of ``services.marl.registry``, whose tables are keyed by it (and
checked to cover it): a name here, so a config, its request schema and the CLI state the
choices without importing the controllers (they build on the env)."""
Rate = Annotated[float, Interval(ge=0.0, le=1.0)]
MAX_BUFFER_SIZE = 2_000_000
"""Replay capacity ceiling: SB3 allocates the buffer up front (observations twice, about
0.8 KB per transition of a 4-arm task)."""
ENT_COEF_PATTERN = r"^(auto(_[0-9]*\.?[0-9]+)?|[0-9]*\.?[0-9]+([eE]-?[0-9]+)?)$"
"""SB3's ``ent_coef``: ``auto``, ``auto_<initial value>`` or a fixed temperature. A
pattern, so the request schema states it; pydantic matches it with Rust's linear-time
regex engine."""


RECORDED_BEFORE: dict[str, Any] = {"curriculum_metric": "success"}
"""Fields whose default changed after results were recorded, with the value a record
without the field ran with (``from_dict`` fills it in, so old runs stay reproducible)."""


@dataclass(frozen=True)
class SafetyConfig:
    """The speed and separation monitoring rule."""

    clearance: Annotated[float, Interval(ge=0.0, le=0.5)] = 0.02
    """Protective separation (m) between the capsules of two arms."""
    lookahead_steps: Annotated[int, Interval(ge=1, le=25)] = 2
    """Control steps (40 ms each at 25 Hz) over which the held commands are rolled out."""
    scales: Annotated[tuple[Annotated[float, Interval(ge=0.0, le=1.0)], ...], MinLen(1), MaxLen(8)] = (0.5, 0.0)
    """Speed factors tried in turn on the arm that yields (the last one, 0, stops it)."""
    priority: Priority = "progress"
    """Which arm of a pair yields: ``progress``, the one farther from its target (the
    other is finishing); ``index``, the one with the higher index."""
    table: bool = True
    """Also slow down an arm whose command is predicted to touch the table or an obstacle."""
    screen_distance: Annotated[float, Interval(ge=0.0, le=5.0)] = 0.3
    """No roll-out while every pair is farther apart than this (m): at 180 deg/s a UR5's
    elbow moves under 0.15 m in the two-step look-ahead, so two arms close at most twice that."""
    prediction: Prediction = "rollout"
    """How the look-ahead is predicted: ``rollout``, the held commands stepped through the
    simulator on a snapshot (actuator lag and contacts included); ``kinematic``, forward
    kinematics of the commanded joint velocities integrated over the look-ahead, with no
    physics step (cheaper; assumes the servos track their set points)."""

    def __post_init__(self) -> None:
        check_fields(self)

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

    episodes: Annotated[int, Interval(ge=1, le=10_000)] = 100
    """Seeded episodes per evaluation."""
    seed: Seed = 10_000
    """First evaluation seed (episodes use ``seed, seed + 1, ...``); far from the
    training stream and from the periodic evaluation's ``TrainConfig.eval_seed``."""
    holdout_episodes: Annotated[int, Interval(ge=1, le=10_000)] = 200
    """Episodes of the second, held-out evaluation range."""
    holdout_seed: Seed = 40_000
    """First seed of the held-out range: never used in training, by the periodic
    evaluation, the demonstrations (training seed + 1,000,000) or the first range."""
    torch_threads: Annotated[int, Interval(ge=1, le=64)] = 1
    """``torch.set_num_threads`` of an evaluation, as the policy is deployed: one batched
    forward pass of a 128x128 actor gains nothing from a second thread, and on a shared
    machine the second thread only contends."""

    def __post_init__(self) -> None:
        check_fields(self)

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass(frozen=True)
class TrainConfig:
    """Hyper-parameters of shared-parameter SAC training (Algorithm 2)."""

    env: EnvConfig = field(default_factory=EnvConfig)
    """Environment configuration (its defaults live in ``EnvConfig``); ``env.n_arms`` is
    the number of agent slots."""
    total_timesteps: Annotated[int, Interval(ge=1, le=1_000_000_000)] = 400_000
    """Budget in agent transitions (SB3 counts one per agent per vector step)."""
    seed: Seed = 0
    """Seeds SB3, torch, the replay sampling and the training env."""
    out_dir: Path = Path("var/runs/default")
    """Run directory: TensorBoard logs, checkpoints, the final artifact, the curve."""
    learning_rate: Annotated[float, Interval(gt=0.0, le=1.0)] = 1e-3
    """Adam step size for actor, critics and temperature (lambda_Q, lambda_pi, lambda)."""
    buffer_size: Annotated[int, Interval(ge=1, le=MAX_BUFFER_SIZE)] = 500_000
    """Replay buffer D capacity, in transitions (Algorithm 2 line 3)."""
    batch_size: Annotated[int, Interval(ge=1, le=8_192)] = 512
    """Transitions per gradient step; larger because one step covers N agents' data."""
    gamma: Annotated[float, Interval(ge=0.0, le=1.0)] = 0.95
    """Discount; short horizon task so a short effective horizon (~20 steps)."""
    n_steps: Annotated[int, Interval(ge=1, le=100)] = 1
    """n-step returns (SB3's ``NStepReplayBuffer``): each update bootstraps ``n_steps``
    transitions ahead, so the value of waiting for another arm reaches back faster."""
    tau: Annotated[float, Interval(gt=0.0, le=1.0)] = 0.01
    """Target-network Polyak factor (Algorithm 2 line 17)."""
    train_freq: Annotated[int, Interval(ge=1, le=10_000)] = 1
    """Vector steps (each N transitions) between update phases."""
    gradient_steps: Annotated[int, Interval(ge=1, le=64)] = 1
    """Gradient steps per update phase (Algorithm 2 line 13)."""
    learning_starts: Annotated[int, Interval(ge=0, le=1_000_000)] = 2_000
    """Transitions collected with random actions before the first update."""
    net_arch: Annotated[tuple[Annotated[int, Interval(ge=1, le=1_024)], ...], MinLen(1), MaxLen(4)] = (
        128,
        128,
    )
    """Hidden layers of the actor and of each of the twin critics."""
    ent_coef: Annotated[str, StringConstraints(max_length=32, pattern=ENT_COEF_PATTERN)] = "auto"
    """``auto``: temperature alpha tuned by Eq. 9 towards ``target_entropy``."""
    target_entropy: Annotated[float, Interval(ge=-100.0, le=100.0)] | None = None
    """Entropy threshold H_0 of Eq. 8; ``None`` means SB3's ``-dim(A)``."""
    torch_threads: Annotated[int, Interval(ge=1, le=256)] = 1
    """``torch.set_num_threads``; 1 was fastest for these small nets on 2 cores."""
    device: Annotated[str, MaxLen(32)] = "cpu"
    """Torch device; ``auto`` picks a GPU when present."""
    curriculum: bool = True
    """Shrink the reach tolerance from ``curriculum_start_tolerance`` to ``env.tolerance``."""
    curriculum_start_tolerance: Annotated[float, Interval(gt=0.0, le=0.5)] = 0.10
    """First tolerance of the curriculum (m)."""
    curriculum_factor: Annotated[float, Interval(gt=0.0, lt=1.0)] = 0.7
    """Tolerance multiplier applied each time the success threshold is met."""
    curriculum_threshold: Rate = 0.8
    """Rolling rate (of ``curriculum_metric``) at which the tolerance shrinks."""
    curriculum_metric: CurriculumMetric = "reach"
    """What the curriculum watches: ``reach`` (the share of arms within tolerance when the
    episode ends) or ``success`` (team episodes; the default before). On ``contested``
    targets the team rate stalls below the threshold while crossings are unsolved, and
    the tolerance stalled with it (7 cm after 400k transitions); precision is each arm's
    own skill, so ``reach`` lets it shrink."""
    success_window: Annotated[int, Interval(ge=1, le=10_000)] = 50
    """Team episodes in the rolling success / collision statistics."""
    target_success_rate: Annotated[float, Interval(ge=0.0, le=2.0)] | None = 0.97
    """Stop early once a periodic evaluation reaches this success rate (with collisions at
    most ``max_collision_rate``); ``None`` or above 1: never."""
    eval_every: Annotated[int, Interval(ge=0, le=1_000_000_000)] = 20_000
    """Transitions between deterministic evaluations at the final tolerance (0: off)."""
    eval_episodes: Annotated[int, Interval(ge=1, le=1_000)] = 20
    """Episodes per periodic evaluation (fixed seeds from ``eval_seed``)."""
    eval_seed: Seed = 20_000
    """First seed of the periodic evaluation (the final one uses ``EvalConfig.seed``)."""
    max_collision_rate: Rate = 0.05
    """Early stop also requires the periodic evaluation's collision rate at most this."""
    checkpoint_every: Annotated[int, Interval(ge=0, le=1_000_000_000)] = 100_000
    """Transitions between checkpoints (0 disables)."""
    tensorboard: bool = True
    """Write TensorBoard logs under ``out_dir/tb``."""
    report_every: Annotated[int, Interval(ge=1, le=1_000_000_000)] = 2_000
    """Transitions between progress reports."""
    init_policy: Path | None = None
    """Optional artifact to fine-tune from (e.g. train on 2 arms, continue on 4)."""
    demo_episodes: Annotated[int, Interval(ge=0, le=10_000)] = 0
    """Successful baseline episodes put in the replay buffer before learning (0: off)."""
    demo_controller: Controller = "prioritised"
    """Baseline that produces the demonstrations (one of ``services.marl.baselines``)."""
    warm_start_steps: Annotated[int, Interval(ge=0, le=1_000_000)] = 0
    """Gradient steps fitting the actor (behaviour cloning) and the critics (soft policy
    evaluation) to the demonstrations before learning (``services.marl.warm_start``; 0: off)."""
    safety_layer: bool = False
    """Train under the speed and separation monitoring layer (``services.marl.safety``,
    settings in ``safety``) and record it as the policy's deployment, so every evaluation
    of the artifact applies it too."""
    safety: SafetyConfig = field(default_factory=SafetyConfig)
    """The layer's settings (used with ``safety_layer``)."""

    def __post_init__(self) -> None:
        check_fields(self)

    @property
    def n_arms(self) -> int:
        return self.env.n_arms

    def deployment(self) -> dict[str, Any]:
        """How the trained policy is to be run (recorded in its artifact)."""
        return {"safety_layer": self.safety.to_dict() if self.safety_layer else None}

    def replay_buffer_bytes(self) -> int:
        """What SB3 allocates up front for the replay buffer D: float32 observations and
        next observations, actions, reward, done and timeout per transition."""
        env = self.env
        obs = obs_size_for(env.n_neighbour_points, env.n_neighbour_arms, env.right_of_way)
        action = 6 if env.action_mode == "joint" else 3
        return self.buffer_size * (2 * obs + action + 3) * 4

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
