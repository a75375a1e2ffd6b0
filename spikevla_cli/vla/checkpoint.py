"""A VLA checkpoint directory on disk (safetensors, no remote code), written by :func:`save`, read by :func:`load`::

    vla.json                 frames, image size, prompt, vision layer, projector sizes (:class:`VLAMeta`)
    vision/                  SiglipVisionModel.save_pretrained
    projector.safetensors    MlpDownsampleProjector weights
    llm/                     LlamaForCausalLM.save_pretrained (LoRA merged)
    tokenizer/               the tokenizer (trained here at the embedded default, the LLM's own at full scale)

A file is data: every missing, malformed or mismatched part is a one-line error naming the checkpoint.
"""

from __future__ import annotations

import contextlib
import json
from collections.abc import Iterator
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import TypeVar

import torch
from torch import nn

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.runtime import hf_dtype_kwargs
from spikevla_cli.vla.projector import MlpDownsampleProjector
from spikevla_cli.vla.prompt import NAVILA_PROMPT

# the model class is a parameter, not an import: vla.model imports this module
VLA = TypeVar("VLA", bound=nn.Module)


@dataclass
class VLAMeta:
    """What ``vla.json`` holds besides the sub-models' own configs."""

    frames: int = 8  # history + current (NaVILA num_video_frames)
    image_size: int = 64
    prompt: str = NAVILA_PROMPT
    select_layer: int = -1  # vision hidden state fed to the projector (NaVILA: -2)
    vision_hidden: int = 256
    llm_hidden: int = 256
    max_new_tokens: int = 16  # greedy decoding budget for one answer


@contextlib.contextmanager
def _no_progress_bar() -> Iterator[None]:
    from transformers.utils import logging as hf_logging

    was = hf_logging.is_progress_bar_enabled()
    hf_logging.disable_progress_bar()
    try:
        yield
    finally:
        if was:
            hf_logging.enable_progress_bar()


def _check_meta(meta: VLAMeta, where: str) -> None:
    """Types and ranges of ``vla.json`` (a file is data: a wrong field is a one-line error, not a crash later)."""
    for name in ("frames", "image_size", "vision_hidden", "llm_hidden", "max_new_tokens"):
        v = getattr(meta, name)
        if isinstance(v, bool) or not isinstance(v, int) or v < 1:
            raise SpikevlaError(f"{where} {name}={v!r}: expected a positive integer")
    if isinstance(meta.select_layer, bool) or not isinstance(meta.select_layer, int):
        raise SpikevlaError(f"{where} select_layer={meta.select_layer!r}: expected an integer")
    p = meta.prompt
    if not isinstance(p, str) or p.count("<image>") != 1 or "{history}" not in p or "{instruction}" not in p:
        raise SpikevlaError(f"{where} prompt: needs {{history}}, one <image> and {{instruction}}")


def save(model: nn.Module, out_dir: str | Path, llm_dtype: torch.dtype | None = None) -> Path:
    """Write the checkpoint directory (LoRA adapters merged into the LLM first).

    ``llm_dtype`` (e.g. ``torch.float16``) stores the LLM's floating-point weights in that dtype, halving the
    largest file; the live model is not changed, and :func:`load` casts to its ``dtype`` on load.
    """
    from safetensors.torch import save_file

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    llm = model.llm.merge_and_unload() if hasattr(model.llm, "merge_and_unload") else model.llm
    model.vision.save_pretrained(out / "vision")
    if llm_dtype is None:
        llm.save_pretrained(out / "llm")
    else:  # a cast state dict, one cast per storage so tied weights stay tied; config.json gets the dtype
        cast: dict[int, torch.Tensor] = {}
        sd = {}
        for k, v in llm.state_dict().items():
            if v.is_floating_point() and v.data_ptr() not in cast:
                cast[v.data_ptr()] = v.to(llm_dtype)
            sd[k] = cast[v.data_ptr()] if v.is_floating_point() else v
        llm.save_pretrained(out / "llm", state_dict=sd)
        conf = out / "llm" / "config.json"  # HF writes the live model's dtype
        conf.write_text(json.dumps({**json.loads(conf.read_text()), "dtype": str(llm_dtype).split(".")[-1]},
                                   indent=2) + "\n")  # fmt: skip
    model.tokenizer.save_pretrained(out / "tokenizer")
    save_file(
        {k: v.contiguous() for k, v in model.projector.state_dict().items()}, out / "projector.safetensors"
    )
    (out / "vla.json").write_text(json.dumps(asdict(model.meta), indent=1))
    return out


