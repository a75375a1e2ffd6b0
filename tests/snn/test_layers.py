"""Event-driven SOP counting of the two-input product units, on a hand-counted case."""

import torch

from spikevla_cli.snn import timecode as tc
from spikevla_cli.snn.layers import SpikingMatMul
from spikevla_cli.snn.neuron import DiffNeuron


def test_product_sops_count_only_nonzero_entries_of_the_running_means():
    # wires (T+1, B, N, K) and (T+1, B, K, M), T = 2, slot 0 = bias pass (0: neuron outputs)
    a = torch.zeros(3, 1, 2, 2)
    b = torch.zeros(3, 1, 2, 2)
    a[1, 0, 0, 0] = 1.0  # step 1: a[n0, k0]
    a[2, 0, 1, 0] = a[2, 0, 1, 1] = 0.5  # step 2: a[n1, k0], a[n1, k1]
    b[1, 0, 1, 0] = 2.0  # step 1: b[k1, m0]
    b[2, 0, 0, 0] = -1.0  # step 2: b[k0, m0]
    unit = SpikingMatMul(DiffNeuron(), DiffNeuron())
    unit._record(a, b, tc.TimeContext(steps=2, batch=1, record=True))
    # step 1: running means are 0 -> no cross terms; coincidences: k0 has an a-spike but no b-spike, k1 the
    #   reverse -> 0.
    # step 2: c_a[1] = a[1], c_b[1] = b[1].
    #   a[n1, k0] meets row k0 of c_b[1] = [0, 0] -> 0;  a[n1, k1] meets row k1 = [2, 0] -> 1
    #   b[k0, m0] meets column k0 of c_a[1] = [1, 0] -> 1
    #   coincidences: k0 has 1 a-spike and 1 b-spike -> 1
    assert unit.sops_steps.tolist() == [0.0, 3.0]
    assert unit.dense_macs == 2 * 2 * 2
    # the old rule nnz(a) M + nnz(b) N (as if the means were dense) would give 2*2 + 1*2 + 1 = 7 at step 2


def test_the_product_from_the_neurons_means_equals_the_product_of_their_spikes():
    """Without recording, the telescoped unit takes its operands' running means straight from the neurons
    (no spike wire); it must give the numbers of the path that spikes first, on attention's permuted views."""
    g = torch.Generator().manual_seed(3)
    steps, b, h, n, d = 6, 2, 3, 7, 4
    q = (torch.randn((steps + 1) * b, n, h, d, generator=g) * 2).transpose(1, 2)  # (.., H, N, d) view
    k = (torch.randn((steps + 1) * b, n, h, d, generator=g) * 2).transpose(1, 2)
    unit = SpikingMatMul(DiffNeuron(channel_dim=1), DiffNeuron(channel_dim=1))
    unit.neuron_a.set_threshold(torch.rand(h, generator=g) + 0.5)
    unit.neuron_b.set_threshold(torch.rand(h, generator=g) + 0.5)
    outs = []
    for record in (False, True):  # record=True takes the spiking path (it counts the spikes)
        with tc.time_context(tc.TimeContext(steps=steps, batch=b, record=record)):
            outs.append(unit(q, k.transpose(-1, -2)))
    assert torch.equal(outs[0], outs[1])
    assert unit.sops_steps is not None and unit.sops_steps.sum() > 0  # spikes were fired and counted
    ref = unit.neuron_a.decoded  # decoded() is running_means of forward()'s wire
    with tc.time_context(tc.TimeContext(steps=steps, batch=b)):
        assert torch.equal(ref(q), tc.running_means(tc.unfold(unit.neuron_a(q), tc.current())))
