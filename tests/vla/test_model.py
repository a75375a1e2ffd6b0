"""VLA model: loss on answer tokens, LoRA, full-scale shapes (NaVILA's 196 tokens), stop decoding."""

from __future__ import annotations

import json

import pytest
import torch

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vla.build import apply_lora, build_vla
from spikevla_cli.vla.model import NavilaVLA
from spikevla_cli.vla.projector import MlpDownsampleProjector
from spikevla_cli.vla.prompt import NAVILA_PROMPT, build_ids
from tests.vla.conftest import TINY


def test_loss_only_on_answer_tokens(tiny_vla) -> None:
    from spikevla_cli.vla.prompt import IGNORE, answer_ids

    tok = tiny_vla.tokenizer
    ids = tiny_vla.expand(build_ids(tok, NAVILA_PROMPT, "Walk out of the bedroom.", 4))
    ans = answer_ids(tok, "The next action is stop.")
    x = torch.tensor([ids + ans])
    frames = torch.randint(0, 255, (1, 4, 32, 32, 3), dtype=torch.uint8)
    labels = torch.tensor([[IGNORE] * len(ids) + ans])
    loss = tiny_vla(x, torch.ones_like(x), frames, labels)["loss"]
    # the same loss by hand: next-token CE over the answer positions only
    logits = tiny_vla(x, torch.ones_like(x), frames)["logits"][0]
    ref = torch.nn.functional.cross_entropy(logits[len(ids) - 1 : -1], torch.tensor(ans))
    assert loss.item() == pytest.approx(ref.item(), rel=1e-5)


def test_lora_trains_adapters_and_merges_on_save(tiny_vla, tmp_path) -> None:
    lora = {"r": 4, "alpha": 8, "dropout": 0.0, "target_modules": ["q_proj", "v_proj"], "freeze_vision": True}
    vla = apply_lora(tiny_vla, lora)
    trainable = {n for n, p in vla.named_parameters() if p.requires_grad}
    assert any("lora_" in n for n in trainable) and not any(n.startswith("vision.") for n in trainable)
    assert not any("llm" in n and "lora_" not in n for n in trainable)  # the base LLM is frozen
    for n, p in vla.llm.named_parameters():  # make the adapters non-trivial
        if "lora_B" in n:
            p.data.normal_()
    frames = torch.randint(0, 255, (1, 4, 32, 32, 3), dtype=torch.uint8)
    ids = torch.tensor([vla.expand(build_ids(vla.tokenizer, NAVILA_PROMPT, "Go.", 4))])
    before = vla(ids, torch.ones_like(ids), frames)["logits"]
    out = vla.save_pretrained(tmp_path / "lora")
    assert not json.loads((out / "llm" / "config.json").read_text()).get("peft_type")
    after = NavilaVLA.from_pretrained(out)(ids, torch.ones_like(ids), frames)["logits"]
    assert torch.allclose(before, after, atol=1e-5)


def test_full_scale_path_loads_real_checkpoint_dirs(tmp_path, tokenizer) -> None:
    """model.vision.name_or_path / model.llm.name_or_path: HF checkpoint directories (tiny random ones here)."""
    from transformers import LlamaConfig, LlamaForCausalLM, SiglipVisionConfig, SiglipVisionModel

    SiglipVisionModel(SiglipVisionConfig(hidden_size=32, intermediate_size=64, num_hidden_layers=2,
                                         num_attention_heads=2, image_size=56, patch_size=14)
                      ).save_pretrained(tmp_path / "siglip")  # fmt: skip
    LlamaForCausalLM(LlamaConfig(vocab_size=len(tokenizer), hidden_size=32, intermediate_size=64,
                                 num_hidden_layers=1, num_attention_heads=2, num_key_value_heads=1)
                     ).save_pretrained(tmp_path / "llama")  # fmt: skip
    tokenizer.save_pretrained(tmp_path / "llama")
    cfg = {"frames": 8, "image_size": 56, "select_layer": -2,
           "vision": {"name_or_path": str(tmp_path / "siglip")}, "llm": {"name_or_path": str(tmp_path / "llama")}}  # fmt: skip
    from spikevla_cli.vla.build import build_tokenizer

    vla = build_vla(cfg, build_tokenizer(cfg, []))
    assert vla.tokens_per_frame == 4  # 56/14 = 4x4 patches -> 2x2
    frames = torch.randint(0, 255, (3, 56, 56, 3), dtype=torch.uint8)
    assert vla.encode_frames(frames).shape == (3, 4, 32)
    with pytest.raises(SpikevlaError, match="model.image_size=64"):
        build_vla({**cfg, "image_size": 64}, vla.tokenizer)
    with pytest.raises(SpikevlaError, match="model.llm.name_or_path"):
        build_vla({**cfg, "llm": {"name_or_path": str(tmp_path / "none")}}, vla.tokenizer)


