"""A tiny VLA (random weights, trained tokenizer) shared by the vla tests; built in about a second."""

from __future__ import annotations

import pytest
import torch

from spikevla_cli.vla.actions import ALL_ACTIONS
from spikevla_cli.vla.build import build_vla
from spikevla_cli.vla.prompt import NAVILA_PROMPT
from spikevla_cli.vla.tokenizer import train_tokenizer

CORPUS = (
    [
        "Walk out of the bedroom and stop next to the purple lamp.",
        "Turn left, walk into the kitchen, stop by the red table.",
        "Go straight through the hall and wait beside the green sofa.",
    ]
    * 5
    + [NAVILA_PROMPT.replace("{history}", "").replace("{instruction}", "")] * 3
    + [a.text() for a in ALL_ACTIONS] * 3
)

TINY = {
    "frames": 4,
    "image_size": 32,
    "max_new_tokens": 12,
    "vision": {"config": {"hidden_size": 32, "intermediate_size": 64, "num_hidden_layers": 1,
                          "num_attention_heads": 2, "patch_size": 8, "vision_use_head": False}},
    "llm": {"config": {"hidden_size": 32, "intermediate_size": 64, "num_hidden_layers": 1,
                       "num_attention_heads": 2, "num_key_value_heads": 2, "max_position_embeddings": 256}},
}  # fmt: skip


@pytest.fixture(scope="session")
def tokenizer():
    return train_tokenizer(CORPUS, vocab_size=300, max_token_length=12)


@pytest.fixture
def tiny_vla(tokenizer):
    torch.manual_seed(0)
    return build_vla(TINY, tokenizer, seed=0).eval()


@pytest.fixture
def tiny_ckpt(tiny_vla, tmp_path):
    return tiny_vla.save_pretrained(tmp_path / "vla")
