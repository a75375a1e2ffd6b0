"""Find dense or nonlinear ops that a conversion left behind (not silently skipped, unlike DCGS's name match).

Converted units run their own ANN ops (the linear layer on spikes, F on running means) inside
:func:`inside_unit`; everything else the model executes is seen by :class:`UnconvertedOpGuard` at aten level,
so a functional ``torch.matmul``/``softmax``/SDPA call in some attention forward, or a ``gelu`` applied as a
function, is reported by name. Elementwise affine ops (add, mul by constants, views) are not listed: they pass
the differential code through exactly.
"""

from __future__ import annotations

import threading
from collections import Counter
from collections.abc import Callable, Iterable, Iterator
from contextlib import contextmanager
from typing import Any

import torch
from torch.utils._python_dispatch import TorchDispatchMode

_local = threading.local()

# aten ops that are either dense MAC producers or nonlinear in their input (need a neuron or graded unit).
GUARDED_OPS = (
    "mm",
    "addmm",
    "bmm",
    "baddbmm",
    "matmul",
    "linear",
    "convolution",
    "_softmax",
    "_log_softmax",
    "native_layer_norm",
    "native_group_norm",
    "gelu",
    "silu",
    "tanh",
    "sigmoid",
    "exp",
    "erf",
    "relu",
    "_scaled_dot_product_flash_attention_for_cpu",
    "_scaled_dot_product_flash_attention",
    "_scaled_dot_product_efficient_attention",
    "_scaled_dot_product_cudnn_attention",
    "_scaled_dot_product_attention_math",
)


@contextmanager
def inside_unit() -> Iterator[None]:
    """Mark the enclosed ops as belonging to a converted unit (not reported by the guard)."""
    depth = getattr(_local, "depth", 0)
    _local.depth = depth + 1
    try:
        yield
    finally:
        _local.depth = depth


class UnconvertedOpGuard(TorchDispatchMode):
    """Dispatch mode that counts guarded aten ops executed outside converted units.

    Usage: ``with UnconvertedOpGuard(allowed=["gelu"]) as g: model(x)``; then ``g.found`` (Counter by op name).
    """

    def __init__(self, allowed: Iterable[str] = ()) -> None:
        super().__init__()
        self.allowed = {a.removeprefix("aten.").split(".")[0] for a in allowed}
        self.found: Counter[str] = Counter()

    def __torch_dispatch__(
        self,
        func: torch._ops.OpOverload,
        types: tuple[type, ...],
        args: tuple[Any, ...] = (),
        kwargs: dict[str, Any] | None = None,
    ):
        name = func.overloadpacket.__name__
        if getattr(_local, "depth", 0) == 0 and name in GUARDED_OPS and name not in self.allowed:
            self.found[f"aten.{name}"] += 1
        return func(*args, **(kwargs or {}))


def find_unconverted(fn: Callable[..., Any], *args, allowed: Iterable[str] = (), **kwargs) -> Counter[str]:
    """Run ``fn(*args, **kwargs)`` under the guard (no grad) and return the unconverted ops it executed."""
    guard = UnconvertedOpGuard(allowed)
    with torch.no_grad(), guard:
        fn(*args, **kwargs)
    return guard.found
