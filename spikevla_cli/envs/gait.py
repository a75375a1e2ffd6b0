"""Gait clock: a per-env phase that the actor observes and that sets a desired foot-contact schedule.

Outside the paper's 48-d observation and reward (``env.gait.enabled=false`` restores those); on by default for
``go2_flat`` because without it PPO alone never found a gait for Spike-A on this project's budget. With it on,
the actor sees ``(sin 2 pi phi, cos 2 pi phi)`` appended to its observation, and two reward terms can shape the
gait to the schedule (``env.rewards.scales.gait_contact`` / ``gait_clearance``). The idea is the periodic
reward composition of Siekmann et al. (2021) and the contact schedule of Margolis & Agrawal's "Walk These Ways"
(2022): foot i is in stance while ``(phi + offset_i) mod 1 < duty``, a trot is offsets (0, .5, .5, 0) for
(FL, FR, RL, RR). Why here: a network without the clock must build the oscillation of a gait from its own state
feedback, which a spike-count network at T = 3 represents only coarsely (docs/policy.md).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from spikevla_cli.errors import SpikevlaError

CLOCK_DIM = 2  # sin, cos appended to the actor observation


class GaitClock:
    """Phases of ``n`` envs in [0, 1), advanced by ``frequency_hz * dt`` per control step."""

    def __init__(self, cfg: Mapping[str, Any], n: int, dt: float):
        # the numbers live in conf/env/<env>.yaml; a checkpoint from before the clock has no `gait`: off
        self.enabled = bool(cfg.get("enabled", False))
        self.dt = float(dt)
        self.phase = np.zeros(int(n))
        if not self.enabled:
            return
        self.freq = float(cfg["frequency_hz"])
        self.offsets = np.asarray(cfg["offsets"], dtype=np.float64)
        self.duty = float(cfg["duty"])
        self.swing_height = float(cfg["swing_height"])
        if self.offsets.shape != (4,):
            raise SpikevlaError(f"env.gait.offsets={list(self.offsets)}: needs one phase offset per foot (4)")
        if not 0.0 < self.duty < 1.0:
            raise SpikevlaError(f"env.gait.duty={self.duty}: must be in (0, 1)")
        if self.freq <= 0:
            raise SpikevlaError(f"env.gait.frequency_hz={self.freq}: must be > 0")

    def reset(self, ids: np.ndarray, rng: np.random.Generator | None = None) -> None:
        """Random phases for training envs (``rng``), phase 0 otherwise (a deterministic controller). Off, it
        draws nothing, so the env's random stream stays that of the env without a clock."""
        if self.enabled:
            self.phase[ids] = rng.random(len(ids)) if rng is not None else 0.0

    def advance(self) -> None:
        if self.enabled:
            self.phase = (self.phase + self.freq * self.dt) % 1.0

    def features(self) -> np.ndarray:
        """(n, 2) observation of the phase; empty (n, 0) when the clock is off."""
        if not self.enabled:
            return np.zeros((len(self.phase), 0))
        a = 2.0 * np.pi * self.phase
        return np.stack([np.sin(a), np.cos(a)], axis=1)

    def desired_contact(self, moving: np.ndarray) -> np.ndarray:
        """(n, 4) 1 where the schedule wants the foot on the ground; all feet down where not ``moving``."""
        stance = ((self.phase[:, None] + self.offsets[None]) % 1.0) < self.duty
        return np.where(moving[:, None], stance, True).astype(np.float64)


def clock_dim(env_cfg: Mapping[str, Any]) -> int:
    """Observation dims the gait clock adds under ``env_cfg`` (a checkpoint's ``infos.spikevla.env``)."""
    return CLOCK_DIM if bool((env_cfg.get("gait") or {}).get("enabled", False)) else 0
