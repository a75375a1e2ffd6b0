"""Exact collision geometry and exact geodesics of a :class:`~.house.House` (reduced visibility graph).

Free space for an agent of radius ``r`` is the house interior minus every obstacle grown by ``r``: boxes become
rounded boxes, cylinders discs. Shortest paths in such a space are straight segments that bend only around
obstacle corners. Each rounded corner is replaced by its circumscribed polygon (``arc_segments`` edges per
quarter circle), whose vertices are the graph nodes; an edge joins two nodes when the straight segment between
them keeps a clearance of at least ``r`` from every obstacle and is tangent to the obstacle at both ends (the
*reduced* visibility graph: a shortest path never bends at a vertex it could cut). Distances are then Dijkstra
on that graph (networkx). The only approximation is the polygonised arc: going round a corner costs
``tan(phi)/phi`` (``phi = pi / (4 arc_segments)``) times the arc, +1.3 % of ~0.16 m per 90 deg turn for 4
segments, i.e. < 0.1 % of a 10 m path (tests/vln/test_geodesic.py checks it against shapely).

A query point ``p`` joins the graph on the fly: ``d(p) = min over nodes v visible from p of |p - v| + D(v)``,
evaluated in increasing order of that value so the first visible node gives the answer.
"""

from __future__ import annotations

import math

import networkx as nx
import numpy as np
import shapely

from spikevla_cli.vln.embedded.house import House

EPS = 1e-7


