"""Teacher-student warm start for a Go2 actor (DAgger): regress the student's action mean onto a trained
teacher's deterministic actions on states the student itself visits, before PPO continues.

Used by ``spikevla train-policy train.teacher=<checkpoint>`` (off by default). Round 0 rolls out the teacher,
later rounds roll out the student (DAgger, Ross et al. 2011); every visited observation is labelled with
the teacher's action and aggregated. The student also takes over the teacher's observation normaliser and
action std, so PPO starts from the teacher's exploration level instead of std 1.
"""

from __future__ import annotations

import logging
from collections.abc import Callable

import numpy as np
import torch

from spikevla_cli.envs.go2_velocity import Go2VelocityEnv
from spikevla_cli.errors import SpikevlaError
from spikevla_cli.models.policy_io import build_actor

log = logging.getLogger(__name__)


def load_teacher(ckpt: dict, env: Go2VelocityEnv, path: str) -> torch.nn.Module:
    """Build the checkpoint's actor for ``env`` (obs layout must match) and load its weights."""
    from spikevla_cli.envs.gait import clock_dim

    teacher_clock = bool(clock_dim(ckpt["infos"]["spikevla"]["env"]))  # load_checkpoint checked the metadata
    if teacher_clock != env.gait.enabled:
        want = "true" if teacher_clock else "false"
        raise SpikevlaError(
            f"train.teacher={path}: the teacher was trained with env.gait.enabled={want}; set the same here"
        )
    return build_actor(ckpt, env, f"train.teacher={path}")


def distill(
    student: torch.nn.Module,
    teacher: torch.nn.Module,
    env: Go2VelocityEnv,
    rounds: int,
    steps: int,
    updates: int,
    lr: float,
    batch: int,
    log_metrics: Callable[[dict, int], None] | None = None,
) -> float:
    """DAgger for ``rounds`` rounds of ``steps`` control steps and ``updates`` Adam steps; returns the last MSE.

    ``student``/``teacher`` are rsl_rl models (``obs_normalizer``, ``mlp``, ``distribution``); only the
    student's ``mlp`` is trained (the normaliser is copied from the teacher and frozen here).
    """
    student.obs_normalizer.load_state_dict(teacher.obs_normalizer.state_dict())
    if hasattr(student.distribution, "std_param") and hasattr(teacher.distribution, "std_param"):
        with torch.no_grad():
            student.distribution.std_param.copy_(teacher.distribution.std_param)
    opt = torch.optim.Adam(student.mlp.parameters(), lr=lr)
    xs: list[torch.Tensor] = []
    ys: list[torch.Tensor] = []
    loss_val = float("nan")
    for r in range(rounds):
        env._reset_envs(np.arange(env.num_envs))
        obs = env._compute_obs()
        driver = teacher if r == 0 else student
        for _ in range(steps):
            with torch.inference_mode():
                label = teacher(obs)
                act = driver(obs, stochastic_output=True)
            xs.append(obs["actor"].clone())
            ys.append(label.clone())
            obs, _, _, _ = env.step(act)
        x, y = torch.cat(xs), torch.cat(ys)
        student.train()
        for u in range(updates):
            idx = torch.randint(0, len(x), (batch,))
            with torch.no_grad():
                z = student.obs_normalizer(x[idx])
            loss = torch.mean((student.mlp(z) - y[idx]) ** 2)
            opt.zero_grad()
            loss.backward()
            opt.step()
            loss_val = float(loss.detach())
            if log_metrics is not None and u % 100 == 0:
                log_metrics({"distill/mse": loss_val, "distill/samples": float(len(x))}, r * updates + u)
        log.info("distill round %d: %d samples, mse %.4f", r, len(x), loss_val)
    env._reset_envs(np.arange(env.num_envs))
    env._obs = env._compute_obs()
    return loss_val
