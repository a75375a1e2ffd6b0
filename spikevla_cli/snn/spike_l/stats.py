"""Operation counts, energy, ACE and memory of a Spike-L model and of its ANN, by the same accounting.

Spiking (charged as accumulates, E_AC): every nn.Linear of attention (q, k, v, o) and of the MLP (gate, up,
down): popcount(s) SOPs per multi-level spike s per output it reaches (linear.py).
Dense (charged as MACs, E_MAC), for the spiking model and the ANN alike:
- the two attention products q k^T and attn v: H * N * N_k * d MACs each per sequence (N_k = keys incl. cache);
- the LM head (N * C * V), and in the spiking model each unit's per-token rescale and zero-point add (2 * O);
- elementwise work at one MAC per element per op: RMSNorm (2 per element: square-accumulate, scale), rotary
  (2 per q/k element), SiLU and the gate product (2 per MLP element), softmax (1 per score).
Embedding lookups are memory reads, not counted. The ANN's Linears are N * C * O MACs each.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any

import torch
from torch import nn

from spikevla_cli.energy import CostPreset, LayerStat, estimate
from spikevla_cli.snn.spike_l.convert import find_blocks
from spikevla_cli.snn.spike_l.gptq import group_size_for
from spikevla_cli.snn.spike_l.linear import SpikeLinear


def spiking_units(model: nn.Module) -> list[tuple[str, SpikeLinear]]:
    """(path of the first member, unit) for every SpikeLinear, in block order."""
    seen: dict[int, tuple[str, SpikeLinear]] = {}
    for name, m in model.named_modules():
        if isinstance(m, SpikeLinear) and id(m) not in seen:
            seen[id(m)] = (name.rsplit(".group", 1)[0], m)
    return list(seen.values())


class _DenseCounter:
    """Hooks on the decoder blocks and the LM head counting the dense ops of each forward (see module doc)."""

    def __init__(self, model: nn.Module) -> None:
        c = model.config
        self.heads = c.num_attention_heads
        self.kv_heads = getattr(c, "num_key_value_heads", None) or self.heads
        self.head_dim = getattr(c, "head_dim", None) or c.hidden_size // self.heads
        self.hidden, self.inter = c.hidden_size, c.intermediate_size
        self.macs: dict[str, float] = {"attention_products": 0.0, "lm_head": 0.0, "elementwise": 0.0}
        self.linear_macs = 0.0  # ANN mode: N * C * O per nn.Linear call inside the blocks
        self.sequences = 0
        self.handles = []
        for block in find_blocks(model):
            self.handles.append(block.register_forward_pre_hook(self._block, with_kwargs=True))
            for m in block.modules():
                if isinstance(m, nn.Linear):
                    self.handles.append(m.register_forward_hook(self._linear))
        head = model.get_output_embeddings() if hasattr(model, "get_output_embeddings") else None
        if isinstance(head, nn.Linear):
            self.handles.append(head.register_forward_hook(self._head))
        self.handles.append(model.register_forward_pre_hook(self._top, with_kwargs=True))

    def _top(self, mod: nn.Module, args: tuple[Any, ...], kwargs: dict[str, Any]) -> None:
        x = kwargs.get("input_ids", kwargs.get("inputs_embeds"))
        if x is None and args:
            x = args[0]
        if x is not None:
            self.sequences += x.shape[0]

    def _block(self, mod: nn.Module, args: tuple[Any, ...], kwargs: dict[str, Any]) -> None:
        h = args[0] if args else kwargs["hidden_states"]
        b, n = h.shape[0], h.shape[1]
        cache = kwargs.get("cache", kwargs.get("past_key_values"))
        past = 0
        if cache is not None and hasattr(cache, "get_seq_length"):
            past = int(cache.get_seq_length(getattr(getattr(mod, "self_attn", None), "layer_idx", 0) or 0))
        nk = n + past
        d, hq, hk = self.head_dim, self.heads, self.kv_heads
        self.macs["attention_products"] += 2.0 * b * hq * n * nk * d
        per_token = 2 * 2 * self.hidden + 2 * (hq + hk) * d + 2 * self.inter
        self.macs["elementwise"] += b * n * per_token + b * hq * n * nk

    def _linear(self, mod: nn.Linear, args: tuple[torch.Tensor, ...], out: torch.Tensor) -> None:
        x = args[0]
        self.linear_macs += x.numel() // x.shape[-1] * mod.in_features * mod.out_features

    def _head(self, mod: nn.Linear, args: tuple[torch.Tensor, ...], out: torch.Tensor) -> None:
        x = args[0]
        self.macs["lm_head"] += x.numel() // x.shape[-1] * mod.in_features * mod.out_features
        self.macs["elementwise"] += 2 * x.numel()  # the final RMSNorm

    def close(self) -> None:
        for h in self.handles:
            h.remove()


@dataclass
class Recording:
    """What :func:`recording` collected: per-sequence counts (divide by ``sequences``)."""

    units: list[tuple[str, SpikeLinear]]
    dense: _DenseCounter
    merged_steps: int

    @property
    def sequences(self) -> int:
        return max(self.dense.sequences, 1)

    def layer_stats(self) -> list[LayerStat]:
        """Per sequence: one LayerStat per spiking unit (SOPs over T' merged steps), then the dense ops."""
        n = self.sequences
        out = []
        for name, u in self.units:
            st = u.stats
            dense = st["tokens"] * u.in_features * u.out_features / n
            out.append(LayerStat(name, "spike_linear", dense, st["sops"] / n, self.merged_steps))
        extra = sum(u.stats["extra_macs"] for _, u in self.units)
        for kind, macs in (*self.dense.macs.items(), ("spike_rescale", extra)):
            out.append(LayerStat(kind, "dense", macs / n, 0.0, 1))
        return out

    def totals(self) -> dict[str, float]:
        """Totals over every forward recorded (not per sequence): ``sops`` of the spiking units, ``macs`` of the
        dense ops (incl. the units' rescale/zero-point MACs), ``events`` and ``slots`` (firing rate = ratio)."""
        units = [u.stats for _, u in self.units]
        return {
            "sops": float(sum(st["sops"] for st in units)),
            "macs": float(sum(self.dense.macs.values()) + sum(st["extra_macs"] for st in units)),
            "events": float(sum(st["events"] for st in units)),
            "slots": float(sum(st["slots"] for st in units)),
        }

    def block_stats(self) -> list[dict]:
        """Per block: firing rate (nonzero spike tokens / spike slots), mean merged steps per channel, fine-spike rate."""
        blocks: dict[str, dict] = {}
        for name, u in self.units:
            key = name.split(".self_attn")[0].split(".mlp")[0]
            b = blocks.setdefault(
                key,
                {"block": key, "slots": 0, "events": 0, "fine": 0, "channel_tokens": 0, "L": u.merge_window},
            )
            st = u.stats
            b["slots"] += st["slots"]
            b["events"] += st["events"]
            b["fine"] += st["fine_spikes"]
            b["channel_tokens"] += st["tokens"] * u.in_features
        rows = []
        for b in blocks.values():
            rows.append(
                {
                    "block": b["block"],
                    "firing_rate": b["events"] / max(b["slots"], 1),
                    "mean_steps": b["slots"] / max(b["channel_tokens"], 1),
                    "fine_spike_rate": b["fine"] / max(b["slots"] * b["L"], 1),
                }
            )
        return rows


@contextmanager
def recording(model: nn.Module) -> Iterator[Recording]:
    """Count the operations of the forwards run inside (spiking units reset first)."""
    units = spiking_units(model)
    for _, u in units:
        u.reset_stats()
        u.record = True
    steps = getattr(getattr(model, "spike_l_config", None), "merged_steps", 1)
    rec = Recording(units, _DenseCounter(model), steps)
    try:
        yield rec
    finally:
        rec.dense.close()
        for _, u in units:
            u.record = False


@contextmanager
def counting(model: nn.Module) -> Iterator[dict[str, float]]:
    """The ANN's dense MACs of the forwards run inside, by the same accounting (block Linears + dense ops).

    Yields a dict whose ``macs`` (total over every forward, all sequences) is filled when the block ends.
    """
    counter = _DenseCounter(model)
    out: dict[str, float] = {"macs": 0.0}
    try:
        yield out
    finally:
        counter.close()
        out["macs"] = float(counter.linear_macs + sum(counter.macs.values()))


def ann_layer_stats(model: nn.Module, batch: dict) -> list[LayerStat]:
    """The ANN's per-sequence dense MACs by the same accounting: block Linears, then the dense ops."""
    counter = _DenseCounter(model)
    try:
        with torch.no_grad():
            model(**{k: v for k, v in batch.items() if k != "modality_mask"})
    finally:
        counter.close()
    n = max(counter.sequences, 1)
    out = [LayerStat("block_linears", "linear", counter.linear_macs / n, 0.0, 1)]
    out += [LayerStat(k, "dense", v / n, 0.0, 1) for k, v in counter.macs.items()]
    return out


def energy(stats: list[LayerStat], preset: str | Mapping | CostPreset = "paper") -> dict[str, float]:
    """E = E_MAC * (dense MACs) + E_AC * SOPs; ACE; the fraction of operations that are additions."""
    sops = sum(s.sops for s in stats)
    macs = sum(s.dense_macs for s in stats if s.kind != "spike_linear")
    est = estimate(macs, sops, preset)
    return {
        "energy_j": est.energy_j,
        "ace": est.ace,
        "macs": macs,
        "sops": sops,
        "addition_fraction": sops / (sops + macs) if sops + macs else 0.0,
    }


def memory_mb(model: nn.Module) -> float:
    """Parameters and buffers in MiB, spiking-unit weights at ``weight_bits`` plus a 16-bit scale and minimum
    per weight group, the salient masks at one bit per channel and modality; the rest at their dtype."""
    cfg = getattr(model, "spike_l_config", None)
    units = {id(u) for _, u in spiking_units(model)}
    bits = 0.0
    seen: set[int] = set()
    for m in model.modules():
        if isinstance(m, SpikeLinear):
            if id(m) in seen:
                continue
            seen.add(id(m))
            w = m.weight
            if cfg is not None and cfg.weight_bits is not None:
                g = group_size_for(w.shape[1], cfg.weight_group_size) or w.shape[1]
                bits += w.numel() * cfg.weight_bits + 2 * 16 * w.numel() / g
            else:
                bits += w.numel() * w.element_size() * 8
            if m.bias is not None:
                bits += m.bias.numel() * m.bias.element_size() * 8
            bits += m.salient.numel()
    for name, p in [*model.named_parameters(), *model.named_buffers()]:
        owner = model.get_submodule(name.rsplit(".", 1)[0]) if "." in name else model
        if isinstance(owner, SpikeLinear) and id(owner) in units:
            continue
        bits += p.numel() * p.element_size() * 8
    return bits / 8 / 2**20
