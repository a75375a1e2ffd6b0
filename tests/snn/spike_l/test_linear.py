"""The spiking Linear: per-branch zero point, per-modality channel sets, popcount SOPs."""

import pytest
import torch

from spikevla_cli.snn.spike_l import modality
from spikevla_cli.snn.spike_l.linear import SpikeLinear, popcount
from spikevla_cli.snn.spike_l.neuron import decode, if_spike_tokens, token_code


def _unit(c=16, o=6, salient=None, tm=2, L=4, seed=0):
    g = torch.Generator().manual_seed(seed)
    w = torch.randn(o, c, generator=g)
    b = torch.randn(o, generator=g)
    if salient is None:
        salient = torch.zeros(2, c, dtype=torch.bool)
        salient[:, :3] = True
    return SpikeLinear(w, b, salient, (("lin", 0, o),), tm, L), w, b


@pytest.mark.parametrize("encoder", ["auto", "torch"])
def test_output_is_decoded_branches_times_their_own_weight_columns(encoder):
    unit, w, b = _unit()
    unit.encoder = encoder
    x = torch.randn(1, 5, 16) * 2 + 1.0  # positive offset: the zero point matters
    y = unit(x)[0]
    ref = b.clone().expand(5, -1).clone()
    for idx, steps in ((torch.arange(3, 16), 1), (torch.arange(3), 2)):
        xb = x[0][:, idx]
        r, v_th, z = token_code(xb, 4)
        ref += decode(if_spike_tokens(r, steps, 4), v_th, z) @ w[:, idx].t()
    assert torch.allclose(y, ref, atol=1e-4)
    # the double-counted zero point (rowsum over all channels in each branch, SpikeLLM bug 3) differs
    z_all = x[0].amin(1)
    assert (y - (ref + z_all[:, None] * w[:, :3].sum(1))).abs().max() > 1e-2


def test_more_levels_converge_to_the_dense_layer():
    errs = []
    for L in (2, 8, 64):
        unit, w, b = _unit(L=L)
        x = torch.randn(2, 7, 16)
        errs.append(float((unit(x) - (x @ w.t() + b)).pow(2).mean()))
    assert errs[0] > errs[1] > errs[2]


def test_each_token_uses_its_modality_channel_set():
    c = 16
    salient = torch.zeros(2, c, dtype=torch.bool)
    salient[1] = True  # visual tokens: every channel gets T' steps, text tokens: one step
    unit, w, b = _unit(c=c, salient=salient, tm=8, L=2)
    x = torch.randn(1, 40, c)
    mask = torch.zeros(1, 40, dtype=torch.bool)
    mask[:, :20] = True
    with modality.use_modality(mask):
        y = unit(x)
    dense = x @ w.t() + b
    err_vis = (y - dense)[0, :20].pow(2).mean()
    err_txt = (y - dense)[0, 20:].pow(2).mean()
    assert err_vis < err_txt / 4
    unit.clear()
    with modality.use_modality(torch.ones(1, 40, dtype=torch.bool)):
        y_all_vis = unit(x)
    assert torch.allclose(y_all_vis[0, :20], y[0, :20], atol=1e-5)


def test_popcount_hand_counted():
    s = torch.tensor([0.0, 1.0, 2.0, 3.0, 4.0, 7.0, 8.0])
    assert int(popcount(s, 8)) == 0 + 1 + 1 + 2 + 1 + 3 + 1


def test_recorded_counts_hand_checked():
    unit, w, b = _unit(c=4, o=3, salient=torch.zeros(2, 4, dtype=torch.bool), tm=1, L=4)
    x = torch.tensor([[[0.0, 1.0, 2.0, 4.0]]])  # z = 0, range 4, V_th = 1: spikes 0, 1, 2, 4
    unit.record = True
    y = unit(x)
    assert torch.allclose(y, x @ w.t() + b, atol=1e-5)
    st = unit.stats
    assert st["tokens"] == 1 and st["slots"] == 4 and st["events"] == 3 and st["fine_spikes"] == 7
    assert st["sops"] == (1 + 1 + 1) * 3  # popcount(1) + popcount(2) + popcount(4), fan-out 3
    assert st["extra_macs"] == 2 * 3


