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
    prev = getattr(_state, "ids", None), getattr(_state, "layouts", None)
    _state.ids, _state.layouts = as_ids(mask), {}
    try:
        yield
    finally:
        _state.ids, _state.layouts = prev


def token_ids(batch: int, tokens: int, device: torch.device) -> torch.Tensor | None:
    """Modality ids for the rows of a (batch, tokens, C) input, flattened to (batch * tokens,); None = all text."""
    ids = getattr(_state, "ids", None)
    if ids is None:
        return None
    if ids.shape[0] != batch or ids.shape[1] < tokens:
        raise ValueError(
            f"modality_mask of shape {tuple(ids.shape)} does not cover a ({batch}, {tokens}) input"
        )
    return ids[:, ids.shape[1] - tokens :].reshape(-1).to(device)


def _runs(ids: torch.Tensor, n: int) -> list[tuple[int, int, int]]:
    cuts = (torch.nonzero(ids[1:] != ids[:-1]).flatten() + 1).tolist()
    starts, ends = [0, *cuts], [*cuts, n]
    return list(zip(starts, ends, ids[starts].tolist(), strict=True))


def layout(batch: int, tokens: int, device: torch.device) -> tuple:
    """How the rows of a (batch, tokens, C) input split by modality, computed once per forward and shape.

    Returns (ids, runs, per_sequence): ids (batch*tokens,) or None (all text); runs = [(start, end, modality)]
    over the flattened rows; per_sequence = the runs within one sequence when every sequence has the same
    layout, else None.
    """
    cache = getattr(_state, "layouts", None)
    key = (batch, tokens)
    if cache is not None and key in cache:
        return cache[key]
    ids = token_ids(batch, tokens, device)
    if ids is None:
        out = (None, [(0, batch * tokens, TEXT)], [(0, tokens, TEXT)])
    else:
        same = bool((ids.view(batch, tokens) == ids[:tokens]).all())
        out = (ids, _runs(ids, ids.numel()), _runs(ids[:tokens], tokens) if same else None)
    if cache is not None:
        cache[key] = out
    return out
