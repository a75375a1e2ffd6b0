"""NaVILA's projector: 2x2 folding, odd-grid padding, the tokens a frame size gives."""

from __future__ import annotations

import pytest
import torch

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vla.build import build_vla
from spikevla_cli.vla.projector import MlpDownsampleProjector, tokens_per_frame
from tests.vla.conftest import TINY


def test_projector_folds_2x2_and_pads_odd_grids() -> None:
    assert tokens_per_frame(384, 14) == 196  # so400m at 384 px: 27x27 -> padded 28x28 -> 14x14 (NaVILA)
    assert tokens_per_frame(64, 16) == 4
    proj = MlpDownsampleProjector(8, 16)
    x = torch.randn(2, 27 * 27, 8)
    assert proj(x).shape == (2, 196, 16)
    # the 2x2 fold: token (0, 0) sees exactly patches (0,0), (0,1), (1,0), (1,1)
    y = torch.zeros(1, 16, 8)
    base = proj(y)
    y[0, 5] = 1.0  # patch (1, 1) of a 4x4 grid -> token 0
    changed = (proj(y) - base).abs().sum(-1)[0] > 0
    assert changed.tolist() == [True, False, False, False]


def test_image_size_the_patches_cannot_take(tokenizer) -> None:
    with pytest.raises(SpikevlaError, match="model.image_size=4"):
        build_vla({**TINY, "image_size": 4}, tokenizer)
    assert build_vla({**TINY, "image_size": 24}, tokenizer).tokens_per_frame == 4  # 3x3 patches padded to 4x4
    with pytest.raises(SpikevlaError, match="model.frames=0"):
        build_vla({**TINY, "frames": 0}, tokenizer)
