"""Converter: ANN-equivalent rewrite, exactness with identity neurons, trend with MT neurons, guard, stats."""

from __future__ import annotations

import pytest
import torch
import torch.nn.functional as F
import transformers as tf
from torch import nn

from spikevla_cli.energy import dense_macs
from spikevla_cli.errors import SpikevlaError
from spikevla_cli.models.vision import build_tiny, model_inputs
from spikevla_cli.snn.converter import ConversionConfig, convert, prepare
from spikevla_cli.snn.graded import GradedUnit
from spikevla_cli.snn.layers import SpikingLinear, SpikingMatMul

TINY = dict(hidden_size=32, intermediate_size=64, num_hidden_layers=2, num_attention_heads=4)


def _siglip(attn: str = "eager") -> nn.Module:
    m = build_tiny(
        {**TINY, "image_size": 32, "patch_size": 8, "hidden_act": "gelu_pytorch_tanh"}, "siglip", 0
    )
    m.config._attn_implementation = attn
    return m


def _siglip2() -> nn.Module:
    return build_tiny(
        {**TINY, "num_patches": 16, "patch_size": 8, "hidden_act": "gelu_pytorch_tanh"}, "siglip2"
    )


def _vit() -> nn.Module:
    return build_tiny({**TINY, "image_size": 32, "patch_size": 8, "hidden_act": "gelu"}, "vit", 0)


def _bert(attn: str = "sdpa") -> nn.Module:
    torch.manual_seed(0)
    cfg = tf.BertConfig(vocab_size=50, max_position_embeddings=16, **TINY, attn_implementation=attn)
    return tf.BertModel(cfg).eval()


def _inputs(name: str, model: nn.Module, batch: int = 3) -> dict:
    g = torch.Generator().manual_seed(1)
    if name == "bert":
        ids = torch.randint(0, 50, (batch, 10), generator=g)
        mask = torch.ones(batch, 10, dtype=torch.long)
        mask[0, 7:] = 0  # a padded sequence: the attention mask must survive conversion
        return {"input_ids": ids, "attention_mask": mask}
    inputs = model_inputs(model, torch.rand(batch, 3, 32, 32, generator=g) * 2 - 1)
    if name == "siglip2":
        inputs["pixel_attention_mask"][0, -3:] = 0
    return inputs


MODELS = {
    "siglip": _siglip,
    "siglip_sdpa": lambda: _siglip("sdpa"),
    "siglip2": _siglip2,
    "vit": _vit,
    "bert": _bert,
}


def _outputs(out) -> list[torch.Tensor]:
    return [out.last_hidden_state, out.pooler_output]


@pytest.mark.parametrize("name", list(MODELS))
def test_rewrite_computes_the_ann_and_converts_every_op(name: str) -> None:
    model = MODELS[name]()
    x = _inputs(name.split("_")[0], model)
    with torch.no_grad():
        ref = _outputs(model(**x))
        net = prepare(model, ConversionConfig())
        got = _outputs(net(**x))
    for r, g in zip(ref, got, strict=True):
        assert torch.allclose(r, g, atol=1e-5), name
    kinds = {type(m) for m in net.modules()}
    assert {SpikingLinear, SpikingMatMul, GradedUnit} <= kinds
    assert not any(type(m) is nn.MultiheadAttention for m in net.modules())  # pooling heads rewritten


@pytest.mark.parametrize("name", list(MODELS))
def test_identity_neurons_reproduce_the_ann_at_every_t(name: str) -> None:
    model = MODELS[name]()
    x = _inputs(name.split("_")[0], model)
    snn = convert(model, [x], ConversionConfig(timesteps=6, quantizer="identity"), progress=False)
    with torch.no_grad():
        ref = _outputs(model(**x))
    sim = snn.simulate(**x, timesteps=6)
    for t in range(1, 7):
        for r, g in zip(ref, _outputs(sim.decoded(t)), strict=True):
            assert torch.allclose(r, g, atol=2e-5), (name, t, (r - g).abs().max())
    out = snn(**x)  # called like the ANN, same output structure
    assert type(out) is type(model(**x))


