"""``spikevla train-policy``: PPO (rsl-rl-lib 5.x) for the Spike-A or ANN actor on Go2 velocity tracking.

Life cycle: build the MuJoCo VecEnv and the PPO runner (:mod:`spikevla_cli.envs.ppo_runner`) from the config,
optionally resume from ``train.resume``, learn in chunks of ``train.save_interval`` iterations (a checkpoint after
each chunk, the iteration counter continues across resumes), log through :class:`~spikevla_cli.tracking.rslrl.MlflowLogWriter`.
Ctrl-C (or SIGTERM) writes ``interrupted.pt`` and re-raises, so the dispatcher ends the MLflow run KILLED;
``interrupted.pt`` holds the state after the last *finished* iteration and ``iter`` names that iteration,
so a resume continues at ``iter + 1`` and no iteration is skipped or repeated.
Checkpoints are rsl_rl's dict plus ``infos["spikevla"]`` (architecture and env config, plain types only;
``infos.spikevla.train`` = provenance: teacher, iterations, wall_s, git_commit), so they load with
``torch.load(weights_only=True)``. ``train/command_dependence`` (RMS change of the deterministic action when
the command in the observation is replaced by another random command, same states) is logged every
``train.command_dependence_every`` iterations: it rises within ~100 iterations in runs that learn to walk.
"""

from __future__ import annotations

import logging
import signal
import threading
import time
import types
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import torch
from omegaconf import DictConfig, OmegaConf

from spikevla_cli.envs.go2_velocity import Go2VelocityEnv
from spikevla_cli.envs.ppo_runner import PolicyRunner, WallClockReached
from spikevla_cli.errors import SpikevlaError
from spikevla_cli.models import policy_io
from spikevla_cli.models.policy_io import load_checkpoint
from spikevla_cli.tracking import TrackedRun
from spikevla_cli.tracking.params import git_state

log = logging.getLogger(__name__)
CHECKPOINT_FORMAT = policy_io.CHECKPOINT_FORMAT
_SNN_KEYS = ("timesteps", "pop_dim", "kernel", "decoder_pop_dim", "neuron", "mean_range", "sigma_init",
             "readout", "head", "head_scale", "decoder_init")  # fmt: skip


def actor_cfg(policy: Mapping[str, Any]) -> dict:
    """rsl_rl ``actor`` model config from the ``policy`` group (spike_a | ann)."""
    dist = {"class_name": "GaussianDistribution", "init_std": float(policy["init_std"]), "std_type": "scalar"}
    name = str(policy["name"])
    base = {"class_name": str(policy["class_name"]), "hidden_dims": [int(h) for h in policy["actor_dims"]]}
    base.update(obs_normalization=True, distribution_cfg=dist)
    if name == "ann":
        return {**base, "activation": str(policy["activation"])}
    if name == "spike_a":
        snn = {k: policy[k] for k in _SNN_KEYS}
        snn["mean_range"] = [float(x) for x in snn["mean_range"]]
        snn["encoder"] = dict(policy["encoder"])
        snn["neuron_cfg"] = dict(policy["neuron_cfg"])
        return {**base, **snn}
    raise SpikevlaError(f"policy={name}: expected spike_a or ann")


def train_cfg(cfg: DictConfig, run_id: str | None = None) -> dict:
    """The rsl_rl OnPolicyRunner config (plain dict) for a composed stage config."""
    policy = OmegaConf.to_container(cfg.policy, resolve=True)
    tc: dict[str, Any] = {
        "num_steps_per_env": int(cfg.train.num_steps_per_env),
        "save_interval": int(cfg.train.save_interval),
        "obs_groups": {"actor": ["actor"], "critic": ["critic"]},
        "algorithm": {"class_name": "PPO", **OmegaConf.to_container(cfg.train.algorithm, resolve=True)},
        "actor": actor_cfg(policy),
        "critic": {
            "class_name": "MLPModel",
            "hidden_dims": [int(h) for h in policy["critic_dims"]],
            "activation": str(policy["critic_activation"]),
            "obs_normalization": True,
        },
        "run_name": f"{policy['name']}_{cfg.env.name}",
    }
    if run_id is not None:
        tc["logger"] = {
            "class_name": "spikevla_cli.tracking.rslrl:MlflowLogWriter",
            "run_id": run_id,
            "tracking_uri": str(cfg.tracking.uri),
        }
    return tc


