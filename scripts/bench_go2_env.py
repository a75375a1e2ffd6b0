"""Benchmark the Go2 VecEnv against raw MuJoCo and split a PPO iteration into collect / learn.

    python scripts/bench_go2_env.py [--num-envs 128] [--nthread 2] [--steps 200] [--ppo-iters 3] [--json]

``ratio`` = (env policy steps/s x substeps) / raw mj_step/s, both measured here in one run with the same
model, solver options, number of envs and threads (raw = one ``mujoco.rollout`` call stepping the same
states open-loop). Also reported: the Python-loop stepping mode, the menagerie's own solver options
(elliptic cone, impratio 100, condim 6 feet) and a PPO iteration of each actor (collect s, learn s, and
``ppo_time_ratio_spike_a_over_ann`` = Spike-A seconds per iteration / the ANN's; target <= 2).
With ``--json`` the last line is one JSON object (keys: ratio, env_steps_per_s, raw_mj_steps_per_s, ...).
"""

from __future__ import annotations

import argparse
import copy
import json
import os
import time
from pathlib import Path

import numpy as np
import torch
import yaml
from mujoco import rollout

REPO = Path(__file__).resolve().parents[1]
os.environ.setdefault("MENAGERIE_ROOT", str(REPO.parent / "shared" / "menagerie"))

from spikevla_cli.envs.go2_base import build_go2_model  # noqa: E402
from spikevla_cli.envs.go2_velocity import Go2VelocityEnv  # noqa: E402

MENAGERIE_OPTIONS = {
    "cone": "elliptic",
    "impratio": 100.0,
    "iterations": 100,
    "ls_iterations": 50,
    "foot_condim": 6,
}


