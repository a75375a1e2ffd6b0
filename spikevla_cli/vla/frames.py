"""Frames as the VLA sees them: uint8 RGB resized (bilinear, antialiased) and normalised for SigLIP, and their
visual tokens through a per-episode cache.

One resize for the SFT cache, the closed loop and calibration, so training and evaluation see identical pixels.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
import torch
import torch.nn.functional as F


def preprocess(frames: torch.Tensor, size: int) -> torch.Tensor:
    """uint8 ``(N, H, W, 3)`` or ``(N, 3, H, W)`` -> SigLIP input ``(N, 3, size, size)`` in [-1, 1].

    Resize: bilinear with antialiasing (what a SigLIP processor's resize does); the SFT cache stores frames
    already at ``size`` through this same function, so training and closed loop see identical pixels.
    """
    if frames.shape[-1] == 3 and frames.shape[1] != 3:
        frames = frames.permute(0, 3, 1, 2)
    x = frames.float() / 255.0
    if x.shape[-1] != size or x.shape[-2] != size:
        x = F.interpolate(x, size=(size, size), mode="bilinear", antialias=True, align_corners=False)
    return (x - 0.5) / 0.5  # SigLIP image_mean = image_std = 0.5


def resize_uint8(frame: np.ndarray | torch.Tensor, size: int) -> torch.Tensor:
    """One RGB frame ``(H, W, 3)`` uint8 -> ``(size, size, 3)`` uint8 through :func:`preprocess`'s resize."""
    t = torch.as_tensor(frame)[None].permute(0, 3, 1, 2).float() / 255.0
    if t.shape[-1] != size or t.shape[-2] != size:
        t = F.interpolate(t, size=(size, size), mode="bilinear", antialias=True, align_corners=False)
    return (t[0].permute(1, 2, 0) * 255.0).round().clamp(0, 255).to(torch.uint8)


def visual_tokens(
    idx: list[int], frames: Sequence, cache: dict, encode: Callable, black: Callable
) -> tuple[torch.Tensor, int]:
    """Visual tokens ``(len(idx), T, D)`` of frames ``idx`` (``-1``: ``black()``), with the number of tower calls.

    ``cache`` maps a frame index to its tokens; the frames never seen go through ``encode`` in one call, so each
    frame of an episode is encoded once (the closed-loop agent and the DAgger policy share this).
    """
    todo = sorted({i for i in idx if i >= 0 and i not in cache})
    if todo:
        out = encode(torch.stack([torch.as_tensor(frames[i]) for i in todo]))
        cache.update(zip(todo, out, strict=True))
    return torch.stack([cache[i] if i >= 0 else black() for i in idx]), len(todo)
