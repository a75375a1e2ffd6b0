"""Legged backend: the controller interface, the scripted trot, Spike-A checkpoints, a walked oracle episode."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from omegaconf import OmegaConf

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.stages.eval_vln import legged_controller
from spikevla_cli.vln.benchmark import PROJECT_ROOT
from spikevla_cli.vln.dataset import load_r2r, parse_episode
from spikevla_cli.vln.embedded.generate import write_scene
from spikevla_cli.vln.embedded.house import House, Obstacle, Room
from spikevla_cli.vln.embedded.legged import LeggedSim
from spikevla_cli.vln.embedded.locomotion import RobotState, SpikeAController, TrotController
from spikevla_cli.vln.embedded.sim import SimConfig
from spikevla_cli.vln.evaluator import run_episode
from spikevla_cli.vln.frames import yaw_to_quat
from tests.conftest import run_cli

LEGGED = OmegaConf.load(PROJECT_ROOT / "conf" / "backend" / "embedded.yaml").legged


def make_controller(kind: str, checkpoint) -> object:
    return legged_controller(
        OmegaConf.merge(LEGGED, {"controller": kind, "checkpoint": checkpoint and str(checkpoint)})
    )


def _sim(scenes: Path, **over) -> LeggedSim:
    lc = OmegaConf.merge(LEGGED, over)
    return LeggedSim(scenes, SimConfig(render=False), lc, legged_controller(lc))


@pytest.fixture(scope="module")
def open_house(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("open")
    walls = [Obstacle("s", "box", (6, 0), (6.05, 0.05, 1.25), (1, 1, 1)), Obstacle("n", "box", (6, 12), (6.05, 0.05, 1.25), (1, 1, 1)),
             Obstacle("w", "box", (0, 6), (0.05, 6.05, 1.25), (1, 1, 1)), Obstacle("e", "box", (12, 6), (0.05, 6.05, 1.25), (1, 1, 1))]  # fmt: skip
    write_scene(d, House("house_open", [Room("a", (0.05, 0.05, 11.95, 11.95))], walls, [], (12.0, 12.0)))
    return d


def _ep():
    return parse_episode({"episode_id": 1, "scene_id": "embedded/house_open/house_open.xml",
                          "start_position": [6.0, 0.0, -6.0], "start_rotation": yaw_to_quat(0.0),
                          "goals": [{"position": [6.0, 0.0, -11.0]}], "instruction": {"instruction_text": "go"}}, "m")  # fmt: skip


def test_scripted_trot_walks_forward_and_turns_both_ways(open_house: Path) -> None:
    sim = _sim(open_house, controller="scripted")
    sim.reset(_ep())
    p0, h0 = sim.uv.copy(), sim.heading
    for _ in range(8):  # 8 x 0.25 m commanded along +v (Habitat -Z)
        sim.step(1)
    moved = sim.uv - p0
    assert moved[1] > 1.0 and abs(moved[0]) < 0.5 and not sim.episode_over
    for action, sign in ((2, 1), (3, -1)):
        sim.reset(_ep())
        h0 = sim.heading
        for _ in range(6):  # 90 deg commanded
            sim.step(action)
        assert sign * math.degrees(sim.heading - h0) > 45
    s = sim.episode_stats()
    assert s["fell"] == 0.0 and s["controller"] == "scripted_trot" and 0 <= s["ang_vel_error"] < 0.6


def test_walked_oracle_episode_reaches_the_goal() -> None:
    data = PROJECT_ROOT / "data" / "vln" / "embedded"
    eps, _ = load_r2r(data, "val_unseen")
    from spikevla_cli.agents.baselines import OracleAgent

    rec = run_episode(_sim(data / "scenes", controller="scripted"), OracleAgent(), eps[0], 500, {})
    assert rec["success"] == 1.0 and rec["fell"] == 0.0 and rec["ndtw"] > 0.7
    assert rec["sim_time_s"] > 0.5 * rec["steps"] * 0.5  # every action was walked (>= 0.5 s each, minus STOP)


def test_controller_selection_and_errors(tmp_path: Path) -> None:
    assert isinstance(make_controller("auto", tmp_path / "none.pt"), TrotController)
    with pytest.raises(SpikevlaError, match="backend.legged.checkpoint=.*none.pt: file not found"):
        make_controller("spike_a", tmp_path / "none.pt")
    with pytest.raises(SpikevlaError, match="backend.legged.controller=wheels"):
        make_controller("wheels", None)
    bad = tmp_path / "bad.pt"
    bad.write_bytes(b"junk")
    with pytest.raises(SpikevlaError, match="not a loadable torch checkpoint"):
        make_controller("spike_a", bad)


def test_spike_a_checkpoint_drives_the_go2(tmp_path: Path, open_house: Path) -> None:
    """A (1-iteration) train-policy checkpoint loads through the policy stage's API and runs in the house."""
    tiny = ["train.iterations=1", "train.num_steps_per_env=4", "env.num_envs=2", "env.nthread=1",
            "policy.actor_dims=[16,16]", "policy.critic_dims=[16]"]  # fmt: skip
    assert run_cli(["train-policy", "policy=spike_a", *tiny, f"tracking.uri=sqlite:///{tmp_path / 'm.db'}",
                    f"hydra.run.dir={tmp_path / 'run'}"]) == 0  # fmt: skip
    ckpt = tmp_path / "run" / "checkpoints" / "last.pt"
    ctrl = make_controller("auto", ckpt)
    assert isinstance(ctrl, SpikeAController) and ctrl.name == "spike_a" and ctrl.kp == 35.0
    s = RobotState(np.zeros(3), np.zeros(3), np.array([0, 0, -1.0]), np.zeros(12), np.zeros(12), 0.0)
    targets = ctrl(s, np.array([0.5, 0.0, 0.0]))
    assert targets.shape == (12,) and np.isfinite(targets).all()
    sim = _sim(open_house, controller="spike_a", checkpoint=str(ckpt))
    sim.reset(_ep())
    sim.step(1)
    stats = sim.episode_stats()
    assert stats["controller"] == "spike_a" and stats["sim_time_s"] > 0.5


