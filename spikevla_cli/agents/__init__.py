"""VLN agents. ``build_agent(cfg.agent)`` instantiates the config's ``_target_`` (an agent class).

Agents implement :class:`spikevla_cli.vln.evaluator.Agent`: ``reset(episode)`` and ``act(observations) -> int``.
"""

from __future__ import annotations

from typing import Any

from omegaconf import DictConfig, OmegaConf

from spikevla_cli.errors import SpikevlaError


def build_agent(cfg: DictConfig, **runtime: Any) -> Any:
    """Instantiate ``cfg._target_`` with the config's other keys (``name`` excluded) plus ``runtime`` kwargs."""
    from hydra.utils import get_class

    target = cfg.get("_target_")
    if not target:
        raise SpikevlaError(f"agent={cfg.get('name')}: config has no _target_ (an agent class)")
    try:
        cls = get_class(str(target))
    except Exception as e:  # noqa: BLE001 - hydra wraps import errors in its own types
        raise SpikevlaError(f"agent._target_={target}: cannot import ({e})") from e
    kwargs = {
        k: v for k, v in OmegaConf.to_container(cfg, resolve=True).items() if k not in ("_target_", "name")
    }
    try:
        return cls(**kwargs, **runtime)
    except TypeError as e:
        raise SpikevlaError(f"agent={cfg.get('name', target)}: bad agent arguments ({e})") from e
