"""Go2 MuJoCo model building and batched physics stepping (task-agnostic).

The menagerie model is edited through ``MjSpec`` so that one ``mujoco.rollout`` call can step every env:

* torque ``motor`` actuators become joint-space PD servos inside MuJoCo (gain ``kp``, bias ``-kp q - kd qdot``,
  force limits = the menagerie motor ctrlranges), so the PD law runs at the physics rate without Python;
* solver options (cone, impratio, iterations) come from config: the menagerie's elliptic cone with
  impratio 100 and condim-6 feet is ~4x slower on this CPU (measured in ``scripts/bench_go2_env.py``);
* the robot collides with the floor only (no self-collision), as in mujoco_playground's Go1 joystick;
* ``framepos`` sensors on the four foot geoms give foot heights (contact = height below radius + margin).
"""

from __future__ import annotations

import copy
import os
from collections.abc import Mapping, Sequence
from typing import Any

import mujoco
import numpy as np
from mujoco import rollout

from spikevla_cli.envs import go2_constants as C
from spikevla_cli.errors import SpikevlaError

_CONES = {"pyramidal": mujoco.mjtCone.mjCONE_PYRAMIDAL, "elliptic": mujoco.mjtCone.mjCONE_ELLIPTIC}
_STATE = mujoco.mjtState.mjSTATE_FULLPHYSICS


def load_go2_spec(menagerie_root: str | None = None) -> mujoco.MjSpec:
    """Load the menagerie ``unitree_go2`` scene as an editable spec, offline.

    ``menagerie_root`` (or the ``MENAGERIE_ROOT`` environment variable) names a directory that contains
    ``unitree_go2/scene.xml``; without either, the mujoco_menagerie cache is tried (which would download on
    first use, impossible offline), so a missing model raises one clear error.
    """
    root = menagerie_root or os.environ.get("MENAGERIE_ROOT")
    if root:
        scene = os.path.join(root, C.ROBOT_NAME, "scene.xml")
        if not os.path.isfile(scene):
            raise SpikevlaError(
                f"MENAGERIE_ROOT={root}: {scene} not found; point MENAGERIE_ROOT (or env.menagerie_root) at a "
                "mujoco_menagerie checkout that contains unitree_go2/, or leave both unset to download the model"
            )
        return mujoco.MjSpec.from_file(scene)
    try:
        import mujoco_menagerie as mm

        return mm.get(C.ROBOT_NAME).spec(C.SCENE_ENTRY)
    except Exception as exc:  # network failure, missing cache, ... -> one line for the user
        raise SpikevlaError(
            f"MENAGERIE_ROOT=<unset>: cannot load the Go2 model ({type(exc).__name__}: {exc}); unset, it is "
            "downloaded on first use (needs the network once); offline, set MENAGERIE_ROOT to a mujoco_menagerie "
            "checkout containing unitree_go2/"
        ) from None


def build_go2_model(physics: Mapping[str, Any], menagerie_root: str | None = None) -> mujoco.MjModel:
    """Compile the Go2 scene with PD servos and the solver options of ``physics`` (``conf/env/*.yaml``)."""
    spec = load_go2_spec(menagerie_root)
    opt = spec.option
    opt.timestep = float(physics["timestep"])
    cone = str(physics["cone"])
    if cone not in _CONES:
        raise SpikevlaError(f"env.physics.cone={cone}: expected one of {sorted(_CONES)}")
    opt.cone = _CONES[cone]
    opt.impratio = float(physics["impratio"])
    opt.iterations = int(physics["iterations"])
    opt.ls_iterations = int(physics["ls_iterations"])
    kp, kd = float(physics["kp"]), float(physics["kd"])
    for act in spec.actuators:
        lo, hi = (float(x) for x in act.ctrlrange)  # menagerie motor torque limits (N m)
        joint = spec.joint(act.target)
        act.gaintype = mujoco.mjtGain.mjGAIN_FIXED
        act.gainprm[0] = kp
        act.biastype = mujoco.mjtBias.mjBIAS_AFFINE
        act.biasprm[0], act.biasprm[1], act.biasprm[2] = 0.0, -kp, -kd
        act.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
        act.forcerange = [lo, hi]
        act.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
        act.ctrlrange = list(joint.range)  # position targets stay inside the joint range
    if not bool(physics.get("frictionloss", True)):
        for j in spec.joints:
            j.frictionloss = 0.0
    floor = spec.geom("floor")
    for g in spec.geoms:
        if g.name == "floor":
            continue
        if g.contype or g.conaffinity:
            g.contype, g.conaffinity = 2, 1  # 2&1 == 0: no robot-robot pairs; floor (1,1) still collides
        if g.name in C.FOOT_GEOMS:
            g.condim = int(physics["foot_condim"])
    floor.contype, floor.conaffinity = 1, 1
    for name in C.FOOT_GEOMS:
        spec.add_sensor(
            name=f"{name}_pos",
            type=mujoco.mjtSensor.mjSENS_FRAMEPOS,
            objtype=mujoco.mjtObj.mjOBJ_GEOM,
            objname=name,
        )
    return spec.compile()


def actuator_index(model: mujoco.MjModel) -> np.ndarray:
    """Actuator id for each policy joint (policy order FL, FR, RL, RR), found by name.

    Returns:
        (12,) int array ``idx`` with ``ctrl[idx[j]]`` driving policy joint ``j``.
    """
    idx = []
    for jname, aname in zip(C.JOINT_NAMES, C.ACTUATOR_NAMES, strict=True):
        aid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, aname)
        if aid < 0 or model.actuator_trnid[aid, 0] != mujoco.mj_name2id(
            model, mujoco.mjtObj.mjOBJ_JOINT, jname
        ):
            raise SpikevlaError(f"model: actuator {aname} missing or not driving {jname}")
        idx.append(aid)
    return np.asarray(idx)


