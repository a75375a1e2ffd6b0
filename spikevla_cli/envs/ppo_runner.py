"""PPO runner of ``spikevla train-policy``: rsl-rl-lib's OnPolicyRunner with exact-iteration interrupts.

:class:`PolicyRunner` keeps a copy of the training state after every finished iteration (so Ctrl-C / SIGTERM
can save exactly the last finished one), stops at an iteration boundary on SIGTERM or past its wall-clock
deadline, stores the architecture in its checkpoints (``infos["spikevla"]``) and logs
``train/command_dependence`` (:func:`command_dependence`), the leading indicator of a run that will learn to walk.
"""

from __future__ import annotations

import copy
import logging
import signal
import time
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING

import torch
from rsl_rl.runners import OnPolicyRunner
from tensordict import TensorDict

from spikevla_cli.envs import go2_constants as C

if TYPE_CHECKING:
    from spikevla_cli.envs.go2_velocity import Go2VelocityEnv

log = logging.getLogger(__name__)


@torch.no_grad()
def command_dependence(
    policy: torch.nn.Module, obs: TensorDict, ranges: Mapping, gen: torch.Generator
) -> float:
    """RMS change of the deterministic action mean (N, 12) between two random commands at the same states.

    ``obs`` is the current observation batch; the command slice of ``actor`` is overwritten with two draws from
    the env's uniform command ranges. A policy that ignores its command scores 0.
    """
    sl = C.OBS_SLICES["command"]
    x = obs["actor"]
    lo = torch.tensor([float(ranges[k][0]) for k in ("lin_vel_x", "lin_vel_y", "ang_vel_z")])
    hi = torch.tensor([float(ranges[k][1]) for k in ("lin_vel_x", "lin_vel_y", "ang_vel_z")])
    acts = []
    for _ in range(2):
        xc = x.clone()
        xc[:, sl] = lo + (hi - lo) * torch.rand(x.shape[0], 3, generator=gen)
        acts.append(policy(TensorDict({**obs.to_dict(), "actor": xc}, batch_size=obs.batch_size)))
    return float(torch.sqrt(torch.mean((acts[0] - acts[1]) ** 2)))


class WallClockReached(Exception):  # noqa: N818 - a normal end, not an error
    """Raised from the iteration hook when ``train.max_wall_s`` has passed (the run then ends normally)."""


class PolicyRunner(OnPolicyRunner):
    """OnPolicyRunner whose checkpoints carry the architecture (``infos["spikevla"]``) for ``eval go2``.

    After every finished iteration (rsl_rl calls ``logger.log``) it keeps a copy of the training state, so an
    interrupt can save exactly the last finished iteration, and logs ``train/command_dependence``.
    A SIGTERM sets :attr:`stop_requested`; the run then stops at the next iteration boundary.
    """

    def __init__(self, env: Go2VelocityEnv, cfg: dict, meta: dict, log_dir: str | None = None, device: str = "cpu",
                 cd_every: int = 10):  # fmt: skip
        super().__init__(env, cfg, log_dir, device)
        self.meta = meta
        self.finished: int = -1  # last finished iteration
        self.snapshot: dict | None = None
        self.stop_requested = False
        self.cd_every = int(cd_every)
        self.cd_gen = torch.Generator().manual_seed(0)
        self.last_command_dependence = float("nan")
        self.deadline = float("inf")  # time.time() after which the run stops at the next iteration boundary
        self.t_start = time.time()  # provenance wall_s counts from here (the stage moves it to its own start)
        self._log = self.logger.log
        self.logger.log = self._after_iteration  # type: ignore[method-assign]

    def _after_iteration(self, it: int, **kwargs) -> None:
        self._log(it=it, **kwargs)
        if self.cd_every > 0 and it % self.cd_every == 0:
            policy = self.alg.get_policy()
            was_training = policy.training
            policy.eval()
            cd = command_dependence(
                policy, self.env.get_observations(), self.env.cfg["commands"], self.cd_gen
            )
            policy.train(was_training)
            self.last_command_dependence = cd
            rew = self.logger.rewbuffer
            log.info("iteration %d: train/command_dependence %.3f, mean reward %.2f", it, cd,
                     sum(rew) / len(rew) if rew else float("nan"))  # fmt: skip
            if self.logger.writer is not None:
                self.logger.writer.add_scalar("Train/command_dependence", cd, it)
        self.finished = it
        self.snapshot = copy.deepcopy(self.alg.save())
        if self.stop_requested:
            raise KeyboardInterrupt(f"signal {int(signal.SIGTERM)}")  # exit 143 (signals.exit_code)
        if time.time() > self.deadline:
            if self.logger.writer is not None:  # rsl_rl would save model_<it> only after this hook
                self.save(str(Path(self.logger.log_dir) / f"model_{it}.pt"))
            raise WallClockReached(it)

    def save(self, path: str, infos: dict | None = None) -> None:
        self.meta["train"]["iterations"] = int(self.current_learning_iteration) + 1
        self.meta["train"]["wall_s"] = float(self.meta["train"]["wall_s_before"] + time.time() - self.t_start)
        super().save(path, infos={"spikevla": self.meta, **(infos or {})})

    def save_finished(self, path: str) -> None:
        """Save the state after the last finished iteration (``iter`` = that iteration)."""
        self.current_learning_iteration = self.finished
        if self.snapshot is None:  # nothing finished in this process: the loaded / initial state is unchanged
            self.save(path)
            return
        live = self.alg.save()
        self.alg.load(self.snapshot, None, strict=True)
        self.save(path)
        self.alg.load(live, None, strict=True)