def _reference(x, w, b, salient, ids, tm, L):
    """Per token: its modality's branches decoded times their weight columns (the module docstring's y)."""
    ys, slots, events = [], 0, 0
    for xi, m in zip(x, ids, strict=True):
        y = b.clone()
        for idx, steps in (
            (torch.nonzero(~salient[m]).flatten(), 1),
            (torch.nonzero(salient[m]).flatten(), tm),
        ):
            if idx.numel():
                r, v_th, z = token_code(xi[idx][None], L)
                s = if_spike_tokens(r, steps, L)
                y += (decode(s, v_th, z) @ w[:, idx].t())[0]
                slots, events = slots + s.numel(), events + int(torch.count_nonzero(s))
        ys.append(y)
    return torch.stack(ys), slots, events


# "auto" is the compiled CPU loop, "torch" the torch ops (CUDA's path): both against the hand-written reference
@pytest.mark.parametrize("encoder", ["auto", "torch"])
def test_modalities_with_different_branch_sizes_share_one_padded_layout(encoder):
    """Visual tokens with 7 salient channels, text with 3 (or none): padding changes neither outputs nor counts."""
    c, o, tm, L = 16, 5, 2, 4
    for text_salient in (3, 0):
        salient = torch.zeros(2, c, dtype=torch.bool)
        salient[modality.TEXT, :text_salient] = True
        salient[modality.VISUAL, 4:11] = True
        unit, w, b = _unit(c=c, o=o, salient=salient, tm=tm, L=L, seed=text_salient)
        unit.encoder = encoder
        x = torch.randn(1, 10, c) * 2 + 1.0
        mask = torch.zeros(1, 10, dtype=torch.bool)
        mask[:, :4] = True
        unit.record = True
        with modality.use_modality(mask):
            y = unit(x)[0]
        ref, slots, events = _reference(x[0], w, b, salient, mask[0].long().tolist(), tm, L)
        assert torch.allclose(y, ref, atol=1e-4)
        assert unit.stats["slots"] == slots and unit.stats["events"] == events


@pytest.mark.parametrize("encoder", ["auto", "torch"])
def test_mixed_layouts_and_row_chunks_give_the_same_rows(monkeypatch, encoder):
    """Sequences with different visual/text layouts (per-row gather), and inputs split into row chunks."""
    import spikevla_cli.snn.spike_l.linear as lin

    c, tm, L = 16, 2, 4
    salient = torch.zeros(2, c, dtype=torch.bool)
    salient[modality.TEXT, :2] = True
    salient[modality.VISUAL, 5:10] = True
    unit, w, b = _unit(c=c, salient=salient, tm=tm, L=L)
    unit.encoder = encoder
    x = torch.randn(3, 6, c)
    same = torch.zeros(3, 6, dtype=torch.bool)
    same[:, :2] = True  # every sequence [visual, text]: token ranges, each modality on its own exact plan
    mask = torch.zeros(3, 6, dtype=torch.bool)
    mask[0, :2], mask[1, 1:5], mask[2, 3] = True, True, True
    for layout in (same, mask):
        unit.clear()
        unit.record = True
        unit.reset_stats()
        with modality.use_modality(layout):
            y = unit(x)
        ref, slots, _ = _reference(x.reshape(-1, c), w, b, salient, layout.reshape(-1).long().tolist(), tm, L)
        assert torch.allclose(y.reshape(-1, y.shape[-1]), ref, atol=1e-4)
        assert unit.stats["slots"] == slots
    unit.record = False
    monkeypatch.setattr(lin, "CHUNK_ELEMENTS", 4 * c)  # 4 rows per chunk, cutting through modality runs
    unit.clear()
    with modality.use_modality(mask):
        assert torch.allclose(unit(x), y, atol=1e-5)
