"""Does the embedded benchmark measure language grounding? The measurements behind scripts/audit_embedded_vln.py.

* ``chance_fraction``: mean over episodes of the share of navigable floor within the success radius (geodesic)
  of the goal, sampled on a 0.2 m lattice: what an agent stopping at a uniformly random place would get.
* ``random_landmark_sr``: an agent walking to a random landmark or room centre, exact expectation over targets.
* ``landmark_visibility``: share of landmark mentions that are the goal, or stand in a room the reference path
  enters and cover >= 0.4 % of a segmentation render from some reference frame.
* ``geodesic_error``: the geodesic used for NE/SPL (circumscribed arcs, 4 per quarter) against a lower bound of
  the exact geodesic (inscribed arcs, 16 per quarter): max relative difference, an upper bound of its error.
* ``blank_first_frame``: share of episodes whose first frame is >= 90 % the start room's own walls and floor
  with no furniture in view.
"""

from __future__ import annotations

import math

import numpy as np

from spikevla_cli.vln.dataset import VLNEpisode
from spikevla_cli.vln.embedded.generate import VISIBLE_PIXELS
from spikevla_cli.vln.embedded.geodesic import VisGraph
from spikevla_cli.vln.embedded.house import House
from spikevla_cli.vln.embedded.sim import EmbeddedScene
from spikevla_cli.vln.frames import heading_of_yaw, quat_to_yaw, to_plan


def lattice(graph: VisGraph, step: float = 0.2) -> np.ndarray:
    """Navigable points ``(N, 2)`` on a ``step`` m lattice."""
    W, D = graph.house.extent
    u, v = np.meshgrid(np.arange(step / 2, W, step), np.arange(step / 2, D, step))
    pts = np.stack([u.ravel(), v.ravel()], 1)
    return pts[graph.navigable(pts)]


def chance_fraction(graph: VisGraph, goal: np.ndarray, pts: np.ndarray, radius: float = 3.0) -> float:
    """Share of the lattice ``pts`` whose geodesic distance to ``goal`` is below ``radius``."""
    near = pts[np.linalg.norm(pts - goal, axis=1) < radius]  # geodesic >= euclidean
    seen = graph._visible_from(
        np.asarray(goal, dtype=np.float64), near
    )  # straight line: geodesic = euclidean
    hit = int(seen.sum()) + sum(graph.geodesic(p, goal) < radius for p in near[~seen])
    return hit / max(1, len(pts))


def targets(house: House, graph: VisGraph) -> np.ndarray:
    """What a random-landmark walker may walk to: a point in front of every piece of furniture, room centres."""
    out = []
    for o in house.landmarks:
        f = np.array([math.cos(o.facing), math.sin(o.facing)])
        depth = o.size[1] if abs(f[1]) > 0.5 else o.size[0]
        out.append(np.asarray(o.center) + f * (depth + 0.7))
    for r in house.rooms:
        out.append(np.array([(r.bounds[0] + r.bounds[2]) / 2, (r.bounds[1] + r.bounds[3]) / 2]))
    pts = np.array(out)
    return pts[graph.navigable(pts)]


def random_landmark_sr(graph: VisGraph, goal: np.ndarray, tg: np.ndarray, radius: float = 3.0) -> float:
    near = tg[np.linalg.norm(tg - goal, axis=1) < radius]
    seen = graph._visible_from(np.asarray(goal, dtype=np.float64), near)
    return (int(seen.sum()) + sum(graph.geodesic(t, goal) < radius for t in near[~seen])) / max(1, len(tg))


def geodesic_error(graph: VisGraph, lower: VisGraph, pairs: list[tuple[np.ndarray, np.ndarray]]) -> float:
    """Max of (d_used - d_lower) / d_lower over point pairs (d_lower <= exact <= d_used)."""
    err = 0.0
    for a, b in pairs:
        d, lo = graph.geodesic(a, b), lower.geodesic(a, b)
        if math.isfinite(d) and lo > 0.05:
            err = max(err, (d - lo) / lo)
    return err


def mention_visibility(scene: EmbeddedScene, ep: VLNEpisode, sensor_height: float) -> tuple[int, int]:
    """(grounded, total) landmark mentions of an episode (``info.landmarks``, written by the generator).

    Every frame of the reference path is a candidate: the ``gt_locations`` looking along the path (the last
    one along the final heading), rendered as segmentation masks until the landmark is found.
    """
    house, names = scene.house, scene.body_names()
    body = {n: i for i, n in enumerate(names)}
    plan = np.array([to_plan(p) for p in ep.gt_locations])
    heads = [heading_of_yaw(quat_to_yaw(ep.start_rotation))]
    for a, b in zip(plan[:-1], plan[1:], strict=True):
        heads.append(math.atan2(b[1] - a[1], b[0] - a[0]))
    rooms = {house.room_at(*p).name for p in plan}
    mentions = list(ep.info.get("landmarks", []))
    ok = 0
    for name in mentions:
        if name == ep.info.get("goal_object"):
            ok += 1
            continue
        ob = next((o for o in house.landmarks if o.name == name), None)
        if ob is None or ob.room not in rooms:
            continue
        for i in np.argsort(np.linalg.norm(plan - np.asarray(ob.center), axis=1)):
            seg = scene.segment(plan[i], heads[i], sensor_height)
            if (seg == body[name]).sum() >= VISIBLE_PIXELS * seg.size:
                ok += 1
                break
    return ok, len(mentions)


def blank_first_frame(scene: EmbeddedScene, ep: VLNEpisode, sensor_height: float) -> bool:
    house, names = scene.house, scene.body_names()
    p = to_plan(ep.start_position)
    seg = scene.segment(p, heading_of_yaw(quat_to_yaw(ep.start_rotation)), sensor_height, floors=True)
    own = {names.index("walls"), names.index(house.room_at(*p).name), -1}
    furniture = [i for i, n in enumerate(names) if n.startswith("lm_")]
    own_share = np.isin(seg, list(own)).mean()
    seen = np.isin(seg, furniture).mean()
    return bool(own_share >= 0.9 and seen < VISIBLE_PIXELS)
