"""Vision towers for Spike-V: a tiny SigLIP-style encoder built from config, and full-scale HF loaders.

The tiny encoder is a real ``transformers.SiglipVisionModel`` (same modules as SigLIP/SigLIP2 so400m:
patch conv, pre-LN blocks with gelu_pytorch_tanh MLPs, post-LayerNorm, attention-pooling head) with seeded
random weights, so nothing is downloaded. Full-scale towers load by HF id or local directory:
``google/siglip2-so400m-patch14-384`` (SpikeVLA's Spike-V backbone, 27 blocks) and
``google/siglip-so400m-patch14-384`` (NaVILA's tower). Fixed-resolution SigLIP2 checkpoints use the SigLIP
architecture; NaFlex SigLIP2 ones (``model_type: siglip2``) load as ``Siglip2VisionModel``.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING

import torch
from torch import nn

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.runtime import dtype_of, hf_dtype_kwargs

if TYPE_CHECKING:
    from transformers.utils import ModelOutput

_FAMILIES = ("siglip", "siglip2", "vit")


def _classes(family: str):
    import transformers as tf

    return {
        "siglip": (tf.SiglipVisionConfig, tf.SiglipVisionModel),
        "siglip2": (tf.Siglip2VisionConfig, tf.Siglip2VisionModel),
        "vit": (tf.ViTConfig, tf.ViTModel),
    }[family]


def build_tiny(config: Mapping, family: str = "siglip", seed: int = 0) -> nn.Module:
    """A vision tower from an explicit config dict (no download), weights from HF's init under ``seed``."""
    if family not in _FAMILIES:
        raise SpikevlaError(f"model.family={family}: expected one of {list(_FAMILIES)}")
    config_cls, model_cls = _classes(family)
    cfg = config_cls(**dict(config))
    cfg._attn_implementation = "eager"
    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(int(seed))
        model = model_cls(cfg)
    return model.eval()


def _looks_like_path(name: str) -> bool:
    """True for strings that can only be file-system paths (HF ids are ``name`` or ``org/name``)."""
    return name.startswith((".", "/", "~")) or name.count("/") > 1 or "\\" in name


def load_pretrained(
    name_or_path: str, dtype: str = "fp32", local_files_only: bool | None = None
) -> nn.Module:
    """Load a vision tower by HF id (``org/name``) or local directory; the class follows ``model_type``.

    Raises:
        SpikevlaError: one line naming ``model.name_or_path`` when the path/id is missing or not a vision tower.
    """
    from transformers import AutoConfig

    key = f"model.name_or_path={name_or_path}"
    path = Path(os.path.expanduser(name_or_path))
    if path.exists():
        if not (path / "config.json").is_file():
            raise SpikevlaError(f"{key}: directory has no config.json (not a Hugging Face checkpoint)")
        source = str(path)
    elif _looks_like_path(name_or_path):
        raise SpikevlaError(f"{key}: no such directory, and not a Hugging Face id of the form org/name")
    else:
        source = name_or_path
    offline = os.environ.get("HF_HUB_OFFLINE", "0") == "1" if local_files_only is None else local_files_only
    try:
        conf = AutoConfig.from_pretrained(source, local_files_only=offline)
    except (OSError, ValueError) as e:
        raise SpikevlaError(
            f"{key}: cannot load a config ({type(e).__name__}: {str(e).splitlines()[0]})"
        ) from None
    mtype = getattr(conf, "model_type", "")
    family = {"siglip": "siglip", "siglip_vision_model": "siglip", "siglip2": "siglip2"}.get(mtype)
    family = family or {"siglip2_vision_model": "siglip2", "vit": "vit"}.get(mtype)
    if family is None:
        raise SpikevlaError(
            f"{key}: model_type {mtype!r} is not a supported vision tower (siglip, siglip2, vit)"
        )
    _, model_cls = _classes(family)
    try:
        model = model_cls.from_pretrained(
            source, attn_implementation="eager", local_files_only=offline, **hf_dtype_kwargs(dtype_of(dtype))
        )
    except (OSError, ValueError) as e:
        raise SpikevlaError(
            f"{key}: cannot load weights ({type(e).__name__}: {str(e).splitlines()[0]})"
        ) from None
    return model.eval()


def build_vision_model(cfg: Mapping, seed: int = 0) -> nn.Module:
    """The tower named by the ``model`` config group (tiny from ``model.config``, else ``model.name_or_path``)."""
    name_or_path = cfg.get("name_or_path")
    dtype = str(cfg.get("dtype", "fp32"))
    if name_or_path:
        return load_pretrained(str(name_or_path), dtype)
    if not cfg.get("config"):
        raise SpikevlaError(f"model={cfg.get('name')}: neither model.name_or_path nor model.config is set")
    return build_tiny(cfg["config"], str(cfg.get("family", "siglip")), seed).to(dtype_of(dtype))


def image_size_of(model: nn.Module) -> int:
    """Input resolution of a tower (SigLIP/ViT ``image_size``; NaFlex SigLIP2: sqrt(num_patches) * patch)."""
    c = model.config
    if hasattr(c, "num_patches") and not hasattr(c, "image_size"):
        return int(round(c.num_patches**0.5)) * c.patch_size
    size = c.image_size
    return int(size[0] if isinstance(size, (tuple, list)) else size)


def model_inputs(model: nn.Module, pixel_values: torch.Tensor) -> dict[str, torch.Tensor]:
    """Keyword inputs of ``model`` for normalised images (B, 3, S, S).

    SigLIP/ViT take them as they are; NaFlex SigLIP2 takes patch rows (B, N, 3*p*p) in (row, col, channel)
    order, a patch mask and the patch grid shape.
    """
    dtype = next(model.parameters()).dtype
    pixel_values = pixel_values.to(dtype)
    if type(model).__name__ != "Siglip2VisionModel":
        return {"pixel_values": pixel_values}
    p = model.config.patch_size
    b, c, h, w = pixel_values.shape
    patches = (
        pixel_values.view(b, c, h // p, p, w // p, p).permute(0, 2, 4, 3, 5, 1).reshape(b, -1, p * p * c)
    )
    mask = torch.ones(b, patches.shape[1], dtype=torch.long)
    shapes = torch.tensor([[h // p, w // p]] * b, dtype=torch.long)
    return {"pixel_values": patches, "pixel_attention_mask": mask, "spatial_shapes": shapes}


def final_features(output: ModelOutput | tuple[torch.Tensor, ...]) -> torch.Tensor:
    """The final-layer token features an SNN is compared on (tab:ann2sn): ``last_hidden_state``."""
    return output.last_hidden_state if hasattr(output, "last_hidden_state") else output[0]
