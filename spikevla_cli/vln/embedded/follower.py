"""Shortest-path follower (VLN-CE's oracle action sensor) over the exact visibility graph of a house.

It is the privileged ``shortest_path_sensor`` of the embedded simulators and the generator of the ground-truth
``locations``/``actions``. Like habitat's ``ShortestPathFollower`` it is greedy: aim at the next vertex of the
shortest path (planned for a slightly fatter agent so 15-degree headings do not clip corners), turn when the
heading error exceeds half a turn, otherwise step forward, and STOP once the geodesic distance (for the real
agent radius) is below ``stop_radius`` (VLN-CE ``SHORTEST_PATH_SENSOR.GOAL_RADIUS`` = 0.5 m).
"""

from __future__ import annotations

import math

import numpy as np

from spikevla_cli.vln.actions import FORWARD, LEFT, RIGHT, STOP
from spikevla_cli.vln.embedded.geodesic import VisGraph
from spikevla_cli.vln.frames import wrap


class ShortestPathFollower:
    """Oracle actions towards a goal. The planned path is kept per goal and the agent aims at its farthest
    vertex in sight (re-planned when none is), so a vertex once passed is never aimed at again."""

    def __init__(self, metric: VisGraph, plan: VisGraph | None = None, turn_angle_deg: float = 15.0,
                 stop_radius: float = 0.5):  # fmt: skip
        self.metric, self.plan = metric, plan or metric
        self.turn, self.stop_radius = math.radians(turn_angle_deg), float(stop_radius)
        self.reset()

    def reset(self) -> None:
        self._key, self._path, self._k = None, np.zeros((0, 2)), 1

    def _plan(self, uv: np.ndarray, goal: np.ndarray) -> None:
        path = self.plan.path(uv, goal)
        self._path, self._k = (path if len(path) >= 2 else self.metric.path(uv, goal)), 1

    def _farthest_visible(self, uv: np.ndarray) -> np.ndarray | None:
        cand = self._path[self._k :]
        if len(cand) == 0:
            return None
        for r in (self.plan.radius, self.metric.radius):
            vis = self.metric.geo.segments_clear(np.broadcast_to(uv, cand.shape), cand, r)
            if vis.any():
                j = int(np.nonzero(vis)[0][-1])
                self._k += j  # never aim at a vertex before this one again
                return cand[j]
        return None

    def target(self, uv: np.ndarray, goal: np.ndarray) -> np.ndarray | None:
        """Farthest vertex in sight on the planned path, not before the last one aimed at."""
        key = (round(float(goal[0]), 5), round(float(goal[1]), 5))
        if key != self._key:
            self._key = key
            self._plan(uv, goal)
        tgt = self._farthest_visible(uv)
        if tgt is None:  # nothing ahead in sight (pushed off the path): plan again from here
            self._plan(uv, goal)
            tgt = self._farthest_visible(uv)
        if tgt is None:  # the exact next vertex for the agent's own radius
            _, hop = self.metric.first_hop(uv, goal)
            tgt = None if hop == -2 else (np.asarray(goal) if hop == -1 else self.metric.nodes[hop])
        return tgt

    def action(self, uv: np.ndarray, heading: float, goal: np.ndarray) -> int:
        """Next discrete action (0 STOP, 1 FORWARD, 2 LEFT, 3 RIGHT) at plan pose ``(uv, heading)``.

        Turns only when the heading error exceeds 0.7 turn (10.5 deg for 15-deg turns): after a turn the
        error is within +-4.5 deg, so the agent does not zig-zag between two headings that bracket the target.
        """
        d = self.metric.geodesic(uv, goal)
        if d < self.stop_radius or not math.isfinite(d):
            return STOP
        tgt = self.target(uv, goal)
        if tgt is None:
            return STOP
        err = wrap(math.atan2(tgt[1] - uv[1], tgt[0] - uv[0]) - heading)
        if abs(err) <= 0.7 * self.turn + 1e-6:
            return FORWARD
        return LEFT if err > 0 else RIGHT
