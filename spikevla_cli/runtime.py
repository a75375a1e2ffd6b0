"""Process-level set-up shared by every stage: device, dtype, seeding."""

from __future__ import annotations

import os
import random

import numpy as np
import torch

from spikevla_cli.errors import SpikevlaError

_DTYPES = {"fp32": torch.float32, "float32": torch.float32, "bf16": torch.bfloat16, "fp16": torch.float16}


def resolve_device(name: str) -> torch.device:
    """Map the ``device`` key (auto|cpu|cuda|cuda:N) to a torch device; ``auto`` picks CUDA when present."""
    name = str(name)
    if name == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    if name == "cpu":
        return torch.device("cpu")
    if name.startswith("cuda"):
        if not torch.cuda.is_available():
            raise SpikevlaError(
                f"device={name}: CUDA is not available on this machine (use device=cpu or auto)"
            )
        return torch.device(name)
    raise SpikevlaError(f"device={name}: expected auto, cpu, cuda or cuda:N")


def dtype_of(name: str) -> torch.dtype:
    """Map a dtype key value (fp32|bf16|fp16) to a torch dtype."""
    try:
        return _DTYPES[str(name)]
    except KeyError:
        raise SpikevlaError(f"dtype={name}: expected one of {sorted(_DTYPES)}") from None


def hf_dtype_kwargs(dtype: torch.dtype) -> dict:
    """``from_pretrained``'s dtype argument for the installed transformers (5 renamed ``torch_dtype`` to ``dtype``)."""
    import transformers

    return {"dtype" if int(transformers.__version__.split(".")[0]) >= 5 else "torch_dtype": dtype}


def seed_everything(seed: int) -> None:
    """Seed Python, NumPy and torch (all devices) so a run is repeatable on the same machine."""
    seed = int(seed)
    os.environ.setdefault("PYTHONHASHSEED", str(seed))
    random.seed(seed)
    np.random.seed(seed % 2**32)
    torch.manual_seed(seed)
