"""Exact collision geometry and grid geodesics for a :class:`~spikevla_cli.vln.house.House`.

Collision is exact: a point is navigable iff it lies inside the outer shell and its clearance (signed distance to
the nearest box/cylinder) is at least the agent radius. Geodesics are shortest paths on a 16-connected grid of
navigable cell centres (scipy.sparse.csgraph Dijkstra), which over-estimates the true free-space geodesic by at
most 1/cos(13.3 deg) - 1 = 2.7 % (vs 8.2 % for 8-connectivity); a continuous query adds the straight step from the
point to the best of its 5x5 neighbouring cells.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from spikevla_cli.vln.house import House

# half of the 16-neighbourhood (the graph is undirected); each with the cells a move sweeps through
_MOVES = [
    ((0, 1), []), ((1, 0), []), ((1, 1), [(0, 1), (1, 0)]), ((1, -1), [(0, -1), (1, 0)]),
    ((1, 2), [(0, 1), (1, 1)]), ((2, 1), [(1, 0), (1, 1)]), ((1, -2), [(0, -1), (1, -1)]),
    ((2, -1), [(1, 0), (1, -1)]),
]  # fmt: skip


class NavGrid:
    """Navigable grid of a house for an agent of ``radius`` metres.

    Attributes:
        free: ``(ny, nx)`` bool, cell ``[j, i]`` centred at ``(u0 + (i+.5) res, v0 + (j+.5) res)``.
    """

    def __init__(self, house: House, radius: float = 0.1, resolution: float = 0.05):
        self.house, self.radius, self.res = house, float(radius), float(resolution)
        boxes = [o for o in house.obstacles if o.shape == "box"]
        cyls = [o for o in house.obstacles if o.shape == "cylinder"]
        self._bc = np.array([o.center for o in boxes], dtype=np.float64).reshape(-1, 2)
        self._bh = np.array([o.size[:2] for o in boxes], dtype=np.float64).reshape(-1, 2)
        self._cc = np.array([o.center for o in cyls], dtype=np.float64).reshape(-1, 2)
        self._cr = np.array([o.size[0] for o in cyls], dtype=np.float64)
        W, D = house.extent
        self.nx, self.ny = int(math.ceil(W / self.res)), int(math.ceil(D / self.res))
        iu, jv = np.meshgrid(np.arange(self.nx), np.arange(self.ny))
        self.centers = np.stack([(iu + 0.5) * self.res, (jv + 0.5) * self.res], -1)  # (ny, nx, 2)
        self.free = self.navigable(self.centers.reshape(-1, 2)).reshape(self.ny, self.nx)
        self.graph = self._build_graph()
        self._fields: dict[tuple[float, float], tuple[np.ndarray, np.ndarray]] = {}

    # ---- exact geometry -------------------------------------------------------------------------------
    def clearance(self, pts: np.ndarray) -> np.ndarray:
        """Signed distance ``(N,)`` from points ``(N, 2)`` to the nearest obstacle (negative inside)."""
        pts = np.asarray(pts, dtype=np.float64).reshape(-1, 2)
        best = np.full(len(pts), np.inf)
        if len(self._bc):
            q = np.abs(pts[:, None, :] - self._bc[None]) - self._bh[None]  # (N, B, 2)
            out = np.linalg.norm(np.maximum(q, 0.0), axis=-1)
            inside = np.minimum(q.max(-1), 0.0)
            best = np.minimum(best, (out + inside).min(1))
        if len(self._cc):
            d = np.linalg.norm(pts[:, None, :] - self._cc[None], axis=-1) - self._cr[None]
            best = np.minimum(best, d.min(1))
        return best

    def navigable(self, pts: np.ndarray, radius: float | None = None) -> np.ndarray:
        """``(N,)`` bool: inside the house shell and at least ``radius`` from every obstacle."""
        pts = np.asarray(pts, dtype=np.float64).reshape(-1, 2)
        r = self.radius if radius is None else radius
        W, D = self.house.extent
        inside = (pts[:, 0] > 0) & (pts[:, 0] < W) & (pts[:, 1] > 0) & (pts[:, 1] < D)
        return inside & (self.clearance(pts) >= r)

    def segment_clear(
        self, a: np.ndarray, b: np.ndarray, radius: float | None = None, step: float = 0.02
    ) -> bool:
        """Whether a disc of ``radius`` can sweep straight from ``a`` to ``b`` (sampled every ``step`` m)."""
        n = max(2, int(np.linalg.norm(np.subtract(b, a)) / step) + 1)
        t = np.linspace(0.0, 1.0, n)[:, None]
        return bool(self.navigable(np.asarray(a) * (1 - t) + np.asarray(b) * t, radius).all())

    # ---- grid -----------------------------------------------------------------------------------------
    def _build_graph(self):
        free, ny, nx = self.free, self.ny, self.nx
        rows, cols, w = [], [], []
        idx = np.arange(ny * nx).reshape(ny, nx)
        for (dj, di), via in _MOVES:
            j0, j1 = max(0, -dj), ny - max(0, dj)
            i0, i1 = max(0, -di), nx - max(0, di)
            ok = free[j0:j1, i0:i1] & free[j0 + dj : j1 + dj, i0 + di : i1 + di]
            for vj, vi in via:
                ok &= free[j0 + vj : j1 + vj, i0 + vi : i1 + vi]
            rows.append(idx[j0:j1, i0:i1][ok])
            cols.append(idx[j0 + dj : j1 + dj, i0 + di : i1 + di][ok])
            w.append(np.full(int(ok.sum()), self.res * math.hypot(dj, di)))
        r, c, ww = np.concatenate(rows), np.concatenate(cols), np.concatenate(w)
        return coo_matrix((ww, (r, c)), shape=(ny * nx, ny * nx)).tocsr()

    def cell_of(self, p: np.ndarray) -> tuple[int, int]:
        """Nearest navigable cell ``(j, i)`` to plan point ``p`` (searched in a growing window)."""
        i, j = int(p[0] // self.res), int(p[1] // self.res)
        for k in range(1, 40):
            j0, j1, i0, i1 = max(0, j - k), min(self.ny, j + k + 1), max(0, i - k), min(self.nx, i + k + 1)
            win = self.free[j0:j1, i0:i1]
            if win.any():
                c = self.centers[j0:j1, i0:i1][win]
                jj, ii = np.nonzero(win)
                m = int(np.argmin(np.linalg.norm(c - p, axis=-1)))
                return j0 + int(jj[m]), i0 + int(ii[m])
        return -1, -1

    def field(self, goal: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Geodesic distance ``(ny, nx)`` from every cell to ``goal`` and the predecessor toward it (cached)."""
        key = (round(float(goal[0]), 4), round(float(goal[1]), 4))
        if key not in self._fields:
            j, i = self.cell_of(np.asarray(goal, dtype=np.float64))
            if j < 0:
                dist, pred = np.full(self.ny * self.nx, np.inf), np.full(self.ny * self.nx, -9999)
            else:
                dist, pred = dijkstra(
                    self.graph, directed=False, indices=j * self.nx + i, return_predecessors=True
                )
                dist = dist + float(np.linalg.norm(self.centers[j, i] - goal))
            if len(self._fields) > 64:  # bound memory over a long evaluation
                self._fields.clear()
            self._fields[key] = (dist.reshape(self.ny, self.nx), pred)
        return self._fields[key]

    def _near(self, p: np.ndarray, k: int = 2) -> tuple[np.ndarray, np.ndarray]:
        i, j = int(p[0] // self.res), int(p[1] // self.res)
        j0, j1, i0, i1 = max(0, j - k), min(self.ny, j + k + 1), max(0, i - k), min(self.nx, i + k + 1)
        jj, ii = np.mgrid[j0:j1, i0:i1]
        return jj.ravel(), ii.ravel()

    def geodesic(self, a: np.ndarray, goal: np.ndarray) -> float:
        """Geodesic distance (m) from plan point ``a`` to ``goal``; ``inf`` if unreachable."""
        a, goal = np.asarray(a, dtype=np.float64), np.asarray(goal, dtype=np.float64)
        dist, _ = self.field(goal)
        jj, ii = self._near(a)
        d = dist[jj, ii] + np.linalg.norm(self.centers[jj, ii] - a, axis=-1)
        d[~self.free[jj, ii]] = np.inf
        best = float(d.min()) if len(d) else math.inf
        if math.isinf(best):  # off the grid (a walking robot inside a planning margin): nearest free cell
            j, i = self.cell_of(a)
            best = float(dist[j, i] + np.linalg.norm(self.centers[j, i] - a)) if j >= 0 else math.inf
        return best

    def path(self, a: np.ndarray, goal: np.ndarray) -> np.ndarray:
        """Cell-centre path ``(K, 2)`` from the cell nearest ``a`` to the goal's cell (empty if unreachable)."""
        _, pred = self.field(goal)
        j, i = self.cell_of(np.asarray(a, dtype=np.float64))
        if j < 0:
            return np.zeros((0, 2))
        node, out = j * self.nx + i, []
        while node >= 0 and len(out) < self.nx * self.ny:
            out.append(node)
            node = int(pred[node])
        if not np.isfinite(self.field(goal)[0].ravel()[out[0]]):
            return np.zeros((0, 2))
        return self.centers.reshape(-1, 2)[out]