def test_a_gait_clock_checkpoint_gets_its_phase_in_the_observation(tmp_path: Path) -> None:
    """A policy trained with env.gait.enabled sees (sin, cos) of a phase that the controller advances per call."""
    tiny = ["train.iterations=1", "train.num_steps_per_env=4", "env.num_envs=2", "env.nthread=1",
            "policy.actor_dims=[16,16]", "policy.critic_dims=[16]", "env.gait.enabled=true"]  # fmt: skip
    assert run_cli(["train-policy", "policy=spike_a", *tiny, f"tracking.uri=sqlite:///{tmp_path / 'm.db'}",
                    f"hydra.run.dir={tmp_path / 'run'}"]) == 0  # fmt: skip
    ctrl = make_controller("spike_a", tmp_path / "run" / "checkpoints" / "last.pt")
    seen = []
    actor = ctrl.actor
    ctrl.actor = lambda td: (seen.append(td["actor"].clone()), actor(td))[1]
    s = RobotState(np.zeros(3), np.zeros(3), np.array([0, 0, -1.0]), np.zeros(12), np.zeros(12), 0.0)
    for _ in range(3):
        ctrl(s, np.array([0.5, 0.0, 0.0]))
    ctrl.reset()
    ctrl(s, np.array([0.5, 0.0, 0.0]))
    a = 2 * np.pi * np.array([0.0, 0.04, 0.08, 0.0])  # 2 Hz x 0.02 s per control step; reset restarts at 0
    assert seen[0].shape == (1, 50)
    assert np.array([x[0, 48:].tolist() for x in seen]) == pytest.approx(np.stack([np.sin(a), np.cos(a)], 1))


def test_leg_ik_inverts_the_two_link_forward_kinematics() -> None:
    from spikevla_cli.vln.embedded.locomotion import LINK

    home_h = 2 * LINK * math.cos(0.9)
    assert TrotController(height=home_h)._ik(0.0, 0.0, 0.0) == pytest.approx((0.0, 0.9, -1.8))
    t = TrotController()
    for x, y, z in [(0.05, 0.0, 0.0), (-0.06, 0.02, 0.05), (0.0, -0.03, 0.08)]:
        hip, th, ca = t._ik(x, y, z)
        # sagittal FK in the hip-rolled plane: foot = -l (sin th + sin(th + ca), cos th + cos(th + ca))
        fx = -LINK * (math.sin(th) + math.sin(th + ca))
        fd = LINK * (math.cos(th) + math.cos(th + ca))
        assert fx == pytest.approx(x, abs=1e-9)
        assert (fd * math.sin(hip), -fd * math.cos(hip)) == pytest.approx((y, z - t.height), abs=1e-9)


def test_a_robot_that_cannot_move_ends_the_episode_as_stuck(open_house: Path) -> None:
    from spikevla_cli.vln.embedded.locomotion import HOME

    class Stand(TrotController):  # a real controller that only ever holds the home pose
        def __call__(self, state, cmd):
            return HOME.copy()

    sim = _sim(open_house, controller="scripted", stuck_actions=6)
    sim.controller = Stand()
    sim.reset(_ep())
    steps = 0
    while not sim.episode_over and steps < 10:
        sim.step(1)
        steps += 1
    assert steps == 6 and sim.episode_stats()["stuck"] == 1.0 and sim.episode_stats()["fell"] == 0.0


def test_spike_a_observation_matches_the_policy_env(open_house: Path) -> None:
    """The 48-d observation built in the house equals the training env's (noise off) for the same state; the gait
    clock's two dims after them are tested in test_a_gait_clock_checkpoint_gets_its_phase_in_the_observation."""
    import torch

    from spikevla_cli.envs.go2_velocity import Go2VelocityEnv
    from spikevla_cli.vln.embedded.locomotion import HOME

    cfg = OmegaConf.to_container(
        OmegaConf.load(PROJECT_ROOT / "conf" / "env" / "go2_flat.yaml"), resolve=True
    )
    cfg.update(num_envs=1, nthread=1)
    cfg["noise"]["enabled"] = False
    cfg["domain_rand"]["enabled"] = False
    env = Go2VelocityEnv(cfg, 1, seed=0)
    env.set_commands(np.array([[0.4, -0.1, 0.3]]))
    rng = np.random.default_rng(0)
    for _ in range(5):
        env.step(torch.as_tensor(rng.uniform(-0.3, 0.3, (1, 12)), dtype=torch.float32))
    theirs = env.get_observations()["actor"][0, :48].numpy()
    sim = _sim(open_house, controller="scripted")
    sim.reset(_ep())
    sim.data.qpos[:] = env.physics.qpos[0]
    sim.data.qvel[:] = env.physics.qvel[0]
    import mujoco

    mujoco.mj_forward(sim.model, sim.data)
    s = sim._state()
    ours = np.concatenate([s.lin_vel, s.ang_vel, s.gravity, s.q - HOME, s.qd, env.action[0], env.cmd[0]])
    env.close()
    assert ours == pytest.approx(theirs.astype(np.float64), abs=1e-5)
