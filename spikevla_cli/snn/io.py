"""Save/load a converted model: ``model.safetensors`` (weights + thresholds) + ``spikevla_snn.json``.

The JSON holds the conversion config and the ANN architecture (HF class path + its config dict), so
:func:`load` rebuilds the module tree without downloading anything, re-applies :func:`prepare` and loads the
tensors. Files are data, never code: the architecture class the JSON names must be one of
:data:`ARCHITECTURES` (an allow-list; anything else is a one-line error and nothing is imported). Writes are atomic: files go to a temporary sibling directory that replaces the target only when
complete, so an interrupted save never leaves a half-written model.
"""

from __future__ import annotations

import importlib
import json
import os
import shutil
import tempfile
from pathlib import Path

import torch
from safetensors.torch import load_file, save_file
from torch import nn

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.snn.converter import ConversionConfig, prepare
from spikevla_cli.snn.model import SpikingModel

FORMAT_VERSION = 1
WEIGHTS, META = "model.safetensors", "spikevla_snn.json"
#: "module:Class" a saved model may name as its architecture -> the transformers class it denotes. Add a vision
#: or language tower here to make it loadable from a file.
ARCHITECTURES: dict[str, str] = {
    f"transformers.models.{mod}.modeling_{mod}:{cls}": f"transformers:{cls}"
    for mod, cls in [("siglip", "SiglipVisionModel"), ("siglip2", "Siglip2VisionModel"), ("vit", "ViTModel"),
                     ("bert", "BertModel"), ("clip", "CLIPVisionModel")]
}  # fmt: skip


def _architecture(model: nn.Module) -> dict | None:
    config = getattr(model, "config", None)
    if config is None or not hasattr(config, "to_dict"):
        return None
    cls = type(model)
    return {"class": f"{cls.__module__}:{cls.__qualname__}", "config": config.to_dict()}


def save(snn: SpikingModel, path: str | os.PathLike, ann: nn.Module | None = None) -> Path:
    """Write ``snn`` to directory ``path`` atomically; ``ann`` (the unconverted model) names the architecture.

    Returns the directory. Tensors shared between modules (a neuron serving q/k/v) are stored once.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    meta = {
        "format": FORMAT_VERSION,
        "conversion": snn.config.to_dict(),
        "main_input_name": snn.main_input_name,
        "architecture": _architecture(ann if ann is not None else snn.model),
    }
    tensors: dict[str, torch.Tensor] = {}
    seen: dict[tuple, str] = {}
    aliases: dict[str, str] = {}
    for name, t in snn.model.state_dict().items():
        key = (t.data_ptr(), t.dtype, tuple(t.shape), tuple(t.stride()))
        if t.numel() and key in seen:
            aliases[name] = seen[key]
            continue
        seen[key] = name
        tensors[name] = t.detach().contiguous().cpu()
    meta["aliases"] = aliases
    tmp = Path(tempfile.mkdtemp(prefix=f".{path.name}.", dir=path.parent))
    try:
        save_file(tensors, str(tmp / WEIGHTS), metadata={"format": "spikevla_snn"})
        (tmp / META).write_text(json.dumps(meta, indent=1, default=str))
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o777 & ~umask)  # mkdtemp makes it 0700; the saved model should read like any output
        for f in (WEIGHTS, META):
            os.chmod(tmp / f, 0o666 & ~umask)
        old = None
        if path.exists():
            old = path.with_name(f".{path.name}.old-{os.getpid()}")
            os.replace(path, old)
        os.replace(tmp, path)
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return path


def _build_architecture(arch: dict, where: str) -> nn.Module:
    name = arch.get("class") if isinstance(arch, dict) else None
    target = ARCHITECTURES.get(name) if isinstance(name, str) else None
    if target is None:
        raise SpikevlaError(f"{where}: architecture class {name!r} is not an allowed model class ({META})")
    mod_name, _, cls_name = target.partition(":")
    cls = getattr(importlib.import_module(mod_name), cls_name)
    try:
        config = cls.config_class.from_dict(dict(arch.get("config") or {}))
        config._attn_implementation = "eager"
        return cls(config)
    except Exception as exc:  # a corrupt config dict: wrong types, impossible sizes
        raise SpikevlaError(
            f"{where}: architecture config does not build {cls_name} ({type(exc).__name__})"
        ) from None


def load(
    path: str | os.PathLike, model: nn.Module | None = None, device: str | torch.device = "cpu"
) -> SpikingModel:
    """Load a converted model saved by :func:`save`.

    Args:
        path: the directory.
        model: the ANN skeleton to convert into (needed only when the JSON has no HF architecture).
    Raises:
        SpikevlaError: missing/corrupt files.
    """
    path = Path(path)
    if not (path / WEIGHTS).is_file() or not (path / META).is_file():
        raise SpikevlaError(f"snn.path={path}: not a saved spiking model ({WEIGHTS} + {META} expected)")
    try:
        meta = json.loads((path / META).read_text())
    except (ValueError, UnicodeDecodeError) as exc:
        raise SpikevlaError(f"snn.path={path}: {META} is not valid JSON ({type(exc).__name__})") from None
    if not isinstance(meta, dict) or meta.get("format") != FORMAT_VERSION:
        fmt = meta.get("format") if isinstance(meta, dict) else None
        raise SpikevlaError(f"snn.path={path}: unsupported format {fmt}")
    try:
        cfg = ConversionConfig(**meta["conversion"]).validate()
    except (KeyError, TypeError, ValueError) as exc:
        raise SpikevlaError(
            f"snn.path={path}: bad conversion settings in {META} ({type(exc).__name__})"
        ) from None
    if model is None:
        if not meta.get("architecture"):
            raise SpikevlaError(f"snn.path={path}: no architecture stored; pass the ANN skeleton as `model`")
        model = _build_architecture(meta["architecture"], f"snn.path={path}")
    snn = SpikingModel(prepare(model, cfg), cfg)
    tensors = load_file(str(path / WEIGHTS))
    for name, target in meta.get("aliases", {}).items():
        tensors[name] = tensors[target]
    # Thresholds are per tensor or per channel: give each neuron's buffer the stored shape first.
    for name, t in tensors.items():
        if name.endswith(".theta"):
            snn.model.get_submodule(name[: -len(".theta")]).theta = torch.empty_like(t)
    missing, unexpected = snn.model.load_state_dict(tensors, strict=False)
    if missing or unexpected:
        raise SpikevlaError(
            f"snn.path={path}: tensors do not match the architecture ({missing[:3]} {unexpected[:3]})"
        )
    return snn.to(device)
