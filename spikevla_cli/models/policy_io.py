"""Load and check a ``spikevla-policy`` checkpoint and rebuild its actor (eval go2, DAgger teacher, legged VLN).

Files are data, never code: the actor class a checkpoint names (``infos.spikevla.actor.class_name``) is looked
up in :data:`ACTOR_CLASSES`, an allow-list of the classes this package trains; any other name is a one-line
error and nothing is imported. The metadata is checked (keys, types, policy name, finite weights) before use.
"""

from __future__ import annotations

import importlib
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import torch

from spikevla_cli.errors import SpikevlaError

CHECKPOINT_FORMAT = "spikevla-policy/1"

#: class name as written in a policy config / checkpoint -> "module:attribute" it denotes (the only ones imported)
ACTOR_CLASSES: dict[str, str] = {
    "MLPModel": "rsl_rl.models:MLPModel",
    "rsl_rl.models:MLPModel": "rsl_rl.models:MLPModel",
    "spikevla_cli.models.spike_a:SpikeAModel": "spikevla_cli.models.spike_a:SpikeAModel",
}
#: policy name (``policy.name``) -> the actor class it is built with (decides SNN vs ANN energy accounting)
POLICY_ACTORS: dict[str, str] = {
    "ann": "rsl_rl.models:MLPModel",
    "spike_a": "spikevla_cli.models.spike_a:SpikeAModel",
}
_META_TYPES = {"policy": Mapping, "env": Mapping, "actor": Mapping, "obs_groups": Mapping}


def actor_class(name: Any, where: str) -> type:
    """The allow-listed class for ``name`` (SpikevlaError for anything else; nothing else is imported)."""
    target = ACTOR_CLASSES.get(name) if isinstance(name, str) else None
    if target is None:
        raise SpikevlaError(
            f"{where}: actor class {name!r} is not an allowed policy class ({', '.join(ACTOR_CLASSES)})"
        )
    module, _, attr = target.partition(":")
    return getattr(importlib.import_module(module), attr)


def check_checkpoint(ckpt: Any, where: str) -> dict:
    """Check a loaded checkpoint's metadata and weights; returns ``ckpt["infos"]["spikevla"]``.

    ``where`` names the config key and file (``"checkpoint=data/x.pt"``) in the one-line errors.
    """
    meta = (ckpt.get("infos") or {}).get("spikevla") if isinstance(ckpt, dict) else None
    if (
        not isinstance(meta, dict)
        or meta.get("format") != CHECKPOINT_FORMAT
        or "actor_state_dict" not in ckpt
    ):
        raise SpikevlaError(f"{where}: not a spikevla policy checkpoint (no infos.spikevla metadata)")
    for key, kind in _META_TYPES.items():
        if not isinstance(meta.get(key), kind):
            raise SpikevlaError(
                f"{where}: infos.spikevla.{key} is missing or not a mapping (corrupt checkpoint)"
            )
    name = meta["policy"].get("name")
    if name not in POLICY_ACTORS:
        raise SpikevlaError(
            f"{where}: infos.spikevla.policy.name={name}: expected one of {', '.join(POLICY_ACTORS)}"
        )
    cls_name = meta["actor"].get("class_name")
    actor_class(cls_name, f"{where}: infos.spikevla.actor.class_name={cls_name}")
    if ACTOR_CLASSES[cls_name] != POLICY_ACTORS[name]:
        raise SpikevlaError(
            f"{where}: policy {name} does not use actor class {cls_name} (corrupt checkpoint)"
        )
    for group in ("actor_state_dict", "critic_state_dict"):
        state = ckpt.get(group, {})
        if not isinstance(state, Mapping):
            raise SpikevlaError(f"{where}: {group} is not a mapping of tensors (corrupt checkpoint)")
        for key, t in state.items():
            if not isinstance(t, torch.Tensor):
                raise SpikevlaError(f"{where}: {group}.{key} is not a tensor (corrupt checkpoint)")
            if t.is_floating_point() and not bool(torch.isfinite(t).all()):
                raise SpikevlaError(f"{where}: {group}.{key} holds NaN or inf weights")
    if not math.isfinite(float(ckpt.get("iter", 0) or 0)):
        raise SpikevlaError(f"{where}: iter={ckpt.get('iter')} is not a number")
    return meta


def load_checkpoint(path: str | Path, key: str = "checkpoint") -> dict:
    """``torch.load(weights_only=True)`` and check a policy checkpoint; errors name ``<key>=<path>``."""
    p = Path(str(path))
    if not p.is_file():
        raise SpikevlaError(f"{key}={path}: file not found")
    try:
        ckpt = torch.load(p, map_location="cpu", weights_only=True)
    except Exception as exc:
        raise SpikevlaError(f"{key}={path}: not a loadable torch checkpoint ({type(exc).__name__})") from None
    check_checkpoint(ckpt, f"{key}={path}")
    return ckpt


def build_actor(ckpt: dict, env: Any, where: str) -> torch.nn.Module:
    """Instantiate the checkpoint's (allow-listed) actor class for ``env`` and load its weights strictly, eval mode.

    Args:
        ckpt: a checkpoint dict with ``infos.spikevla`` metadata and ``actor_state_dict``.
        env: anything with ``get_observations()`` (TensorDict of observation groups) and ``num_actions``.
        where: the config key and value the checkpoint came from, e.g. ``"checkpoint=data/x.pt"``, for errors.
    """
    meta = check_checkpoint(ckpt, where)
    kwargs = dict(meta["actor"])
    cls = actor_class(kwargs.pop("class_name"), where)
    try:
        actor = cls(env.get_observations(), meta["obs_groups"], "actor", env.num_actions, **kwargs)
        actor.load_state_dict(ckpt["actor_state_dict"], strict=True)
    except (RuntimeError, KeyError, TypeError, ValueError, AttributeError) as exc:
        msg = str(exc).splitlines()[0][:160] if str(exc) else type(exc).__name__
        raise SpikevlaError(f"{where}: weights do not match the recorded architecture ({msg})") from None
    return actor.eval()
