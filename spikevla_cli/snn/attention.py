"""Attention in module form: HF eager/SDPA attention functions and ``nn.MultiheadAttention`` rewritten so that
q k^T, the softmax and attn v are modules a converter can find (ANN-equivalent; tests check it).

HF encoders (SigLIP, SigLIP2, ViT, BERT) call ``ALL_ATTENTION_FUNCTIONS.get_interface(config._attn_implementation)``
with the attention module as first argument. :func:`modularize_attention` gives each such module its own config
copy whose implementation is ``"spikevla_modular"`` and attaches :class:`AttentionOps`; the registered
function below runs the products and softmax through those modules. The model-level config is untouched.
SigLIP's attention-pooling head uses ``nn.MultiheadAttention``, which is replaced by :class:`ModularMHA`.
"""

from __future__ import annotations

import copy
import importlib

import torch
from torch import nn

from spikevla_cli.snn.graded import MatMul, Softmax

IMPLEMENTATION = "spikevla_modular"

# (module path, class name) of HF self-attention classes that dispatch through ALL_ATTENTION_FUNCTIONS.
HF_ATTENTION_CLASSES = (
    ("transformers.models.siglip.modeling_siglip", "SiglipAttention"),
    ("transformers.models.siglip2.modeling_siglip2", "Siglip2Attention"),
    ("transformers.models.vit.modeling_vit", "ViTAttention"),  # transformers >= 5.x
    ("transformers.models.vit.modeling_vit", "ViTSelfAttention"),  # 4.x
    ("transformers.models.bert.modeling_bert", "BertSelfAttention"),
)
# Names of the q, k, v projections per family (they share one input, hence one neuron).
QKV_NAMES = (("q_proj", "k_proj", "v_proj"), ("query", "key", "value"))


