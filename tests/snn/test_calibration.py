"""Percentile thresholds: exact kthvalue quantile, per channel, beyond torch.quantile's 2^24 limit."""

from __future__ import annotations

import math

import pytest
import torch
from torch import nn

from spikevla_cli.snn.calibration import CalibrationSpec, PercentileObserver, calibrate, neurons_of
from spikevla_cli.snn.converter import ConversionConfig, prepare


def test_percentile_is_the_kth_smallest_absolute_value() -> None:
    x = torch.randn(4, 10, 7, generator=torch.Generator().manual_seed(0))
    obs = PercentileObserver(None, budget=10**9, generator=torch.Generator())
    obs(x[:2])
    obs(x[2:])
    flat = x.abs().flatten().sort().values
    for p in (50.0, 99.0, 100.0):
        k = math.ceil(p / 100 * flat.numel())
        assert obs.percentile(p).item() == flat[k - 1].item()
    assert obs.percentile(99.0).item() == pytest.approx(
        torch.quantile(x.abs().flatten(), 0.99).item(), rel=0.05
    )


def test_per_channel_percentiles_follow_the_channel_dim() -> None:
    x = torch.randn(3, 5, 4) * torch.tensor([1.0, 10.0, 100.0, 1000.0])  # channel scales on the last dim
    obs = PercentileObserver(-1, budget=10**9, generator=torch.Generator())
    obs(x)
    q = obs.percentile(100.0)
    assert q.shape == (4,)
    assert torch.equal(q, x.abs().amax(dim=(0, 1)))


def test_subsampling_handles_more_than_2_pow_24_values() -> None:
    x = torch.rand(2**24 + 7)  # torch.quantile refuses this size
    with pytest.raises(RuntimeError):
        torch.quantile(x, 0.999)
    obs = PercentileObserver(None, budget=2**18, generator=torch.Generator().manual_seed(0))
    obs(x)
    assert obs.percentile(99.9).item() == pytest.approx(0.999, abs=2e-3)  # uniform[0,1): quantile = p


def test_calibrate_sets_scaled_thresholds_on_every_neuron() -> None:
    net = prepare(nn.Sequential(nn.Linear(6, 5), nn.GELU(), nn.Linear(5, 3)), ConversionConfig())
    batches = [torch.randn(8, 6) for _ in range(3)]
    spec = CalibrationSpec(percentile=100.0, granularity="per_tensor", threshold_scale=8.0)
    counts = calibrate(net, lambda b: net(b), batches, spec, progress=False)
    assert counts == {"neurons": 2, "batches": 3}
    first = neurons_of(net)[0]
    assert first.theta.item() == pytest.approx(8.0 * torch.cat(batches).abs().max().item())
    assert all(n.observer is None for n in neurons_of(net))
    calibrate(net, lambda b: net(b), batches, CalibrationSpec(granularity="per_channel"), progress=False)
    assert neurons_of(net)[0].theta.shape == (6,) and neurons_of(net)[1].theta.shape == (5,)
