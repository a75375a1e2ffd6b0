"""One validation layer for every stage's config: typed pydantic schemas, checked before any compute.

The stage life cycle (``spikevla_cli/stages/__init__.py``: ``execute``) calls :func:`validate` right after
Hydra composed the config, before seeding, device selection, the MLflow run or any model/env/dataset is built.
The first bad value leaves as one line, ``spikevla <stage>: error: <key>=<value>: <why>``, exit status 2:
a wrong type (``seed=abc``, ``snn.timesteps=[1.5]``), a non-finite number (``energy.e_mac_pj=nan``, anywhere
in the config, named in a schema or not), a zero or negative size, a value out of range or not in a set.

Writing the schema of a new stage (finetune, report, ...)::

    # spikevla_cli/schema/finetune.py
    from spikevla_cli.schema.common import StageConfig
    from spikevla_cli.schema.fields import Name, PosFloat, PosInt, Section
    from spikevla_cli.schema.registry import register

    class Optim(Section):            # one class per config group / mapping
        lr: PosFloat = None          # every field defaults to None: a missing key is the stage's business,
        batch_size: PosInt = None    # a present key must have this type

    @register("finetune")            # the stage's primary config name (conf/finetune.yaml, Stage.config)
    class FinetuneConfig(StageConfig):   # StageConfig already types seed, device, tracking, energy
        optim: Optim = None

and add ``finetune`` to the import line at the bottom of this file. Types live in ``fields.py`` (``PosInt``,
``Fraction``, ``Range``, ...); cross-key rules are pydantic ``model_validator(mode="after")`` methods raising
``ValueError("...")`` (the message becomes the ``<why>``; ``fields.KeyedError(key, "...")`` names one key of
the section). Unknown keys pass, so a schema never blocks a key
another branch adds; a stage without a schema still gets the shared keys and the finiteness rule.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from pydantic import ValidationError

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.schema.fields import KeyedError
from spikevla_cli.schema.registry import SCHEMAS, register, schema_for

__all__ = ["SCHEMAS", "check", "format_value", "register", "schema_for", "validate"]

_WHY = {
    "int_type": "expected an integer",
    "int_parsing": "expected an integer",
    "int_from_float": "expected an integer",
    "float_type": "expected a number",
    "float_parsing": "expected a number",
    "finite_number": "must be a finite number",
    "bool_type": "expected true or false",
    "bool_parsing": "expected true or false",
    "string_type": "expected a string",
    "list_type": "expected a list",
    "dict_type": "expected a mapping",
    "model_type": "expected a mapping",
    "model_attributes_type": "expected a mapping",
}


def format_value(value: Any) -> str:
    """A config value as a user typed it: ``null``, ``true``, ``nan``, ``[1.5,2]``, ``{a:1}``."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, Mapping):
        return "{" + ",".join(f"{k}:{format_value(v)}" for k, v in value.items()) + "}"
    if isinstance(value, (list, tuple)):
        return "[" + ",".join(format_value(v) for v in value) + "]"
    return str(value)


def _why(err: dict) -> str:
    kind, ctx = err["type"], err.get("ctx") or {}
    if kind in _WHY:
        return _WHY[kind]
    if kind in ("greater_than", "greater_than_equal", "less_than", "less_than_equal"):
        op = {"greater_than": ">", "greater_than_equal": ">=", "less_than": "<", "less_than_equal": "<="}[
            kind
        ]
        bound = next(iter(ctx.values()))
        bound = int(bound) if isinstance(bound, float) and bound.is_integer() else bound
        return f"must be {op} {bound}"
    if kind == "literal_error":
        return f"expected {ctx.get('expected', '')}".replace("'", "")
    if kind == "string_too_short" or (kind == "too_short" and isinstance(err.get("input"), str)):
        return "must not be empty"
    if kind in ("too_short", "too_long"):
        lo = ctx.get("min_length", ctx.get("max_length"))
        return f"expected {lo} item{'s' * (lo != 1)} ({ctx.get('actual_length')} given)" if lo else err["msg"]
    if kind == "value_error":
        return str(ctx.get("error", err["msg"]))
    return err["msg"][0].lower() + err["msg"][1:]


def _locate(data: Mapping, loc: tuple) -> tuple[str, Any]:
    """The config key (dotted, down to the last mapping) and its value for a pydantic error location."""
    keys, node = [], data
    for part in loc:
        if isinstance(node, Mapping) and part in node:
            keys.append(str(part))
            node = node[part]
        else:
            break
    return ".".join(keys), node


def _non_finite(tree: Any, prefix: str = "") -> tuple[str, Any] | None:
    if isinstance(tree, float) and not math.isfinite(tree):
        return prefix, tree
    items = tree.items() if isinstance(tree, Mapping) else enumerate(tree) if isinstance(tree, list) else ()
    for key, value in items:
        hit = _non_finite(value, f"{prefix}.{key}" if prefix else str(key))
        if hit:
            return (prefix, tree) if isinstance(tree, list) else hit
    return None


def check(schema: type, data: Mapping[str, Any], prefix: str = "") -> None:
    """Validate ``data`` (a plain mapping) against ``schema``; SpikevlaError naming the first bad key."""
    try:
        schema.model_validate(dict(data))
    except ValidationError as exc:
        # a union (``PosInt | list[PosInt]``) reports every branch: the deepest names what is wrong inside the value
        err = max(exc.errors(), key=lambda e: len(e["loc"]))
        cause = (err.get("ctx") or {}).get("error")
        loc = (*err["loc"], *cause.key.split(".")) if isinstance(cause, KeyedError) else err["loc"]
        key, value = _locate(data, loc)
        key = ".".join(k for k in (prefix, key) if k)
        raise SpikevlaError(f"{key}={format_value(value)}: {_why(err)}") from None
    hit = _non_finite(data)
    if hit:
        key = ".".join(k for k in (prefix, hit[0]) if k)
        raise SpikevlaError(f"{key}={format_value(hit[1])}: must be a finite number")


def validate(config: str, cfg: Any) -> None:
    """Resolve a composed stage config (no ``hydra`` node) and check it against the stage's schema.

    Args:
        config: the primary config name (``Stage.config``: ``convert``, ``eval_vln``, ...).
        cfg: the DictConfig Hydra passed to the task.
    Raises:
        SpikevlaError: ``<key>=<value>: <why>`` for the first bad value or unresolvable interpolation.
    """
    from omegaconf import OmegaConf
    from omegaconf.errors import OmegaConfBaseException

    try:
        data = OmegaConf.to_container(cfg, resolve=True)
    except OmegaConfBaseException as exc:
        key = getattr(exc, "full_key", None) or "config"
        raw = OmegaConf.select(cfg, key, throw_on_resolution_failure=False) if key != "config" else None
        raw = raw if raw is not None else _raw(cfg, key)
        msg = str(exc).splitlines()[0]
        raise SpikevlaError(f"{key}={raw}: cannot resolve ({msg})") from None
    data.pop("hydra", None)
    check(schema_for(config), data)


def _raw(cfg: Any, key: str) -> str:
    """The unresolved text of ``key`` (e.g. ``${oc.env:NOPE}``) for an interpolation error."""
    node = cfg
    for part in key.split("."):
        try:
            node = node._get_node(part)
        except Exception:
            return "?"
    try:
        return str(node._value())
    except Exception:
        return "?"


from spikevla_cli.schema import convert, policy, stages_extra, vln  # noqa: E402, F401  (each module registers its schema)
