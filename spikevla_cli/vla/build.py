"""Build a :class:`NavilaVLA` from the finetune stage's ``model`` group (tiny from configs, or real checkpoints).

``model=vla_tiny``: every part from ``model.vision.config`` / ``model.llm.config`` with seeded HF init and a
tokenizer trained on the SFT corpus (nothing pretrained, nothing downloaded). ``model=navila_8b``: the SigLIP
tower from ``model.vision.name_or_path`` (NaVILA: ``google/siglip-so400m-patch14-384``), the Llama from
``model.llm.name_or_path`` with its own tokenizer; the projector starts from HF-style random init unless
``model.projector_path`` points at a ``projector.safetensors``. ``train.lora=on`` wraps the LLM with ``peft``.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import TYPE_CHECKING, Any

import torch
from omegaconf import DictConfig, OmegaConf

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.runtime import dtype_of, hf_dtype_kwargs
from spikevla_cli.vla.checkpoint import VLAMeta
from spikevla_cli.vla.model import NavilaVLA
from spikevla_cli.vla.projector import MlpDownsampleProjector, tokens_per_frame
from spikevla_cli.vla.prompt import NAVILA_PROMPT

if TYPE_CHECKING:
    from transformers import PreTrainedTokenizerBase


def _plain(c: DictConfig | Mapping[str, Any] | None) -> dict:
    return OmegaConf.to_container(c, resolve=True) if isinstance(c, DictConfig) else dict(c or {})


def _vision(m: Mapping, seed: int, dtype: torch.dtype):
    from transformers import SiglipVisionConfig, SiglipVisionModel

    v = m["vision"]
    if v.get("name_or_path"):
        src = str(v["name_or_path"])
        try:  # a SigLIP vision tower or a full SigLIP checkpoint (its vision half is loaded)
            model = SiglipVisionModel.from_pretrained(
                src, attn_implementation="sdpa", **hf_dtype_kwargs(dtype)
            )
        except (OSError, ValueError) as e:
            raise SpikevlaError(
                f"model.vision.name_or_path={src}: cannot load ({str(e).splitlines()[0]})"
            ) from None
        return model
    conf = SiglipVisionConfig(**{**_plain(v.get("config")), "image_size": int(m["image_size"])})
    conf._attn_implementation = "sdpa"
    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(seed)
        return SiglipVisionModel(conf).to(dtype)


def _llm(m: Mapping, tokenizer: PreTrainedTokenizerBase, seed: int, dtype: torch.dtype):
    from transformers import LlamaConfig, LlamaForCausalLM

    lm = m["llm"]
    if lm.get("name_or_path"):
        src = str(lm["name_or_path"])
        try:
            return LlamaForCausalLM.from_pretrained(src, attn_implementation="sdpa", **hf_dtype_kwargs(dtype))
        except (OSError, ValueError) as e:
            raise SpikevlaError(
                f"model.llm.name_or_path={src}: cannot load ({str(e).splitlines()[0]})"
            ) from None
    conf = LlamaConfig(
        **_plain(lm.get("config")),
        vocab_size=len(tokenizer),
        bos_token_id=tokenizer.bos_token_id,
        eos_token_id=tokenizer.eos_token_id,
        pad_token_id=tokenizer.pad_token_id,
    )
    conf._attn_implementation = "sdpa"
    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(seed + 1)
        return LlamaForCausalLM(conf).to(dtype)


def build_tokenizer(m: Mapping, corpus: Iterable[str]) -> PreTrainedTokenizerBase:
    """The LLM checkpoint's tokenizer, or one trained on ``corpus`` (instructions + prompt + actions)."""
    from spikevla_cli.vla.tokenizer import load_tokenizer, train_tokenizer

    lm = m["llm"]
    if lm.get("name_or_path"):
        return load_tokenizer(str(lm.get("tokenizer") or lm["name_or_path"]), "model.llm.name_or_path")
    tk = m.get("tokenizer") or {}
    return train_tokenizer(corpus, int(tk.get("vocab_size", 2048)), int(tk.get("max_token_length", 16)))


def build_vla(
    model_cfg: Mapping, tokenizer: PreTrainedTokenizerBase, seed: int = 0, precision: str = "fp32"
) -> NavilaVLA:
    """A fresh VLA for SFT (``model`` group of conf/finetune)."""
    m = _plain(model_cfg)
    frames, size = int(m["frames"]), int(m["image_size"])
    if frames < 1:
        raise SpikevlaError(f"model.frames={frames}: need at least 1 (the current frame)")
    dtype = dtype_of(precision)
    vision = _vision(m, seed, dtype)
    patch = int(vision.config.patch_size)
    tokens_per_frame(size, patch)  # raises for an image size the projector cannot take
    if int(vision.config.image_size) != size:
        raise SpikevlaError(
            f"model.image_size={size}: the vision tower {m['vision'].get('name_or_path')} takes "
            f"{vision.config.image_size} px frames"
        )
    llm = _llm(m, tokenizer, seed, dtype)
    meta = VLAMeta(
        frames=frames,
        image_size=size,
        prompt=str(m.get("prompt") or NAVILA_PROMPT),
        select_layer=int(m.get("select_layer", -1)),
        vision_hidden=int(vision.config.hidden_size),
        llm_hidden=int(llm.config.hidden_size),
        max_new_tokens=int(m.get("max_new_tokens", 16)),
    )
    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(seed + 2)
        proj = MlpDownsampleProjector(meta.vision_hidden, meta.llm_hidden)
    if m.get("projector_path"):
        from safetensors.torch import load_file

        try:
            proj.load_state_dict(load_file(str(m["projector_path"])))
        except Exception as e:  # noqa: BLE001 - OSError, a shape mismatch, or safetensors' own SafetensorError
            raise SpikevlaError(
                f"model.projector_path={m['projector_path']}: cannot load ({str(e).splitlines()[0][:200]})"
            ) from None
    return NavilaVLA(vision, proj.to(dtype), llm, tokenizer, meta)


def apply_lora(vla: NavilaVLA, lora: Mapping) -> NavilaVLA:
    """``train.lora=on``: LoRA adapters on the LLM's attention and MLP projections (peft); the rest trains fully
    unless ``lora.freeze_vision`` (NaVILA tunes tower and projector too)."""
    from peft import LoraConfig, get_peft_model

    conf = LoraConfig(
        r=int(lora["r"]),
        lora_alpha=int(lora["alpha"]),
        lora_dropout=float(lora["dropout"]),
        target_modules=list(lora["target_modules"]),
        task_type="CAUSAL_LM",
    )
    try:
        vla.llm = get_peft_model(vla.llm, conf)
    except ValueError as e:  # peft: target modules not found in the base model
        raise SpikevlaError(
            f"train.lora_config.target_modules={list(lora['target_modules'])}: {str(e).splitlines()[0][:200]}"
        ) from None
    if lora.get("freeze_vision"):
        vla.vision.requires_grad_(False)
    return vla
