"""VLN-CE metrics, computed exactly as VLN-CE's ``habitat_extensions/measures.py`` + habitat-lab ``nav.py`` do.

Per episode (updated at reset and after every action, STOP included):
- ``ne``: geodesic distance from the final position to the goal (habitat DistanceToGoal).
- ``oracle_success`` (OS): 1 if any visited position (start included) had geodesic distance < ``success_distance``.
- ``success`` (SR): 1 if STOP was called and the final geodesic distance < ``success_distance`` (strict ``<``).
- ``spl``: ``success * d0 / max(d0, L)``, d0 = geodesic start->goal at reset, L = ``path_length``
  (Anderson et al. 2018, arXiv:1807.06757; habitat-lab SPL).
- ``path_length``: sum of Euclidean distances between consecutive positions (VLN-CE PathLength).
- ``ndtw``: ``exp(-DTW(Q, R) / (|R| * d_th))`` with Q = agent positions (consecutive exact duplicates skipped),
  R = gt ``locations``, Euclidean point distance, d_th = 3 m (Ilharco et al. 2019, arXiv:1907.05446; VLN-CE NDTW).
- ``sdtw``: ``success * ndtw``.
- ``steps``: number of actions taken (STOP counts, as VLN-CE StepsTaken).
DTW is exact dynamic programming by default; ``method="fastdtw"`` reproduces VLN-CE's ``FDTW: True`` (fastdtw,
radius 1), which never under-estimates DTW and so under-estimates nDTW.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np

from spikevla_cli.errors import SpikevlaError

DTW_METHODS = ("exact", "fastdtw")


def dtw(query: np.ndarray, reference: np.ndarray, method: str = "exact") -> float:
    """DTW cost between point sequences ``(N, D)`` and ``(M, D)`` with Euclidean point distance.

    Exact: ``D[i,j] = c(i,j) + min(D[i-1,j], D[i,j-1], D[i-1,j-1])``, swept by anti-diagonals (each diagonal
    depends only on the two before it), O(N*M) work in O(N+M) numpy calls.
    """
    q, r = np.asarray(query, dtype=np.float64), np.asarray(reference, dtype=np.float64)
    if len(q) == 0 or len(r) == 0:
        return math.inf
    if method == "fastdtw":
        from fastdtw import fastdtw
        from scipy.spatial.distance import euclidean

        return float(fastdtw(q, r, dist=euclidean)[0])
    if method != "exact":
        raise SpikevlaError(f"metrics.dtw={method}: choose from {', '.join(DTW_METHODS)}")
    n, m = len(q), len(r)
    cost = np.linalg.norm(q[:, None, :] - r[None, :, :], axis=-1)
    D = np.full((n + 1, m + 1), np.inf)
    D[0, 0] = 0.0
    for s in range(2, n + m + 1):  # s = i + j over 1-based cells
        i = np.arange(max(1, s - m), min(n, s - 1) + 1)
        j = s - i
        D[i, j] = cost[i - 1, j - 1] + np.minimum(np.minimum(D[i - 1, j], D[i, j - 1]), D[i - 1, j - 1])
    return float(D[n, m])


def ndtw(query: np.ndarray, reference: np.ndarray, threshold: float = 3.0, method: str = "exact") -> float:
    """Normalised DTW in (0, 1]; the normaliser is the number of reference points (VLN-CE, r4r dtw.py)."""
    if len(reference) == 0:
        return math.nan
    return math.exp(-dtw(query, reference, method) / (len(reference) * threshold))


def path_length(positions: Sequence[Sequence[float]]) -> float:
    p = np.asarray(positions, dtype=np.float64)
    return float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum()) if len(p) > 1 else 0.0


def spl(success: float, d0: float, length: float) -> float:
    """Per-episode SPL; ``d0 = 0`` (start inside the goal) counts as efficiency 1 when successful."""
    if d0 <= 0:
        return float(success)
    return float(success) * d0 / max(d0, length)


def dedup(points: Sequence[Sequence[float]]) -> list[list[float]]:
    """Drop consecutive exact duplicates (VLN-CE NDTW only appends a position that changed)."""
    out: list[list[float]] = []
    for p in points:
        p = [float(x) for x in p]
        if not out or p != out[-1]:
            out.append(p)
    return out


class EpisodeMeasures:
    """Tracks one episode the way habitat updates measures; ``result()`` gives the per-episode dict.

    Args:
        distance_to_goal: geodesic distance function of a Habitat position ``(3,)``.
        reference: gt ``locations`` ``(M, 3)`` for nDTW (None -> nDTW/SDTW are nan).
    """

    def __init__(
        self,
        distance_to_goal: Callable[[np.ndarray], float],
        reference: Sequence[Sequence[float]] | None,
        success_distance: float = 3.0,
        dtw_threshold: float = 3.0,
        dtw_method: str = "exact",
    ):
        if dtw_method not in DTW_METHODS:
            raise SpikevlaError(f"metrics.dtw={dtw_method}: choose from {', '.join(DTW_METHODS)}")
        self.dist_fn, self.reference = distance_to_goal, reference
        self.success_distance, self.dtw_threshold, self.dtw_method = (
            success_distance,
            dtw_threshold,
            dtw_method,
        )

    def reset(self, position: np.ndarray) -> None:
        p = [float(x) for x in position]
        self.positions, self.actions = [p], []
        self.d0 = self.d = float(self.dist_fn(np.asarray(p)))
        self.oracle_success = self.d < self.success_distance
        self.stop_called = False

    def update(self, action: int, position: np.ndarray) -> None:
        p = [float(x) for x in position]
        if not np.allclose(p, self.positions[-1], atol=1e-4):  # habitat recomputes only when the agent moved
            self.d = float(self.dist_fn(np.asarray(p)))
        self.positions.append(p)
        self.actions.append(int(action))
        self.oracle_success = self.oracle_success or self.d < self.success_distance
        self.stop_called = self.stop_called or action == 0

    def result(self) -> dict:
        success = float(self.stop_called and self.d < self.success_distance)
        length = path_length(self.positions)
        path = dedup(self.positions)
        if self.reference is not None and len(self.reference) > 0:
            nd = ndtw(np.asarray(path), np.asarray(self.reference), self.dtw_threshold, self.dtw_method)
        else:
            nd = math.nan
        return {
            "ne": self.d,
            "oracle_success": float(self.oracle_success),
            "success": success,
            "spl": spl(success, self.d0, length),
            "ndtw": nd,
            "sdtw": success * nd,
            "path_length": length,
            "steps": len(self.actions),
            "geodesic_distance": self.d0,
            "agent_path": path,
            "actions": list(self.actions),
        }


# per-episode key -> aggregate (contract) name
AGGREGATE_KEYS = {
    "ne": "ne",
    "oracle_success": "os",
    "success": "sr",
    "spl": "spl",
    "ndtw": "ndtw",
    "sdtw": "sdtw",
    "path_length": "path_length",
    "steps": "steps",
}

# optional per-episode keys -> aggregate names: energy of model agents, the legged backend's safety/tracking
LEGGED_KEYS = {
    "energy_j": "energy_j",
    "fell": "fall_rate",
    "stuck": "stuck_rate",
    "collisions": "collisions",
    "lin_vel_error": "lin_vel_error",
    "ang_vel_error": "ang_vel_error",
    "invalid_actions": "invalid_actions",  # agent=vla: unparseable answers per episode
    "vision_calls_per_step": "vision_calls_per_step",
    "oracle_agreement": "oracle_agreement",  # any agent, where the backend has the shortest-path sensor
    # agent=vla energy by module, firing rates of its spiking modules, memory of the model as evaluated
    **{
        k: k
        for k in (
            "energy/vision_j",
            "energy/projector_j",
            "energy/language_j",
            "ace",
            "firing_rate/vision",
            "firing_rate/language",
            "mem_mb",
        )
    },  # fmt: skip
}


def aggregate(results: Sequence[dict]) -> dict[str, float]:
    """Mean over episodes of every metric (VLN-CE ``stats_*.json``), under the contract names, plus ``episodes``.

    nan values (no gt path) are skipped for that metric and counted in ``<name>_missing``, never silently zeroed.
    """
    out: dict[str, float] = {"episodes": float(len(results))}
    keys = dict(AGGREGATE_KEYS)
    for k, name in LEGGED_KEYS.items():  # model agents report energy_j, the legged backend these
        if any(k in r for r in results):
            keys[k] = name
    for k, name in keys.items():
        vals = np.array([float(r.get(k, math.nan)) for r in results], dtype=np.float64)
        ok = np.isfinite(vals)
        out[name] = float(vals[ok].mean()) if ok.any() else math.nan
        if (~ok).any():
            out[f"{name}_missing"] = float((~ok).sum())
    return out