def load(
    cls: type[VLA], path: str | Path, device: str | torch.device = "cpu", dtype: torch.dtype = torch.float32,
    key: str = "agent.checkpoint",
) -> VLA:  # fmt: skip
    """Load a checkpoint directory written by :func:`save`; missing files are one-line errors."""
    from safetensors.torch import load_file
    from transformers import LlamaForCausalLM, SiglipVisionModel

    from spikevla_cli.vla.tokenizer import load_tokenizer

    root = Path(path).expanduser()
    need = ["vla.json", "projector.safetensors", "vision/config.json", "llm/config.json", "tokenizer"]
    for rel in need:
        if not (root / rel).exists():
            raise SpikevlaError(f"{key}={path}: missing {rel} (not a VLA checkpoint from spikevla finetune)")
    try:
        meta = VLAMeta(**json.loads((root / "vla.json").read_text()))
    except (TypeError, json.JSONDecodeError) as e:
        raise SpikevlaError(f"{key}={path}: vla.json is malformed ({e})") from None
    _check_meta(meta, f"{key}={path}: vla.json")
    kw = hf_dtype_kwargs(dtype)
    parts = {}
    for name, loader in (("vision", SiglipVisionModel), ("llm", LlamaForCausalLM)):
        try:
            with _no_progress_bar():  # a tiny local checkpoint: no "Loading weights" bar before an error
                parts[name] = loader.from_pretrained(root / name, attn_implementation="sdpa", **kw)
        except Exception as e:  # noqa: BLE001 - a file is data: any parse failure is this one-line error
            why = str(e).splitlines()[0][:200] if str(e) else type(e).__name__
            raise SpikevlaError(f"{key}={path}: cannot load {name}/ ({why})") from None
    vision, llm = _own_aligned(parts["vision"]), _own_aligned(parts["llm"])
    proj = MlpDownsampleProjector(meta.vision_hidden, meta.llm_hidden)
    try:
        proj.load_state_dict(load_file(root / "projector.safetensors"))
    except RuntimeError as e:
        raise SpikevlaError(
            f"{key}={path}: projector.safetensors does not match vla.json ({str(e).splitlines()[0][:200]})"
        ) from None
    except Exception as e:  # noqa: BLE001 - safetensors raises its own SafetensorError for a damaged file
        raise SpikevlaError(f"{key}={path}: projector.safetensors is unreadable ({e})") from None
    if int(vision.config.image_size) != meta.image_size:
        raise SpikevlaError(
            f"{key}={path}: vla.json image_size={meta.image_size} but vision/ takes {vision.config.image_size} px"
        )
    n_layers = int(vision.config.num_hidden_layers)
    if not -(n_layers + 1) <= meta.select_layer <= n_layers:
        raise SpikevlaError(
            f"{key}={path}: vla.json select_layer={meta.select_layer} but vision/ has {n_layers} layers"
        )
    for part, module in (("vision", vision), ("projector", proj), ("llm", llm)):
        bad = next((n for n, w in module.state_dict().items() if not torch.isfinite(w).all()), None)
        if bad:
            raise SpikevlaError(f"{key}={path}: {part} weight {bad} is not finite (NaN or inf)")
    try:
        model = cls(vision, proj.to(dtype), llm, load_tokenizer(root / "tokenizer", key), meta)
    except SpikevlaError as e:  # tokenizer vs LLM, image size vs tower: name the checkpoint
        raise SpikevlaError(f"{key}={path}: {e}") from None
    return model.to(device).eval()


_ALIGN = 64  # bytes: torch's CPU allocator aligns every new tensor to this


def _own_aligned(module: nn.Module) -> nn.Module:
    """Give every CPU tensor of ``module`` that sits at an unaligned address its own aligned copy.

    ``from_pretrained`` can leave weights as views into the safetensors file's buffer at its byte offsets
    (33 of a tiny VLA's tensors were 8 or 56 bytes off). CPU matmul kernels take another summation order on
    unaligned operands, so a reloaded model's logits differed from the same weights in memory by 3e-8 (seen on an
    AMD EPYC): enough to flip a closed-loop argmax between runs of one checkpoint. Aligned tensors are untouched.
    """
    for t in [*module.parameters(), *module.buffers()]:
        if t.device.type == "cpu" and t.data_ptr() % _ALIGN:
            t.data = t.data.clone()
    return module
