"""The spiking model: time loop folded into the batch, decoding to the ANN's output structure, layer statistics.

``SpikingModel(net, cfg)(*args, **kwargs)`` runs the T+1 slots (bias pass + T steps) of every input as one
batch of (T+1)*B, and decodes every batched output tensor to c[T] = b + sum_{t<=T} d[t]/t (timecode.py), so it
returns what the ANN returns (e.g. BaseModelOutputWithPooling), approximated after T steps.
``simulate`` keeps the whole trajectory: because the dynamics are causal, one run at T_max gives the decoded
outputs and the per-step spike counts for every T <= T_max.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, is_dataclass
from typing import Any

import torch
from torch import nn

from spikevla_cli.energy import LayerStat
from spikevla_cli.snn import timecode as tc
from spikevla_cli.snn.graded import GradedUnit
from spikevla_cli.snn.guard import inside_unit
from spikevla_cli.snn.layers import SpikingLinear, SpikingMatMul, _Recorder
from spikevla_cli.snn.neuron import DiffNeuron


class PulseEmbedding(nn.Module):
    """Token-embedding lookup whose output is the input pulse [0, e, 0, ..., 0] in spiking mode.

    For integer main inputs (BERT ``input_ids``) the ids are repeated over the slots and this module turns the
    looked-up embeddings into the differential input code; position/type embeddings stay constant (biases).
    """

    def __init__(self, embedding: nn.Embedding) -> None:
        super().__init__()
        self.embedding = embedding

    @property
    def weight(self) -> torch.Tensor:
        return self.embedding.weight

    def forward(self, ids: torch.Tensor) -> torch.Tensor:
        e = self.embedding(ids)
        ctx = tc.current()
        if ctx is None:
            return e
        with inside_unit():
            s = tc.unfold(e, ctx).clone()
            s[0].zero_()
            s[2:].zero_()
            return tc.fold(s)


@dataclass
class Simulation:
    """Raw folded outputs of one spiking run; :meth:`decoded` gives the ANN-structured output at any t <= T."""

    raw: object
    ctx: tc.TimeContext

    def decoded(self, t: int | None = None) -> Any:
        t = self.ctx.steps if t is None else int(t)
        if not 1 <= t <= self.ctx.steps:
            raise ValueError(f"t={t}: must lie in 1..{self.ctx.steps}")
        return _map_tensors(self.raw, lambda x: _decode(x, self.ctx, t))


def _decode(x: torch.Tensor, ctx: tc.TimeContext, t: int) -> torch.Tensor:
    if x.dim() == 0 or x.shape[0] != ctx.slots * ctx.batch or not x.is_floating_point():
        return x
    s = tc.unfold(x, ctx)[: t + 1].float()
    return tc.running_means(s)[t].to(x.dtype)


def first_sample(x: Any) -> Any:
    """The first batch element of a tensor input (kept batched); other values unchanged."""
    return x[:1] if isinstance(x, torch.Tensor) and x.dim() > 0 else x


def _map_tensors(obj: Any, fn: Callable[[torch.Tensor], torch.Tensor]) -> Any:
    """Apply ``fn`` to every tensor of a nested output (ModelOutput, dataclass, dict, tuple, list)."""
    if isinstance(obj, torch.Tensor):
        return fn(obj)
    if isinstance(obj, Mapping):  # includes HF ModelOutput (an OrderedDict subclass)
        return type(obj)(**{k: _map_tensors(v, fn) for k, v in obj.items()})
    if is_dataclass(obj) and not isinstance(obj, type):
        return type(obj)(**{k: _map_tensors(v, fn) for k, v in vars(obj).items()})
    if isinstance(obj, (tuple, list)):
        return type(obj)(_map_tensors(v, fn) for v in obj)
    return obj


class SpikingModel(nn.Module):
    """A converted network plus its time protocol.

    Attributes:
        model: the converted module tree (HF model with spiking units inside).
        config: the ConversionConfig it was built with (``timesteps`` = T used by ``forward``).
        main_input_name: name of the signal input (HF ``main_input_name``; first positional otherwise).
    """

    # config: a snn.converter.ConversionConfig (not imported: converter imports this module, and
    # import-linter counts TYPE_CHECKING imports, so even a typing-only import would be a cycle).
    def __init__(self, model: nn.Module, config: Any) -> None:
        super().__init__()
        self.model = model
        self.config = config
        self.main_input_name = getattr(model, "main_input_name", None)
        self._wrap_token_embeddings()

    def _wrap_token_embeddings(self) -> None:
        if self.main_input_name != "input_ids" or not hasattr(self.model, "get_input_embeddings"):
            return
        emb = self.model.get_input_embeddings()
        if isinstance(emb, nn.Embedding):
            self.model.set_input_embeddings(PulseEmbedding(emb))

    @staticmethod
    def as_call(batch: torch.Tensor | Mapping[str, Any] | tuple[Any, Mapping[str, Any]]) -> tuple[list, dict]:
        """A calibration/eval batch (tensor, dict of kwargs, or (args, kwargs)) as call arguments."""
        if isinstance(batch, torch.Tensor):
            return [batch], {}
        if isinstance(batch, Mapping):
            return [], dict(batch)
        if isinstance(batch, tuple) and len(batch) == 2 and isinstance(batch[1], Mapping):
            return list(batch[0]), dict(batch[1])
        raise TypeError(f"unsupported batch type {type(batch).__name__}")

    def run_ann(self, batch: torch.Tensor | Mapping[str, Any] | tuple[Any, Mapping[str, Any]]) -> Any:
        """Run the converted tree as the ANN (neurons are the identity outside a time context)."""
        args, kwargs = self.as_call(batch)
        with torch.no_grad():
            return self.model(*args, **kwargs)

    def _fold_inputs(self, args: list, kwargs: dict, steps: int) -> tuple[list, dict, int]:
        if args:
            main, where = args[0], ("arg", 0)
        elif self.main_input_name in kwargs:
            main, where = kwargs[self.main_input_name], ("kw", self.main_input_name)
        else:
            raise TypeError(f"missing the main input {self.main_input_name!r}")
        batch = main.shape[0]

        def repeat(x: Any) -> Any:
            if isinstance(x, torch.Tensor) and x.dim() > 0 and x.shape[0] == batch:
                return x.repeat(steps + 1, *([1] * (x.dim() - 1)))
            return x

        args, kwargs = [repeat(a) for a in args], {k: repeat(v) for k, v in kwargs.items()}
        if main.is_floating_point():  # images, embeddings: the pulse [0, x, 0, ...]
            pulse = tc.pulse_input(main, steps)
            if where[0] == "arg":
                args[0] = pulse
            else:
                kwargs[where[1]] = pulse
        return args, kwargs, batch

    def simulate(self, *args, timesteps: int | None = None, record: bool = False, **kwargs) -> Simulation:
        """Run T = ``timesteps`` (default config.timesteps) steps; keep the trajectory (and SOPs if ``record``)."""
        steps = int(self.config.timesteps if timesteps is None else timesteps)
        if steps <= 0:
            raise ValueError(f"snn.timesteps={steps}: T must be a positive integer")
        fargs, fkwargs, batch = self._fold_inputs(list(args), kwargs, steps)
        ctx = tc.TimeContext(steps=steps, batch=batch, record=record)
        try:
            with torch.no_grad(), tc.time_context(ctx):
                raw = self.model(*fargs, **fkwargs)
        finally:
            for n in self.neurons():
                n.clear()
        return Simulation(raw, ctx)

    def forward(self, *args, **kwargs) -> Any:
        """Called like the ANN; returns the ANN's output structure decoded after ``config.timesteps`` steps."""
        return self.simulate(*args, **kwargs).decoded()

    def neurons(self) -> list[DiffNeuron]:
        seen: dict[int, DiffNeuron] = {}
        for m in self.model.modules():
            if isinstance(m, DiffNeuron):
                seen.setdefault(id(m), m)
        return list(seen.values())

    def recorders(self) -> list[tuple[str, _Recorder]]:
        """Spiking dense layers in registration order (the patch embedding first): (module path, unit)."""
        return [(n, m) for n, m in self.model.named_modules() if isinstance(m, _Recorder)]

    def reset_stats(self) -> None:
        for _, r in self.recorders():
            r.reset_stats()

    def layer_stats(self, steps: int) -> list[LayerStat]:
        """Per-layer stats per image for horizon ``steps`` (<= recorded T), from the recorded runs."""
        stats = []
        for name, r in self.recorders():
            if r.sops_steps is None:
                continue
            if steps > r.sops_steps.numel():
                raise ValueError(f"T={steps}: only {r.sops_steps.numel()} steps were recorded")
            sops = float(r.sops_steps[:steps].sum()) / max(r.images, 1)
            stats.append(LayerStat(name, r.kind, r.dense_macs, sops, steps))
        return stats

    def state_numel(self, example: torch.Tensor | Mapping[str, Any] | tuple[Any, Mapping[str, Any]]) -> int:
        """Neuron/unit state elements per image of a step-serial implementation (for mem_mb).

        Each neuron keeps v and c_r; a graded unit c[t-1] and F(c[t-1]); a product unit c_a and c_b.
        """
        sizes: dict[int, int] = {}
        hooks = []

        def hook(mod: nn.Module, inp: tuple[Any, ...], out: Any) -> None:
            n = sum(x[0].numel() for x in inp if isinstance(x, torch.Tensor))
            m = out[0].numel() if isinstance(mod, GradedUnit) else 0
            sizes[id(mod)] = 2 * n if isinstance(mod, (DiffNeuron, SpikingMatMul)) else n + m

        for m in self.model.modules():
            if isinstance(m, (DiffNeuron, GradedUnit, SpikingMatMul)):
                hooks.append(m.register_forward_hook(hook))
        try:
            args, kwargs = self.as_call(example)
            self.run_ann(([first_sample(a) for a in args], {k: first_sample(v) for k, v in kwargs.items()}))
        finally:
            for h in hooks:
                h.remove()
        # SpikingMatMul's operands are already counted by its neurons; keep c_a, c_b as its own state.
        return sum(sizes.values())


__all__ = ["PulseEmbedding", "Simulation", "SpikingLinear", "SpikingModel"]
