"""Spike-L conversion of an HF causal LM: block by block, calibrated on the same batches that give the Hessians.

    model = convert_llm(llm, calibration_batches, SpikeLConfig(timesteps=16, merge_window=8))
    out = model(input_ids=ids, modality_mask=visual)     # the HF forward (and .generate) of the same class

Per decoder block (GPTQ-style sequential calibration):
1. run the block on its calibration inputs (the outputs of the already converted blocks before it) with hooks
   on every nn.Linear: Linears fed by the same tensor form a group (q/k/v, gate/up); each group accumulates
   per-modality x^2 per channel (saliency.py) and, for weight quantisation, H = 2/N sum x x^T;
2. quantise each group's fused weights (GPTQ with H when ``second_order=on``, else round-to-nearest), allocate
   its salient channels, and put one :class:`SpikeLinear` in place of its members;
3. run the converted (spiking) block to produce the next block's calibration inputs.
Embeddings, RMSNorm, rotary, SiLU, softmax, the attention products and the LM head stay dense (stats.py counts
them as MACs).
"""

from __future__ import annotations

import copy
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

import torch
from torch import nn

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.snn.spike_l import modality
from spikevla_cli.snn.spike_l.config import SpikeLConfig
from spikevla_cli.snn.spike_l.gptq import gptq, group_size_for, hessian, rtn
from spikevla_cli.snn.spike_l.linear import MemberLinear, SpikeLinear
from spikevla_cli.snn.spike_l.saliency import SaliencyStats, allocate


class _Stop(Exception):
    pass


def find_blocks(model: nn.Module) -> nn.ModuleList:
    """The decoder blocks: the longest nn.ModuleList whose blocks contain nn.Linear (or converted) layers.

    Raises SpikevlaError when there is none (e.g. GPT-2's Conv1D blocks): Spike-L converts nn.Linear layers.
    """
    lists = [
        m
        for m in model.modules()
        if isinstance(m, nn.ModuleList)
        and len(m)
        and any(isinstance(x, (nn.Linear, MemberLinear)) for x in m[0].modules())
    ]
    if not lists:
        name = type(model).__name__
        raise SpikevlaError(
            f"model={name}: no decoder blocks built from nn.Linear; Spike-L converts HF causal LMs whose "
            "attention and MLP projections are nn.Linear (Llama, Qwen2, Mistral)"
        )
    return max(lists, key=len)


def _batches(calibration: Sequence | Iterable) -> list[dict]:
    batches = list(calibration) if not isinstance(calibration, Mapping) else [calibration]
    if not batches:
        raise SpikevlaError(
            "spike_l.calibration: zero calibration batches; need at least one batch of prompts"
        )
    out = []
    for b in batches:
        if isinstance(b, torch.Tensor):
            b = {"input_ids": b}
        if not isinstance(b, Mapping) or not ({"input_ids", "inputs_embeds"} & set(b)):
            raise SpikevlaError(
                "spike_l.calibration: each batch must be a dict with input_ids or inputs_embeds"
            )
        out.append(dict(b))
    return out


def _capture(model: nn.Module, block: nn.Module, batches: list[dict]) -> list[list]:
    """[args, kwargs, modality ids] that ``block`` receives for every calibration batch."""
    seen: list[list] = []

    def hook(mod: nn.Module, args: tuple[Any, ...], kwargs: dict[str, Any]) -> None:
        seen.append([list(args), dict(kwargs)])
        raise _Stop

    handle = block.register_forward_pre_hook(hook, with_kwargs=True)
    try:
        for b in batches:
            b = dict(b)
            mask = b.pop("modality_mask", None)
            try:
                with torch.no_grad(), modality.use_modality(mask):
                    model(**b, use_cache=False)
            except _Stop:
                pass
            seen[-1].append(modality.as_ids(mask))
    finally:
        handle.remove()
    return seen


