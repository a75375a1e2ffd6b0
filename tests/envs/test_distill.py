"""DAgger warm start: the student's action mean approaches the teacher's; normaliser and std are taken over."""

from __future__ import annotations

from pathlib import Path

import torch
import yaml
from rsl_rl.models import MLPModel

from spikevla_cli.envs.distill import distill
from spikevla_cli.envs.go2_velocity import Go2VelocityEnv
from spikevla_cli.models.spike_a import SpikeAModel

CONF = Path(__file__).resolve().parents[2] / "conf" / "env" / "go2_flat.yaml"
DIST = {"class_name": "GaussianDistribution", "init_std": 1.0, "std_type": "scalar"}


def test_student_learns_teacher_actions() -> None:
    torch.manual_seed(0)
    env = Go2VelocityEnv(yaml.safe_load(CONF.read_text()), num_envs=8, seed=0)
    obs, groups = env.get_observations(), {"actor": ["actor"], "critic": ["critic"]}
    teacher = MLPModel(obs, groups, "actor", 12, [16], "elu", True, {**DIST, "init_std": 0.3}).eval()
    teacher.obs_normalizer.update(torch.randn(64, obs["actor"].shape[1]) * 2 + 1)
    student = SpikeAModel(obs, groups, "actor", 12, [32, 32], True, DIST, timesteps=3, pop_dim=5)
    probe = env.get_observations()

    def gap() -> float:
        with torch.no_grad():
            return float(((student(probe) - teacher(probe)) ** 2).mean())

    before = gap()
    distill(student, teacher, env, rounds=2, steps=8, updates=100, lr=3e-3, batch=64)
    assert gap() < 0.5 * before
    torch.testing.assert_close(student.distribution.std_param, teacher.distribution.std_param)
    torch.testing.assert_close(student.obs_normalizer._mean, teacher.obs_normalizer._mean)
    env.close()
