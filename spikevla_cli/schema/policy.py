"""Schemas of ``spikevla train-policy`` and ``spikevla eval go2`` (groups env, policy, train; eval)."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import AfterValidator, Field, model_validator

from spikevla_cli.schema.common import StageConfig
from spikevla_cli.schema.fields import (
    Bool,
    Dims,
    Float,
    Fraction,
    Int,
    Name,
    NonNegFloat,
    NonNegInt,
    PosFloat,
    PosInt,
    PosRange,
    Prob,
    Range,
    Section,
)
from spikevla_cli.schema.registry import register

# rsl_rl.utils.resolve_nn_activation (rsl-rl-lib 5.x)
Activation = Literal["elu", "selu", "relu", "crelu", "lrelu", "tanh", "sigmoid", "softplus", "gelu", "swish",
                     "mish", "identity"]  # fmt: skip


class Physics(Section):
    timestep: PosFloat = None
    substeps: PosInt = None
    cone: Literal["pyramidal", "elliptic"] = None
    impratio: PosFloat = None
    iterations: PosInt = None
    ls_iterations: PosInt = None
    foot_condim: Literal[1, 3, 4, 6] = None  # MuJoCo's allowed contact dimensionalities
    frictionloss: Bool = None
    kp: NonNegFloat = None
    kd: NonNegFloat = None


class Commands(Section):
    lin_vel_x: Range = None
    lin_vel_y: Range = None
    ang_vel_z: Range = None
    resample_s: PosRange = None
    standing_prob: Prob = None


class Noise(Section):
    enabled: Bool = None
    linvel: NonNegFloat = None
    gyro: NonNegFloat = None
    gravity: NonNegFloat = None
    joint_pos: NonNegFloat = None
    joint_vel: NonNegFloat = None


class DomainRand(Section):
    enabled: Bool = None
    num_models: PosInt = None
    floor_friction: PosRange = None
    base_mass_add: Range = None


class Reset(Section):
    yaw: NonNegFloat = None
    joint_pos: NonNegFloat = None
    base_vel: NonNegFloat = None


class Termination(Section):
    min_up_z: Annotated[Float, Field(ge=-1, le=1)] = None
    min_base_height: NonNegFloat = None


class Gait(Section):
    enabled: Bool = None
    frequency_hz: PosFloat = None
    offsets: list[Prob] = None
    duty: Fraction = None
    swing_height: NonNegFloat = None


class Rewards(Section):
    tracking_sigma: PosFloat = None
    air_time_target: NonNegFloat = None
    soft_joint_limit: Fraction = None
    clip_negative: Bool = None
    scales: dict[str, Float] = None


class Env(Section):
    """``env`` (conf/env/go2_flat.yaml); also the type of ``eval.env_overrides`` entries."""

    name: Name = None
    num_envs: PosInt = None
    menagerie_root: Name | None = None
    stepping: Literal["rollout", "loop"] = None
    nthread: PosInt = None
    episode_length_s: PosFloat = None
    action_scale: PosFloat = None
    action_clip: PosFloat = None
    contact_margin: NonNegFloat = None
    physics: Physics = None
    commands: Commands = None
    noise: Noise = None
    domain_rand: DomainRand = None
    reset: Reset = None
    termination: Termination = None
    gait: Gait = None  # absent in checkpoints from before the gait clock: off
    rewards: Rewards = None


def _allowed_actor(v: str) -> str:
    from spikevla_cli.models.policy_io import ACTOR_CLASSES  # the allow-list registry (loads rsl_rl)

    if v not in ACTOR_CLASSES:
        raise ValueError(f"not an allowed actor class (allowed: {', '.join(ACTOR_CLASSES)})")
    return v


class Encoder(Section):
    lam: PosFloat | Literal["auto"] = None  # auto = theta*(T+1)/T: every spike count 0..T reachable
    theta: PosFloat = None
    eps: NonNegFloat = None


class NeuronCfg(Section):
    threshold: PosFloat = None
    c_decay: Prob = None
    v_decay: Prob = None
    surrogate: Name = None
    width: PosFloat = None


class Policy(Section):
    name: Literal["spike_a", "ann"] = None
    class_name: Annotated[Name, AfterValidator(_allowed_actor)] = None
    actor_dims: Dims = None
    critic_dims: Dims = None
    activation: Activation = None
    critic_activation: Activation = None
    init_std: PosFloat = None
    timesteps: PosInt = None
    pop_dim: PosInt = None
    kernel: Literal["laplacian", "gaussian", "triangular", "imq"] = None  # the paper's tab:table6 kernels
    decoder_pop_dim: PosInt = None
    neuron: Literal["if", "lif", "clif"] = None
    mean_range: Range = None
    sigma_init: PosFloat = None
    encoder: Encoder = None
    neuron_cfg: NeuronCfg = None
    readout: Literal["membrane", "rate"] = None  # the paper's decoder equation vs its text
    head: Literal["linear", "tanh"] = None
    head_scale: PosFloat = None
    decoder_init: PosFloat = None
    learning_rate: PosFloat = None


class Algorithm(Section):
    learning_rate: PosFloat = None
    schedule: Literal["fixed", "adaptive"] = None
    desired_kl: PosFloat = None
    entropy_coef: NonNegFloat = None
    num_learning_epochs: PosInt = None
    num_mini_batches: PosInt = None
    clip_param: PosFloat = None
    gamma: Prob = None
    lam: Prob = None
    value_loss_coef: NonNegFloat = None
    max_grad_norm: PosFloat = None


class Train(Section):
    iterations: NonNegInt = None
    resume: Name | None = None
    num_steps_per_env: PosInt = None
    save_interval: PosInt = None
    init_at_random_ep_len: Bool = None
    max_wall_s: PosFloat | None = None
    teacher: Name | None = None
    teacher_rounds: PosInt = None
    teacher_steps: PosInt = None
    teacher_updates: NonNegInt = None
    teacher_lr: PosFloat = None
    teacher_batch: PosInt = None
    threads: PosInt = None
    algorithm: Algorithm = None


@register("train_policy")
class TrainPolicyConfig(StageConfig):
    env: Env = None
    policy: Policy = None
    train: Train = None

    @model_validator(mode="after")
    def _minibatches(self) -> TrainPolicyConfig:
        e, t = self.env, self.train
        batches = t and t.algorithm and t.algorithm.num_mini_batches
        if (
            e
            and e.num_envs
            and t
            and t.num_steps_per_env
            and batches
            and e.num_envs * t.num_steps_per_env < batches
        ):
            raise ValueError(
                f"train.algorithm.num_mini_batches={batches}: more mini-batches than the {e.num_envs} x "
                f"{t.num_steps_per_env} samples of an iteration (env.num_envs x train.num_steps_per_env)"
            )
        return self


class Eval(Section):
    episodes: PosInt = None
    commands: Literal["uniform", "navila"] = None
    num_envs: PosInt = None
    threads: PosInt = None
    env_overrides: Env | None = None
    video: Bool = None
    video_format: Literal["mp4", "gif"] = None
    video_steps: PosInt = None
    video_every: PosInt = None
    video_size: Annotated[list[PosInt], Field(min_length=2, max_length=2)] = None


@register("eval_go2")
class EvalGo2Config(StageConfig):
    checkpoint: Name | None = None
    eval: Eval = None


__all__ = ["Env", "EvalGo2Config", "Int", "TrainPolicyConfig"]
