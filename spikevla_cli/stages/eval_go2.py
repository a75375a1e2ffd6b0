"""``spikevla eval go2 checkpoint=<file>``: closed-loop velocity tracking of a trained Go2 policy.

Loads a ``train-policy`` checkpoint (``torch.load(weights_only=True)``), rebuilds the env and actor from its
``infos["spikevla"]`` metadata, runs ``eval.episodes`` deterministic episodes under ``eval.commands``
(uniform | navila) and the same episodes with a standing-still reference (zero action = hold the home pose),
and logs the contract metrics (:mod:`spikevla_cli.envs.evaluation`), actor energy (paper presets), a
per-episode CSV and an off-screen video of one episode.
"""

from __future__ import annotations

import csv
import logging
import os
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import torch
from omegaconf import DictConfig, OmegaConf

from spikevla_cli.energy import CostPreset, ann_energy, dense_macs, estimate, memory_mb
from spikevla_cli.envs.evaluation import EpisodeStats, SpikeCounter, run_episodes
from spikevla_cli.envs.go2_velocity import Go2VelocityEnv
from spikevla_cli.errors import SpikevlaError
from spikevla_cli.models import policy_io
from spikevla_cli.models.policy_io import load_checkpoint
from spikevla_cli.tracking import TrackedRun

if TYPE_CHECKING:
    from tensordict import TensorDict

log = logging.getLogger(__name__)


def build_actor(ckpt: dict, env: Go2VelocityEnv, path: str) -> torch.nn.Module:
    """The checkpoint's actor for ``env`` (one-line error naming ``checkpoint=<path>`` on a mismatch)."""
    return policy_io.build_actor(ckpt, env, f"checkpoint={path}")


def override_env(env_cfg: dict, overrides: dict, prefix: str = "eval.env_overrides") -> dict:
    """``env_cfg`` with ``overrides`` merged in (nested mappings key by key); an unknown key is an error."""
    out = dict(env_cfg)
    for key, value in overrides.items():
        if key not in env_cfg:
            known = ", ".join(sorted(map(str, env_cfg)))
            raise SpikevlaError(f"{prefix}.{key}={value}: not a key of the checkpoint's env config ({known})")
        if isinstance(value, dict) and isinstance(env_cfg[key], dict):
            value = override_env(env_cfg[key], value, f"{prefix}.{key}")
        out[key] = value
    return out


def env_config(meta: dict, overrides: dict | None, path: str) -> dict:
    """The checkpoint's env config (type-checked) with ``eval.env_overrides`` applied (type-checked again)."""
    from spikevla_cli.schema import check
    from spikevla_cli.schema.policy import Env

    try:
        check(Env, meta["env"], "infos.spikevla.env")
    except SpikevlaError as err:
        raise SpikevlaError(f"checkpoint={path}: {err}") from None
    if not overrides:
        return dict(meta["env"])
    merged = override_env(dict(meta["env"]), overrides)
    check(Env, merged, "eval.env_overrides")  # only the overridden values can fail here
    return merged


def actor_energy(
    actor: torch.nn.Module,
    counter: SpikeCounter | None,
    env: Go2VelocityEnv,
    preset: str | Mapping | CostPreset,
) -> dict:
    """Energy/ACE per inference (one control step) and memory of the actor network (not the critic).

    Spike-A: every op of :meth:`SpikeCounter.ops` (encoder, SOPs, biases, readout MACs; neuron state updates
    with ``energy.count_neuron_updates=true``); ANN: its dense MACs (paper eq. energy_ann).
    """
    x = actor.get_latent(env.get_observations()[:1])
    if counter is not None:
        ops = counter.ops(bool(preset.get("count_neuron_updates", False)))
        est = estimate(ops["macs"], ops["acs"], preset)
        neurons = sum(fc.out_features for fc in actor.mlp.fcs) + actor.mlp.encoder.out_dim
        state = [torch.zeros(2 * neurons)]  # membrane + current of every neuron
        rates = {f"energy/rate_{s.name}": s.rate for s in counter.stats()[1:-1]}
        rates.update({f"energy/{k}": v for k, v in ops.items() if k not in ("macs", "acs")})
    else:
        est = ann_energy(dense_macs(actor.mlp, x), preset)
        state, rates = [], {}
    return {
        "energy_uj": est.energy_j * 1e6,
        "ace": float(est.ace),
        "mem_mb": memory_mb(actor, state),
        "energy/macs": float(est.macs),
        "energy/acs": float(est.acs),
        **rates,
    }