def git_commit() -> str:
    """The source tree's commit (``+dirty`` with uncommitted changes), or ``unknown`` outside a git checkout."""
    state = git_state(Path(__file__).resolve().parent)
    commit = state["git.commit"]
    return commit + ("+dirty" if state["git.dirty"] == "true" else "")


def make_runner(
    cfg: DictConfig, env: Go2VelocityEnv, run_id: str | None, log_dir: Path | None
) -> PolicyRunner:
    """Build env-bound PPO runner + checkpoint metadata from the composed config."""
    tc = train_cfg(cfg, run_id)
    teacher = cfg.train.get("teacher")
    meta = {
        "train": {  # provenance; iterations/wall_s are rewritten at every save, a resume adds to them
            "teacher": str(teacher) if teacher else None,
            "iterations": 0,
            "wall_s": 0.0,
            "wall_s_before": 0.0,
            "git_commit": git_commit(),
            "resumed_from": None,
            "seed": int(cfg.seed),
            "num_envs": int(cfg.env.num_envs),
            "learning_rate": float(cfg.train.algorithm.learning_rate),
        },
        "format": CHECKPOINT_FORMAT,
        "policy": OmegaConf.to_container(cfg.policy, resolve=True),
        "env": OmegaConf.to_container(cfg.env, resolve=True),
        "actor": tc["actor"],
        "critic": tc["critic"],
        "obs_groups": tc["obs_groups"],
    }
    runner = PolicyRunner(env, tc, meta, str(log_dir) if log_dir else None, "cpu",
                          int(cfg.train.get("command_dependence_every", 10)))  # fmt: skip
    return runner


def resume(runner: PolicyRunner, path: str) -> int:
    """Load weights, optimizer and iteration from ``path``; returns the next iteration index."""
    ckpt = load_checkpoint(path, "train.resume")
    try:
        runner.alg.load(ckpt, None, strict=True)
    except (RuntimeError, KeyError, ValueError) as exc:
        msg = str(exc).splitlines()[0][:160]
        raise SpikevlaError(
            f"train.resume={path}: checkpoint does not match this policy config ({msg})"
        ) from None
    alg = runner.alg
    if (
        alg.schedule == "fixed"
    ):  # a fixed schedule means the configured lr, not the one saved with the optimizer
        for group in alg.optimizer.param_groups:
            group["lr"] = runner.cfg["algorithm"]["learning_rate"]
        alg.learning_rate = float(runner.cfg["algorithm"]["learning_rate"])
    prev = ckpt["infos"]["spikevla"].get("train") or {}
    train = runner.meta["train"]
    train["wall_s_before"] = float(prev.get("wall_s", 0.0))
    train["resumed_from"] = str(path)
    if prev.get("teacher") and not train["teacher"]:  # a resumed DAgger run stays a DAgger run
        train["teacher"] = prev["teacher"]
    runner.finished = int(ckpt["iter"])
    runner.current_learning_iteration = int(ckpt["iter"]) + 1
    return runner.current_learning_iteration