def joint_qpos_qvel_index(model: mujoco.MjModel) -> tuple[np.ndarray, np.ndarray]:
    """qpos / qvel addresses of the 12 policy joints, found by name. Returns two (12,) int arrays."""
    jids = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, n) for n in C.JOINT_NAMES]
    return model.jnt_qposadr[jids].copy(), model.jnt_dofadr[jids].copy()


def randomized_models(base: mujoco.MjModel, cfg: Mapping[str, Any], rng: np.random.Generator) -> list:
    """A pool of model copies with light domain randomisation (index 0 is always the nominal model).

    ``cfg`` keys (``env.domain_rand``): ``num_models``, ``floor_friction`` [lo, hi], ``base_mass_add`` [lo, hi] kg.
    """
    models = [base]
    if not bool(cfg.get("enabled", True)):
        return models
    floor = mujoco.mj_name2id(base, mujoco.mjtObj.mjOBJ_GEOM, "floor")
    body = mujoco.mj_name2id(base, mujoco.mjtObj.mjOBJ_BODY, C.BASE_BODY)
    for _ in range(int(cfg["num_models"]) - 1):
        m = copy.copy(base)
        m.geom_friction[floor, 0] = rng.uniform(*cfg["floor_friction"])
        m.body_mass[body] = base.body_mass[body] + rng.uniform(*cfg["base_mass_add"])
        models.append(m)
    return models


class BatchedPhysics:
    """Steps ``num_envs`` independent MuJoCo states with one call per control step.

    ``mode="rollout"`` uses ``mujoco.rollout.Rollout`` (C++ loop, ``nthread`` threads, GIL released);
    ``mode="loop"`` is the plain Python loop over envs and substeps, kept for the benchmark.

    Attributes:
        state: (num_envs, nstate) float64 full physics state (time | qpos | qvel).
        sensordata: (num_envs, nsensordata) sensors after the last substep.
    """

    def __init__(self, models: Sequence[mujoco.MjModel], num_envs: int, nthread: int, mode: str = "rollout"):
        if mode not in ("rollout", "loop"):
            raise SpikevlaError(f"env.stepping={mode}: expected rollout or loop")
        self.models = list(models)
        self.model = self.models[0]
        self.num_envs = int(num_envs)
        self.mode = mode
        self.nthread = max(1, int(nthread))
        self.model_of_env = np.zeros(self.num_envs, dtype=np.int64)
        nstate = mujoco.mj_stateSize(self.model, _STATE)
        self.nq, self.nv = self.model.nq, self.model.nv
        assert nstate == 1 + self.nq + self.nv + self.model.na, "unexpected full-physics state layout"
        self.state = np.zeros((self.num_envs, nstate))
        self.sensordata = np.zeros((self.num_envs, self.model.nsensordata))
        self.datas = [mujoco.MjData(self.model) for _ in range(self.nthread)]
        self._pool = rollout.Rollout(nthread=self.nthread) if mode == "rollout" and self.nthread > 1 else None

    @property
    def qpos(self) -> np.ndarray:
        """(num_envs, nq) view into :attr:`state`."""
        return self.state[:, 1 : 1 + self.nq]

    @property
    def qvel(self) -> np.ndarray:
        """(num_envs, nv) view into :attr:`state`."""
        return self.state[:, 1 + self.nq : 1 + self.nq + self.nv]

    def set_state(self, env_ids: np.ndarray, qpos: np.ndarray, qvel: np.ndarray) -> None:
        """Overwrite qpos (k, nq) and qvel (k, nv) of ``env_ids`` and refresh their sensors."""
        self.state[env_ids, 0] = 0.0
        self.state[env_ids, 1 : 1 + self.nq] = qpos
        self.state[env_ids, 1 + self.nq : 1 + self.nq + self.nv] = qvel
        d = self.datas[0]
        for i in np.atleast_1d(env_ids):
            m = self.models[self.model_of_env[i]]
            mujoco.mj_setState(m, d, self.state[i], _STATE)
            mujoco.mj_forward(m, d)
            self.sensordata[i] = d.sensordata

    def step(self, ctrl: np.ndarray, nstep: int) -> None:
        """Advance every env by ``nstep`` physics steps holding ``ctrl`` (num_envs, nu) constant."""
        if self.mode == "loop":
            d = self.datas[0]
            for i in range(self.num_envs):
                m = self.models[self.model_of_env[i]]
                mujoco.mj_setState(m, d, self.state[i], _STATE)
                d.qacc_warmstart[:] = 0.0  # as rollout: no solver warm start carried between control steps
                d.ctrl[:] = ctrl[i]
                for _ in range(nstep):
                    mujoco.mj_step(m, d)
                mujoco.mj_getState(m, d, self.state[i], _STATE)
                self.sensordata[i] = d.sensordata
            return
        models = self.models[0] if len(self.models) == 1 else [self.models[k] for k in self.model_of_env]
        control = np.ascontiguousarray(ctrl[:, None, :])
        runner = self._pool.rollout if self._pool is not None else rollout.rollout
        state, sens = runner(models, self.datas, self.state, control, nstep=nstep)
        self.state[:] = state[:, -1]
        self.sensordata[:] = sens[:, -1]

    def close(self) -> None:
        """Stop the thread pool."""
        if self._pool is not None:
            self._pool.close()
            self._pool = None