def _run_block(block: nn.Module, inputs: list[list]) -> list[torch.Tensor]:
    outs = []
    with torch.no_grad():
        for args, kwargs, ids in inputs:
            with modality.use_modality(ids):
                out = block(*args, **kwargs)
            outs.append(out[0] if isinstance(out, (tuple, list)) else out)
            for m in block.modules():
                if isinstance(m, SpikeLinear):
                    m.clear()
    return outs


def advance(inputs: list[list], outs: list[torch.Tensor]) -> None:
    """Make the block outputs the next block's calibration inputs (hidden states positional or keyword)."""
    for item, out in zip(inputs, outs, strict=True):
        if item[0]:
            item[0] = [out, *item[0][1:]]
        else:
            item[1]["hidden_states"] = out


def _groups(block: nn.Module, inputs: list[list]) -> list[list[str]]:
    """Names of the block's nn.Linears grouped by the input tensor object they read (first calibration batch).

    The inputs are kept alive during the pass, so no two distinct tensors can share an id.
    """
    keys: dict[str, int] = {}
    alive: list[torch.Tensor] = []
    handles = []
    for name, mod in block.named_modules():
        if isinstance(mod, nn.Linear):

            def hook(m: nn.Module, args: tuple[torch.Tensor, ...], _name: str = name) -> None:
                alive.append(args[0])
                keys.setdefault(_name, id(args[0]))

            handles.append(mod.register_forward_pre_hook(hook))
    try:
        _run_block(block, inputs[:1])
    finally:
        for h in handles:
            h.remove()
    grouped: dict[int, list[str]] = {}
    for name, key in keys.items():
        grouped.setdefault(key, []).append(name)
    return list(grouped.values())


def _collect(block: nn.Module, groups: list[list[str]], inputs: list[list], want_h: bool) -> list[dict]:
    """Per group: SaliencyStats and (optionally) the Hessian of its input over all calibration batches."""
    mods = dict(block.named_modules())
    acc = []
    handles = []
    ids_now: list = [None]
    for names in groups:
        lead = mods[names[0]]
        entry = {"sal": SaliencyStats(lead.in_features), "h": None, "n": 0}
        acc.append(entry)

        def hook(m: nn.Module, args: tuple[torch.Tensor, ...], _e: dict[str, Any] = entry) -> None:
            x = args[0].detach()
            x2 = x.reshape(-1, x.shape[-1])
            ids = None
            if ids_now[0] is not None and x.dim() == 3:
                ids = ids_now[0][:, ids_now[0].shape[1] - x.shape[1] :].reshape(-1)
            _e["sal"].add(x2, ids)
            if want_h:
                h = hessian(x2) * x2.shape[0] / 2.0  # sum x x^T; normalised below
                _e["h"] = h if _e["h"] is None else _e["h"] + h
            _e["n"] += x2.shape[0]

        handles.append(lead.register_forward_pre_hook(hook))
    try:
        with torch.no_grad():
            for args, kwargs, ids in inputs:
                ids_now[0] = ids
                with modality.use_modality(ids):
                    block(*args, **kwargs)
    finally:
        for h in handles:
            h.remove()
    for e in acc:
        if e["h"] is not None:
            e["h"] = e["h"] * (2.0 / max(e["n"], 1))
    return acc


def _set(root: nn.Module, path: str, value: nn.Module) -> None:
    parent, _, leaf = path.rpartition(".")
    setattr(root.get_submodule(parent) if parent else root, leaf, value)


