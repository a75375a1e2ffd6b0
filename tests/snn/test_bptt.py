"""Fused Spike-A BPTT (snn.bptt): same spikes as the plain step loop, same gradients, exact readout weights."""

from __future__ import annotations

import pytest
import torch

from spikevla_cli.models.spike_a import SpikingNeuron
from spikevla_cli.snn.bptt import deterministic_encode, membrane_weights, spiking_layer
from spikevla_cli.snn.population import deterministic_if_encode


def _plain(neuron: SpikingNeuron, current: torch.Tensor) -> torch.Tensor:
    """The reference: SpikingNeuron.step through plain autograd ops."""
    state, out = None, []
    for t in range(current.shape[0]):
        s, state = neuron.step(current[t], state)
        out.append(s)
    return torch.stack(out)


@pytest.mark.parametrize("kind", ["if", "lif", "clif"])
def test_fused_layer_matches_plain_autograd(kind: str) -> None:
    torch.manual_seed(0)
    neuron = SpikingNeuron(kind)
    current = (torch.randn(5, 64, 32) * 0.6 + 0.3).requires_grad_()
    upstream = torch.randn(5, 64, 32)
    ref = _plain(neuron, current)
    (g_ref,) = torch.autograd.grad(ref, current, upstream)
    fused = spiking_layer(current, kind, neuron.th, neuron.cd, neuron.vd, neuron.width)
    (g_fused,) = torch.autograd.grad(fused, current, upstream)
    assert torch.equal(fused, ref)  # same update equations in the same order: bit-identical spikes
    assert 0.05 < float(ref.detach().mean()) < 0.95  # both spiking and silent neurons are exercised
    torch.testing.assert_close(g_fused, g_ref)
    assert g_ref.abs().sum() > 0


def test_fused_layer_gradient_through_the_reset_by_hand() -> None:
    # CLIF, T=2, one neuron: I = (.6, 0): c = .6, .3; v1 = .6 (spike, surrogate 1), v2 = .75*.6*0 + .3 = .3
    # dL/dI1 for L = s1 + s2: ds1/dv1 = 1; ds2/dv2 = 1 (|.3-.5| < .5); dv2/ds1 = -.75*.6; dv2/dc2 = 1, dc2/dI1 = .5
    # -> dL/dI1 = 1 + (1 * -.45) + 1 * .5 = 1.05, dL/dI2 = 1
    current = torch.tensor([[[0.6]], [[0.0]]], requires_grad=True)
    spiking_layer(current, "clif", 0.5, 0.5, 0.75, 0.5).sum().backward()
    torch.testing.assert_close(current.grad.flatten(), torch.tensor([1.05, 1.0]))


def test_fused_encoder_matches_straight_through_loop() -> None:
    torch.manual_seed(0)
    stim = torch.rand(64, 40, requires_grad=True)
    upstream = torch.randn(3, 64, 40)
    ref = deterministic_if_encode(stim, 3, lam=4 / 3, theta=1.0, eps=1e-3)
    (g_ref,) = torch.autograd.grad(ref, stim, upstream)
    fused = deterministic_encode(stim, 3, 4 / 3, 1.0, 1e-3)
    (g_fused,) = torch.autograd.grad(fused, stim, upstream)
    # the loop's straight-through value x + (1 - x) can round to 1 - 2^-24; the fused spikes are exactly 0/1
    assert set(fused.unique().tolist()) <= {0.0, 1.0}
    torch.testing.assert_close(fused, ref)
    torch.testing.assert_close(g_fused, g_ref)


def test_membrane_weights_by_hand() -> None:
    # clif (cd .5, vd .75), T=3: I_0 reaches v_0..v_2 with 1, .75+.5, .75^2+.75*.5+.5^2; I_1: 1, 1.25; I_2: 1
    assert membrane_weights("clif", 3, 0.5, 0.75) == pytest.approx((3.4375 / 3, 2.25 / 3, 1 / 3))
    assert membrane_weights("if", 3, 0.5, 0.75) == pytest.approx((1.0, 2 / 3, 1 / 3))
    assert membrane_weights("lif", 2, 0.5, 0.75) == pytest.approx((1.75 / 2, 0.5))


@pytest.mark.parametrize("kind", ["if", "lif", "clif"])
def test_membrane_mean_equals_mean_of_membrane(kind: str) -> None:
    torch.manual_seed(0)
    neuron, fc = SpikingNeuron(kind), torch.nn.Linear(24, 10)
    x = (torch.rand(4, 8, 24) < 0.3).float()
    torch.testing.assert_close(neuron.membrane_mean(x, fc), neuron.membrane(fc(x)).mean(0))
