"""Differential temporal sparsity allocation within and across modalities."""

import torch

from spikevla_cli.snn.spike_l.saliency import SaliencyStats, allocate


def _stats():
    st = SaliencyStats(8)
    text = torch.zeros(10, 8)
    text[:, 0] = 5.0  # text: channel 0 dominates, channel 1 next
    text[:, 1] = 1.0
    vis = torch.zeros(10, 8)
    vis[:, 7] = 10.0  # visual: channels 7, 6 and 5 are all larger than text's
    vis[:, 6] = 8.0
    vis[:, 5] = 6.0
    x = torch.cat([text, vis])
    ids = torch.cat([torch.zeros(10, dtype=torch.long), torch.ones(10, dtype=torch.long)])
    st.add(x, ids)
    return st


def test_within_takes_each_modality_top_k():
    m = allocate(_stats(), torch.ones(8), 0.25, "within")
    assert m[0].nonzero().flatten().tolist() == [0, 1]
    assert m[1].nonzero().flatten().tolist() == [6, 7]


def test_across_moves_budget_to_the_modality_that_matters_more():
    m = allocate(_stats(), torch.ones(8), 0.25, "across")
    assert m.sum() == 4  # the same total budget as within
    assert m[1].nonzero().flatten().tolist() == [5, 6, 7]
    assert m[0].nonzero().flatten().tolist() == [0]


def test_shared_is_one_set_and_weight_norms_count():
    m = allocate(_stats(), torch.ones(8), 0.25, "shared")
    assert torch.equal(m[0], m[1])
    norms = torch.ones(8)
    norms[2] = 1e6  # a channel that is tiny in x but hits huge weights
    st = SaliencyStats(8)
    st.add(torch.full((4, 8), 0.1), None)
    assert allocate(st, norms, 0.125, "within")[0].nonzero().flatten().tolist() == [2]


def test_absent_modality_falls_back_to_shared_and_fraction_edges():
    st = SaliencyStats(8)
    st.add(torch.arange(8.0).expand(3, 8), None)  # text only
    m = allocate(st, torch.ones(8), 0.25, "across")
    assert torch.equal(m[1], m[0]) and m[0].nonzero().flatten().tolist() == [6, 7]
    assert allocate(st, torch.ones(8), 0.0, "across").sum() == 0
    assert allocate(st, torch.ones(8), 1.0, "within").all()
