"""Per-token modality ids: validation, alignment to the newest tokens, the per-forward layout."""

import pytest
import torch

from spikevla_cli.snn.spike_l import modality


def test_mask_is_validated_and_aligned_to_the_last_tokens():
    with pytest.raises(ValueError, match="modality_mask: values must be 0"):
        modality.as_ids(torch.tensor([[0, 2]]))
    mask = torch.tensor([[1, 1, 0, 0, 0]], dtype=torch.bool)
    with modality.use_modality(mask):
        assert modality.token_ids(1, 2, torch.device("cpu")).tolist() == [0, 0]  # decoding: newest tokens
        assert modality.token_ids(1, 5, torch.device("cpu")).tolist() == [1, 1, 0, 0, 0]
        with pytest.raises(ValueError, match="does not cover"):
            modality.token_ids(2, 5, torch.device("cpu"))
    assert modality.token_ids(1, 5, torch.device("cpu")) is None  # restored: all text


def test_layout_runs_and_shared_per_sequence_layout():
    mask = torch.tensor([[1, 1, 0], [1, 1, 0]], dtype=torch.bool)
    with modality.use_modality(mask):
        ids, runs, per_seq = modality.layout(2, 3, torch.device("cpu"))
        assert runs == [(0, 2, 1), (2, 3, 0), (3, 5, 1), (5, 6, 0)]
        assert per_seq == [(0, 2, 1), (2, 3, 0)]
    with modality.use_modality(torch.tensor([[1, 0, 0], [1, 1, 0]], dtype=torch.bool)):
        assert modality.layout(2, 3, torch.device("cpu"))[2] is None  # layouts differ: rows are gathered
