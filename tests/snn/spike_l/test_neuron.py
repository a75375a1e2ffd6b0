"""Token spiking dynamics: the IF reduction, the closed form, decoding bounds, the leak."""

import torch

from spikevla_cli.snn.spike_l.neuron import (
    decode,
    if_spike_tokens,
    lif_spike_tokens,
    spike_tokens,
    token_code,
)


def _soft_reset_if(current: torch.Tensor, v_th: torch.Tensor, steps: int) -> torch.Tensor:
    """Textbook soft-reset IF (SpikeLLM): v += I; S = v >= V_th; v -= V_th S; v starts at V_th/2. -> (steps, ...)"""
    v = v_th / 2
    spikes = []
    for _ in range(steps):
        v = v + current
        s = (v >= v_th).to(current.dtype)
        v = v - v_th * s
        spikes.append(s)
    return torch.stack(spikes)


def test_alpha1_beta_vth_is_soft_reset_if_step_by_step():
    g = torch.Generator().manual_seed(0)
    x = torch.randn(64, 32, generator=g, dtype=torch.float64) * 3
    L, tm = 4, 3
    r, v_th, z = token_code(x, L)
    current = (x - z[:, None]) / L  # I = (x - z) / L per fine step, in volts
    ref = _soft_reset_if(current, v_th[:, None].expand_as(x), tm * L)
    merged_ref = ref.view(tm, L, *x.shape).sum(1)
    assert torch.equal(lif_spike_tokens(r, tm, L, alpha=1.0, beta=1.0), merged_ref)
    assert torch.equal(if_spike_tokens(r, tm, L), merged_ref)  # the closed form is the same neuron


def test_closed_form_spikes_are_multilevel_in_0_to_L():
    r = torch.rand(100, 50, dtype=torch.float64)
    s = spike_tokens(r, 4, 5)
    assert s.shape == (4, 100, 50)
    assert s.min() >= 0 and s.max() <= 5 and torch.equal(s, s.round())


def test_decode_error_is_at_most_half_a_level_and_top_level_kept():
    x = torch.randn(200, 64, dtype=torch.float64)
    for tm, L in ((1, 4), (4, 4), (2, 16)):
        r, v_th, z = token_code(x, L)
        h = decode(if_spike_tokens(r, tm, L), v_th, z)
        step = v_th / tm  # one fine spike = V_th / T_c
        assert torch.all((h - x).abs() <= step[:, None] / 2 + 1e-12)
        # the channel at the token maximum decodes to it exactly: no top level lost (SpikeLLM bug 4)
        top = x.argmax(1)
        assert torch.allclose(h.gather(1, top[:, None]), x.gather(1, top[:, None]))
        bottom = x.argmin(1)
        assert torch.allclose(h.gather(1, bottom[:, None]), x.gather(1, bottom[:, None]))


def test_negative_activations_are_encoded_by_the_zero_point():
    x = -torch.rand(10, 8, dtype=torch.float64) - 1.0  # all negative
    r, v_th, z = token_code(x, 8)
    h = decode(if_spike_tokens(r, 2, 8), v_th, z)
    assert torch.all(z < 0) and torch.all((h - x).abs() <= v_th[:, None] / 4 + 1e-12)


def test_leak_loses_spikes_and_hyperpolarisation_reduces_them():
    r = torch.rand(50, 40, dtype=torch.float64)
    base = lif_spike_tokens(r, 2, 8).sum()
    assert lif_spike_tokens(r, 2, 8, alpha=0.8, beta=1.0).sum() < base
    assert lif_spike_tokens(r, 2, 8, alpha=1.0, beta=1.5).sum() < base
    assert torch.equal(spike_tokens(r, 2, 8, alpha=0.9), lif_spike_tokens(r, 2, 8, alpha=0.9))


def test_fused_writer_equals_the_closed_form():
    from spikevla_cli.snn.spike_l.neuron import if_counts_into

    x = torch.randn(30, 7, dtype=torch.float64)
    for tm, L in ((1, 8), (3, 4)):
        r, v_th, z = token_code(x, L)
        out = torch.empty(30, 2 + tm * 7, dtype=torch.float64)[:, 1 : 1 + tm * 7]  # a strided slice
        if_counts_into(out, x, z[:, None], (1.0 / v_th)[:, None], tm)  # a = L / range = 1 / V_th
        ref = if_spike_tokens(r, tm, L).permute(1, 0, 2).reshape(30, -1)
        assert (out != ref).sum() <= 1  # the fused arithmetic may round one exact boundary the other way


def test_fused_writer_is_exact_for_small_ranges_and_constant_branches():
    """x - lo first: with a range 1e-7 of |lo| (or 0, a constant branch) x a - lo a would cancel into garbage."""
    from spikevla_cli.snn.spike_l.neuron import if_counts_into

    g = torch.Generator().manual_seed(3)
    x = 37.1 + 1e-4 * torch.rand(
        20, 9, generator=g
    )  # range ~3e-6 of |lo|: x a - lo a gave counts down to -24
    x[0] = 1.2345  # a constant token (or a one-channel branch): range 0 -> no spike at all
    for tm, L in ((1, 8), (2, 8), (4, 2)):
        r, v_th, z = token_code(x, L)
        out = torch.empty(20, tm * 9)
        if_counts_into(out, x, z[:, None], (1.0 / v_th)[:, None], tm)  # a = L / range = 1 / V_th
        assert out.min() >= 0 and out.max() <= L
        assert torch.count_nonzero(out[0]) == 0
        ref = if_spike_tokens(r, tm, L).permute(1, 0, 2).reshape(20, -1)
        assert (out != ref).sum() == 0
