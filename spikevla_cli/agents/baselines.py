"""Non-learning VLN agents: the oracle (shortest-path sensor), a noisy oracle, VLN-CE's random agent and a
forward-only agent.

Actions: 0 STOP, 1 MOVE_FORWARD, 2 TURN_LEFT, 3 TURN_RIGHT. Each agent is deterministic given its seed and the
episode id, so a resumed evaluation reproduces the episodes it had not finished.
"""

from __future__ import annotations

import zlib

import numpy as np

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vln.actions import FORWARD, STOP  # noqa: E402 - 0 STOP, 1 FORWARD, 2 LEFT, 3 RIGHT
from spikevla_cli.vln.dataset import VLNEpisode


class OracleAgent:
    """Acts on the privileged ``shortest_path_sensor`` observation (VLN-CE's oracle action sensor)."""

    name = "oracle"

    def reset(self, episode: VLNEpisode) -> None:
        self.episode_id = episode.episode_id

    def act(self, observations: dict) -> int:
        if "shortest_path_sensor" not in observations:
            raise SpikevlaError(
                "agent=oracle: the backend provides no shortest_path_sensor observation "
                "(set backend.shortest_path_sensor=true)"
            )
        return int(observations["shortest_path_sensor"])


class NoisyOracleAgent(OracleAgent):
    """The oracle with independent mistakes: how SR falls with a policy's per-step accuracy on this benchmark.

    At each step the oracle's action ``a`` is kept with probability ``1 - error_rate`` and otherwise replaced by a
    wrong action ``b != a`` drawn from row ``a`` of ``confusion`` (counts; rows: the oracle's action, columns: the
    action taken, both in STOP/FORWARD/LEFT/RIGHT order; the diagonal is ignored). ``error_rate=null`` uses each
    row's own error rate, ``1 - C[a, a] / sum(C[a])``. Mistakes are independent across steps and the oracle
    corrects every one of them at the next step, so for a given accuracy this is an optimistic policy: a learned
    one errs in runs, in the states its own errors lead to.
    """

    name = "noisy_oracle"

    def __init__(self, confusion: list[list[float]], error_rate: float | None = None, seed: int = 0):
        c = np.asarray(confusion, dtype=np.float64)
        if c.shape != (4, 4) or (c < 0).any():
            raise SpikevlaError(f"agent.confusion={confusion}: need a 4x4 matrix of non-negative counts")
        off = c * (1.0 - np.eye(4))
        if (c.sum(1) <= 0).any():
            raise SpikevlaError(f"agent.confusion={confusion}: every row needs a non-zero count")
        if error_rate is None:
            self.error = 1.0 - np.diag(c) / c.sum(1)
        elif not 0.0 <= float(error_rate) <= 1.0:
            raise SpikevlaError(f"agent.error_rate={error_rate}: must lie in [0, 1] (or null)")
        else:
            self.error = np.full(4, float(error_rate))
        n_off = off.sum(1, keepdims=True)
        if ((n_off[:, 0] <= 0) & (self.error > 0)).any():
            raise SpikevlaError(
                f"agent.confusion={confusion}: a row with no off-diagonal count cannot err (agent.error_rate={error_rate})"
            )
        self.wrong = np.divide(off, n_off, out=np.zeros_like(off), where=n_off > 0)  # P(b | a, mistake)
        self.seed = int(seed)

    def reset(self, episode: VLNEpisode) -> None:
        super().reset(episode)
        self.rng = np.random.default_rng([self.seed, zlib.crc32(episode.episode_id.encode())])

    def act(self, observations: dict) -> int:
        a = super().act(observations)
        if self.rng.random() < self.error[a]:
            return int(self.rng.choice(4, p=self.wrong[a]))
        return a


class RandomAgent:
    """VLN-CE's ``RandomAgent``: i.i.d. actions with probabilities ``probs`` over [STOP, FWD, LEFT, RIGHT]."""

    name = "random"

    def __init__(self, probs: list[float] | tuple[float, ...] = (0.02, 0.68, 0.15, 0.15), seed: int = 0):
        p = np.asarray(probs, dtype=np.float64)
        if p.shape != (4,) or (p < 0).any() or not np.isclose(p.sum(), 1.0):
            raise SpikevlaError(f"agent.probs={list(probs)}: need 4 non-negative probabilities summing to 1")
        self.probs, self.seed = p, int(seed)

    def reset(self, episode: VLNEpisode) -> None:
        # per-episode stream: resuming after episode k gives the same actions as an uninterrupted run
        self.rng = np.random.default_rng([self.seed, zlib.crc32(episode.episode_id.encode())])

    def act(self, observations: dict) -> int:
        return int(self.rng.choice(4, p=self.probs))


class ForwardAgent:
    """Walks straight for ``forward_steps`` actions, then STOPs (VLN-CE's HandcraftedAgent without its turns).

    37 steps x 0.25 m = 9.25 m, VLN-CE's choice: about the mean R2R path length.
    """

    name = "forward"

    def __init__(self, forward_steps: int = 37):
        if int(forward_steps) < 0:
            raise SpikevlaError(f"agent.forward_steps={forward_steps}: must be >= 0")
        self.forward_steps = int(forward_steps)

    def reset(self, episode: VLNEpisode) -> None:
        self.t = 0

    def act(self, observations: dict) -> int:
        self.t += 1
        return FORWARD if self.t <= self.forward_steps else STOP