def run(cfg: DictConfig, tracker: TrackedRun) -> dict[str, float]:
    """Train; returns the headline metrics of the last iterations (train/mean_reward, ...)."""
    t_begin = time.time()
    torch.set_num_threads(int(cfg.train.threads))
    if int(cfg.train.iterations) < (0 if cfg.train.get("teacher") else 1):
        raise SpikevlaError(
            f"train.iterations={cfg.train.iterations}: must be >= 1 (>= 0 with train.teacher)"
        )
    env = Go2VelocityEnv(cfg.env, int(cfg.env.num_envs), seed=int(cfg.seed))
    ckpt_dir = tracker.output_dir / "checkpoints"
    ckpt_dir.mkdir(parents=True, exist_ok=True)
    runner = make_runner(cfg, env, tracker.run_id, ckpt_dir)
    runner.t_start = t_begin  # provenance wall_s counts env build + distillation + PPO
    start = resume(runner, str(cfg.train.resume)) if cfg.train.resume else 0
    if cfg.train.get("teacher"):
        from spikevla_cli.envs.distill import distill, load_teacher

        teacher = load_teacher(
            load_checkpoint(str(cfg.train.teacher), "train.teacher"), env, str(cfg.train.teacher)
        )
        t = cfg.train
        mse = distill(runner.alg.get_policy(), teacher, env, int(t.teacher_rounds), int(t.teacher_steps),
                      int(t.teacher_updates), float(t.teacher_lr), int(t.teacher_batch), tracker.log_metrics)  # fmt: skip
        runner.save(str(ckpt_dir / "distilled.pt"))
        tracker.log_metrics({"distill/final_mse": mse})
    total = start + int(cfg.train.iterations)
    chunk = max(1, int(cfg.train.save_interval))
    max_wall = float(cfg.train.max_wall_s) if cfg.train.max_wall_s else float("inf")
    tracker.set_tags({"spikevla.policy": cfg.policy.name, "spikevla.start_iteration": start})
    runner.deadline = t_begin + max_wall  # counted from the stage start: env build + distillation + PPO
    first = True

    def _stop(
        signum: int, _frame: types.FrameType | None
    ) -> None:  # SIGTERM (pre-emption, `kill`): finish the iteration, then the Ctrl-C path
        if runner.stop_requested:  # a second SIGTERM does not wait
            raise KeyboardInterrupt(f"signal {signum}")
        runner.stop_requested = True

    main_thread = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGTERM, _stop) if main_thread else None
    try:
        while runner.current_learning_iteration < total:
            n = min(chunk, total - runner.current_learning_iteration)
            runner.learn(n, init_at_random_ep_len=first and bool(cfg.train.init_at_random_ep_len))
            first = False
            if runner.stop_requested:  # SIGTERM between iterations
                raise KeyboardInterrupt(f"signal {int(signal.SIGTERM)}")  # exit 143 (signals.exit_code)
            runner.current_learning_iteration += 1  # rsl_rl leaves it at the last finished iteration
    except WallClockReached:
        runner.current_learning_iteration = runner.finished + 1
        log.info("train.max_wall_s=%s reached after iteration %d", max_wall, runner.finished)
    except KeyboardInterrupt:
        runner.save_finished(str(ckpt_dir / "interrupted.pt"))
        log.warning("interrupted: checkpoint written to %s", ckpt_dir / "interrupted.pt")
        raise
    finally:
        if main_thread:
            signal.signal(signal.SIGTERM, previous)
        env.close()
    wall = time.time() - t_begin  # env build + optional distillation + PPO
    last = ckpt_dir / "last.pt"
    runner.current_learning_iteration -= 1
    runner.save(str(last))
    lg = runner.logger
    metrics = {
        "train/wall_s": wall,
        "train/final_command_dependence": runner.last_command_dependence,
        "train/iterations_done": float(runner.current_learning_iteration + 1 - start),
        "train/nan_resets": float(env.nan_resets),
    }
    if lg.rewbuffer:
        metrics["train/final_mean_reward"] = float(sum(lg.rewbuffer) / len(lg.rewbuffer))
        metrics["train/final_mean_episode_length"] = float(sum(lg.lenbuffer) / len(lg.lenbuffer))
    tracker.log_metrics(metrics, step=runner.current_learning_iteration)
    log.info("training done: %s; checkpoint %s", metrics, last)
    return metrics
