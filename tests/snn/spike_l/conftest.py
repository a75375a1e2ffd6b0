"""Tiny random HF causal LMs built from config (no download) and calibration batches with a modality mask."""

import pytest
import torch
from transformers import (
    LlamaConfig,
    LlamaForCausalLM,
    MistralConfig,
    MistralForCausalLM,
    Qwen2Config,
    Qwen2ForCausalLM,
)

_COMMON = dict(
    hidden_size=64, intermediate_size=128, num_hidden_layers=2, num_attention_heads=4, vocab_size=97
)


def tiny_llm(family: str = "llama", seed: int = 0):
    torch.manual_seed(seed)
    if family == "llama":
        return LlamaForCausalLM(LlamaConfig(**_COMMON, num_key_value_heads=4)).eval()
    if family == "qwen2":  # q/k/v with bias, grouped-query attention
        return Qwen2ForCausalLM(Qwen2Config(**_COMMON, num_key_value_heads=2)).eval()
    if family == "mistral":
        return MistralForCausalLM(MistralConfig(**_COMMON, num_key_value_heads=2, sliding_window=None)).eval()
    raise ValueError(family)


def batches(n: int = 3, b: int = 2, tokens: int = 24, visual: int = 16, seed: int = 1) -> list[dict]:
    g = torch.Generator().manual_seed(seed)
    out = []
    for _ in range(n):
        mask = torch.zeros(b, tokens, dtype=torch.bool)
        mask[:, :visual] = True
        out.append({"input_ids": torch.randint(0, 97, (b, tokens), generator=g), "modality_mask": mask})
    return out


@pytest.fixture
def llama():
    return tiny_llm("llama")
