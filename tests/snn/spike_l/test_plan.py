"""The shared column layout: widths are the widest modality's, padding repeats a branch's own channel and has
zero weight rows, the zero-point rows are each modality's own branch sums."""

import torch

from spikevla_cli.snn.spike_l.plan import build_plan


def test_layout_pads_each_branch_to_the_widest_modality():
    c, o, tm = 6, 3, 2
    w = torch.randn(o, c)
    salient = torch.zeros(2, c, dtype=torch.bool)
    salient[0, [1]] = True  # modality 0: rest 5, salient 1
    salient[1, [0, 2, 4]] = True  # modality 1: rest 3, salient 3
    p = build_plan(w, salient, tm, merge_window=4)
    assert p.sizes == [[5, 1], [3, 3]] and p.widths == [5, 3] and p.width == 5 and p.steps == [1, tm]
    assert p.columns == [5, tm * 3, 2] and p.weights.shape == (2, 5 + tm * 3 + 2, o)
    g = p.gather.view(2, 2, 5)
    assert g[0, 0].tolist() == [0, 2, 3, 4, 5] and g[0, 1].tolist() == [1, 1, 1, 1, 1]
    assert g[1, 0].tolist() == [1, 3, 5, 1, 1] and g[1, 1].tolist() == [0, 2, 4, 0, 0]
    w1 = p.weights[1]
    assert torch.equal(w1[:3], w[:, [1, 3, 5]].t()) and torch.count_nonzero(w1[3:5]) == 0  # rest + padding
    for step in range(tm):  # one copy of the salient columns per merged step
        assert torch.equal(w1[5 + 3 * step : 8 + 3 * step], w[:, [0, 2, 4]].t())
    assert torch.allclose(w1[-2], w[:, [1, 3, 5]].sum(1)) and torch.allclose(w1[-1], w[:, [0, 2, 4]].sum(1))
    w0 = p.weights[0]
    assert (
        torch.equal(w0[5], w[:, 1]) and torch.count_nonzero(w0[6:8]) == 0
    )  # salient step 1: 1 real + 2 pads


def test_a_branch_no_modality_has_is_dropped():
    w = torch.randn(2, 4)
    p = build_plan(w, torch.zeros(2, 4, dtype=torch.bool), 2, merge_window=8)
    assert p.steps == [1] and p.columns == [4, 1] and p.weights.shape == (2, 5, 2)
