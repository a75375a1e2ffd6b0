"""INT4 baselines of tab:quant: weight-only INT4 round-to-nearest (optimum-quanto) and INT4 GPTQ (gptq.py).

Both quantise the same layers Spike-L spikes (every nn.Linear of the decoder blocks; embeddings and the LM head
stay in floating point) on the same grid: asymmetric min-max, 4 bits, groups of 128 input channels (fewer when
128 does not divide the width, quanto's rule). Activations stay in floating point (W4A16).

Library choice (tried here, CPU, offline): optimum-quanto runs (its qint4 weights are the RTN baseline;
the weights are then dequantised into plain nn.Linear, which computes the same numbers without quanto's CPU
kernel, whose first use JIT-compiles an extension for minutes); torchao's Int4WeightOnlyConfig needs the
``mslk`` kernels package (not on CPU); llm-compressor pins transformers <= 5.17 (we use 5.27); GPTQModel pulls a
CUDA torch build. No library left for GPTQ on this CPU, so INT4 GPTQ is the project's own second-order code,
tested against a naive OBS reference and against RTN (tests/snn/spike_l/test_gptq.py).
"""

from __future__ import annotations

import copy
from collections.abc import Iterable, Sequence

from torch import nn

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.snn.spike_l import convert as conv
from spikevla_cli.snn.spike_l.gptq import gptq, group_size_for

METHODS = ("int4_rtn", "int4_gptq")
BITS, GROUP_SIZE = 4, 128


def _quanto_rtn(block: nn.Module) -> None:
    from optimum.quanto import freeze, qint4, quantize

    originals = {n: m for n, m in block.named_modules() if isinstance(m, nn.Linear)}
    probe = copy.deepcopy(block)
    quantize(probe, weights=qint4)
    freeze(probe)
    for name, lin in originals.items():
        lin.weight.data.copy_(probe.get_submodule(name).weight.dequantize().to(lin.weight.dtype))


def quantize_int4(
    model: nn.Module,
    method: str,
    calibration: Sequence | Iterable | None = None,
    damp: float = 0.01,
    inplace: bool = False,
) -> nn.Module:
    """Weight-only INT4 copy of the causal LM ``model`` (``method`` = int4_rtn | int4_gptq).

    ``calibration`` (batches as for convert_llm) is needed by int4_gptq: GPTQ runs block by block on the
    outputs of the already quantised blocks, the Hessian of each Linear from its calibration inputs.
    """
    if method not in METHODS:
        raise SpikevlaError(f"agent.quant={method}: expected one of {', '.join(METHODS)}")
    net = model if inplace else copy.deepcopy(model)
    net.eval()
    blocks = conv.find_blocks(net)
    if method == "int4_rtn":
        for block in blocks:
            _quanto_rtn(block)
        return net
    inputs = conv._capture(net, blocks[0], conv._batches(calibration if calibration is not None else []))
    for block in blocks:
        groups = conv._groups(block, inputs)
        stats = conv._collect(block, groups, inputs, want_h=True)
        mods = dict(block.named_modules())
        for names, st in zip(groups, stats, strict=True):
            for name in names:
                lin = mods[name]
                gs = group_size_for(lin.in_features, GROUP_SIZE)
                lin.weight.data.copy_(gptq(lin.weight, st["h"], BITS, gs, damp))
        conv.advance(inputs, conv._run_block(block, inputs))
    net.int4_method = method
    return net


def int4_memory_mb(model: nn.Module) -> float:
    """MiB with the block Linears at 4 bits plus a 16-bit scale and minimum per group; the rest at its dtype."""
    quantised = {
        id(m.weight) for b in conv.find_blocks(model) for m in b.modules() if isinstance(m, nn.Linear)
    }
    bits = 0.0
    for p in [*model.parameters(), *model.buffers()]:
        if id(p) in quantised:
            g = group_size_for(p.shape[1], GROUP_SIZE) or p.shape[1]
            bits += p.numel() * BITS + 2 * 16 * p.numel() / g
        else:
            bits += p.numel() * p.element_size() * 8
    return bits / 8 / 2**20
