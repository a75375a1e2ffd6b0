"""ANN -> SNN conversion (Spike-V): module rewrite by ``isinstance``, calibration, unconverted-op check.

    snn = convert(model, calibration_batches, ConversionConfig(percentile=99.9), example=batch)
    out = snn(pixel_values)             # same output structure as model(pixel_values), decoded at T

Steps: (1) :func:`prepare` deep-copies the ANN, rewrites attention into module form (attention.py) and wraps
every nn.Linear/nn.Conv2d in a neuron + layer (projections reading one input share a neuron), every
attention matmul in two operand neurons + product unit, and every LayerNorm/GELU/Softmax/Tanh/... in a graded
unit; the result still computes the ANN exactly when no time context is active. (2) thresholds come from
percentiles on calibration batches (calibration.py). (3) one spiking forward on ``example`` runs under a
dispatch guard; any dense or nonlinear op left outside a converted unit is an error unless allowed.
"""

from __future__ import annotations

import copy
import importlib
from collections.abc import Callable, Iterable, Sequence
from dataclasses import asdict, dataclass, field
from typing import Any

import torch
from torch import nn

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.snn import timecode as tc
from spikevla_cli.snn.attention import modularize_attention
from spikevla_cli.snn.calibration import CalibrationSpec, calibrate
from spikevla_cli.snn.graded import GradedUnit, MatMul
from spikevla_cli.snn.guard import find_unconverted, inside_unit
from spikevla_cli.snn.layers import SpikingLinear, SpikingMatMul
from spikevla_cli.snn.model import SpikingModel, first_sample
from spikevla_cli.snn.neuron import DiffNeuron

# Single-input nonlinear modules that become graded units (torch + HF activation classes, by isinstance).
_TORCH_NONLINEAR = (
    nn.LayerNorm,
    nn.GroupNorm,
    nn.GELU,
    nn.Softmax,
    nn.Tanh,
    nn.SiLU,
    nn.Sigmoid,
    nn.ReLU,
    nn.Hardswish,
)
_HF_ACTIVATIONS = (
    "GELUTanh",
    "PytorchGELUTanh",
    "GELUActivation",
    "NewGELUActivation",
    "FastGELUActivation",
    "QuickGELUActivation",
    "AccurateGELUActivation",
    "SiLUActivation",
    "ClippedGELUActivation",
)


# Methods that compute constants from parameters only (never from the input signal): they run once per slot
# like any constant and are exempt from the unconverted-op guard. (module, class, method)
CONSTANT_METHODS = (
    (
        "transformers.models.siglip2.modeling_siglip2",
        "Siglip2VisionEmbeddings",
        "resize_positional_embeddings",
    ),
    ("transformers.models.siglip.modeling_siglip", "SiglipVisionEmbeddings", "interpolate_pos_encoding"),
    ("transformers.models.vit.modeling_vit", "ViTEmbeddings", "interpolate_pos_encoding"),
)


def _mark_constant_branches(net: nn.Module) -> None:
    classes = []
    for mod_name, cls_name, method in CONSTANT_METHODS:
        try:
            classes.append((getattr(importlib.import_module(mod_name), cls_name), method))
        except (ImportError, AttributeError):
            continue
    for module in net.modules():
        for cls, method in classes:
            if isinstance(module, cls) and hasattr(module, method):
                original = getattr(module, method)

                def constant(*args, _fn: Callable[..., Any] = original, **kwargs):
                    with inside_unit():
                        return _fn(*args, **kwargs)

                setattr(module, method, constant)


def _nonlinear_classes() -> tuple[type, ...]:
    try:
        acts = importlib.import_module("transformers.activations")
    except ImportError:
        return _TORCH_NONLINEAR
    return _TORCH_NONLINEAR + tuple(getattr(acts, n) for n in _HF_ACTIVATIONS if hasattr(acts, n))


@dataclass
class ConversionConfig:
    """Everything that defines a converted model (saved with it). Keys mirror conf/snn + conf/calibration."""

    timesteps: int = 16  # T used when the spiking model is called like the ANN
    num_levels: int = 6  # MT levels theta/2^k, k < n (DCGS ViT configs: n = 6)
    threshold_scale: float = 8.0  # theta = scale * percentile (DCGS converter.py hard-codes 8)
    percentile: float = 99.9
    granularity: str = "per_channel"
    max_samples: int = 2**20
    product_mode: str = "telescoped"  # telescoped | expand (equal per unit only; expand: 3 matmuls)
    quantizer: str = "mt"  # mt | identity (exactness checks only)
    allow_unconverted: list[str] = field(default_factory=list)  # aten op names allowed outside units

    def validate(self) -> ConversionConfig:
        """Raise SpikevlaError naming the offending key for out-of-range values."""
        if int(self.timesteps) <= 0:
            raise SpikevlaError(f"snn.timesteps={self.timesteps}: T must be a positive integer")
        if not 0 < float(self.percentile) <= 100:
            raise SpikevlaError(f"snn.percentile={self.percentile}: must lie in (0, 100]")
        if int(self.num_levels) < 1:
            raise SpikevlaError(f"snn.num_levels={self.num_levels}: must be >= 1")
        if float(self.threshold_scale) <= 0:
            raise SpikevlaError(f"snn.threshold_scale={self.threshold_scale}: must be > 0")
        if self.granularity not in ("per_tensor", "per_channel"):
            raise SpikevlaError(
                f"calibration.granularity={self.granularity}: expected per_tensor or per_channel"
            )
        if self.product_mode not in ("expand", "telescoped"):
            raise SpikevlaError(f"snn.product_mode={self.product_mode}: expected expand or telescoped")
        if self.quantizer not in ("mt", "identity"):
            raise SpikevlaError(f"snn.quantizer={self.quantizer}: expected mt or identity")
        if int(self.max_samples) < 1:
            raise SpikevlaError(f"calibration.max_samples={self.max_samples}: must be >= 1")
        return self

    def to_dict(self) -> dict:
        return asdict(self)


