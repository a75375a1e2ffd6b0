"""Differential MT neuron: quantiser levels, hand-computed trains, decoded-error bound, identity variant."""

from __future__ import annotations

import pytest
import torch

from spikevla_cli.snn import timecode as tc
from spikevla_cli.snn.neuron import DiffNeuron, identity_spike_train, mt_quantize_, mt_spike_train


def _reference_train(x: list[float], theta: float, n: int) -> list[float]:
    """The paper's recursion written out literally (scalar): I = c_r + x, v += I, fire, soft reset, c_r update."""
    bias, incs = x[0], [xi - x[0] for xi in x[1:]]
    levels = [theta / 2**k for k in range(n)]
    v, c_r, out = 0.0, bias, []
    for t, dx in enumerate(incs, start=1):
        v += c_r + dx
        s = 0.0
        for lvl in levels:  # largest level L with |v| >= 0.75 L
            if abs(v) >= 0.75 * lvl:
                s = lvl if v > 0 else -lvl
                break
        v -= s
        c_r += dx / t - s / t
        out.append(s)
    return out


def test_mt_quantizer_rounds_to_power_of_two_levels() -> None:
    # units of 0.75 theta: r >= 1 -> level 1 (theta); [0.5, 1) -> 1/2; ... below 2^-(n-1) -> 0
    r = torch.tensor([3.0, 1.0, 0.99, 0.5, 0.26, 0.25, 0.0624, 0.0625, 0.031, -0.7, -5.0, 0.0])
    p = mt_quantize_(r.clone(), num_levels=5)
    expected = [1.0, 1.0, 0.5, 0.5, 0.25, 0.25, 0.0, 0.0625, 0.0, -0.5, -1.0, 0.0]
    assert p.tolist() == expected


def test_hand_computed_train() -> None:
    # theta = 1, n = 2 (levels 1, 0.5); bias 0.2, one input pulse 0.9 at t = 1 (value 1.1 for every t >= 1).
    # t=1: v = 0.2+0.9 = 1.1 -> fires 1 (1.1 >= 0.75), v = 0.1, c_r = 0.2 + 0.9 - 1 = 0.1
    # t=2: v = 0.1 + 0.1 = 0.2 -> below 0.375: silent; c_r = 0.1
    # t=3: v = 0.3 -> silent; t=4: v = 0.4 >= 0.375 -> fires 0.5, v = -0.1; c_r = 0.1 - 0.125 = -0.025
    x = [0.2, 1.1, 0.2, 0.2, 0.2]
    s = torch.tensor(x, dtype=torch.float32).view(5, 1)
    z = mt_spike_train(s, torch.tensor(1.0), num_levels=2)[:, 0].tolist()
    assert z == pytest.approx([0.0, 1.0, 0.0, 0.0, 0.5])
    assert z[1:] == pytest.approx(_reference_train(x, 1.0, 2))


@pytest.mark.parametrize("n", [1, 3, 6])
def test_vectorised_train_matches_literal_recursion(n: int) -> None:
    g = torch.Generator().manual_seed(n)
    s = torch.randn(9, 5, generator=g, dtype=torch.float64).float()
    theta = torch.tensor(0.7)
    z = mt_spike_train(s, theta, n)
    for j in range(5):
        ref = _reference_train(s[:, j].double().tolist(), 0.7, n)
        assert z[1:, j].tolist() == pytest.approx(ref, abs=1e-5)


def test_decoded_error_shrinks_like_one_over_t() -> None:
    # Constant input after the pulse: the membrane after reset is v = t*(c_in - c_out). Firing level L takes
    # |u| in [0.75 L, 1.5 L) to |v| <= 0.5 L <= 0.5 theta; once settled (a few steps) |v| < 0.75 * smallest
    # level, so |c_in - c_out| <= 0.75 * theta / 2^(n-1) / t.
    torch.manual_seed(0)
    theta, n, steps = 1.0, 4, 16
    x = torch.rand(1000) * 1.4 - 0.7  # within the neuron's range: no saturation
    s = tc.pulse_input(x.view(1, -1), steps).view(steps + 1, 1, -1)
    z = mt_spike_train(s, torch.tensor(theta), n)
    c_out = tc.running_means(z)[1:, 0]
    bound = 0.75 * theta / 2 ** (n - 1)
    for t in range(1, steps + 1):
        err = (c_out[t - 1] - x).abs().max().item()
        assert t * err <= 0.5 * theta + 1e-6
        if t >= n:
            assert t * err <= bound + 1e-6
    assert (c_out[-1] - x).abs().mean() < (c_out[0] - x).abs().mean() / 4


def test_per_channel_thresholds_broadcast() -> None:
    neuron = DiffNeuron(num_levels=3, channel_dim=-1)
    neuron.set_threshold(torch.tensor([1.0, 4.0]))
    x = torch.tensor([[[0.9, 0.9]]])  # (B=1, N=1, C=2)
    with tc.time_context(tc.TimeContext(steps=1, batch=1)):
        z = neuron(tc.pulse_input(x, 1))
    # channel 0: 0.9 >= 0.75 * 1 -> 1; channel 1: levels 4, 2, 1 -> 0.9 >= 0.75 -> 1
    assert z[1, 0].tolist() == [1.0, 1.0]
    neuron.set_threshold(torch.tensor([1.0, 8.0]))  # levels 8, 4, 2: 0.9 < 1.5 -> silent
    with tc.time_context(tc.TimeContext(steps=1, batch=1)):
        z = neuron(tc.pulse_input(x, 1))
    assert z[1, 0].tolist() == [1.0, 0.0]


def test_identity_train_decodes_exactly_and_ann_mode_is_identity() -> None:
    s = torch.randn(6, 3, 4, dtype=torch.float64)
    c_in = tc.running_means(s)
    c_out = tc.running_means(identity_spike_train(s.clone()))
    assert torch.allclose(c_out[1:], c_in[1:], atol=1e-12)
    neuron = DiffNeuron()
    x = torch.randn(2, 3)
    assert neuron(x) is x
    with pytest.raises(ValueError):
        neuron.set_threshold(torch.tensor([1.0, 0.0]))
