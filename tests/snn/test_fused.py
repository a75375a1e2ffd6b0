"""The compiled time recurrences (fused.py) give the torch code's numbers bit for bit."""

import pytest
import torch

from spikevla_cli.snn import fused, neuron
from spikevla_cli.snn import timecode as tc

pytestmark = pytest.mark.skipif(not fused.available(), reason="numba not installed")


def _torch_only(monkeypatch, fn, *args):
    with monkeypatch.context() as m:
        m.setattr(fused, "_HAS_NUMBA", False)
        return fn(*args)


@pytest.mark.parametrize("steps", [1, 3, 8, 16])
def test_mt_neuron_equals_the_torch_loop(monkeypatch, steps):
    g = torch.Generator().manual_seed(steps)
    s = torch.randn(steps + 1, 2, 33, 12, generator=g) * 2
    s[:, :, 0] = 0.0  # an idle channel
    s[1, :, 1] = 1e-3  # below the smallest level: stays in the membrane
    for theta in (torch.tensor(0.7), (torch.rand(12, generator=g) + 0.1).view(1, 1, 12)):
        for levels in (1, 4, 6):
            got = neuron.mt_spike_train(s, theta, levels)
            assert torch.equal(got, _torch_only(monkeypatch, neuron.mt_spike_train, s, theta, levels))
    conv = torch.randn(steps + 1, 2, 5, 4, 4, generator=g)  # per-channel thresholds on dim 1 of (B, C, H, W)
    theta = (torch.rand(5, generator=g) + 0.1).view(1, 5, 1, 1)
    assert torch.equal(neuron.mt_spike_train(conv, theta, 4),
                       _torch_only(monkeypatch, neuron.mt_spike_train, conv, theta, 4))  # fmt: skip


@pytest.mark.parametrize("steps", [1, 4, 8, 16])
def test_running_means_and_their_inverse_equal_the_torch_loops(monkeypatch, steps):
    g = torch.Generator().manual_seed(100 + steps)
    s = torch.randn(steps + 1, 3, 17, 9, generator=g) * 3
    assert torch.equal(tc.running_means(s), _torch_only(monkeypatch, tc.running_means, s))
    assert torch.equal(tc.encode_from_means(s), _torch_only(monkeypatch, tc.encode_from_means, s))
    bias = torch.randn(3, 17, 9, generator=g)
    assert torch.equal(tc.encode_from_means(s[1:], bias),
                       _torch_only(monkeypatch, tc.encode_from_means, s[1:], bias))  # fmt: skip


def test_other_tensors_take_the_torch_code():
    x = torch.randn(3, 4)
    assert fused.usable(x)
    assert not fused.usable(x.double())
    assert not fused.usable(x.t())  # not contiguous
    assert not fused.usable(x.to(torch.bfloat16))
    assert not fused.usable(torch.randn(2, 3, requires_grad=True))  # numpy cannot carry a gradient
