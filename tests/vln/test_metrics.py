"""VLN-CE metrics against published test vectors and hand-computed paths."""

from __future__ import annotations

import math

import numpy as np
import pytest

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vln.metrics import EpisodeMeasures, aggregate, dedup, dtw, ndtw, path_length, spl


def test_r4r_dtw_test_vector() -> None:
    # google-research r4r dtw.py doctest: nx.grid_graph([3, 4]); on these points geodesic == Euclidean
    pred = np.array([(0, 0), (1, 0), (2, 0), (3, 0)], dtype=float)
    ref = np.array([(0, 0), (1, 0), (2, 1), (3, 2)], dtype=float)
    assert dtw(pred, ref) == pytest.approx(3.0, abs=1e-12)
    assert ndtw(pred, ref) == pytest.approx(0.77880078307140488, abs=1e-12)


def test_vlnce_3d_vector_and_fastdtw_agree_on_it() -> None:
    agent = [[0, 0, 0], [0, 0, -0.25], [0, 0, -0.5], [0, 0, -0.75]]
    gt = agent + [[0, 0, -1.0], [0, 0, -1.25]]
    assert dtw(agent, gt) == pytest.approx(0.75)
    assert ndtw(agent, gt) == pytest.approx(0.9591894571091383, abs=1e-12)
    assert ndtw(agent, gt, method="fastdtw") == pytest.approx(0.9591894571091383, abs=1e-12)


def _brute_dtw(a: np.ndarray, b: np.ndarray) -> float:
    n, m = len(a), len(b)
    D = np.full((n + 1, m + 1), np.inf)
    D[0, 0] = 0
    for i in range(1, n + 1):
        for j in range(1, m + 1):
            D[i, j] = np.linalg.norm(a[i - 1] - b[j - 1]) + min(D[i - 1, j], D[i, j - 1], D[i - 1, j - 1])
    return D[n, m]


def test_exact_dtw_matches_row_by_row_dp_and_bounds_fastdtw() -> None:
    rng = np.random.default_rng(0)
    over = 0
    for _ in range(40):
        a = np.cumsum(rng.normal(size=(int(rng.integers(2, 30)), 3)), 0)
        b = np.cumsum(rng.normal(size=(int(rng.integers(2, 30)), 3)), 0)
        exact = dtw(a, b)
        assert exact == pytest.approx(_brute_dtw(a, b), rel=1e-12)
        fast = dtw(a, b, "fastdtw")
        assert fast >= exact - 1e-9  # fastdtw restricts the warping window: never below the optimum
        over += fast > exact + 1e-9
    assert over > 0  # ... and on random walks it is strictly worse at least sometimes


def test_dtw_unknown_method_is_a_user_error() -> None:
    with pytest.raises(SpikevlaError, match="metrics.dtw=bogus"):
        dtw([[0, 0]], [[0, 0]], "bogus")


def test_spl_path_length_dedup() -> None:
    assert spl(1.0, 4.0, 5.0) == pytest.approx(0.8)
    assert spl(1.0, 4.0, 3.0) == 1.0  # shorter than the geodesic (grid over-estimate) caps at 1
    assert spl(0.0, 4.0, 4.0) == 0.0
    assert path_length([[0, 0, 0], [3, 0, 4], [3, 0, 4]]) == 5.0
    assert dedup([[0, 0, 0], [0, 0, 0], [1, 0, 0], [0, 0, 0]]) == [[0, 0, 0], [1, 0, 0], [0, 0, 0]]


def _walk(measures: EpisodeMeasures, actions_positions):
    for a, p in actions_positions:
        measures.update(a, np.asarray(p, dtype=float))
    return measures.result()


def test_episode_measures_hand_computed() -> None:
    goal = np.array([0.0, 0.0, -10.0])
    dist = lambda p: float(np.linalg.norm(p - goal))  # noqa: E731 - straight corridor: geodesic = Euclidean
    ref = [[0, 0, -z] for z in np.arange(0, 10.01, 0.25)]  # 41 points
    m = EpisodeMeasures(dist, ref)
    m.reset(np.zeros(3))
    # turn (no motion), then 30 forward steps of 0.25 m to z = -7.5 (2.5 m from the goal), then STOP
    steps = [(2, [0, 0, 0])] + [(1, [0, 0, -0.25 * k]) for k in range(1, 31)] + [(0, [0, 0, -7.5])]
    r = _walk(m, steps)
    assert r["ne"] == pytest.approx(2.5)
    assert r["success"] == 1.0 and r["oracle_success"] == 1.0
    assert r["path_length"] == pytest.approx(7.5)
    assert r["spl"] == pytest.approx(1.0)  # 10 / max(10, 7.5)
    assert r["steps"] == 32  # STOP counts
    assert len(r["agent_path"]) == 31  # the turn adds no point
    # DTW: the 31 agent points match ref[0..30] exactly; ref[31..40] (10 pts) all match the last agent point
    expected = sum(0.25 * k for k in range(1, 11))
    assert r["ndtw"] == pytest.approx(math.exp(-expected / (41 * 3.0)))
    assert r["sdtw"] == r["ndtw"]


def test_success_needs_stop_and_strict_threshold_but_oracle_success_does_not() -> None:
    goal = np.array([0.0, 0.0, -4.0])
    dist = lambda p: float(np.linalg.norm(p - goal))  # noqa: E731
    m = EpisodeMeasures(dist, None)
    m.reset(np.zeros(3))
    r = _walk(m, [(1, [0, 0, -1.5]), (1, [0, 0, -0.5])])  # came within 2.5 m, walked back, no STOP
    assert r["success"] == 0.0 and r["oracle_success"] == 1.0 and r["spl"] == 0.0
    assert math.isnan(r["ndtw"]) and math.isnan(r["sdtw"])
    m.reset(np.zeros(3))
    r = _walk(m, [(1, [0, 0, -1.0]), (0, [0, 0, -1.0])])  # exactly 3.0 m: not < 3.0
    assert r["success"] == 0.0 and r["oracle_success"] == 0.0


def test_aggregate_uses_contract_names_and_counts_missing() -> None:
    recs = [
        {"ne": 1.0, "oracle_success": 1.0, "success": 1.0, "spl": 0.5, "ndtw": 0.8, "sdtw": 0.8,
         "path_length": 4.0, "steps": 10},
        {"ne": 3.0, "oracle_success": 0.0, "success": 0.0, "spl": 0.0, "ndtw": float("nan"), "sdtw": "nan",
         "path_length": 2.0, "steps": 20},
    ]  # fmt: skip
    s = aggregate(recs)
    assert set(s) >= {"ne", "os", "sr", "spl", "ndtw", "sdtw", "path_length", "steps", "episodes"}
    assert s["episodes"] == 2 and s["ne"] == 2.0 and s["os"] == 0.5 and s["sr"] == 0.5 and s["steps"] == 15
    assert s["ndtw"] == 0.8 and s["ndtw_missing"] == 1.0
