"""``spikevla train-policy``: PPO (rsl-rl-lib 5.x) for the Spike-A or ANN actor on Go2 velocity tracking.

Life cycle: build the MuJoCo VecEnv and rsl_rl's OnPolicyRunner from the config, optionally resume from
``train.resume``, learn in chunks of ``train.save_interval`` iterations (a checkpoint after each chunk, the
iteration counter continues across resumes), log through :class:`~spikevla_cli.tracking.rslrl.MlflowLogWriter`.
Ctrl-C (or SIGTERM) writes ``interrupted.pt`` and re-raises, so the dispatcher ends the MLflow run KILLED.
Checkpoints are rsl_rl's dict plus ``infos["spikevla"]`` (architecture and env config, plain types only),
so they load with ``torch.load(weights_only=True)``.
"""

from __future__ import annotations

import logging
import signal
import threading
import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import torch
from omegaconf import DictConfig, OmegaConf
from rsl_rl.runners import OnPolicyRunner

from spikevla_cli.envs.go2_velocity import Go2VelocityEnv
from spikevla_cli.errors import SpikevlaError
from spikevla_cli.models import policy_io
from spikevla_cli.tracking import TrackedRun

log = logging.getLogger(__name__)
CHECKPOINT_FORMAT = policy_io.CHECKPOINT_FORMAT
_SNN_KEYS = ("timesteps", "pop_dim", "kernel", "decoder_pop_dim", "neuron", "mean_range", "sigma_init")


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


class PolicyRunner(OnPolicyRunner):
    """OnPolicyRunner whose checkpoints carry the architecture (``infos["spikevla"]``) for ``eval go2``."""

    def __init__(self, env, cfg: dict, meta: dict, log_dir: str | None = None, device: str = "cpu"):
        super().__init__(env, cfg, log_dir, device)
        self.meta = meta

    def save(self, path: str, infos: dict | None = None) -> None:
        super().save(path, infos={"spikevla": self.meta, **(infos or {})})


def load_checkpoint(path: str | Path, key: str = "checkpoint") -> dict:
    """Load and check a policy checkpoint (:func:`spikevla_cli.models.policy_io.load_checkpoint`); errors name ``key``."""
    return policy_io.load_checkpoint(path, key)


def make_runner(
    cfg: DictConfig, env: Go2VelocityEnv, run_id: str | None, log_dir: Path | None
) -> PolicyRunner:
    """Build env-bound PPO runner + checkpoint metadata from the composed config."""
    tc = train_cfg(cfg, run_id)
    meta = {
        "format": CHECKPOINT_FORMAT,
        "policy": OmegaConf.to_container(cfg.policy, resolve=True),
        "env": OmegaConf.to_container(cfg.env, resolve=True),
        "actor": tc["actor"],
        "critic": tc["critic"],
        "obs_groups": tc["obs_groups"],
    }
    return PolicyRunner(env, tc, meta, str(log_dir) if log_dir else None, "cpu")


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
    t0 = time.time()
    first = True

    def _stop(
        signum, _frame
    ):  # SIGTERM (cluster pre-emption, `kill`) takes the Ctrl-C path: checkpoint + KILLED
        raise KeyboardInterrupt(f"signal {signum}")

    main_thread = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGTERM, _stop) if main_thread else None
    try:
        while runner.current_learning_iteration < total:
            n = min(chunk, total - runner.current_learning_iteration)
            runner.learn(n, init_at_random_ep_len=first and bool(cfg.train.init_at_random_ep_len))
            first = False
            runner.current_learning_iteration += 1  # rsl_rl leaves it at the last finished iteration
            if time.time() - t0 > max_wall:
                log.info(
                    "train.max_wall_s=%s reached at iteration %d", max_wall, runner.current_learning_iteration
                )
                break
    except KeyboardInterrupt:
        runner.current_learning_iteration = max(start, runner.current_learning_iteration)
        runner.save(str(ckpt_dir / "interrupted.pt"))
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
        "train/iterations_done": float(runner.current_learning_iteration + 1 - start),
        "train/nan_resets": float(env.nan_resets),
    }
    if lg.rewbuffer:
        metrics["train/final_mean_reward"] = float(sum(lg.rewbuffer) / len(lg.rewbuffer))
        metrics["train/final_mean_episode_length"] = float(sum(lg.lenbuffer) / len(lg.lenbuffer))
    tracker.log_metrics(metrics, step=runner.current_learning_iteration)
    log.info("training done: %s; checkpoint %s", metrics, last)
    return metrics
