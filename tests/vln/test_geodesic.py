"""Exact geometry and geodesics: clearance, segment tests, the visibility graph against hand values and shapely."""

from __future__ import annotations

import math

import networkx as nx
import numpy as np
import pytest
import shapely

from spikevla_cli.vln.embedded.geodesic import Geometry, VisGraph
from spikevla_cli.vln.embedded.house import WALL_T, House, Obstacle, Room, generate_house
from spikevla_cli.vln.frames import quat_to_yaw, to_habitat, to_plan, yaw_to_quat


def _box_house(inner_wall: bool = False, sealed: bool = False, pillar: bool = False) -> House:
    """A 6 x 4 m box; optionally a wall at u = 3 from v = 0 to v = 3 (1 m gap at the top), or all across."""
    obs = [
        Obstacle("s", "box", (3, 0), (3.05, 0.05, 1), (1, 1, 1)), Obstacle("n", "box", (3, 4), (3.05, 0.05, 1), (1, 1, 1)),
        Obstacle("w", "box", (0, 2), (0.05, 2.05, 1), (1, 1, 1)), Obstacle("e", "box", (6, 2), (0.05, 2.05, 1), (1, 1, 1)),
    ]  # fmt: skip
    if inner_wall:
        obs.append(Obstacle("mid", "box", (3, 1.5), (0.05, 1.5, 1), (1, 1, 1)))
    if sealed:
        obs.append(Obstacle("mid", "box", (3, 2.0), (0.05, 2.0, 1), (1, 1, 1)))
    if pillar:
        obs.append(Obstacle("p", "cylinder", (3, 2.0), (0.4, 0.4, 1), (1, 1, 1), "plant"))
    return House("box", [Room("a", (0.05, 0.05, 5.95, 3.95))], obs, [], (6.0, 4.0))


def test_frames_round_trip_and_conventions() -> None:
    for yaw in np.linspace(-3.0, 3.0, 13):
        assert quat_to_yaw(yaw_to_quat(yaw)) == pytest.approx(yaw, abs=1e-9)
    p = np.array([1.5, 0.0, -2.5])
    assert to_plan(p).tolist() == [1.5, 2.5] and to_habitat(to_plan(p)).tolist() == p.tolist()


def test_clearance_and_segment_tests_are_exact() -> None:
    g = Geometry(_box_house(inner_wall=True))
    assert g.clearance(np.array([[1.0, 2.0]]))[0] == pytest.approx(0.95)  # to the west wall's face
    assert (
        not g.navigable(np.array([[3.0, 3.08]]), 0.1).any()
        and g.navigable(np.array([[3.0, 3.12]]), 0.1).all()
    )
    # a segment passing 0.12 m above the wall end (v = 3.0) clears r = 0.1, not r = 0.15
    a, b = np.array([[2.0, 3.12]]), np.array([[4.0, 3.12]])
    assert g.segments_clear(a, b, 0.1)[0] and not g.segments_clear(a, b, 0.15)[0]
    assert g.segments_clear_exact(a, b, 0.1)[0] and not g.segments_clear_exact(a, b, 0.15)[0]
    rng = np.random.default_rng(0)
    a, b = rng.uniform([0, 0], [6, 4], (300, 2)), rng.uniform([0, 0], [6, 4], (300, 2))
    fast, exact = g.segments_clear(a, b, 0.1), g.segments_clear_exact(a, b, 0.1)
    assert (fast == exact).mean() > 0.99  # they differ only within 0.2 mm of an arc


def test_open_room_is_euclidean_and_a_sealed_wall_is_unreachable() -> None:
    g = VisGraph(_box_house(), radius=0.1)
    a, b = np.array([0.7, 0.9]), np.array([5.1, 3.3])
    assert g.geodesic(a, b) == pytest.approx(float(np.linalg.norm(a - b)), abs=1e-9)
    sealed = VisGraph(_box_house(sealed=True), radius=0.1)
    assert math.isinf(sealed.geodesic(np.array([2.0, 1.0]), np.array([4.0, 1.0])))
    assert len(sealed.path(np.array([2.0, 1.0]), np.array([4.0, 1.0]))) == 0


def test_geodesic_round_a_wall_end_matches_the_exact_value() -> None:
    """Over the wall end the exact path is tangent, arc, 0.1 m across the top, arc, tangent (mirror image)."""
    g = VisGraph(_box_house(inner_wall=True), radius=0.1)
    a, b, r = np.array([2.0, 1.0]), np.array([4.0, 1.0]), 0.1
    c1 = np.array([3 - WALL_T / 2, 3.0])  # the wall's top-left corner
    da = float(np.linalg.norm(a - c1))
    theta = math.atan2(a[1] - c1[1], a[0] - c1[0]) % (2 * math.pi)  # a seen from the corner (~245 deg)
    tangent_at = theta - math.acos(r / da)  # tangent point on the corner's circle (~157 deg)
    exact = 2 * (math.sqrt(da * da - r * r) + r * (tangent_at - math.pi / 2)) + WALL_T
    d = g.geodesic(a, b)
    assert exact - 1e-6 <= d <= exact * 1.001
    lower = VisGraph(_box_house(inner_wall=True), radius=0.1, arc_segments=16, inscribed=True)
    assert exact * 0.999 <= lower.geodesic(a, b) <= exact + 1e-6