def raw_steps_per_s(physics: dict, num_envs: int, nthread: int, steps: int) -> float:
    """mj_step/s of one rollout call over ``num_envs`` states x ``steps`` physics steps (no Python per step)."""
    model = build_go2_model(physics)
    import mujoco

    data = [mujoco.MjData(model) for _ in range(nthread)]
    d = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, d, 0)
    state0 = np.empty(mujoco.mj_stateSize(model, mujoco.mjtState.mjSTATE_FULLPHYSICS))
    mujoco.mj_getState(model, d, state0, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    init = np.tile(state0, (num_envs, 1))
    rng = np.random.default_rng(0)
    # the env benchmark's control distribution: home + 0.5 * U(-0.3, 0.3), a new target every `substeps` steps
    sub = int(physics["substeps"])
    per_ctrl = model.key_ctrl[0] + 0.5 * rng.uniform(
        -0.3, 0.3, size=(num_envs, max(steps // sub, 1), 1, model.nu)
    )
    ctrl = np.repeat(per_ctrl, sub, axis=2).reshape(num_envs, -1, model.nu)
    steps = ctrl.shape[1]
    pool = rollout.Rollout(nthread=nthread) if nthread > 1 else None
    run = pool.rollout if pool else rollout.rollout
    state, _ = run(model, data, init, model.key_ctrl[0][None, None], nstep=200)  # settle onto the feet first
    init = state[:, -1].copy()
    best = 0.0
    for _ in range(3):  # best of 3: other processes share these cores
        t = time.perf_counter()
        run(model, data, init, ctrl)
        best = max(best, num_envs * steps / (time.perf_counter() - t))
    if pool:
        pool.close()
    return best


def env_steps_per_s(cfg: dict, num_envs: int, steps: int) -> float:
    """Control steps/s of the full env.step (PD targets, physics, obs, rewards, resets), random actions."""
    env = Go2VelocityEnv(cfg, num_envs, seed=0)
    gen = torch.Generator().manual_seed(0)
    acts = [torch.rand(num_envs, 12, generator=gen) * 0.6 - 0.3 for _ in range(steps)]
    for a in acts[:10]:
        env.step(a)
    best = 0.0
    for _ in range(3):  # best of 3, as for the raw rate
        t = time.perf_counter()
        for a in acts:
            env.step(a)
        best = max(best, num_envs * steps / (time.perf_counter() - t))
    env.close()
    return best


def ppo_split(cfg: dict, policy: str, num_envs: int, iters: int) -> dict[str, float]:
    """Mean collect / learn seconds of PPO iterations (after one warm-up iteration)."""
    from omegaconf import OmegaConf
    from rsl_rl.runners import OnPolicyRunner
    from rsl_rl.utils import LogWriter

    from spikevla_cli.stages.train_policy import train_cfg

    times: dict[str, list[float]] = {"Perf/collection_time": [], "Perf/learning_time": []}

    class Recorder(LogWriter):
        def __init__(self, log_dir: str) -> None:
            pass

        def add_scalar(self, tag: str, value: float, step: int) -> None:
            if tag in times and step > 0:
                times[tag].append(float(value))

    conf = OmegaConf.create(
        {
            "env": cfg,
            "policy": yaml.safe_load((REPO / "conf" / "policy" / f"{policy}.yaml").read_text()),
            "train": yaml.safe_load((REPO / "conf" / "train" / "ppo.yaml").read_text()),
        }
    )
    tc = train_cfg(conf)
    tc["logger"] = {"class_name": Recorder}
    tc["save_interval"] = 10**9
    env = Go2VelocityEnv(cfg, num_envs, seed=0)
    import tempfile

    with tempfile.TemporaryDirectory() as d:
        runner = OnPolicyRunner(env, tc, log_dir=d, device="cpu")
        runner.logger._store_code_state = lambda: []  # no git diff in a benchmark
        runner.save = lambda *a, **k: None
        runner.learn(iters + 1)
    env.close()
    samples = num_envs * tc["num_steps_per_env"]
    collect, learn = np.mean(times["Perf/collection_time"]), np.mean(times["Perf/learning_time"])
    return {"collect_s": collect, "learn_s": learn, "samples_per_s": samples / (collect + learn)}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--env", default="go2_flat")
    p.add_argument("--num-envs", type=int, default=128)
    p.add_argument("--nthread", type=int, default=2)
    p.add_argument("--steps", type=int, default=200, help="control steps per measurement")
    p.add_argument("--ppo-iters", type=int, default=3, help="0 skips the PPO split")
    p.add_argument("--repeats", type=int, default=3, help="alternating Spike-A / ANN PPO measurements")
    p.add_argument("--ppo-only", action="store_true", help="skip the env / raw MuJoCo measurements")
    p.add_argument("--json", action="store_true")
    a = p.parse_args()
    torch.set_num_threads(1)
    cfg = yaml.safe_load((REPO / "conf" / "env" / f"{a.env}.yaml").read_text())
    cfg["nthread"] = a.nthread
    sub = int(cfg["physics"]["substeps"])
    res: dict[str, float] = {"num_envs": a.num_envs, "nthread": a.nthread, "substeps": sub}
    if not a.ppo_only:
        res["raw_mj_steps_per_s"] = raw_steps_per_s(cfg["physics"], a.num_envs, a.nthread, a.steps * sub)
        res["env_steps_per_s"] = env_steps_per_s(cfg, a.num_envs, a.steps)
        res["ratio"] = res["env_steps_per_s"] * sub / res["raw_mj_steps_per_s"]
        loop = copy.deepcopy(cfg)
        loop["stepping"], loop["nthread"] = "loop", 1
        res["loop_env_steps_per_s"] = env_steps_per_s(loop, a.num_envs, max(a.steps // 4, 10))
        menag = copy.deepcopy(cfg)
        menag["physics"].update(MENAGERIE_OPTIONS)
        res["menagerie_options_raw_mj_steps_per_s"] = raw_steps_per_s(
            menag["physics"], a.num_envs, a.nthread, a.steps
        )
        res["menagerie_options_env_steps_per_s"] = env_steps_per_s(menag, a.num_envs, max(a.steps // 4, 10))
    if a.ppo_iters > 0:
        # issue 11 target: a Spike-A PPO iteration within 2x of the ANN's. The two actors are measured in
        # alternation (--repeats rounds) so a change of the machine's load hits both; medians are reported.
        rounds: dict[str, list[dict[str, float]]] = {"spike_a": [], "ann": []}
        for _ in range(a.repeats):
            for policy in ("spike_a", "ann"):
                rounds[policy].append(ppo_split(cfg, policy, a.num_envs, a.ppo_iters))
        for policy, rs in rounds.items():
            for k in rs[0]:
                res[f"ppo_{policy}_{k}"] = float(np.median([r[k] for r in rs]))
            per_iter = [r["collect_s"] + r["learn_s"] for r in rs]
            res[f"ppo_{policy}_s_per_iter"] = float(np.median(per_iter))
            res[f"ppo_{policy}_s_per_iter_min"], res[f"ppo_{policy}_s_per_iter_max"] = (
                min(per_iter),
                max(per_iter),
            )
        ratios = [
            (s["collect_s"] + s["learn_s"]) / (n["collect_s"] + n["learn_s"])
            for s, n in zip(rounds["spike_a"], rounds["ann"], strict=True)
        ]
        res["ppo_time_ratio_spike_a_over_ann"] = float(np.median(ratios))
        res["ppo_time_ratio_min"], res["ppo_time_ratio_max"] = min(ratios), max(ratios)
    width = max(len(k) for k in res)
    print(f"{'quantity':<{width}}  value")
    for k, v in res.items():
        print(f"{k:<{width}}  {v:,.3f}" if isinstance(v, float) else f"{k:<{width}}  {v}")
    if a.json:
        print(json.dumps({k: round(v, 4) if isinstance(v, float) else v for k, v in res.items()}))


if __name__ == "__main__":
    main()
