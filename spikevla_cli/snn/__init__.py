"""Spiking building blocks: Spike-V ANN->SNN conversion (docs/convert.md) and Spike-A population coding.

Conversion API (imported lazily, so ``spikevla_cli.snn.population`` users do not pay for it)::

    from spikevla_cli.snn import ConversionConfig, convert, save, load
"""

from __future__ import annotations

import importlib

_LAZY = {
    "ConversionConfig": "spikevla_cli.snn.converter",
    "convert": "spikevla_cli.snn.converter",
    "prepare": "spikevla_cli.snn.converter",
    "SpikingModel": "spikevla_cli.snn.model",
    "save": "spikevla_cli.snn.io",
    "load": "spikevla_cli.snn.io",
}
__all__ = sorted(_LAZY)


def __getattr__(name: str):
    if name in _LAZY:
        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'spikevla_cli.snn' has no attribute {name!r}")
