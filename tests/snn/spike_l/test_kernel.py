"""The compiled CPU encoder (kernel.py) against the torch ops it replaces: same spike tokens, outputs, counts."""

import pytest
import torch

from spikevla_cli.snn import fused
from spikevla_cli.snn.spike_l import kernel, modality
from spikevla_cli.snn.spike_l.linear import SpikeLinear, _row_order
from spikevla_cli.snn.spike_l.plan import encode

pytestmark = pytest.mark.skipif(not fused.available(), reason="numba not installed")


def _unit(c: int, tm: int, L: int, seed: int, all_text_salient: bool = False) -> SpikeLinear:
    g = torch.Generator().manual_seed(seed)
    salient = torch.rand(2, c, generator=g) < 0.15
    salient[modality.VISUAL, :2] = True  # the modalities' sets differ in size and members
    if all_text_salient:
        salient[modality.TEXT] = False  # one modality with no salient channel: its layout has one branch
    return SpikeLinear(torch.randn(12, c, generator=g), torch.randn(12, generator=g), salient,
                       (("a", 0, 5), ("b", 5, 12)), tm, L)  # fmt: skip


@pytest.mark.parametrize(("tm", "L"), [(2, 8), (1, 4), (4, 2), (3, 1)])
def test_spike_tokens_equal_the_torch_encoder_bit_for_bit(tm, L):
    g = torch.Generator().manual_seed(tm * 10 + L)
    for seed, c in enumerate((7, 64, 301)):
        unit = _unit(c, tm, L, seed, all_text_salient=seed == 1)
        x = torch.randn(97, c, generator=g) * 3 + torch.randn(1, c, generator=g)
        x[5] = 0.25  # a constant token: range 0, no spike, decodes to its zero point
        for m in (modality.TEXT, modality.VISUAL):
            plan = unit._plan(m)
            xg = torch.index_select(x, 1, plan.gathers[0]).view(97, len(plan.steps), plan.width)
            order, _ = _row_order(((0, 97, m),), modality.NUM_MODALITIES)
            got = kernel.encode_rows(x, order, unit._layout(), None)[:, : unit._layout().columns[m]]
            assert torch.equal(got, encode(xg, plan, L, unit._levels))


def _both(unit: SpikeLinear, x: torch.Tensor, mask: torch.Tensor | None) -> tuple:
    out = []
    for enc in ("auto", "torch"):
        unit.encoder = enc
        unit.reset_stats()
        unit.record = True
        with modality.use_modality(mask):
            y = unit(x)
        unit.clear()
        out.append((y, dict(unit.stats)))
    unit.record = False
    return out


@pytest.mark.parametrize("layout", ["one_sequence", "same_layout", "mixed_layouts", "text_only"])
def test_unit_outputs_and_counts_match_the_torch_path(layout):
    g = torch.Generator().manual_seed(3)
    unit = _unit(40, 2, 4, seed=7)
    b = 1 if layout in ("one_sequence", "text_only") else 3
    x = torch.randn(b, 11, 40, generator=g) + 0.5
    mask = torch.zeros(b, 11, dtype=torch.bool)
    mask[:, :4] = True  # NaVILA's layout: frames first, then text
    if layout == "mixed_layouts":
        mask[1] = False
        mask[2, 6:9] = True
    (y_fast, st_fast), (y_ref, st_ref) = _both(unit, x, None if layout == "text_only" else mask)
    assert torch.allclose(y_fast, y_ref, atol=1e-5, rtol=1e-5)  # same tokens, sums in another order
    assert st_fast == st_ref  # every count: slots, events, fine spikes, SOPs, the dense rescale MACs
    assert st_fast["events"] > 0


def test_cuda_and_reference_requests_take_the_torch_path(monkeypatch):
    unit = _unit(16, 2, 4, seed=0)
    called = []
    monkeypatch.setattr(kernel, "encode_rows", lambda *a, **k: called.append(1))
    unit.encoder = "torch"
    unit(torch.randn(1, 3, 16))
    assert not called
    unit.encoder = "auto"
    unit.clear()
    with pytest.raises(TypeError):  # the stub returns None: proof the compiled path was taken on CPU
        unit(torch.randn(1, 3, 16))
    assert called


def test_layout_is_each_modalitys_own_plan_and_builds_no_unused_stack():
    unit = _unit(30, 2, 4, seed=5, all_text_salient=True)  # text: one branch; visual: two
    lay = unit._layout()
    assert not unit._plans  # the masks suffice: no weight stack built yet
    for m in (modality.TEXT, modality.VISUAL):
        plan = unit._plan(m)
        g = plan.gathers[0].view(len(plan.steps), plan.width)
        cols = torch.cat([g[b, :w] for b, w in enumerate(plan.widths)])
        assert lay.shape[m, 0] == len(plan.steps)
        assert lay.gather[m, : cols.numel()].tolist() == cols.tolist()
        assert lay.columns[m] == plan.weights.shape[1]  # the stack reads exactly the columns the loop writes
    unit._plans.clear()
    unit(torch.randn(1, 4, 30))  # text only
    assert set(unit._plans) == {modality.TEXT}
