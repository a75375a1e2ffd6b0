"""Houses, grid geodesics, frames and the discrete simulator's motion model."""

from __future__ import annotations

import math

import numpy as np
import pytest

from spikevla_cli.vln.frames import quat_to_yaw, to_habitat, to_plan, yaw_to_quat
from spikevla_cli.vln.house import WALL_T, House, Obstacle, Room, generate_house
from spikevla_cli.vln.navgrid import NavGrid


def _box_house(inner_wall: bool = False, sealed: bool = False) -> House:
    """A 6 x 4 m box; optionally a wall at u = 3 from v = 0 to v = 3 (1 m gap at the top) or all across."""
    obs = [
        Obstacle("s", "box", (3, 0), (3.05, 0.05, 1), (1, 1, 1)), Obstacle("n", "box", (3, 4), (3.05, 0.05, 1), (1, 1, 1)),
        Obstacle("w", "box", (0, 2), (0.05, 2.05, 1), (1, 1, 1)), Obstacle("e", "box", (6, 2), (0.05, 2.05, 1), (1, 1, 1)),
    ]  # fmt: skip
    if inner_wall:
        obs.append(Obstacle("mid", "box", (3, 1.5), (0.05, 1.5, 1), (1, 1, 1)))
    if sealed:
        obs.append(Obstacle("mid", "box", (3, 2.0), (0.05, 2.0, 1), (1, 1, 1)))
    return House("box", [Room("a", (0.05, 0.05, 5.95, 3.95))], obs, [], (6.0, 4.0))


def test_frames_round_trip_and_conventions() -> None:
    for yaw in np.linspace(-3.0, 3.0, 13):
        assert quat_to_yaw(yaw_to_quat(yaw)) == pytest.approx(yaw, abs=1e-9)
    p = np.array([1.5, 0.0, -2.5])
    assert to_plan(p).tolist() == [1.5, 2.5] and to_habitat(to_plan(p)).tolist() == p.tolist()


def test_clearance_is_exact_for_boxes() -> None:
    g = NavGrid(_box_house(), radius=0.1)
    assert g.clearance(np.array([[3.0, 2.0]]))[0] == pytest.approx(1.95)  # to the n/s wall faces
    assert not g.navigable(np.array([[3.0, 0.12]])).any() and g.navigable(np.array([[3.0, 0.16]])).all()


def test_geodesic_open_room_is_euclidean_within_grid_bound() -> None:
    g = NavGrid(_box_house(), radius=0.1)
    a, b = np.array([0.7, 0.9]), np.array([5.1, 3.3])
    d = g.geodesic(a, b)
    e = float(np.linalg.norm(a - b))
    assert e - 1e-6 <= d <= e * (1 / math.cos(math.radians(13.3))) + 2 * g.res


def test_geodesic_goes_around_a_wall() -> None:
    g = NavGrid(_box_house(inner_wall=True), radius=0.1)
    a, b = np.array([2.0, 1.0]), np.array([4.0, 1.0])
    # shortest path bends round the wall end at (3, 3.05 + r): two straight legs
    corner = np.array([3.0, 3.0 + WALL_T / 2 + 0.1])
    lower = 2 * float(np.linalg.norm(a - corner))
    d = g.geodesic(a, b)
    assert lower - 1e-6 <= d <= lower * 1.03 + 2 * g.res
    # a goal inside the wall snaps to the nearest navigable cell, as habitat's pathfinder snaps points
    assert g.geodesic(a, np.array([3.0, 1.0])) == pytest.approx(1.0, abs=2 * g.res)
    sealed = NavGrid(_box_house(sealed=True), radius=0.1)
    assert math.isinf(sealed.geodesic(a, b)) and len(sealed.path(a, b)) == 0


def test_generated_houses_are_deterministic_connected_and_unambiguous() -> None:
    h1, h2 = generate_house(3), generate_house(3)
    assert h1.to_json() == h2.to_json() and generate_house(4).to_json() != h1.to_json()
    for k in range(6):
        h = generate_house(k)
        names = [o.name for o in h.landmarks]
        assert len(names) == len(set(names)) and len(names) >= len(h.rooms)
        g = NavGrid(h)
        pts = g.centers[g.free]
        start = None
        for r in h.rooms:  # every room has a navigable cell reachable from the first room's
            u0, v0, u1, v1 = r.bounds
            inside = pts[(pts[:, 0] > u0) & (pts[:, 0] < u1) & (pts[:, 1] > v0) & (pts[:, 1] < v1)]
            assert len(inside), (h.scene, r.name)
            p = inside[np.argmin(np.linalg.norm(inside - [(u0 + u1) / 2, (v0 + v1) / 2], axis=1))]
            start = p if start is None else start
            assert math.isfinite(g.geodesic(p, start)), (h.scene, r.name)
        assert House.from_json(h.to_json()).to_json() == h.to_json()