def _seg_point_dist(a: np.ndarray, b: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Distance from points ``p (..., 2)`` to segments ``a, b (..., 2)`` (broadcast)."""
    ab = b - a
    t = np.clip(((p - a) * ab).sum(-1) / np.maximum((ab * ab).sum(-1), 1e-18), 0.0, 1.0)
    return np.linalg.norm(a + t[..., None] * ab - p, axis=-1)


def _box_dist(p: np.ndarray, c: np.ndarray, h: np.ndarray) -> np.ndarray:
    """Signed distance from points ``p (..., 2)`` to axis-aligned boxes (centre ``c``, half extents ``h``)."""
    q = np.abs(p - c) - h
    return np.linalg.norm(np.maximum(q, 0.0), axis=-1) + np.minimum(q.max(-1), 0.0)


class Geometry:
    """Obstacles of a house as arrays; exact clearance and segment tests."""

    def __init__(self, house: House):
        self.house = house
        boxes = [o for o in house.obstacles if o.shape == "box"]
        cyls = [o for o in house.obstacles if o.shape == "cylinder"]
        self.bc = np.array([o.center for o in boxes], dtype=np.float64).reshape(-1, 2)
        self.bh = np.array([o.size[:2] for o in boxes], dtype=np.float64).reshape(-1, 2)
        self.cc = np.array([o.center for o in cyls], dtype=np.float64).reshape(-1, 2)
        self.cr = np.array([o.size[0] for o in cyls], dtype=np.float64)
        self.extent = house.extent
        self._grown: dict[float, object] = {}

    def clearance(self, pts: np.ndarray) -> np.ndarray:
        """Signed distance ``(N,)`` from points ``(N, 2)`` to the nearest obstacle (negative inside)."""
        pts = np.asarray(pts, dtype=np.float64).reshape(-1, 2)
        best = np.full(len(pts), np.inf)
        if len(self.bc):
            best = np.minimum(best, _box_dist(pts[:, None], self.bc[None], self.bh[None]).min(1))
        if len(self.cc):
            best = np.minimum(best, (np.linalg.norm(pts[:, None] - self.cc[None], axis=-1) - self.cr).min(1))
        return best

    def navigable(self, pts: np.ndarray, radius: float) -> np.ndarray:
        """``(N,)`` bool: inside the house shell and at least ``radius`` from every obstacle."""
        pts = np.asarray(pts, dtype=np.float64).reshape(-1, 2)
        W, D = self.extent
        inside = (pts[:, 0] > 0) & (pts[:, 0] < W) & (pts[:, 1] > 0) & (pts[:, 1] < D)
        return inside & (self.clearance(pts) >= radius - EPS)

    def grown(self, radius: float) -> shapely.Geometry:
        """The obstacles grown by ``radius`` (minus 1 um, so tangent segments do not touch) as one prepared
        shapely geometry; arcs are 64-gons inscribed in the true circle (they cut it by < 0.2 mm)."""
        key = round(float(radius), 9)
        if key not in self._grown:
            r = float(radius) - 1e-6
            geoms = [
                shapely.box(*(c - h), *(c + h)).buffer(r, quad_segs=16)
                for c, h in zip(self.bc, self.bh, strict=True)
            ]
            geoms += [
                shapely.Point(*c).buffer(R + r, quad_segs=16) for c, R in zip(self.cc, self.cr, strict=True)
            ]
            u = shapely.unary_union(geoms)
            shapely.prepare(u)
            self._grown[key] = u
        return self._grown[key]

    def segments_clear(self, a: np.ndarray, b: np.ndarray, radius: float) -> np.ndarray:
        """``(M,)`` bool: a disc of ``radius`` sweeps straight from ``a[i]`` to ``b[i]`` touching nothing."""
        a, b = np.atleast_2d(a).astype(np.float64), np.atleast_2d(b).astype(np.float64)
        if len(a) == 0:
            return np.zeros(0, dtype=bool)
        lines = shapely.linestrings(np.stack([a, b], 1))
        return ~shapely.intersects(self.grown(radius), lines)

    def segments_clear_exact(self, a: np.ndarray, b: np.ndarray, radius: float | np.ndarray) -> np.ndarray:
        """Same as :meth:`segments_clear` with exact circles, in numpy (used for odd radii).

        Exact for boxes: a segment and a box that do not intersect are closest at an endpoint of one of them.
        """
        a, b = np.atleast_2d(a).astype(np.float64), np.atleast_2d(b).astype(np.float64)
        r = np.broadcast_to(np.asarray(radius, dtype=np.float64), (len(a),)) - EPS
        ok = np.ones(len(a), dtype=bool)
        for s in range(0, len(a), 1024):
            A, B, R = a[s : s + 1024, None], b[s : s + 1024, None], r[s : s + 1024, None]
            if len(self.bc):
                c, h = self.bc[None], self.bh[None]
                d = np.minimum(_box_dist(A, c, h), _box_dist(B, c, h))
                for sx, sy in ((1, 1), (1, -1), (-1, 1), (-1, -1)):
                    d = np.minimum(d, _seg_point_dist(A, B, c + h * np.array([sx, sy])))
                d = np.where(_seg_hits_box(A, B, c, h), 0.0, d)
                ok[s : s + 1024] &= (d >= R).all(1)
            if len(self.cc):
                d = _seg_point_dist(A, B, self.cc[None]) - self.cr[None]
                ok[s : s + 1024] &= (d >= R).all(1)
        return ok


def _seg_hits_box(a: np.ndarray, b: np.ndarray, c: np.ndarray, h: np.ndarray) -> np.ndarray:
    """Slab test: does segment a->b intersect the closed box? Broadcast ``(M, K)``."""
    d = b - a
    lo, hi = c - h, c + h
    with np.errstate(divide="ignore", invalid="ignore"):
        t1, t2 = (lo - a) / d, (hi - a) / d
    tmin = np.where(np.abs(d) < 1e-15, np.where((a >= lo) & (a <= hi), -np.inf, np.inf), np.minimum(t1, t2))
    tmax = np.where(np.abs(d) < 1e-15, np.where((a >= lo) & (a <= hi), np.inf, -np.inf), np.maximum(t1, t2))
    t0, t1_ = np.maximum(tmin.max(-1), 0.0), np.minimum(tmax.min(-1), 1.0)
    return t0 <= t1_


class VisGraph:
    """Reduced visibility graph of a house for an agent of ``radius`` m. ``geodesic(a, goal)`` is exact."""

    def __init__(self, house: House, radius: float = 0.1, arc_segments: int = 4, inscribed: bool = False):
        """``inscribed=True`` puts the nodes on the arcs (the inscribed polygon): its distances are a lower
        bound of the exact ones, as the default circumscribed graph's are an upper bound (used by the audit)."""
        self.house, self.radius, self.geo = house, float(radius), Geometry(house)
        k, r = int(arc_segments), self.radius
        pts, prev, nxt = [], [], []
        off = (
            0.0 if inscribed else 0.5
        )  # node angles: on the arc at j/k, or tangent-line crossings at (j+.5)/k
        grow = (lambda x: x + 1e-7) if inscribed else (lambda x: x / math.cos(math.pi / (4 * k)) + 1e-6)
        for c, h in zip(self.geo.bc, self.geo.bh, strict=True):
            poly = []
            for q, (sx, sy) in enumerate(((1, 1), (-1, 1), (-1, -1), (1, -1))):  # counter-clockwise corners
                corner = c + h * np.array([sx, sy])
                for j in range(k + (1 if inscribed else 0)):
                    a = math.pi / 2 * (q + (j + off) / k)
                    poly.append(corner + grow(r) * np.array([math.cos(a), math.sin(a)]))
            self._add_poly(poly, pts, prev, nxt)
        for c, R in zip(self.geo.cc, self.geo.cr, strict=True):
            n = 4 * k
            rr = (R + r + 1e-7) if inscribed else (R + r) / math.cos(math.pi / n) + 1e-6
            poly = [c + rr * np.array([math.cos(2 * math.pi * (j + off) / n), math.sin(2 * math.pi * (j + off) / n)])
                    for j in range(n)]  # fmt: skip
            self._add_poly(poly, pts, prev, nxt)
        pts, prev, nxt = (
            np.array(pts).reshape(-1, 2),
            np.array(prev).reshape(-1, 2),
            np.array(nxt).reshape(-1, 2),
        )
        keep = self.geo.navigable(pts, r)
        self.nodes, self._prev, self._next = pts[keep], prev[keep], nxt[keep]
        self.graph = nx.Graph()
        self.graph.add_nodes_from(range(len(self.nodes)))
        n = len(self.nodes)
        i, j = np.triu_indices(n, 1)
        sel = self._tangent(i, self.nodes[j]) & self._tangent(j, self.nodes[i])
        i, j = i[sel], j[sel]
        vis = self.geo.segments_clear(self.nodes[i], self.nodes[j], r)
        i, j = i[vis], j[vis]
        w = np.linalg.norm(self.nodes[i] - self.nodes[j], axis=1)
        self.graph.add_weighted_edges_from(zip(i.tolist(), j.tolist(), w.tolist(), strict=True))
        self._fields: dict[tuple[float, float], tuple[np.ndarray, np.ndarray]] = {}

    @staticmethod
    def _add_poly(
        poly: list[np.ndarray], pts: list[np.ndarray], prev: list[np.ndarray], nxt: list[np.ndarray]
    ) -> None:
        for j, p in enumerate(poly):
            pts.append(p)
            prev.append(poly[j - 1])
            nxt.append(poly[(j + 1) % len(poly)])

    def _tangent(self, idx: np.ndarray, other: np.ndarray) -> np.ndarray:
        """Whether the line from node ``idx`` towards ``other`` keeps both polygon neighbours on one side."""
        v = self.nodes[idx]
        d = other - v
        c1 = d[..., 0] * (self._prev[idx] - v)[..., 1] - d[..., 1] * (self._prev[idx] - v)[..., 0]
        c2 = d[..., 0] * (self._next[idx] - v)[..., 1] - d[..., 1] * (self._next[idx] - v)[..., 0]
        return c1 * c2 >= -1e-12

    # ---- queries ----------------------------------------------------------------------------------------
    def navigable(self, pts: np.ndarray) -> np.ndarray:
        return self.geo.navigable(pts, self.radius)

    def _visible_from(self, p: np.ndarray, targets: np.ndarray) -> np.ndarray:
        """Segments p -> targets clear; a point inside the grown obstacles (a legged robot brushing a wall) is
        tested with its own clearance so it is not blocked by the obstacle it already touches."""
        c = float(self.geo.clearance(p[None])[0])
        a = np.broadcast_to(p, targets.shape)
        if c >= self.radius - EPS:
            return self.geo.segments_clear(a, targets, self.radius)
        return self.geo.segments_clear_exact(a, targets, max(0.0, c))

    def field(self, goal: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Exact distance ``(N,)`` from every node to ``goal`` and each node's successor towards it (-1: goal)."""
        goal = np.asarray(goal, dtype=np.float64)
        key = (round(float(goal[0]), 5), round(float(goal[1]), 5))
        if key not in self._fields:
            n = len(self.nodes)
            near = self._tangent(np.arange(n), goal[None]) & self._visible_from(goal, self.nodes)
            g = self.graph
            g.add_node(-1)
            for v in np.nonzero(near)[0]:
                g.add_edge(-1, int(v), weight=float(np.linalg.norm(self.nodes[v] - goal)))
            pred, dist = nx.dijkstra_predecessor_and_distance(g, -1)
            g.remove_node(-1)
            D = np.array([dist.get(v, np.inf) for v in range(n)])
            succ = np.array([pred[v][0] if v in pred and pred[v] else -2 for v in range(n)], dtype=np.int64)
            if len(self._fields) > 256:  # bound memory over a long evaluation
                self._fields.clear()
            self._fields[key] = (D, succ)
        return self._fields[key]

    def first_hop(self, a: np.ndarray, goal: np.ndarray) -> tuple[float, int]:
        """(geodesic distance, first node on the shortest path; -1 = straight to the goal, -2 = unreachable)."""
        a, goal = np.asarray(a, dtype=np.float64), np.asarray(goal, dtype=np.float64)
        D, _ = self.field(goal)
        n = len(self.nodes)
        targets = np.vstack([self.nodes, goal[None]])
        full = np.linalg.norm(targets - a, axis=1) + np.append(D, 0.0)
        tangent = np.append(
            self._tangent(np.arange(n), a[None]), True
        )  # the goal itself is always a candidate
        # The tangency filter only prunes: the first hop of a shortest path is tangent at a true rounded corner,
        # but a point within millimetres of a grown obstacle can see only the polygonised corner's vertices it
        # is not tangent to. Then the nodes it pruned are tried too (exact, just slower), instead of inf; the
        # tangent ones were all seen to be hidden already.
        for cand in (np.where(tangent, full, np.inf), np.where(tangent, np.inf, full)):
            order = np.argsort(cand, kind="stable")
            order = order[np.isfinite(cand[order])]
            s, step = 0, 24
            while s < len(order):  # growing chunks: the answer is usually among the first few candidates
                chunk = order[s : s + step]
                s, step = s + step, step * 3
                vis = self._visible_from(a, targets[chunk])
                if vis.any():
                    v = int(chunk[np.argmax(vis)])
                    return float(cand[v]), (-1 if v == n else v)
        return math.inf, -2

    def geodesic(self, a: np.ndarray, goal: np.ndarray) -> float:
        """Geodesic distance (m) from plan point ``a`` to ``goal``; ``inf`` if unreachable."""
        return self.first_hop(a, goal)[0]

    def path(self, a: np.ndarray, goal: np.ndarray) -> np.ndarray:
        """Shortest path ``(K, 2)`` from ``a`` to ``goal`` (both included; empty if unreachable)."""
        d, hop = self.first_hop(a, goal)
        if not math.isfinite(d):
            return np.zeros((0, 2))
        _, succ = self.field(goal)
        out = [np.asarray(a, dtype=np.float64)]
        while hop >= 0:
            out.append(self.nodes[hop])
            hop = int(succ[hop])
        out.append(np.asarray(goal, dtype=np.float64))
        return np.array(out)
