"""INT4 baselines: optimum-quanto RTN and the project's GPTQ on the same grid."""

import pytest
import torch

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.snn.spike_l.quant import int4_memory_mb, quantize_int4
from tests.snn.spike_l.conftest import batches


def _levels_ok(model):
    for b in model.model.layers:
        for n, p in b.named_parameters():
            if "proj" in n:
                assert all(row.unique().numel() <= 16 for row in p.detach())  # one group per row at width 64


def test_rtn_and_gptq_quantise_block_linears_only(llama):
    cal = batches(3, tokens=32)
    rtn = quantize_int4(llama, "int4_rtn")
    gptq = quantize_int4(llama, "int4_gptq", cal)
    for q in (rtn, gptq):
        _levels_ok(q)
        assert torch.equal(q.lm_head.weight, llama.lm_head.weight)
    with torch.no_grad():
        ref = [llama(input_ids=b["input_ids"]).logits for b in cal]

    @torch.no_grad()
    def err(m):
        return sum(
            float((m(input_ids=b["input_ids"]).logits - r).pow(2).mean())
            for b, r in zip(cal, ref, strict=True)
        )

    assert 0 < err(gptq) < err(rtn)  # on the calibration prompts GPTQ's objective is met
    assert int4_memory_mb(rtn) < 0.75 * int4_memory_mb(llama) / 1.0 + 1.0


def test_unknown_method_is_an_error(llama):
    with pytest.raises(SpikevlaError, match="agent.quant=int8: expected one of int4_rtn, int4_gptq"):
        quantize_int4(llama, "int8")
    with pytest.raises(SpikevlaError, match="zero calibration batches"):
        quantize_int4(llama, "int4_gptq", [])