class AttentionOps(nn.Module):
    """The three attention ops as modules: ``qk`` (q @ k^T), ``softmax`` (last dim), ``av`` (attn @ v)."""

    def __init__(self) -> None:
        super().__init__()
        self.qk = MatMul()
        self.softmax = Softmax(dim=-1)
        self.av = MatMul()

    def forward(
        self, q: torch.Tensor, k: torch.Tensor, v: torch.Tensor, scaling: float, mask: torch.Tensor | None
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """q, k, v: (B, H, N, d); mask: additive float or boolean (True = attend), broadcastable to (B, H, N, Nk).

        Returns attn output (B, H, N, d) and weights (B, H, N, Nk).
        """
        scores = self.qk(q, k.transpose(-1, -2)) * scaling
        if mask is not None:
            if mask.dtype == torch.bool:
                mask = torch.zeros(mask.shape, dtype=scores.dtype, device=mask.device).masked_fill(
                    ~mask, torch.finfo(scores.dtype).min
                )
            scores = scores + mask
        weights = self.softmax(scores)
        return self.av(weights, v), weights


def _modular_attention_forward(
    module: nn.Module,
    query: torch.Tensor,
    key: torch.Tensor,
    value: torch.Tensor,
    attention_mask: torch.Tensor | None,
    scaling: float | None = None,
    dropout: float = 0.0,
    **kwargs,
):
    """Drop-in for HF's eager_attention_forward (inference: dropout ignored); returns (B, N, H, d), weights."""
    ops = getattr(module, "spikevla_ops", None)
    if ops is None:
        raise RuntimeError(f"{type(module).__name__} has no spikevla_ops; run modularize_attention first")
    if key.shape[1] != query.shape[1]:  # grouped-query attention: repeat kv heads like HF's repeat_kv
        rep = query.shape[1] // key.shape[1]
        key, value = key.repeat_interleave(rep, dim=1), value.repeat_interleave(rep, dim=1)
    scaling = query.shape[-1] ** -0.5 if scaling is None else scaling
    out, weights = ops(query, key, value, scaling, attention_mask)
    return out.transpose(1, 2).contiguous(), weights


def _register() -> None:
    from transformers.modeling_utils import AttentionInterface

    AttentionInterface.register(IMPLEMENTATION, _modular_attention_forward)


def _hf_classes() -> tuple[type, ...]:
    found = []
    for mod_name, cls_name in HF_ATTENTION_CLASSES:
        try:
            found.append(getattr(importlib.import_module(mod_name), cls_name))
        except (ImportError, AttributeError):  # older/newer transformers without that model
            continue
    return tuple(found)


def _linear(weight: torch.Tensor, bias: torch.Tensor | None) -> nn.Linear:
    """nn.Linear holding copies of ``weight`` (out, in) and ``bias`` (works on any device, meta included)."""
    lin = nn.Linear(weight.shape[1], weight.shape[0], bias=bias is not None, device="meta")
    lin.weight = nn.Parameter(weight.detach().clone())
    if bias is not None:
        lin.bias = nn.Parameter(bias.detach().clone())
    return lin


class ModularMHA(nn.Module):
    """``nn.MultiheadAttention`` (inference) with explicit q/k/v/out Linears and :class:`AttentionOps`.

    Supports batch_first or not, key_padding_mask, attn_mask; not bias_k/bias_v/add_zero_attn.
    """

    def __init__(self, mha: nn.MultiheadAttention) -> None:
        super().__init__()
        if mha.bias_k is not None or mha.add_zero_attn:
            raise ValueError("nn.MultiheadAttention with bias_k/bias_v/add_zero_attn is not supported")
        self.num_heads, self.batch_first = mha.num_heads, mha.batch_first
        if mha._qkv_same_embed_dim:
            weights = mha.in_proj_weight.chunk(3)
        else:
            weights = (mha.q_proj_weight, mha.k_proj_weight, mha.v_proj_weight)
        bias = mha.in_proj_bias
        biases = bias.chunk(3) if bias is not None else (None, None, None)
        self.q_proj, self.k_proj, self.v_proj = (_linear(w, b) for w, b in zip(weights, biases, strict=True))
        self.out_proj = mha.out_proj
        self.ops = AttentionOps()

    def forward(
        self,
        query: torch.Tensor,
        key: torch.Tensor,
        value: torch.Tensor,
        key_padding_mask: torch.Tensor | None = None,
        need_weights: bool = True,
        attn_mask: torch.Tensor | None = None,
        average_attn_weights: bool = True,
        is_causal: bool = False,
    ) -> tuple[torch.Tensor, torch.Tensor | None]:
        if not self.batch_first:
            query, key, value = (x.transpose(0, 1) for x in (query, key, value))
        b, n, _ = query.shape
        nk = key.shape[1]

        def heads(x: torch.Tensor, length: int) -> torch.Tensor:
            return x.view(b, length, self.num_heads, -1).transpose(1, 2)

        q, k, v = heads(self.q_proj(query), n), heads(self.k_proj(key), nk), heads(self.v_proj(value), nk)
        mask = None
        if attn_mask is not None:
            mask = attn_mask.view(-1, self.num_heads, n, nk) if attn_mask.dim() == 3 else attn_mask
            mask = ~mask if mask.dtype == torch.bool else mask  # torch: True = not allowed
        if key_padding_mask is not None:
            kp = key_padding_mask.view(b, 1, 1, nk)
            kp = ~kp if kp.dtype == torch.bool else kp
            if mask is not None and mask.dtype == torch.bool and kp.dtype == torch.bool:
                mask = mask & kp
            elif mask is None:
                mask = kp
            else:
                raise ValueError("mixing float and boolean masks in nn.MultiheadAttention is not supported")
        out, weights = self.ops(q, k, v, q.shape[-1] ** -0.5, mask)
        out = self.out_proj(out.transpose(1, 2).reshape(b, n, -1))
        if not self.batch_first:
            out = out.transpose(0, 1)
        if not need_weights:
            return out, None
        return out, weights.mean(1) if average_attn_weights else weights


def modularize_attention(model: nn.Module) -> list[tuple[nn.Module, list[tuple[str, ...]]]]:
    """In place: rewrite every known attention of ``model`` into module form.

    Returns the rewritten attention modules with groups of projection names that read the same input
    (HF self-attention: q, k, v; pooling head: k, v -- its query is the probe), so the converter gives
    each group one shared neuron.
    """
    _register()
    classes = _hf_classes()
    rewritten: list[tuple[nn.Module, list[tuple[str, ...]]]] = []
    for module in list(model.modules()):
        for child_name, child in list(module.named_children()):
            if isinstance(child, nn.MultiheadAttention):
                new = ModularMHA(child)
                setattr(module, child_name, new)
                rewritten.append((new, [("q_proj",), ("k_proj", "v_proj")]))
        if classes and isinstance(module, classes) and not hasattr(module, "spikevla_ops"):
            module.config = copy.copy(module.config)
            module.config._attn_implementation = IMPLEMENTATION
            module.spikevla_ops = AttentionOps()
            qkv = next(n for n in QKV_NAMES if all(hasattr(module, a) for a in n))
            rewritten.append((module, [qkv]))
    return rewritten