def _neuron(cfg: ConversionConfig, channel_dim: int) -> DiffNeuron:
    return DiffNeuron(cfg.num_levels, channel_dim=channel_dim, quantizer=cfg.quantizer)


def _wrap_layer(layer: nn.Module, neuron: DiffNeuron | None, cfg: ConversionConfig) -> SpikingLinear:
    if neuron is None:
        neuron = _neuron(cfg, 1 if isinstance(layer, nn.Conv2d) else -1)
    return SpikingLinear(neuron, layer)


def _wrap_tree(module: nn.Module, cfg: ConversionConfig, nonlinear: tuple[type, ...]) -> None:
    units = (SpikingLinear, SpikingMatMul, GradedUnit)
    for name, child in list(module.named_children()):
        if isinstance(child, units):
            continue
        if isinstance(child, (nn.Linear, nn.Conv2d)):
            setattr(module, name, _wrap_layer(child, None, cfg))
        elif isinstance(child, MatMul):
            # (B, H, N, d) operands: per-channel thresholds are per head (dim 1).
            setattr(module, name, SpikingMatMul(_neuron(cfg, 1), _neuron(cfg, 1), cfg.product_mode))
        elif isinstance(child, nonlinear):
            setattr(module, name, GradedUnit(child))
        else:
            _wrap_tree(child, cfg, nonlinear)


def _contiguous_in_spiking_mode(module: nn.Module, args: tuple, out: object) -> object:
    """Forward hook: the output wire made contiguous in spiking mode (None keeps the output as it is).

    HF vision embeddings return the patch grid as a transposed view of the patch convolution's output ((B, C, N)
    in memory), and the residual adds carry that layout through every block, so each LayerNorm copied its
    input first (224 px ViT, batch 8, T = 8: 25 copies of 11 MB, ~3 % of the spiking forward). One copy here
    instead; element for element the same values, so the same numbers."""
    if tc.current() is not None and torch.is_tensor(out) and not out.is_contiguous():
        return out.contiguous()
    return None


def prepare(model: nn.Module, cfg: ConversionConfig) -> nn.Module:
    """Deep copy of ``model`` in converted module form (uncalibrated thresholds = 1).

    With no time context active the result computes exactly what ``model`` computes.
    """
    cfg.validate()
    net = copy.deepcopy(model).eval()
    for attn, groups in modularize_attention(net):
        for group in groups:
            shared = _neuron(cfg, -1)  # projections of one input share its spikes (computed once)
            for proj in group:
                setattr(attn, proj, _wrap_layer(getattr(attn, proj), shared, cfg))
    _wrap_tree(net, cfg, _nonlinear_classes())
    for name, module in net.named_modules():
        if name.rsplit(".", 1)[-1] == "embeddings":
            module.register_forward_hook(_contiguous_in_spiking_mode)
    _mark_constant_branches(net)
    return net


def convert(
    model: nn.Module,
    calibration_batches: Sequence | Iterable,
    cfg: ConversionConfig | None = None,
    example: object = None,
    progress: bool = True,
    seed: int = 0,
) -> SpikingModel:
    """Convert an ANN encoder into a calibrated spiking model.

    Args:
        model: HF SiglipVisionModel / Siglip2VisionModel / ViTModel / BertModel-style encoder, or any module
            built from Linear/Conv2d, LayerNorm/GELU/Softmax modules and module-form attention.
        calibration_batches: model inputs, each a tensor (the main input) or a dict of keyword inputs.
        cfg: conversion settings (validated).
        example: one input (tensor or dict) for the unconverted-op check; default: the first calibration batch.
    Returns:
        A :class:`SpikingModel` called like ``model``.
    Raises:
        SpikevlaError: bad settings, or dense/nonlinear ops left unconverted (and not allowed).
    """
    cfg = (cfg or ConversionConfig()).validate()
    snn = SpikingModel(prepare(model, cfg), cfg)
    if isinstance(calibration_batches, torch.Tensor):  # one batch, not a sequence of samples
        batches: Sequence = [calibration_batches]
    elif isinstance(calibration_batches, Sequence):
        batches = calibration_batches
    else:
        batches = list(calibration_batches)
    if len(batches) == 0:
        raise SpikevlaError("calibration.num_images=0: need at least one calibration batch")
    spec = CalibrationSpec(cfg.percentile, cfg.granularity, cfg.threshold_scale, cfg.max_samples)
    calibrate(snn.model, snn.run_ann, batches, spec, progress=progress, seed=seed)
    check_converted(snn, batches[0] if example is None else example, cfg.allow_unconverted)
    return snn


def check_converted(snn: SpikingModel, example: object, allowed: Iterable[str] = ()) -> None:
    """Run one short spiking pass (T=1, first sample) and fail on ops left outside converted units."""
    args, kwargs = SpikingModel.as_call(example)
    args, kwargs = [first_sample(a) for a in args], {k: first_sample(v) for k, v in kwargs.items()}
    found = find_unconverted(snn.simulate, *args, timesteps=1, allowed=allowed, **kwargs)
    if found:
        ops = ", ".join(f"{k} x{v}" for k, v in sorted(found.items()))
        raise SpikevlaError(
            f"snn.allow_unconverted={list(allowed)}: the converted model still runs dense/nonlinear ops outside "
            f"spiking units ({ops}); convert them or list them as allowed"
        )