def test_mt_neurons_error_falls_with_t_and_spikes_are_counted() -> None:
    model = _siglip()
    x = _inputs("siglip", model, batch=4)
    snn = convert(model, [x], ConversionConfig(timesteps=12), progress=False)
    with torch.no_grad():
        ref = model(**x).last_hidden_state
    sim = snn.simulate(**x, record=True)
    mse = [float(((sim.decoded(t).last_hidden_state - ref) ** 2).mean()) for t in (1, 2, 4, 8, 12)]
    assert all(a > b for a, b in zip(mse, mse[1:], strict=False)), mse
    assert mse[-1] < mse[0] / 20
    stats = snn.layer_stats(12)
    assert stats[0].name == "embeddings.patch_embedding" and stats[0].kind == "conv2d"
    assert {s.kind for s in stats} == {"conv2d", "linear", "matmul"}
    # per-layer dense MACs add up to the ANN's MAC count (FlopCounter), per image
    one = {k: v[:1] for k, v in x.items()}
    assert sum(s.dense_macs for s in stats) == dense_macs(model, **one)
    assert all(s.sops > 0 for s in stats)
    s4, s12 = snn.layer_stats(4), stats
    assert all(a.sops <= b.sops for a, b in zip(s4, s12, strict=True))


class _FunctionalAttention(nn.Module):
    """A block whose products and activation are functional calls: must not be skipped silently."""

    def __init__(self) -> None:
        super().__init__()
        self.proj = nn.Linear(8, 8)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        h = self.proj(x)
        w = torch.softmax(h @ h.transpose(-1, -2), dim=-1)
        return F.gelu(w @ h)


def test_unconverted_functional_ops_are_an_error_unless_allowed() -> None:
    x = torch.randn(2, 5, 8)
    with pytest.raises(SpikevlaError, match="aten.bmm.*|aten._softmax|aten.gelu"):
        convert(_FunctionalAttention(), [x], ConversionConfig(), progress=False)
    allowed = ["bmm", "aten._softmax", "gelu"]
    snn = convert(_FunctionalAttention(), [x], ConversionConfig(allow_unconverted=allowed), progress=False)
    assert snn(x).shape == x.shape


@pytest.mark.parametrize(
    ("field", "value", "key"),
    [
        ("timesteps", 0, "snn.timesteps=0"),
        ("percentile", 0.0, "snn.percentile=0.0"),
        ("percentile", 100.5, "snn.percentile=100.5"),
        ("granularity", "per_row", "calibration.granularity=per_row"),
        ("num_levels", 0, "snn.num_levels=0"),
    ],
)
def test_bad_settings_name_their_key(field: str, value, key: str) -> None:
    with pytest.raises(SpikevlaError, match=key.replace(".", r"\.")):
        ConversionConfig(**{field: value}).validate()
    ConversionConfig(percentile=100.0).validate()  # the closed end of (0, 100]


def test_so400m_architecture_converts_structurally() -> None:
    # SigLIP/SigLIP2 so400m/14 @ 384 (the checkpoints' config.json): 27 blocks + attention-pooling head.
    cfg = tf.SiglipVisionConfig(hidden_size=1152, intermediate_size=4304, num_hidden_layers=27,
                                num_attention_heads=16, image_size=384, patch_size=14)  # fmt: skip
    with torch.device("meta"):
        model = tf.SiglipVisionModel(cfg)
    net = prepare(model, ConversionConfig())
    linears = [m for m in net.modules() if isinstance(m, SpikingLinear)]
    products = [m for m in net.modules() if isinstance(m, SpikingMatMul)]
    graded = [m for m in net.modules() if isinstance(m, GradedUnit)]
    assert len(linears) == 1 + 27 * 6 + 6  # patch conv; q,k,v,o,fc1,fc2 per block; head q,k,v,out,fc1,fc2
    assert len(products) == 2 * 28  # q k^T and attn v in 27 blocks + the pooling head
    assert len(graded) == 27 * 4 + 1 + 3  # ln1, ln2, gelu, softmax per block; post-LN; head LN, GELU, softmax
    neurons = {id(m.neuron) for m in linears}
    assert len(neurons) == 1 + 27 * 4 + 5  # q/k/v share a neuron; head: q (probe), k+v shared, out, fc1, fc2


