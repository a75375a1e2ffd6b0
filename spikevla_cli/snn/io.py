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
                     ("bert", "BertModel"), ("clip", "CLIPVisionModel"), ("llama", "LlamaForCausalLM"),
                     ("qwen2", "Qwen2ForCausalLM"), ("mistral", "MistralForCausalLM")]
}  # fmt: skip
#: Spike-L unit classes a saved spiking LLM (:func:`save_spike_l`) may name; each SpikeLinear stands for a group
#: of Linears reading one input, and a MemberLinear (its output slice) takes each original Linear's place.
UNITS: dict[str, str] = {
    "spikevla_cli.snn.spike_l.linear:SpikeLinear": "spikevla_cli.snn.spike_l.linear:SpikeLinear",
    "spikevla_cli.snn.spike_l.linear:MemberLinear": "spikevla_cli.snn.spike_l.linear:MemberLinear",
}
SPIKE_L_WEIGHTS, SPIKE_L_META = "spike_l.safetensors", "spike_l.json"


def _architecture(model: nn.Module) -> dict | None:
    config = getattr(model, "config", None)
    if config is None or not hasattr(config, "to_dict"):
        return None
    cls = type(model)
    return {"class": f"{cls.__module__}:{cls.__qualname__}", "config": config.to_dict()}


def _unique_tensors(state: dict[str, torch.Tensor]) -> tuple[dict[str, torch.Tensor], dict[str, str]]:
    """State dict with tensors shared between modules stored once: (tensors, {alias: stored name})."""
    tensors: dict[str, torch.Tensor] = {}
    seen: dict[tuple, str] = {}
    aliases: dict[str, str] = {}
    for name, t in state.items():
        key = (t.data_ptr(), t.dtype, tuple(t.shape), tuple(t.stride()))
        if t.numel() and key in seen:
            aliases[name] = seen[key]
            continue
        seen[key] = name
        tensors[name] = t.detach().contiguous().cpu()
    return tensors, aliases


