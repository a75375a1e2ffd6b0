"""Gait clock: phase bookkeeping, the trot schedule, the observation it adds and its two reward terms."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from spikevla_cli.envs import go2_constants as C
from spikevla_cli.envs import go2_rewards as R
from spikevla_cli.envs.gait import CLOCK_DIM, GaitClock, clock_dim
from spikevla_cli.envs.go2_velocity import Go2VelocityEnv
from spikevla_cli.errors import SpikevlaError
from tests.envs.test_go2_env import env_cfg

TROT = {
    "enabled": True,
    "frequency_hz": 2.0,
    "offsets": [0.0, 0.5, 0.5, 0.0],
    "duty": 0.5,
    "swing_height": 0.08,
}


def test_phase_advances_by_frequency_times_dt_and_wraps() -> None:
    g = GaitClock(TROT, 3, dt=0.02)
    g.reset(np.arange(3))
    for _ in range(10):
        g.advance()
    assert g.phase == pytest.approx([0.4] * 3)  # 10 steps x 2 Hz x 0.02 s
    for _ in range(15):
        g.advance()
    assert np.minimum(g.phase, 1 - g.phase) == pytest.approx([0.0] * 3, abs=1e-9)  # one full cycle: back at 0
    f = g.features()
    assert f.shape == (3, CLOCK_DIM) and np.allclose(f[:, 0] ** 2 + f[:, 1] ** 2, 1.0)


def test_trot_schedule_puts_diagonal_pairs_in_stance_alternately() -> None:
    g = GaitClock(TROT, 2, dt=0.02)
    g.phase[:] = [0.1, 0.6]
    want = g.desired_contact(np.array([True, True]))
    # phase 0.1: FL and RR (offset 0) in stance, FR and RL (offset 0.5 -> 0.6) in swing; phase 0.6 the reverse
    assert want.tolist() == [[1, 0, 0, 1], [0, 1, 1, 0]]
    assert g.desired_contact(np.array([False, True]))[0].tolist() == [1, 1, 1, 1]  # standing: all feet down


def test_clock_off_adds_nothing_and_bad_settings_are_named() -> None:
    assert GaitClock({"enabled": False}, 4, 0.02).features().shape == (4, 0)
    assert clock_dim({"gait": TROT}) == 2 and clock_dim({}) == 0
    with pytest.raises(SpikevlaError, match="env.gait.duty=1.0"):
        GaitClock({**TROT, "duty": 1.0}, 1, 0.02)
    with pytest.raises(SpikevlaError, match="env.gait.offsets"):
        GaitClock({**TROT, "offsets": [0.0, 0.5]}, 1, 0.02)


def test_env_appends_the_phase_and_keeps_the_paper_layout_first() -> None:
    cfg = env_cfg()
    cfg["gait"] = dict(cfg["gait"], enabled=True)
    cfg["noise"]["enabled"] = False
    env = Go2VelocityEnv(cfg, num_envs=3, seed=0)
    obs = env.get_observations()
    assert obs["actor"].shape == (3, C.ACTOR_OBS_DIM + 2) and obs["critic"].shape == (3, C.CRITIC_OBS_DIM + 2)
    phase = env.gait.phase.copy()
    a = 2 * np.pi * phase
    assert obs["actor"][:, 48:].numpy() == pytest.approx(np.stack([np.sin(a), np.cos(a)], 1), abs=1e-6)
    assert torch.equal(
        obs["actor"][:, C.OBS_SLICES["command"]], torch.as_tensor(env.cmd, dtype=torch.float32)
    )
    obs, *_ = env.step(torch.zeros(3, 12))
    assert env.gait.phase == pytest.approx((phase + 2.0 * env.dt) % 1.0)
    assert torch.equal(obs["critic"][:, :50], torch.cat([obs["critic"][:, :48], obs["actor"][:, 48:]], 1))
    env.close()


def test_clock_off_is_the_paper_env_whatever_the_gait_scales() -> None:
    cfg = env_cfg()
    cfg["gait"] = dict(cfg["gait"], enabled=False)
    cfg["rewards"]["scales"].update(gait_contact=1.0, gait_clearance=-30.0)
    env = Go2VelocityEnv(cfg, num_envs=1, seed=0)
    assert env.get_observations()["actor"].shape == (1, C.ACTOR_OBS_DIM)
    assert not set(env.scales) & set(R.GAIT_TERMS) and "tracking_lin_vel" in env.scales
    env.close()


def test_gait_reward_terms_on_a_hand_counted_step() -> None:
    z = np.zeros((2, 3))
    ctx = R.StepContext(
        cmd=z, lin_vel=z, ang_vel=z, gravity=z, q=None, qd=None, q_home=None, q_lo=None, q_hi=None,
        torque=None, action=None, last_action=None, first_contact=None, air_time=None, terminated=None,
        sigma=0.25, air_time_target=0.1, swing_height=0.08,
        contact=np.array([[True, False, False, True], [True, True, True, True]]),
        desired_contact=np.array([[1.0, 0, 0, 1], [1.0, 0, 0, 1]]),
        foot_clearance=np.array([[0.0, 0.08, 0.05, 0.0], [0.0, 0.0, 0.0, 0.0]]),
    )  # fmt: skip
    assert R.gait_contact(ctx).tolist() == [1.0, 0.5]
    # swing feet FR, RL: (0.08 - 0.08)^2 + (0.05 - 0.08)^2 = 9e-4; grounded: 2 x 0.08^2
    assert R.gait_clearance(ctx) == pytest.approx([9e-4, 2 * 0.0064])
