"""VLA model: projector shapes (NaVILA's 196 tokens), save/load round trip, bad checkpoints, LoRA, full scale."""

from __future__ import annotations

import json

import pytest
import torch

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vla.build import apply_lora, build_vla
from spikevla_cli.vla.model import NavilaVLA
from spikevla_cli.vla.projector import MlpDownsampleProjector, tokens_per_frame
from spikevla_cli.vla.prompt import NAVILA_PROMPT, build_ids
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


def test_save_load_round_trip_is_exact(tiny_vla, tiny_ckpt) -> None:
    loaded = NavilaVLA.from_pretrained(tiny_ckpt)
    frames = torch.randint(0, 255, (2, 4, 48, 48, 3), dtype=torch.uint8)  # resized to 32 inside
    ids = build_ids(tiny_vla.tokenizer, NAVILA_PROMPT, "Walk out of the bedroom.", 4)
    x = torch.tensor([tiny_vla.expand(ids)] * 2)
    a = tiny_vla(x, torch.ones_like(x), frames)["logits"]
    b = loaded(x, torch.ones_like(x), frames)["logits"]
    assert torch.equal(a, b)
    assert loaded.tokens_per_frame == 4 and loaded.meta.frames == 4


@pytest.mark.parametrize("tied", [False, True])
def test_llm_stored_in_fp16_loads_as_the_rounded_fp32_weights(tokenizer, tmp_path, tied) -> None:
    """``llm_dtype=float16`` halves the LLM file; loading casts back, the live model and a tie are kept."""
    from safetensors import safe_open

    spec = json.loads(json.dumps(TINY))
    spec["llm"]["config"]["tie_word_embeddings"] = tied
    vla = build_vla(spec, tokenizer, seed=0).eval()
    before = {k: v.clone() for k, v in vla.llm.state_dict().items()}
    full, half = vla.save_pretrained(tmp_path / "fp32"), vla.save_pretrained(tmp_path / "fp16", torch.float16)
    f32, f16 = (d / "llm" / "model.safetensors" for d in (full, half))
    assert f16.stat().st_size < 0.55 * f32.stat().st_size
    with safe_open(str(f16), "pt") as f:
        assert {f.get_tensor(k).dtype for k in f.keys()} == {torch.float16}  # noqa: SIM118
    assert json.loads((half / "llm" / "config.json").read_text())["dtype"] == "float16"
    assert all(torch.equal(v, before[k]) for k, v in vla.llm.state_dict().items())  # live model untouched
    assert next(vla.llm.parameters()).dtype == torch.float32
    loaded = NavilaVLA.from_pretrained(half)
    for k, v in loaded.llm.state_dict().items():
        assert v.dtype == torch.float32 and torch.equal(v, before[k].half().float()), k
    emb, head = loaded.llm.get_input_embeddings().weight, loaded.llm.get_output_embeddings().weight
    assert (emb.data_ptr() == head.data_ptr()) == tied


def test_bad_checkpoints_are_one_line_errors(tiny_ckpt, tokenizer) -> None:
    (tiny_ckpt / "projector.safetensors").unlink()
    with pytest.raises(SpikevlaError, match="missing projector.safetensors"):
        NavilaVLA.from_pretrained(tiny_ckpt)
    with pytest.raises(SpikevlaError, match="missing vla.json"):
        NavilaVLA.from_pretrained(tiny_ckpt.parent / "nothing")


def _edit_meta(ckpt, **kw) -> None:
    meta = json.loads((ckpt / "vla.json").read_text())
    (ckpt / "vla.json").write_text(json.dumps({**meta, **kw}))


def _nan_weight(path) -> None:
    from safetensors.torch import load_file, save_file

    w = load_file(path)
    first = sorted(w)[0]
    save_file({**w, first: torch.full_like(w[first], float("nan"))}, path)


@pytest.mark.parametrize(
    ("damage", "why"),
    [
        (lambda d: _edit_meta(d, frames="eight"), "vla.json frames='eight': expected a positive integer"),
        (lambda d: _edit_meta(d, frames=0), "vla.json frames=0: expected a positive integer"),
        (lambda d: _edit_meta(d, prompt="no placeholders"), "vla.json prompt: needs"),
        (lambda d: _edit_meta(d, select_layer=5), "select_layer=5 but vision/ has 1 layers"),
        (lambda d: _edit_meta(d, image_size=48), "vla.json image_size=48 but vision/ takes 32 px"),
        (lambda d: (d / "llm" / "model.safetensors").unlink(), "cannot load llm/"),
        (lambda d: (d / "vision" / "config.json").write_text("[1, 2]"), "cannot load vision/"),
        (
            lambda d: (d / "projector.safetensors").write_text("garbage"),
            "projector.safetensors is unreadable",
        ),
        (lambda d: _nan_weight(d / "projector.safetensors"), "projector weight .* is not finite"),
        (lambda d: _nan_weight(d / "llm" / "model.safetensors"), "llm weight .* is not finite"),
    ],
    ids=[
        "frames-str",
        "frames-0",
        "prompt",
        "select-layer",
        "image-size",
        "no-llm-weights",
        "vision-config",
        "projector-garbage",
        "projector-nan",
        "llm-nan",
    ],  # fmt: skip
)
def test_a_damaged_checkpoint_is_one_error_naming_it(tiny_ckpt, damage, why) -> None:
    damage(tiny_ckpt)
    with pytest.raises(SpikevlaError, match=f"^agent.checkpoint={tiny_ckpt}: .*{why}"):
        NavilaVLA.from_pretrained(tiny_ckpt)


def test_tokenizer_model_mismatch(tiny_vla, tokenizer) -> None:
    from spikevla_cli.vla.tokenizer import train_tokenizer

    big = train_tokenizer([f"word{i} " * 3 for i in range(400)], vocab_size=1000)
    assert len(big) > tiny_vla.llm.get_input_embeddings().num_embeddings
    with pytest.raises(SpikevlaError, match="tokenizer has"):
        NavilaVLA(tiny_vla.vision, tiny_vla.projector, tiny_vla.llm, big, tiny_vla.meta)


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


def test_loaded_weights_are_aligned_and_give_the_in_memory_logits(tiny_vla, tiny_ckpt) -> None:
    """from_pretrained may leave tensors at unaligned offsets of the file buffer, where CPU matmuls round
    differently: every loaded tensor is 64-byte aligned, and the reloaded LLM's logits equal the original's."""
    again = NavilaVLA.from_pretrained(tiny_ckpt)
    assert all(t.data_ptr() % 64 == 0 for t in [*again.parameters(), *again.buffers()])
    x = torch.randn(1, 9, tiny_vla.llm.config.hidden_size)
    with torch.no_grad():
        assert torch.equal(again.llm(inputs_embeds=x).logits, tiny_vla.llm(inputs_embeds=x).logits)