def _write_atomic(path: Path, files: dict[str, object]) -> Path:
    """Write ``{file name: tensors dict | JSON-able}`` into directory ``path`` atomically (temporary sibling)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{path.name}.", dir=path.parent))
    try:
        for name, data in files.items():
            if name.endswith(".safetensors"):
                save_file(data, str(tmp / name), metadata={"format": "spikevla_snn"})
            else:
                (tmp / name).write_text(json.dumps(data, indent=1, default=str))
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o777 & ~umask)  # mkdtemp makes it 0700; the saved model should read like any output
        for f in files:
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


def save(snn: SpikingModel, path: str | os.PathLike, ann: nn.Module | None = None) -> Path:
    """Write ``snn`` to directory ``path`` atomically; ``ann`` (the unconverted model) names the architecture.

    Returns the directory. Tensors shared between modules (a neuron serving q/k/v) are stored once.
    """
    meta = {
        "format": FORMAT_VERSION,
        "conversion": snn.config.to_dict(),
        "main_input_name": snn.main_input_name,
        "architecture": _architecture(ann if ann is not None else snn.model),
    }
    tensors, meta["aliases"] = _unique_tensors(snn.model.state_dict())
    return _write_atomic(Path(path), {WEIGHTS: tensors, META: meta})


def _build_architecture(arch: dict, where: str, attn: str = "eager") -> nn.Module:
    name = arch.get("class") if isinstance(arch, dict) else None
    target = ARCHITECTURES.get(name) if isinstance(name, str) else None
    if target is None:
        raise SpikevlaError(f"{where}: architecture class {name!r} is not an allowed model class ({META})")
    mod_name, _, cls_name = target.partition(":")
    cls = getattr(importlib.import_module(mod_name), cls_name)
    try:
        config = cls.config_class.from_dict(dict(arch.get("config") or {}))
        config._attn_implementation = attn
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


def _unit_class(name: str, where: str) -> type:
    target = UNITS.get(name)
    if target is None:
        raise SpikevlaError(f"{where}: unit class {name!r} is not an allowed Spike-L unit ({SPIKE_L_META})")
    mod_name, _, cls_name = target.partition(":")
    return getattr(importlib.import_module(mod_name), cls_name)


def save_spike_l(llm: nn.Module, path: str | os.PathLike) -> Path:
    """Write a Spike-L LLM (``convert_llm``'s result) to directory ``path`` atomically.

    ``spike_l.json``: the Spike-L config, the LLM architecture (allow-listed HF class + config) and one entry per
    SpikeLinear (block path, member slices, T', L, alpha, beta); ``spike_l.safetensors``: every tensor of the
    model once (the units' weights, biases and salient masks included).
    """
    from spikevla_cli.snn.spike_l.linear import SpikeLinear

    cfg = getattr(llm, "spike_l_config", None)
    if cfg is None:
        raise SpikevlaError("save_spike_l: the model is not a Spike-L conversion (no spike_l_config)")
    units, seen = [], set()
    for name, m in llm.named_modules():
        if isinstance(m, SpikeLinear) and id(m) not in seen:
            seen.add(id(m))
            first = name.rsplit(".group", 1)[0]  # path of the first member standing in the block
            block = first[: len(first) - len(m.members[0][0])].rstrip(".")
            units.append({"class": f"{SpikeLinear.__module__}:SpikeLinear", "block": block,
                          "members": [list(x) for x in m.members], "merged_steps": m.merged_steps,
                          "merge_window": m.merge_window, "alpha": m.alpha, "beta": m.beta,
                          "bias": m.bias is not None, "state": f"{first}.group"})  # fmt: skip
    tensors, aliases = _unique_tensors(llm.state_dict())
    meta = {"format": FORMAT_VERSION, "spike_l": cfg.to_dict(), "architecture": _architecture(llm),
            "units": units, "aliases": aliases}  # fmt: skip
    return _write_atomic(Path(path), {SPIKE_L_WEIGHTS: tensors, SPIKE_L_META: meta})


def load_spike_l(path: str | os.PathLike, model: nn.Module | None = None) -> nn.Module:
    """Load a Spike-L LLM saved by :func:`save_spike_l` into ``model`` (an unconverted skeleton of the same
    architecture, converted in place) or, without one, into the allow-listed architecture the JSON names."""
    from spikevla_cli.snn.spike_l.config import SpikeLConfig
    from spikevla_cli.snn.spike_l.convert import attach

    path = Path(path)
    where = f"spike_l.path={path}"
    if not (path / SPIKE_L_WEIGHTS).is_file() or not (path / SPIKE_L_META).is_file():
        raise SpikevlaError(
            f"{where}: not a saved Spike-L model ({SPIKE_L_WEIGHTS} + {SPIKE_L_META} expected)"
        )
    try:
        meta = json.loads((path / SPIKE_L_META).read_text())
        cfg = SpikeLConfig.from_mapping(meta["spike_l"])
        units = list(meta["units"])
    except (ValueError, KeyError, TypeError, UnicodeDecodeError) as exc:
        raise SpikevlaError(f"{where}: {SPIKE_L_META} is malformed ({type(exc).__name__})") from None
    if model is None:
        model = _build_architecture(meta.get("architecture") or {}, where, attn="sdpa")
    tensors = load_file(str(path / SPIKE_L_WEIGHTS))
    for name, target in meta.get("aliases", {}).items():
        tensors[name] = tensors[target]
    member_cls = _unit_class("spikevla_cli.snn.spike_l.linear:MemberLinear", where)
    for u in units:
        cls = _unit_class(str(u.get("class")), where)
        try:
            w, st = tensors[f"{u['state']}.weight"], u["state"]
            unit = cls(w, tensors[f"{st}.bias"] if u["bias"] else None, tensors[f"{st}.salient"],
                       tuple((str(n), int(a), int(b)) for n, a, b in u["members"]), int(u["merged_steps"]),
                       int(u["merge_window"]), float(u["alpha"]), float(u["beta"]))  # fmt: skip
            block = model.get_submodule(u["block"])
        except (KeyError, AttributeError, TypeError, ValueError) as exc:
            raise SpikevlaError(f"{where}: unit {u.get('state')} does not match the model ({exc})") from None
        for n, a, b in unit.members:
            parent, _, leaf = n.rpartition(".")
            setattr(block.get_submodule(parent) if parent else block, leaf, member_cls(unit, a, b))
    missing, unexpected = model.load_state_dict(tensors, strict=False)
    if missing or unexpected:
        raise SpikevlaError(
            f"{where}: tensors do not match the architecture ({missing[:3]} {unexpected[:3]})"
        )
    return attach(model.eval(), cfg)