def test_navila_8b_shapes_on_the_meta_device() -> None:
    """NaVILA's sizes (so400m-384 + Llama-3-8B) without allocating them: 196 tokens of width 4096 per frame."""
    from transformers import LlamaConfig, LlamaForCausalLM, SiglipVisionConfig, SiglipVisionModel

    with torch.device("meta"):
        vision = SiglipVisionModel(
            SiglipVisionConfig(
                hidden_size=1152,
                intermediate_size=4304,
                num_hidden_layers=27,
                num_attention_heads=16,
                image_size=384,
                patch_size=14,
            )
        )
        llm = LlamaForCausalLM(
            LlamaConfig(
                hidden_size=4096,
                intermediate_size=14336,
                num_hidden_layers=32,
                num_attention_heads=32,
                num_key_value_heads=8,
                vocab_size=128256,
            )
        )
        proj = MlpDownsampleProjector(1152, 4096)
        pix = torch.empty(8, 3, 384, 384)
        feats = vision(pixel_values=pix, output_hidden_states=True).hidden_states[-2]
        tokens = proj(feats)
    assert feats.shape == (8, 729, 1152) and tokens.shape == (8, 196, 4096)  # 8 frames x 196 = 1568 tokens
    assert proj.fc1.in_features == 4608  # 1152 x 4 (2x2 fold), NaVILA's LayerNorm(4608) -> Linear(4608, 4096)
    n = sum(p.numel() for p in llm.parameters()) / 1e9
    assert 7.9 < n < 8.1  # Llama-3-8B


def test_stop_branch_is_where_the_stop_sentence_leaves_the_others(tiny_vla) -> None:
    from spikevla_cli.vla.actions import ALL_ACTIONS
    from spikevla_cli.vla.model import stop_branch
    from spikevla_cli.vla.prompt import answer_ids

    tok = tiny_vla.tokenizer  # merges of at most 12 characters: every action sentence is several tokens
    prefix, stop = stop_branch(tok)
    sentences = [answer_ids(tok, a.text())[:-1] for a in ALL_ACTIONS]
    assert prefix and sentences[0][: len(prefix) + 1] == [*prefix, stop]  # on the stop sentence ...
    assert not any(s[: len(prefix) + 1] == [*prefix, stop] for s in sentences[1:])  # ... and on no other
    assert any(s[: len(prefix)] == prefix for s in sentences[1:])  # where another action could still follow


def test_stop_bias_moves_only_the_stop_decision() -> None:
    from spikevla_cli.vla.model import stop_branch
    from spikevla_cli.vla.tokenizer import train_tokenizer
    from tests.vla.conftest import CORPUS

    tok = train_tokenizer(CORPUS, vocab_size=300, max_token_length=64)  # the embedded default: 1 token/action
    torch.manual_seed(0)
    vla = build_vla(TINY, tok, seed=0).eval()
    prefix, stop = stop_branch(tok)
    assert prefix == []  # decided at the first answer token
    ids = build_ids(
        tok, NAVILA_PROMPT, "Walk out of the bedroom and stop next to the purple lamp.", TINY["frames"]
    )
    shown = tok.decode([stop], skip_special_tokens=True)
    torch.manual_seed(1)
    kept = 0
    for _ in range(4):
        vis = vla.encode_frames(torch.randint(0, 255, (TINY["frames"], 32, 32, 3), dtype=torch.uint8))
        plain = vla.answer(ids, vis)
        assert vla.answer(ids, vis, stop_bias=0.0) == plain
        assert vla.answer(ids, vis, stop_bias=1e4).startswith(shown)  # forced onto the stop answer
        assert not vla.answer(ids, vis, stop_bias=-1e4).startswith(shown)  # never takes it
        if not plain.startswith(shown):  # a bias against stop leaves a non-stop answer as it was
            assert vla.answer(ids, vis, stop_bias=-3.0) == plain
            kept += 1
    assert kept > 0  # the last property was exercised