class VideoRecorder:
    """Off-screen frames of env 0 (MUJOCO_GL=osmesa|egl), written as mp4 or gif with imageio."""

    def __init__(self, env: Go2VelocityEnv, steps: int, size: tuple[int, int], every: int):
        import mujoco

        try:
            self.renderer = mujoco.Renderer(env.model, height=size[0], width=size[1])
        except Exception as exc:
            raise SpikevlaError(
                f"eval.video=true: off-screen rendering unavailable (MUJOCO_GL={os.environ.get('MUJOCO_GL')}, "
                f"{type(exc).__name__}); install libosmesa6 (MUJOCO_GL=osmesa) or EGL, or set eval.video=false"
            ) from None
        self.mujoco, self.env, self.steps, self.every = mujoco, env, steps, every
        self.data = mujoco.MjData(env.model)
        self.cam = mujoco.MjvCamera()
        self.cam.distance, self.cam.elevation, self.cam.azimuth = 1.5, -20.0, 135.0
        self.frames: list[np.ndarray] = []

    def __call__(self, t: int) -> None:
        if t >= self.steps or t % self.every:
            return
        m = self.mujoco
        m.mj_setState(self.env.model, self.data, self.env.physics.state[0], m.mjtState.mjSTATE_FULLPHYSICS)
        m.mj_forward(self.env.model, self.data)
        self.cam.lookat[:] = self.data.qpos[:3]
        self.renderer.update_scene(self.data, self.cam)
        self.frames.append(self.renderer.render().copy())

    def save(self, path: Path, fps: float) -> Path:
        import imageio.v2 as imageio

        if path.suffix == ".gif":
            imageio.mimsave(path, self.frames, duration=1.0 / fps)
        else:
            imageio.mimsave(path, self.frames, fps=fps, macro_block_size=1)
        self.renderer.close()
        return path


def write_csv(path: Path, rows: dict[str, EpisodeStats]) -> None:
    """One row per (policy, episode): length, return, mean errors, fell."""
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["policy", "episode", "length", "reward", "lin_vel_error", "ang_vel_error", "fell"])
        for name, s in rows.items():
            for i in range(len(s.length)):
                w.writerow([name, i, s.length[i], f"{s.reward[i]:.4f}", f"{s.lin_err[i]:.4f}",
                            f"{s.ang_err[i]:.4f}", int(s.fell[i])])  # fmt: skip


def run(cfg: DictConfig, tracker: TrackedRun) -> dict[str, float]:
    """Evaluate ``checkpoint``; returns the contract metrics."""
    torch.set_num_threads(int(cfg.eval.threads))
    if not cfg.checkpoint:
        raise SpikevlaError(
            "checkpoint=null: give a policy checkpoint, e.g. checkpoint=data/checkpoints/spike_a_go2_flat.pt"
        )
    episodes = int(cfg.eval.episodes)
    if episodes < 1:
        raise SpikevlaError(f"eval.episodes={episodes}: must be >= 1")
    if str(cfg.eval.commands) not in ("uniform", "navila"):
        raise SpikevlaError(f"eval.commands={cfg.eval.commands}: expected uniform or navila")
    ckpt = load_checkpoint(str(cfg.checkpoint))
    meta = policy_io.check_checkpoint(ckpt, f"checkpoint={cfg.checkpoint}")
    overrides = (
        OmegaConf.to_container(cfg.eval.env_overrides, resolve=True) if cfg.eval.env_overrides else None
    )
    env_cfg = env_config(meta, overrides, str(cfg.checkpoint))
    num_envs = min(episodes, int(cfg.eval.num_envs))
    env = Go2VelocityEnv(env_cfg, num_envs, seed=int(cfg.seed))
    actor = build_actor(ckpt, env, str(cfg.checkpoint))
    is_snn = meta["policy"]["name"] == "spike_a"
    counter = SpikeCounter(actor.mlp) if is_snn else None
    video = None
    if bool(cfg.eval.video):
        video = VideoRecorder(
            env, int(cfg.eval.video_steps), tuple(cfg.eval.video_size), int(cfg.eval.video_every)
        )

    def policy(obs: TensorDict) -> torch.Tensor:
        return actor(obs)

    env.rng = np.random.default_rng(
        int(cfg.seed)
    )  # reset: the standing reference below replays the same draws
    trained = run_episodes(env, policy, episodes, str(cfg.eval.commands), int(cfg.seed), video)
    nan_resets = env.nan_resets
    energy = actor_energy(actor, counter, env, OmegaConf.to_container(cfg.energy, resolve=True))
    if counter is not None:
        counter.close()

    def still(obs: TensorDict) -> torch.Tensor:
        return torch.zeros(obs.batch_size[0], env.num_actions)

    env.rng = np.random.default_rng(int(cfg.seed))  # same resets and first commands as the trained episodes
    standing = run_episodes(env, still, episodes, str(cfg.eval.commands), int(cfg.seed))
    env.close()

    metrics = {**trained.summary(), "max_episode_length": float(env.max_episode_length), **energy}
    ref = standing.summary("standing_")
    metrics.update({k: ref[k] for k in ("standing_lin_vel_error", "standing_ang_vel_error")})
    metrics["nan_resets"] = float(nan_resets)
    out = tracker.output_dir
    out.mkdir(parents=True, exist_ok=True)
    csv_path = out / "episodes.csv"
    write_csv(csv_path, {"trained": trained, "standing": standing})
    tracker.log_artifact(csv_path)
    if video is not None:
        vid = video.save(out / f"episode.{cfg.eval.video_format}", 1.0 / (env.dt * int(cfg.eval.video_every)))
        tracker.log_artifact(vid, "videos")
    tracker.log_metrics(metrics)
    tracker.set_tags({"spikevla.policy": meta["policy"]["name"], "spikevla.checkpoint": str(cfg.checkpoint)})
    log.info("eval go2 %s: %s", cfg.checkpoint, {k: round(v, 4) for k, v in metrics.items()})
    return metrics
