"""Saving/loading a Spike-L LLM (snn/io.py save_spike_l / load_spike_l): identical outputs, allow-listed classes."""

from __future__ import annotations

import json

import pytest
import torch

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.snn import io as snn_io
from spikevla_cli.snn.spike_l import SpikeLConfig, convert_llm
from tests.snn.spike_l.conftest import batches, tiny_llm


@pytest.fixture(scope="module")
def saved(tmp_path_factory):
    cfg = SpikeLConfig(timesteps=8, merge_window=4, weight_group_size=32)
    snn = convert_llm(tiny_llm("qwen2"), batches(2), cfg)  # q/k/v biases, grouped-query attention
    return snn, snn_io.save_spike_l(snn, tmp_path_factory.mktemp("spike_l") / "llm")


@pytest.mark.parametrize("skeleton", [True, False])
def test_roundtrip_gives_identical_logits(saved, skeleton: bool) -> None:
    snn, path = saved
    again = snn_io.load_spike_l(path, tiny_llm("qwen2", seed=5) if skeleton else None)
    assert again.spike_l_config == snn.spike_l_config
    b = batches(1, seed=7)[0]
    with torch.no_grad():
        assert torch.equal(again(**b).logits, snn(**b).logits)


def test_unit_classes_outside_the_allow_list_are_refused(saved, tmp_path) -> None:
    _, path = saved
    out = tmp_path / "bad"
    out.mkdir()
    (out / snn_io.SPIKE_L_WEIGHTS).write_bytes((path / snn_io.SPIKE_L_WEIGHTS).read_bytes())
    meta = json.loads((path / snn_io.SPIKE_L_META).read_text())
    meta["units"][0]["class"] = "os:system"
    (out / snn_io.SPIKE_L_META).write_text(json.dumps(meta))
    with pytest.raises(SpikevlaError, match="'os:system' is not an allowed Spike-L unit"):
        snn_io.load_spike_l(out)
    with pytest.raises(SpikevlaError, match="not a saved Spike-L model"):
        snn_io.load_spike_l(tmp_path)
    with pytest.raises(SpikevlaError, match="not a Spike-L conversion"):
        snn_io.save_spike_l(tiny_llm("llama"), tmp_path / "x")
