"""Spike-L conversion of tiny Llama / Qwen2 / Mistral: forward signature, accuracy trends, bad input."""

import pytest
import torch
from transformers import GPT2Config, GPT2LMHeadModel

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.snn.spike_l import SpikeLConfig, convert_llm, use_modality
from spikevla_cli.snn.spike_l.linear import MemberLinear, SpikeLinear
from tests.snn.spike_l.conftest import batches, tiny_llm


def _rel_err(a, b):
    a, b = a.detach(), b.detach()
    return float((a - b).pow(2).mean() / b.pow(2).mean())


@pytest.mark.parametrize("family", ["llama", "qwen2", "mistral"])
def test_every_block_linear_spikes_and_output_keeps_its_type(family):
    ann = tiny_llm(family)
    snn = convert_llm(ann, batches(), SpikeLConfig(weight_bits=None))
    for block in snn.model.layers:
        assert not any(type(m) is torch.nn.Linear for m in block.modules())
        units = {id(m.group) for m in block.modules() if isinstance(m, MemberLinear)}
        assert len(units) == 4  # (q, k, v), o, (gate, up), down: shared inputs share one unit
    assert type(snn.lm_head) is torch.nn.Linear  # the head stays dense
    test = batches(1, seed=7)[0]
    ref = ann(input_ids=test["input_ids"])
    out = snn(input_ids=test["input_ids"], modality_mask=test["modality_mask"])
    assert type(out) is type(ref) and out.logits.shape == ref.logits.shape
    assert _rel_err(out.logits, ref.logits) < 0.3
    assert torch.nn.functional.cosine_similarity(out.logits, ref.logits, dim=-1).mean() > 0.9
    assert any(type(m) is torch.nn.Linear for m in ann.model.layers.modules())  # the ANN is untouched


def test_error_falls_with_timesteps_and_salient_fraction(llama):
    cal, test = batches(), batches(1, seed=7)[0]
    ref = llama(input_ids=test["input_ids"]).logits

    def err(**kw):
        snn = convert_llm(llama, cal, SpikeLConfig(weight_bits=None, **kw))
        return _rel_err(snn(**test).logits, ref)

    assert (
        err(timesteps=8, merge_window=4)
        > err(timesteps=32, merge_window=16)
        > err(timesteps=128, merge_window=64)
    )
    assert err(salient_fraction=0.0) > err(salient_fraction=0.5) > err(salient_fraction=1.0)


def test_second_order_beats_round_to_nearest_on_calibration_prompts(llama):
    cal = batches(4, tokens=32)
    ref = [llama(input_ids=b["input_ids"]).logits for b in cal]

    def err(mode):
        snn = convert_llm(
            llama, cal, SpikeLConfig(weight_bits=3, second_order=mode, timesteps=64, merge_window=32)
        )
        return sum(_rel_err(snn(**b).logits, r) for b, r in zip(cal, ref, strict=True))

    assert err("on") < err("off")


def test_generate_and_kv_cache_run_on_the_spiking_path(llama):
    snn = convert_llm(llama, batches(), SpikeLConfig())
    ids = batches(1, b=1)[0]
    mask = ids["modality_mask"]
    with use_modality(torch.cat([mask, torch.zeros(1, 3, dtype=torch.bool)], 1)):
        out = snn.generate(input_ids=ids["input_ids"], max_new_tokens=3, do_sample=False)
    assert out.shape == (1, 27)
    assert all(isinstance(m, SpikeLinear) for m in [snn.model.layers[0].mlp.down_proj.group])


def test_modality_mask_changes_the_channel_sets_used(llama):
    cal = batches()
    snn = convert_llm(llama, cal, SpikeLConfig(weight_bits=None, allocation="within", salient_fraction=0.25))
    unit = snn.model.layers[0].self_attn.q_proj.group
    assert not torch.equal(unit.salient[0], unit.salient[1])
    x = cal[0]
    with_mask = snn(**x).logits
    text_only = snn(input_ids=x["input_ids"]).logits
    assert not torch.allclose(with_mask, text_only)


def test_bad_input_is_one_line_error_naming_the_key(llama):
    cal = batches(1)
    cases = [
        (dict(timesteps=16, merge_window=3), "spike_l.merge_window=3: must divide spike_l.timesteps=16"),
        (dict(salient_fraction=1.5), "spike_l.salient_fraction=1.5: must lie in [0, 1]"),
        (dict(salient_fraction=-0.1), "spike_l.salient_fraction=-0.1"),
        (dict(alpha=0.0), "spike_l.alpha=0.0"),
    ]
    for kw, msg in cases:
        with pytest.raises(SpikevlaError, match=msg.replace("[", r"\[").replace("]", r"\]")):
            convert_llm(llama, cal, SpikeLConfig(**kw))
    with pytest.raises(SpikevlaError, match="zero calibration batches"):
        convert_llm(llama, [], SpikeLConfig())
    with pytest.raises(SpikevlaError, match="unknown key"):
        SpikeLConfig.from_mapping({"timestep": 8})
    gpt2 = GPT2LMHeadModel(GPT2Config(n_embd=32, n_layer=1, n_head=2, vocab_size=50)).eval()
    with pytest.raises(SpikevlaError, match="model=GPT2LMHeadModel: no decoder blocks built from nn.Linear"):
        convert_llm(gpt2, [{"input_ids": torch.zeros(1, 4, dtype=torch.long)}], SpikeLConfig())


def test_from_mapping_reads_yaml_on_off():
    assert SpikeLConfig.from_mapping({"second_order": False}).second_order == "off"
    assert SpikeLConfig.from_mapping({"timesteps": 8, "merge_window": 4}).merged_steps == 2
