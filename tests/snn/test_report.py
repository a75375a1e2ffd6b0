"""Metric definitions of `spikevla convert`: IFR/AFR, energy per T, feature error, table layout, CSV."""

from __future__ import annotations

import csv

import pytest
import torch

from spikevla_cli.energy import LayerStat
from spikevla_cli.snn import report


def _stats(t: int) -> list[LayerStat]:
    # layer 1 (dense 100 MACs) fires 50 SOPs per step; layer 2 (dense 300) fires 30 per step
    return [LayerStat("patch", "conv2d", 100, 50 * t, t), LayerStat("fc", "linear", 300, 30 * t, t)]


def test_firing_rates_are_instantaneous_and_cumulative_sop_over_dense() -> None:
    stats = {
        1: _stats(1),
        2: [LayerStat("patch", "conv2d", 100, 90, 2), LayerStat("fc", "linear", 300, 70, 2)],
    }
    ifr1, afr1 = report.firing_rates(stats, 1)
    assert ifr1 == afr1 == pytest.approx(80 / 400)
    ifr2, afr2 = report.firing_rates(stats, 2)
    assert ifr2 == pytest.approx((160 - 80) / 400)  # step 2 alone
    assert afr2 == pytest.approx(160 / (2 * 400)) == pytest.approx((ifr1 + ifr2) / 2)


def test_rows_price_layer_one_dense_and_the_rest_per_sop() -> None:
    err = report.FeatureError()
    ann = torch.zeros(2, 3, 4)
    ann[..., 0] = 1.0  # every token is the unit vector e0
    err.count(ann)
    for t in (1, 2):
        err.add(
            t, ann + torch.eye(4)[1] * (1.0 / t), ann
        )  # SNN error (1/t) e1, orthogonal to the ANN feature
    rows = report.rows_by_t([1, 2], {1: _stats(1), 2: _stats(2)}, err, "paper")
    # mse = (1/t)^2 over 4 channels; cosine(e0, e0 + e1/t) = 1 / sqrt(1 + 1/t^2)
    assert rows[0]["mse"] == pytest.approx(0.25) and rows[1]["mse"] == pytest.approx(0.0625)
    assert rows[0]["cosine"] == pytest.approx(2**-0.5) and rows[1]["cosine"] == pytest.approx(1.25**-0.5)
    assert rows[1]["energy_j"] == pytest.approx((4.6 * 100 + 0.9 * 60) * 1e-12)
    assert rows[1]["ace"] == pytest.approx(128 * 100 + 16 * 60)
    table = report.ann2snn_table(rows)
    assert table.splitlines()[0] == "| Time-step T | MSE | IFR | AFR | Energy (J) |"
    assert table.splitlines()[2].startswith("| 1 | 0.2500 | 0.2000 | 0.2000 |")


def test_layer_csv_has_one_row_per_layer_and_t(tmp_path) -> None:
    path = tmp_path / "layer_stats.csv"
    report.write_layer_csv(path, [1, 2], {1: _stats(1), 2: _stats(2)}, "paper")
    rows = list(csv.DictReader(path.open()))
    assert [(r["T"], r["layer"]) for r in rows] == [("1", "patch"), ("1", "fc"), ("2", "patch"), ("2", "fc")]
    assert float(rows[3]["firing_rate"]) == pytest.approx(60 / (2 * 300))
    assert float(rows[2]["energy_j"]) == pytest.approx(4.6 * 100 * 1e-12)  # layer 1: dense MACs
    assert float(rows[3]["energy_j"]) == pytest.approx(0.9 * 60 * 1e-12)
