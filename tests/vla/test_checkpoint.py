"""VLA checkpoint directories: exact round trip, fp16 storage, aligned reloads, damaged files as one-line errors."""

from __future__ import annotations

import json

import pytest
import torch

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vla.build import build_vla
from spikevla_cli.vla.model import NavilaVLA
from spikevla_cli.vla.prompt import NAVILA_PROMPT, build_ids
from tests.vla.conftest import TINY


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


def test_loaded_weights_are_aligned_and_give_the_in_memory_logits(tiny_vla, tiny_ckpt) -> None:
    """from_pretrained may leave tensors at unaligned offsets of the file buffer, where CPU matmuls round
    differently: every loaded tensor is 64-byte aligned, and the reloaded LLM's logits equal the original's."""
    again = NavilaVLA.from_pretrained(tiny_ckpt)
    assert all(t.data_ptr() % 64 == 0 for t in [*again.parameters(), *again.buffers()])
    x = torch.randn(1, 9, tiny_vla.llm.config.hidden_size)
    with torch.no_grad():
        assert torch.equal(again.llm(inputs_embeds=x).logits, tiny_vla.llm(inputs_embeds=x).logits)
