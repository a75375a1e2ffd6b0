"""Go2 velocity env: create/reset/step, shapes, name-based joint mapping, PD stance, NaN handling."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
import pytest
import torch
import yaml

from spikevla_cli.envs import go2_constants as C
from spikevla_cli.envs.gait import clock_dim
from spikevla_cli.envs.go2_base import BatchedPhysics, actuator_index, build_go2_model, load_go2_spec
from spikevla_cli.envs.go2_velocity import Go2VelocityEnv
from spikevla_cli.errors import SpikevlaError

CONF = Path(__file__).resolve().parents[2] / "conf" / "env"
ENVS = sorted(p.stem for p in CONF.glob("*.yaml"))


def env_cfg(name: str = "go2_flat") -> dict:
    return yaml.safe_load((CONF / f"{name}.yaml").read_text())


@pytest.mark.parametrize("name", ENVS)
def test_create_reset_step_shapes_no_nan(name: str) -> None:
    env = Go2VelocityEnv(env_cfg(name), num_envs=4, seed=0)
    obs = env.get_observations()
    extra = clock_dim(env_cfg(name))  # the gait clock's (sin, cos)
    assert obs["actor"].shape == (4, C.ACTOR_OBS_DIM + extra)
    assert obs["critic"].shape == (4, C.CRITIC_OBS_DIM + extra)
    assert env.max_episode_length == 1000 and env.dt == pytest.approx(0.02)
    for _ in range(20):
        obs, rew, done, extras = env.step(torch.rand(4, 12) * 2 - 1)
        assert rew.shape == (4,) and done.shape == (4,) and extras["time_outs"].shape == (4,)
        assert torch.isfinite(obs["actor"]).all() and torch.isfinite(obs["critic"]).all()
        assert torch.isfinite(rew).all() and (rew >= 0).all()  # clip_negative
    env.close()


def test_actuators_mapped_by_name_not_index() -> None:
    model = build_go2_model(env_cfg()["physics"])
    idx = actuator_index(model)
    # menagerie actuators are ordered FR, FL, RR, RL; policy joints FL, FR, RL, RR
    assert [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_ACTUATOR, i) for i in idx] == list(C.ACTUATOR_NAMES)
    assert list(idx[:6]) == [3, 4, 5, 0, 1, 2]
    # driving policy joint FR_calf (index 5) moves the FR calf joint only
    d = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, d, 0)
    d.qpos[2] = 1.0  # lift the robot so the legs swing freely
    model.opt.gravity[:] = 0
    ctrl = np.asarray(C.HOME_JOINTS, dtype=float)
    ctrl[5] = -1.2
    d.ctrl[idx] = ctrl
    for _ in range(200):
        mujoco.mj_step(model, d)
    qadr = model.jnt_qposadr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, "FR_calf_joint")]
    fl_adr = model.jnt_qposadr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, "FL_calf_joint")]
    assert d.qpos[qadr] == pytest.approx(-1.2, abs=0.1)
    assert d.qpos[fl_adr] == pytest.approx(-1.8, abs=0.1)


def test_held_pd_stance_stays_upright() -> None:
    cfg = env_cfg()
    cfg["noise"]["enabled"] = False
    env = Go2VelocityEnv(cfg, num_envs=4, seed=1)
    for _ in range(150):  # 3 s of zero action = hold the home pose
        _, _, done, _ = env.step(torch.zeros(4, 12))
        assert not done.any()
    up_z = -env.get_observations()["critic"][:, C.OBS_SLICES["gravity"]][:, 2]
    height = env.physics.qpos[:, 2]
    assert (up_z > 0.95).all() and (height > 0.18).all()
    env.close()


def test_nan_physics_resets_env_and_is_counted() -> None:
    env = Go2VelocityEnv(env_cfg(), num_envs=3, seed=0)
    env.physics.state[1, 5] = np.nan
    obs, rew, done, extras = env.step(torch.zeros(3, 12))
    assert env.nan_resets == 1
    assert done.tolist() == [0, 1, 0] and rew[1] == 0
    assert torch.isfinite(obs["actor"]).all()
    assert extras["log"]["metrics/nan_resets"].item() == 1
    env.close()


def test_rollout_and_python_loop_agree() -> None:
    model = build_go2_model(env_cfg()["physics"])
    fast, slow = BatchedPhysics([model], 3, 2, "rollout"), BatchedPhysics([model], 3, 1, "loop")
    rng = np.random.default_rng(0)
    q = np.tile(model.key_qpos[0], (3, 1))
    for p in (fast, slow):
        p.set_state(np.arange(3), q, np.zeros((3, model.nv)))
    for _ in range(5):
        ctrl = model.key_ctrl[0] + rng.uniform(-0.3, 0.3, size=(3, model.nu))
        fast.step(ctrl, 4)
        slow.step(ctrl, 4)
    np.testing.assert_allclose(fast.state, slow.state, atol=1e-9)
    np.testing.assert_allclose(fast.sensordata, slow.sensordata, atol=1e-9)
    fast.close()


def test_missing_menagerie_is_one_clear_error(tmp_path: Path) -> None:
    with pytest.raises(SpikevlaError, match="MENAGERIE_ROOT"):
        load_go2_spec(str(tmp_path))


def test_bad_solver_option_is_reported() -> None:
    phys = {**env_cfg()["physics"], "cone": "round"}
    with pytest.raises(SpikevlaError, match="env.physics.cone=round"):
        build_go2_model(phys)
