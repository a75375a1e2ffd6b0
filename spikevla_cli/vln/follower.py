"""Shortest-path follower over a :class:`~spikevla_cli.vln.navgrid.NavGrid` (VLN-CE's oracle action sensor).

It is the privileged "shortest_path_sensor" of the embedded simulator (what VLN-CE's ``VLNOracleActionSensor``
provides in habitat) and the generator of the ground-truth ``locations``/``actions`` of the embedded dataset. Like
habitat's ``ShortestPathFollower`` it is greedy: aim at a visible point ~1 m ahead on the grid path, turn when the
heading error exceeds half a turn, otherwise step forward, STOP once the geodesic distance is below ``stop_radius``.
"""

from __future__ import annotations

import math

import numpy as np

from spikevla_cli.vln.frames import wrap
from spikevla_cli.vln.navgrid import NavGrid

STOP, FORWARD, LEFT, RIGHT = 0, 1, 2, 3


class ShortestPathFollower:
    def __init__(
        self,
        grid: NavGrid,
        turn_angle_deg: float = 15.0,
        stop_radius: float = 0.25,
        lookahead: float = 1.0,
        margin: float = 0.05,
    ):
        self.grid, self.turn = grid, math.radians(turn_angle_deg)
        self.stop_radius, self.lookahead, self.margin = stop_radius, lookahead, margin

    def target(self, uv: np.ndarray, goal: np.ndarray) -> np.ndarray | None:
        """Farthest point up to ``lookahead`` m along the grid path that a slightly fattened agent sees."""
        path = self.grid.path(uv, goal)
        if len(path) == 0:
            return None
        path = np.vstack([path, np.asarray(goal)[None]])
        seg = np.linalg.norm(np.diff(path, axis=0), axis=1)
        cum = np.concatenate([[0.0], np.cumsum(seg)])
        last = int(np.searchsorted(cum, self.lookahead))
        last = min(last, len(path) - 1)
        r = self.grid.radius + self.margin
        for k in range(last, 0, -2):
            if self.grid.segment_clear(uv, path[k], r):
                return path[k]
        return path[min(1, len(path) - 1)]

    def action(self, uv: np.ndarray, heading: float, goal: np.ndarray) -> int:
        """Next discrete action (0 STOP, 1 FORWARD, 2 LEFT, 3 RIGHT) at plan pose ``(uv, heading)``."""
        d = self.grid.geodesic(uv, goal)
        if d < self.stop_radius or not math.isfinite(d):
            return STOP
        tgt = self.target(uv, goal)
        if tgt is None:
            return STOP
        err = wrap(math.atan2(tgt[1] - uv[1], tgt[0] - uv[0]) - heading)
        if abs(err) <= self.turn / 2 + 1e-6:
            return FORWARD
        return LEFT if err > 0 else RIGHT
