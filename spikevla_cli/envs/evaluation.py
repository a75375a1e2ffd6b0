"""Closed-loop evaluation of a Go2 policy: episodes, command schedules, tracking metrics, energy hooks.

Metric definitions (contract of ``spikevla eval go2``; Isaac Lab ``UniformVelocityCommand`` style):
``lin_vel_error`` = mean over every evaluated control step of ||cmd_xy - v_xy||_2 (m/s, base frame),
``ang_vel_error`` = mean of |cmd_wz - w_z| (rad/s); ``mean_episode_length`` in control steps (max 1000);
``mean_reward`` = mean undiscounted episode return; ``fall_rate`` = fraction of episodes ended by a fall.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import torch
from torch import nn

from spikevla_cli.energy import LayerStat
from spikevla_cli.envs.go2_velocity import Go2VelocityEnv
from spikevla_cli.errors import SpikevlaError

#: NaVILA's low-level velocity vocabulary (forward 0.5 m/s, turn +-pi/6 rad/s, stop), as (vx, vy, wz).
NAVILA_COMMANDS = np.array(
    [[0.5, 0.0, 0.0], [0.0, 0.0, math.pi / 6], [0.0, 0.0, -math.pi / 6], [0.0, 0.0, 0.0]]
)


@dataclass
class EpisodeStats:
    """Per-episode results; the step-weighted error sums give the contract means."""

    length: list[int] = field(default_factory=list)
    reward: list[float] = field(default_factory=list)
    lin_err: list[float] = field(default_factory=list)  # per-episode mean
    ang_err: list[float] = field(default_factory=list)
    fell: list[bool] = field(default_factory=list)
    lin_sum: float = 0.0
    ang_sum: float = 0.0
    steps: int = 0

    def summary(self, prefix: str = "") -> dict[str, float]:
        n = max(self.steps, 1)
        return {
            f"{prefix}lin_vel_error": self.lin_sum / n,
            f"{prefix}ang_vel_error": self.ang_sum / n,
            f"{prefix}mean_episode_length": float(np.mean(self.length)),
            f"{prefix}mean_reward": float(np.mean(self.reward)),
            f"{prefix}fall_rate": float(np.mean(self.fell)),
        }


class CommandSchedule:
    """``uniform``: the env's own resampling (standing commands off); ``navila``: random NaVILA commands held
    for U(hold_s) seconds each."""

    def __init__(
        self,
        kind: str,
        env: Go2VelocityEnv,
        rng: np.random.Generator,
        hold_s: tuple[float, float] = (1.0, 3.0),
    ):
        if kind not in ("uniform", "navila"):
            raise SpikevlaError(f"eval.commands={kind}: expected uniform or navila")
        self.kind, self.env, self.rng, self.hold_s = kind, env, rng, hold_s
        self.timer = np.zeros(env.num_envs)

    def apply(self) -> None:
        """Set new commands where the hold time ran out (call before each step)."""
        if self.kind == "uniform":
            return
        ids = np.flatnonzero(self.timer <= 0)
        if len(ids):
            self.env.cmd[ids] = NAVILA_COMMANDS[self.rng.integers(0, len(NAVILA_COMMANDS), size=len(ids))]
            self.timer[ids] = self.rng.uniform(*self.hold_s, size=len(ids))
        self.env.cmd_timer[:] = 1e9
        self.timer -= self.env.dt


def run_episodes(
    env: Go2VelocityEnv,
    policy: Callable[[object], torch.Tensor],
    episodes: int,
    commands: str,
    seed: int,
    on_step: Callable[[int], None] | None = None,
) -> EpisodeStats:
    """Run ``episodes`` full episodes (each env runs one episode per round, rounds until enough).

    ``policy(obs_tensordict) -> actions (N, 12)``; ``on_step(t)`` is called after every env step (video).
    """
    stats = EpisodeStats()
    n = env.num_envs
    rng = np.random.default_rng(seed)
    global_step = 0
    while len(stats.length) < episodes:
        env._reset_envs(np.arange(n))
        if commands == "uniform":
            env.cfg["commands"] = {**env.cfg["commands"], "standing_prob": 0.0}
        env._sample_commands(np.arange(n))
        sched = CommandSchedule(commands, env, rng)
        obs = env._compute_obs()
        active = np.ones(n, dtype=bool)
        ret = np.zeros(n)
        lin = np.zeros(n)
        ang = np.zeros(n)
        steps = np.zeros(n, dtype=np.int64)
        while active.any():
            sched.apply()
            obs = env._compute_obs() if commands == "navila" else obs
            with torch.inference_mode():
                actions = policy(obs)
            obs, rew, done, extras = env.step(actions)
            lin_e = env.lin_vel_error
            ang_e = env.ang_vel_error
            ret[active] += rew.numpy()[active]
            lin[active] += lin_e[active]
            ang[active] += ang_e[active]
            steps[active] += 1
            stats.lin_sum += float(lin_e[active].sum())
            stats.ang_sum += float(ang_e[active].sum())
            stats.steps += int(active.sum())
            if on_step is not None:
                on_step(global_step)
            global_step += 1
            for j, i in enumerate(extras.get("done_ids", [])):
                if active[i] and len(stats.length) < episodes:
                    stats.length.append(int(steps[i]))
                    stats.reward.append(float(ret[i]))
                    stats.lin_err.append(float(lin[i] / steps[i]))
                    stats.ang_err.append(float(ang[i] / steps[i]))
                    stats.fell.append(bool(extras["fell"][j]))
                active[i] = False
            if len(stats.length) >= episodes:
                break
    return stats


#: Per neuron and time step (MACs, ACs) of the state update, by neuron kind (``energy.count_neuron_updates``):
#: if: v += I; lif: v = decay*v + I; clif: c = decay*c + I, v = decay*v + c. Resets ride on the spike (1 AC each).
NEURON_UPDATE_OPS = {"if": (0, 1), "lif": (1, 1), "clif": (2, 2)}


class SpikeCounter:
    """A forward hook on Spike-A: counts nonzero input spikes of every layer per inference for SOP accounting.

    It reads ``actor.last_spikes`` (the inputs of ``fcs.0..``, then the output spikes in the rate readout), not
    hooks on the ``Linear`` modules: the membrane readout applies the last layer to a time-weighted sum of its
    input spikes (snn.bptt), whose nonzeros are not the spikes the hardware would receive.
    ``stats()`` returns the paper's layer list (encoder first, charged dense; then every spiking layer's SOPs =
    input spikes x fan-out); ``ops()`` counts every operation of one inference, see :meth:`ops`.
    """

    def __init__(self, actor: nn.Module):
        self.actor = actor
        self.nnz = [0.0] * (len(actor.fcs) + 1)
        self.inferences = 0
        self._handles = [actor.register_forward_hook(self._hook)]

    def _hook(self, _m: nn.Module, _inputs: tuple[torch.Tensor, ...], _out: torch.Tensor) -> None:
        spikes = self.actor.last_spikes
        for i in range(len(self.actor.fcs)):
            self.nnz[i] += float((spikes[i] != 0).sum())
        if self.actor.readout == "rate":  # the output populations' spikes reach the decoder
            self.nnz[-1] += float((spikes[-1] != 0).sum())
        self.inferences += int(spikes[0].shape[1])

    def stats(self) -> list[LayerStat]:
        a = self.actor
        n = max(self.inferences, 1)
        t = a.timesteps
        out = [LayerStat("encoder", "population", float(a.encoder.out_dim), 0.0, t)]
        for i, fc in enumerate(a.fcs):
            out.append(LayerStat(f"fcs.{i}", "linear", float(fc.in_features * fc.out_features),
                                 self.nnz[i] / n * fc.out_features, t))  # fmt: skip
        dec = a.decoder
        sops = self.nnz[-1] / n if a.readout == "rate" else 0.0
        out.append(LayerStat("decoder", "grouped_linear", float(dec.act_dim * dec.pop_dim), sops, t))
        return out

    def ops(self, count_neuron_updates: bool = False) -> dict[str, float]:
        """MACs and ACs of one inference (mean over the counted ones), total and per part.

        * encoder: D*P receptive fields (1 MAC each; + D*P MACs for lambda != 1), T*D*P membrane accumulates
          and one reset subtraction per emitted spike (ACs);
        * every fully connected layer: input spikes x fan-out (SOPs, ACs) + one bias add per output and step;
        * readout ``membrane``: the decoder's A*Q MACs on the real-valued mean membrane, (T-1)*A*Q adds for the
          time mean and A bias adds; ``rate``: one AC per output spike (the decoder weight is added) + A biases;
        * ``count_neuron_updates``: every spiking or readout neuron's state update per step
          (:data:`NEURON_UPDATE_OPS`), which the paper's SOP formula leaves out.
        """
        a = self.actor
        n = max(self.inferences, 1)
        t = a.timesteps
        enc_n = a.encoder.out_dim
        parts = {"encoder": (enc_n * (1 + (a.enc_cfg["lam"] != 1.0)), t * enc_n + self.nnz[0] / n)}
        for i, fc in enumerate(a.fcs):
            parts[f"fcs.{i}"] = (0.0, self.nnz[i] / n * fc.out_features + t * fc.out_features)
        aq = a.decoder.act_dim * a.decoder.pop_dim
        if a.readout == "membrane":
            parts["readout"] = (float(aq), (t - 1) * aq + a.decoder.act_dim)
        else:
            parts["readout"] = (0.0, self.nnz[-1] / n + a.decoder.act_dim)
        if count_neuron_updates:
            mac, ac = NEURON_UPDATE_OPS[a.neurons[0].kind]
            neurons = sum(fc.out_features for fc in a.fcs)  # hidden layers + the output populations
            parts["neuron_updates"] = (float(mac * neurons * t), float(ac * neurons * t))
        out = {f"{k}_macs": float(v[0]) for k, v in parts.items()}
        out.update({f"{k}_acs": float(v[1]) for k, v in parts.items()})
        out["macs"] = float(sum(v[0] for v in parts.values()))
        out["acs"] = float(sum(v[1] for v in parts.values()))
        return out

    def close(self) -> None:
        for h in self._handles:
            h.remove()
