"""``agent=blind_prior``: the strongest agent we know that never reads the instruction.

It learns the train split's goal distribution (which room kinds and furniture kinds goals are at, how often a
goal is at a piece of furniture, the start-to-goal geodesic distance, how often the goal is in the start room)
and, in each episode, reads only the map (the house layout) and its pose. It scores candidate goals (a point in
front of every piece of furniture, five points per room) by that learned prior, picks the one that maximises
the prior probability of ending within ``success_distance`` of the goal, walks there on the shortest path and
stops. A benchmark where this agent succeeds often does not measure language grounding (issue: SR <= 0.10).
"""

from __future__ import annotations

import math
from collections import Counter
from pathlib import Path

import numpy as np

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vln.dataset import VLNEpisode, load_r2r
from spikevla_cli.vln.embedded.follower import ShortestPathFollower
from spikevla_cli.vln.embedded.geodesic import VisGraph
from spikevla_cli.vln.embedded.house import House
from spikevla_cli.vln.embedded.sim import resolve_scene
from spikevla_cli.vln.frames import heading_of_yaw, quat_to_yaw, to_plan


def _at(house: House, p: np.ndarray, near: float):
    """The piece of furniture whose footprint edge is nearest ``p`` and closer than ``near`` (m), else None."""
    best, bd = None, near
    for o in house.landmarks:
        d = float(np.linalg.norm(np.asarray(o.center) - p)) - max(o.size[:2])
        if d < bd:
            best, bd = o, d
    return best


def candidates(
    house: House, graph: VisGraph, front_offset: float
) -> list[tuple[np.ndarray, str, str | None]]:
    """``[(plan point, room kind, furniture kind or None)]``: ``front_offset`` m in front of each piece (beyond its
    depth), and the centre plus four quarter points of each room; only navigable points."""
    out = []
    for o in house.landmarks:
        f = np.array([math.cos(o.facing), math.sin(o.facing)])
        depth = o.size[1] if abs(f[1]) > 0.5 else o.size[0]
        p = np.asarray(o.center) + f * (depth + front_offset)
        if graph.navigable(p[None])[0]:
            out.append((p, house.room(o.room).kind, o.kind))
    for r in house.rooms:
        u0, v0, u1, v1 = r.bounds
        for fu, fv in ((0.5, 0.5), (0.25, 0.25), (0.75, 0.25), (0.25, 0.75), (0.75, 0.75)):
            p = np.array([u0 + fu * (u1 - u0), v0 + fv * (v1 - v0)])
            if graph.navigable(p[None])[0]:
                out.append((p, r.kind, None))
    return out


class GoalPrior:
    """Goal statistics of a split: P(room kind), P(at furniture), P(furniture kind), p(distance), P(same room)."""

    def __init__(self, episodes: list[VLNEpisode], houses: dict[str, House], at_furniture: float):
        rooms, kinds, dist = Counter(), Counter(), Counter()
        at = same = 0
        for e in episodes:
            h = houses[e.scene_id]
            g, s = to_plan(e.goal_position), to_plan(e.start_position)
            rooms[h.room_at(*g).kind] += 1
            o = _at(h, g, at_furniture)
            at += o is not None
            kinds[o.kind if o else None] += 1
            same += h.room_at(*g).name == h.room_at(*s).name
            dist[int(float(e.info.get("geodesic_distance", 0.0)))] += 1
        n = max(1, len(episodes))
        self.rooms, self.kinds, self.dist, self.n = rooms, kinds, dist, n
        self.p_at, self.p_same = (at + 1) / (n + 2), (same + 1) / (n + 2)

    def weight(self, room_kind: str, kind: str | None, d: float, same_room: bool) -> float:
        pr = (self.rooms[room_kind] + 1) / (self.n + len(self.rooms) + 1)
        pk = (self.kinds[kind] + 1) / (self.n + len(self.kinds) + 1)
        pd = (self.dist[int(d)] + 0.5) / (self.n + 15) if math.isfinite(d) else 0.0
        ps = self.p_same if same_room else 1 - self.p_same
        return pr * pk * pd * ps


class BlindPriorAgent:
    """Walks to the most probable goal under the train split's goal prior, then STOPs (never reads text)."""

    name = "blind_prior"

    def __init__(
        self,
        success_distance: float = 3.0,
        train_split: str = "train",
        radius: float = 0.1,
        at_furniture: float = 1.3,
        front_offset: float = 0.7,
        stop_radius: float = 0.5,
        plan_margin: float = 0.1,
    ):
        self.sd, self.train_split, self.radius = float(success_distance), str(train_split), float(radius)
        self.at_furniture, self.front_offset = float(at_furniture), float(front_offset)
        self.stop_radius, self.plan_margin = float(stop_radius), float(plan_margin)
        self.prior: GoalPrior | None = None
        self._houses: dict[str, tuple[House, VisGraph, VisGraph, list]] = {}

    def prepare(self, data_dir: Path, scenes_dir: Path) -> None:
        """Learn the goal prior from ``{data_dir}/{train_split}`` (called by the stage before the episodes)."""
        self.scenes_dir = Path(scenes_dir)
        eps, _ = load_r2r(data_dir, self.train_split)
        houses = {sid: House.load(resolve_scene(scenes_dir, sid)[1]) for sid in {e.scene_id for e in eps}}
        self.prior = GoalPrior(eps, houses, self.at_furniture)

    def _house(self, scene_id: str):
        """(house, graph, planning graph, candidates, ``near[i, j]``: candidate j within reach of i), cached."""
        if scene_id not in self._houses:
            if len(self._houses) > 8:
                self._houses.clear()
            h = House.load(resolve_scene(self.scenes_dir, scene_id)[1])
            g = VisGraph(h, self.radius)
            cands = candidates(h, g, self.front_offset)
            pts = np.array([c[0] for c in cands])
            near = np.linalg.norm(pts[:, None] - pts[None], axis=-1) < self.sd  # geodesic >= euclidean
            for i, j in zip(*np.nonzero(near), strict=True):
                near[i, j] = i == j or g.geodesic(pts[j], pts[i]) < self.sd
            self._houses[scene_id] = (h, g, VisGraph(h, self.radius + self.plan_margin), cands, near)
        return self._houses[scene_id]

    def choose(self, episode: VLNEpisode) -> np.ndarray:
        """The candidate maximising sum_c' P(c') [d(c, c') < success_distance]; plan frame ``(2,)``."""
        if self.prior is None:
            raise SpikevlaError("agent=blind_prior: prepare(data_dir, scenes_dir) was not called")
        house, g, _, cands, near = self._house(episode.scene_id)
        s = to_plan(episode.start_position)
        start_room = house.room_at(*s).name
        w = np.array([
            self.prior.weight(rk, k, g.geodesic(s, p), house.room_at(*p).name == start_room)
            for p, rk, k in cands
        ])  # fmt: skip
        score = near @ (w / max(w.sum(), 1e-300))
        return np.array(cands[int(np.argmax(score))][0])

    def reset(self, episode: VLNEpisode) -> None:
        self.target = self.choose(episode)
        house, g, plan, _, _ = self._house(episode.scene_id)
        self.follower = ShortestPathFollower(g, plan, stop_radius=self.stop_radius)
        self.uv = to_plan(episode.start_position)
        self.heading = heading_of_yaw(quat_to_yaw(episode.start_rotation))

    def act(self, observations: dict) -> int:
        if "position" in observations:
            self.uv = to_plan(observations["position"])
        self.heading = heading_of_yaw(float(observations["heading"]))
        return self.follower.action(self.uv, self.heading, self.target)