def test_bf16_tower_converts_and_matches_within_bf16_rounding() -> None:
    model = _siglip().to(torch.bfloat16)
    x = {k: v.to(torch.bfloat16) for k, v in _inputs("siglip", model).items()}
    snn = convert(model, [x], ConversionConfig(timesteps=4, quantizer="identity"), progress=False)
    with torch.no_grad():
        ref = model(**x).last_hidden_state.float()
    got = snn(**x).last_hidden_state
    assert got.dtype == torch.bfloat16
    assert torch.allclose(got.float(), ref, atol=0.1, rtol=0.05)


def test_positional_tensor_input_and_plain_modules() -> None:
    net = nn.Sequential(nn.Linear(6, 8), nn.LayerNorm(8), nn.GELU(), nn.Linear(8, 3))
    x = torch.randn(5, 6)
    snn = convert(net, [x], ConversionConfig(timesteps=5, quantizer="identity"), progress=False)
    assert torch.allclose(snn(x), net(x), atol=1e-5)


def test_dynamics_are_causal_so_one_long_run_covers_every_shorter_t() -> None:
    model = _siglip()
    x = _inputs("siglip", model)
    snn = convert(model, [x], ConversionConfig(timesteps=8), progress=False)
    long = snn.simulate(**x, timesteps=8, record=True)
    long_stats = snn.layer_stats(3)
    snn.reset_stats()
    short = snn.simulate(**x, timesteps=3, record=True)
    a, b = long.decoded(3).last_hidden_state, short.decoded(3).last_hidden_state
    assert torch.allclose(a, b, atol=1e-5)
    assert [s.sops for s in snn.layer_stats(3)] == [s.sops for s in long_stats]


def test_expand_and_telescoped_products_give_the_same_model_output() -> None:
    model = _siglip()
    x = _inputs("siglip", model)
    outs = []
    for mode in ("expand", "telescoped"):
        snn = convert(model, [x], ConversionConfig(timesteps=6, product_mode=mode), progress=False)
        outs.append(snn(**x).last_hidden_state)
    assert torch.allclose(outs[0], outs[1], atol=1e-4)


@pytest.mark.parametrize("name", ["siglip", "siglip2", "vit"])
def test_the_residual_stream_runs_contiguous_in_spiking_mode_with_the_same_numbers(name: str) -> None:
    """SigLIP's embeddings hand the blocks a transposed view of the patch grid; the converted model makes it
    contiguous once (the LayerNorms then need no copy), and every tower's outputs stay the same bit for bit."""
    ann = MODELS[name]()
    x = _inputs(name, ann)
    cfg = ConversionConfig(timesteps=4, percentile=99.0, max_samples=2000)
    fixed, plain = convert(ann, [x], cfg, progress=False), convert(ann, [x], cfg, progress=False)
    hooked = [m for n, m in plain.model.named_modules() if n.endswith("embeddings") and m._forward_hooks]
    assert hooked
    for m in hooked:
        m._forward_hooks.clear()
    seen: dict[str, list[bool]] = {"fixed": [], "plain": []}
    for key, snn in (("fixed", fixed), ("plain", plain)):
        for m in snn.modules():
            if isinstance(m, GradedUnit) and isinstance(m.fn, nn.LayerNorm):
                m.register_forward_pre_hook(lambda mod, a, k=key: seen[k].append(a[0].is_contiguous()))
    a, b = fixed(**x), plain(**x)
    assert seen["fixed"] and all(seen["fixed"])
    if name == "siglip":  # a conv patch embedding (SigLIP2's is a Linear, ViT's cat of the cls token copies)
        assert not all(seen["plain"])  # without the hook the stream keeps the transposed layout
    for r, g in zip(_outputs(a), _outputs(b), strict=True):
        assert torch.equal(r, g)
