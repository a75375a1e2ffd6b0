"""Differential temporal sparsity allocation: which input channels of a spiking Linear get T' merged steps.

Saliency of input channel c in modality m (from calibration activations of that modality's tokens):

    S_m[c] = E_{tokens of m}[x_c^2] * ||W[:, c]||^2

the expected output energy a coarse code of channel c puts at risk (the diagonal, channel-separable form of
SpikeLLM's first-order score x o (x W^T W); with per-token ranges the channels carrying outliers dominate it,
and moving them to the long-horizon branch also shrinks the range of the single-step branch).
For a group of Linears that read one input (q, k, v; gate, up) the ||W[:, c]||^2 of the members add up.

Allocation of k = round(f * C) salient channels per modality:
  within  -- each modality takes its own top-k channels (paper eq. for a single modality, per modality);
  across  -- one budget of k * M over all (modality, channel) pairs ranked by S_m[c] jointly, so a modality
             whose channels matter more gets more long-horizon channels (paper's multimodal eq.: the channel
             set C_m is chosen per modality, the importance compared across them);
  shared  -- one top-k set from all tokens, the same for every modality (modality-blind, as SpikeLLM).
A modality absent from the calibration data falls back to the shared set.
"""

from __future__ import annotations

import torch

from spikevla_cli.snn.spike_l.modality import NUM_MODALITIES


class SaliencyStats:
    """Running per-modality sums of x^2 per channel (and token counts) for one Linear input."""

    def __init__(self, channels: int) -> None:
        self.sq = torch.zeros(NUM_MODALITIES, channels, dtype=torch.float64)
        self.count = torch.zeros(NUM_MODALITIES, dtype=torch.float64)

    def add(self, x: torch.Tensor, ids: torch.Tensor | None) -> None:
        """x: (rows, C) inputs; ids: (rows,) modality ids or None (all text)."""
        x2 = x.detach().to(torch.float64).pow(2)
        if ids is None:
            self.sq[0] += x2.sum(0).cpu()
            self.count[0] += x2.shape[0]
            return
        ids = ids.to(x2.device)
        self.sq += (
            torch.zeros(NUM_MODALITIES, x2.shape[1], dtype=x2.dtype, device=x2.device)
            .index_add_(0, ids, x2)
            .cpu()
        )
        self.count += torch.bincount(ids, minlength=NUM_MODALITIES).to(torch.float64).cpu()

    def scores(self, col_norm2: torch.Tensor) -> torch.Tensor:
        """S_m[c] (M, C); rows of absent modalities are NaN."""
        mean = self.sq / self.count.clamp_min(1)[:, None]
        s = mean * col_norm2.to(torch.float64).cpu()[None, :]
        s[self.count == 0] = float("nan")
        return s

    def shared_scores(self, col_norm2: torch.Tensor) -> torch.Tensor:
        """S[c] over all tokens (C,)."""
        return self.sq.sum(0) / self.count.sum().clamp_min(1) * col_norm2.to(torch.float64).cpu()


def _top(scores: torch.Tensor, k: int) -> torch.Tensor:
    mask = torch.zeros(scores.shape[-1], dtype=torch.bool)
    if k > 0:
        mask[torch.topk(scores, k).indices] = True
    return mask


def allocate(stats: SaliencyStats, col_norm2: torch.Tensor, fraction: float, how: str) -> torch.Tensor:
    """Salient-channel masks (M, C) bool for ``fraction`` of the C input channels per modality."""
    channels = col_norm2.numel()
    k = int(round(fraction * channels))
    shared = _top(stats.shared_scores(col_norm2), k)
    masks = shared.expand(NUM_MODALITIES, channels).clone()
    if how == "shared" or k in (0, channels):
        return masks
    s = stats.scores(col_norm2)
    present = ~torch.isnan(s[:, 0])
    if how == "within":
        for m in range(NUM_MODALITIES):
            if present[m]:
                masks[m] = _top(s[m], k)
        return masks
    if how != "across":
        raise ValueError(f"spike_l.allocation={how}: expected across, within or shared")
    idx = present.nonzero().flatten()
    joint = s[idx].flatten()
    chosen = torch.zeros_like(joint, dtype=torch.bool)
    chosen[torch.topk(joint, k * idx.numel()).indices] = True
    masks[idx] = chosen.view(idx.numel(), channels)
    return masks
