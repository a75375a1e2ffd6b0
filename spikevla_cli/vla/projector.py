"""NaVILA's ``mlp_downsample`` projector: vision patches ``(N, g*g, C)`` -> LLM tokens ``(N, ceil(g/2)**2, D)``."""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import nn

from spikevla_cli.errors import SpikevlaError


class MlpDownsampleProjector(nn.Module):
    """NaVILA's ``mlp_downsample``: pad the g x g patch grid to even, fold 2x2 patches into channels,
    LayerNorm(4C) -> Linear(4C, D) -> GELU -> Linear(D, D). ``(N, g*g, C) -> (N, ceil(g/2)**2, D)``."""

    def __init__(self, vision_hidden: int, llm_hidden: int):
        super().__init__()
        self.norm = nn.LayerNorm(4 * vision_hidden)
        self.fc1 = nn.Linear(4 * vision_hidden, llm_hidden)
        self.fc2 = nn.Linear(llm_hidden, llm_hidden)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        n, p, c = x.shape
        g = math.isqrt(p)
        if g * g != p:
            raise SpikevlaError(f"projector: {p} patches do not form a square grid")
        x = x.view(n, g, g, c)
        if g % 2:  # NaVILA pads 27 -> 28
            x = F.pad(x, (0, 0, 0, 1, 0, 1))
            g += 1
        x = x.view(n, g // 2, 2, g // 2, 2, c).permute(0, 1, 3, 2, 4, 5).reshape(n, (g // 2) ** 2, 4 * c)
        return self.fc2(F.gelu(self.fc1(self.norm(x))))


def tokens_per_frame(image_size: int, patch_size: int) -> int:
    """Projector tokens per frame (the patch conv floors: 384 px / 14 -> 27); raises below one patch."""
    g = image_size // patch_size
    if g < 1:
        raise SpikevlaError(f"model.image_size={image_size}: smaller than one {patch_size} px patch")
    return ((g + 1) // 2) ** 2