def _shapely_geodesic(house: House, r: float, a: np.ndarray, b: np.ndarray) -> float:
    """Independent reference: full visibility graph over shapely's buffered-obstacle vertices + networkx."""
    geoms = []
    for o in house.obstacles:
        if o.shape == "box":
            geoms.append(shapely.box(o.center[0] - o.size[0], o.center[1] - o.size[1],
                                     o.center[0] + o.size[0], o.center[1] + o.size[1]).buffer(r, quad_segs=8))  # fmt: skip
        else:
            geoms.append(shapely.Point(o.center).buffer(o.size[0] + r, quad_segs=8))
    free = shapely.box(0, 0, *house.extent).difference(shapely.unary_union(geoms))
    obstacles = shapely.unary_union(geoms).buffer(-1e-6)
    shapely.prepare(obstacles)
    pts = [a, b] + [np.array(c) for c in shapely.get_coordinates(free.boundary)]
    pts = [p for p in pts if not obstacles.contains(shapely.Point(p))]
    P = np.array(pts)
    i, j = np.triu_indices(len(P), 1)
    vis = ~shapely.intersects(obstacles, shapely.linestrings(np.stack([P[i], P[j]], 1)))
    G = nx.Graph()
    G.add_weighted_edges_from(zip(i[vis], j[vis], np.linalg.norm(P[i[vis]] - P[j[vis]], axis=1), strict=True))
    return nx.shortest_path_length(G, 0, 1, weight="weight")


def test_visibility_graph_agrees_with_an_independent_shapely_construction() -> None:
    """Within 0.5 % (the issue's bound): shapely's inscribed 8-per-quarter arcs are slightly shorter."""
    house = _box_house(inner_wall=True, pillar=False)
    house.obstacles.append(Obstacle("p", "cylinder", (1.5, 2.5), (0.3, 0.3, 1), (1, 1, 1), "plant"))
    house.obstacles.append(Obstacle("t", "box", (4.5, 1.2), (0.4, 0.3, 0.4), (1, 1, 1), "table"))
    g = VisGraph(house, 0.1)
    rng = np.random.default_rng(1)
    pts = rng.uniform([0.2, 0.2], [5.8, 3.8], (40, 2))
    pts = pts[g.navigable(pts)]
    for a, b in zip(pts[:8], pts[8:16], strict=True):
        ref = _shapely_geodesic(house, 0.1, a, b)
        assert g.geodesic(a, b) == pytest.approx(ref, rel=5e-3)
        assert g.geodesic(a, b) >= ref - 1e-6  # circumscribed arcs never under-estimate


def test_generated_house_geodesics_are_bracketed_within_half_a_percent() -> None:
    house = generate_house(3)
    g, lower = VisGraph(house, 0.1), VisGraph(house, 0.1, arc_segments=16, inscribed=True)
    rng = np.random.default_rng(2)
    W, D = house.extent
    pts = rng.uniform([0, 0], [W, D], (60, 2))
    pts = pts[g.navigable(pts)][:20]
    for a, b in zip(pts[:10], pts[10:20], strict=False):
        d, lo = g.geodesic(a, b), lower.geodesic(a, b)
        assert math.isfinite(d) and lo - 1e-6 <= d <= lo * 1.005
        path = g.path(a, b)
        assert np.linalg.norm(np.diff(path, axis=0), axis=1).sum() == pytest.approx(d, rel=1e-9)
        assert g.geo.segments_clear(path[:-1], path[1:], 0.1).all()  # the path itself is collision-free


def test_a_point_millimetres_from_a_grown_obstacle_still_has_its_geodesic() -> None:
    """Regression: a random walk on val_unseen ended 4.7 mm outside the grown obstacles, where the only visible
    node is a polygonised-corner vertex the point is not tangent to; the tangency pruning alone gave inf (NE
    missing). The fallback to every visible node gives the bracketed exact value."""
    house = House.load("data/vln/embedded/scenes/embedded/house_1001/house_1001.json")
    g, lower = VisGraph(house, 0.1), VisGraph(house, 0.1, arc_segments=16, inscribed=True)
    a, goal = np.array([8.02981095, 18.37537101]), np.array([10.17434689, 0.96298078])  # episode 21001008
    assert g.geo.clearance(a[None])[0] == pytest.approx(0.1047, abs=1e-4)
    d, lo = g.geodesic(a, goal), lower.geodesic(a, goal)
    assert math.isfinite(d) and lo - 1e-6 <= d <= lo * 1.005
    path = g.path(a, goal)
    assert np.linalg.norm(np.diff(path, axis=0), axis=1).sum() == pytest.approx(d, rel=1e-9)
