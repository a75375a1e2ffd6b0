"""Rebuild a trained policy actor from a ``spikevla-policy`` checkpoint (used by eval, DAgger and legged VLN)."""

from __future__ import annotations

from typing import Any

import torch
from rsl_rl.utils import resolve_class

from spikevla_cli.errors import SpikevlaError


def build_actor(ckpt: dict, env: Any, where: str) -> torch.nn.Module:
    """Instantiate the checkpoint's actor class for ``env`` and load its weights (strict), in eval mode.

    Args:
        ckpt: a checkpoint dict with ``infos.spikevla`` metadata and ``actor_state_dict``.
        env: anything with ``get_observations()`` (TensorDict of observation groups) and ``num_actions``.
        where: the config key and value the checkpoint came from, e.g. ``"checkpoint=data/x.pt"``, for errors.
    """
    meta = ckpt["infos"]["spikevla"]
    cls, kwargs = resolve_class(dict(meta["actor"]))
    try:
        actor = cls(env.get_observations(), meta["obs_groups"], "actor", env.num_actions, **kwargs)
        actor.load_state_dict(ckpt["actor_state_dict"], strict=True)
    except (RuntimeError, KeyError, TypeError, ValueError) as exc:
        msg = str(exc).splitlines()[0][:160]
        raise SpikevlaError(f"{where}: weights do not match the recorded architecture ({msg})") from None
    return actor.eval()
