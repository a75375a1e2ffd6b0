"""Which modality each token belongs to, for the forward pass under way (text = 0, visual = 1).

The spiking model's forward takes an optional ``modality_mask`` (B, N) (bool or int; True/1 = visual token)
and publishes it here for the spiking Linears, which pick each token's salient channel set by its modality.
Without a mask every token is text. In incremental decoding (a KV cache) a mask longer than the new tokens is
aligned to its last N entries.
"""

from __future__ import annotations

import threading
from collections.abc import Iterator
from contextlib import contextmanager

import torch

TEXT, VISUAL = 0, 1
NAMES = ("text", "visual")
NUM_MODALITIES = len(NAMES)

_state = threading.local()


def as_ids(mask: torch.Tensor | None) -> torch.Tensor | None:
    """A (B, N) bool/int mask as int64 modality ids, validated."""
    if mask is None:
        return None
    ids = mask.to(torch.int64)
    if ids.numel() and (int(ids.min()) < 0 or int(ids.max()) >= NUM_MODALITIES):
        raise ValueError(f"modality_mask: values must be 0 (text) or 1 (visual), got {ids.unique().tolist()}")
    return ids


@contextmanager
def use_modality(mask: torch.Tensor | None) -> Iterator[None]:
    """Run the enclosed forward with per-token modality ids ``mask`` (B, N), or all text when None."""
    prev = getattr(_state, "ids", None)
    _state.ids = as_ids(mask)
    try:
        yield
    finally:
        _state.ids = prev


def token_ids(batch: int, tokens: int, device: torch.device) -> torch.Tensor | None:
    """Modality ids for the rows of a (batch, tokens, C) input, flattened to (batch * tokens,); None = all text."""
    ids = getattr(_state, "ids", None)
    if ids is None:
        return None
    if ids.shape[0] != batch or ids.shape[1] < tokens:
        raise ValueError(f"modality_mask of shape {tuple(ids.shape)} does not cover a ({batch}, {tokens}) input")
    return ids[:, ids.shape[1] - tokens :].reshape(-1).to(device)