def _convert_block(block: nn.Module, inputs: list[list], cfg: SpikeLConfig) -> None:
    groups = _groups(block, inputs)
    quantise = cfg.weight_bits is not None
    stats = _collect(block, groups, inputs, want_h=quantise and cfg.second_order == "on")
    mods = dict(block.named_modules())
    for names, st in zip(groups, stats, strict=True):
        lins = [mods[n] for n in names]
        weight = torch.cat([lin.weight.detach() for lin in lins], 0)
        if any(lin.bias is not None for lin in lins):
            bias = torch.cat(
                [
                    lin.bias.detach() if lin.bias is not None else weight.new_zeros(lin.out_features)
                    for lin in lins
                ]
            )
        else:
            bias = None
        if quantise:
            gs = group_size_for(weight.shape[1], cfg.weight_group_size)
            if cfg.second_order == "on":
                weight = gptq(
                    weight,
                    st["h"],
                    cfg.weight_bits,
                    gs,
                    cfg.damp,
                    salient_fraction=cfg.salient_weight_fraction,
                )
            else:
                weight = rtn(weight, cfg.weight_bits, gs)
        col_norm2 = weight.float().pow(2).sum(0)
        masks = allocate(st["sal"], col_norm2, cfg.salient_fraction, cfg.allocation)
        members, start = [], 0
        for n, lin in zip(names, lins, strict=True):
            members.append((n, start, start + lin.out_features))
            start += lin.out_features
        unit = SpikeLinear(
            weight, bias, masks, tuple(members), cfg.merged_steps, cfg.merge_window, cfg.alpha, cfg.beta
        )
        for n, s, e in members:
            _set(block, n, MemberLinear(unit, s, e))


def _pop_modality(
    module: nn.Module, args: tuple[Any, ...], kwargs: dict[str, Any]
) -> tuple[tuple[Any, ...], dict[str, Any]]:
    mask = kwargs.pop("modality_mask", None)
    ctx = modality.use_modality(mask)
    ctx.__enter__()
    module.__dict__["_spike_l_ctx"] = ctx  # plain attributes: nn.Module.__setattr__ costs per forward
    return args, kwargs


def _end_modality(module: nn.Module, args: tuple[Any, ...], kwargs: dict[str, Any], output: Any) -> None:
    ctx = module.__dict__.pop("_spike_l_ctx", None)
    if ctx is not None:
        ctx.__exit__(None, None, None)
    units = module.__dict__.get("_spike_l_units")
    if units is None:  # found once: walking every module after each forward costs more than the clears
        units = module.__dict__["_spike_l_units"] = [
            m for m in module.modules() if isinstance(m, SpikeLinear)
        ]
    for m in units:
        m.clear()
    return output


def convert_llm(
    model: nn.Module, calibration: Sequence | Iterable, cfg: SpikeLConfig | None = None, inplace: bool = False
) -> nn.Module:
    """Spike-L: the causal LM ``model`` with every decoder-block nn.Linear replaced by spiking units.

    Args:
        model: an HF causal LM (e.g. LlamaForCausalLM, Qwen2ForCausalLM, MistralForCausalLM) built from nn.Linear.
        calibration: batches, each a dict of model inputs (``input_ids`` or ``inputs_embeds``, optional
            ``attention_mask``) plus an optional ``modality_mask`` (B, N), True/1 = visual token.
        cfg: Spike-L settings (validated).
        inplace: convert ``model`` itself instead of a deep copy.
    Returns:
        The converted model, same class and forward signature, plus an optional ``modality_mask`` keyword;
        ``model.spike_l_config`` holds ``cfg``. Operation counts: :mod:`spikevla_cli.snn.spike_l.stats`.
    Raises:
        SpikevlaError: bad settings, zero calibration batches, or a model without nn.Linear blocks.
    """
    cfg = (cfg or SpikeLConfig()).validate()
    batches = _batches(calibration)
    net = model if inplace else copy.deepcopy(model)
    net.eval()
    blocks = find_blocks(net)
    inputs = _capture(net, blocks[0], batches)
    for block in blocks:
        _convert_block(block, inputs, cfg)
        advance(inputs, _run_block(block, inputs))
    return attach(net, cfg)


def attach(net: nn.Module, cfg: SpikeLConfig) -> nn.Module:
    """Give a model whose blocks hold SpikeLinear units (converted or loaded) the ``modality_mask`` keyword
    (popped before the HF forward, published for the units) and ``net.spike_l_config``; returns ``net``."""
    net.register_forward_pre_hook(_pop_modality, with_kwargs=True)
    net.register_forward_hook(_end_modality, with_kwargs=True, always_call=True)
    net.spike_l_config = cfg
    return net
