"""Hydra's side of the command line, made to follow the CLI's rules: flags anywhere, one-line errors, exit 2.

* :func:`split` puts Hydra's flags (``-m``, ``--cfg job``, ...) before every override, so the README's order
  ``spikevla eval embedded -m eval.episodes=1,2`` works (argparse rejects overrides on both sides of ``-m``),
  and refuses an unknown flag or a bad flag value in one line.
* :func:`reword` turns Hydra's own multi-line composition errors (unknown key or group option, parse errors,
  an output dir that cannot be created) into ``<key>=<value>: <why>`` for ``spikevla <stage>: error: ...``.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from spikevla_cli.errors import SpikevlaError

# hydra/_internal/utils.py get_args_parser (hydra-core 1.3): flag -> allowed values (None: any value, ()): no value
_VALUED = {
    "--cfg": ("job", "hydra", "all"), "-c": ("job", "hydra", "all"),
    "--package": None, "-p": None, "--config-path": None, "-cp": None, "--config-name": None, "-cn": None,
    "--config-dir": None, "-cd": None, "--experimental-rerun": None,
}  # fmt: skip
_BARE = {"--multirun", "-m", "--help", "-h", "--hydra-help", "--version", "--resolve", "--run", "-r",
         "--shell-completion", "-sc"}  # fmt: skip
_INFO = ("all", "config", "defaults", "defaults-tree", "plugins", "searchpath")


def split(args: Sequence[str]) -> tuple[list[str], list[str]]:
    """(flags with their values, overrides) of the arguments after the stage name; SpikevlaError on a bad flag."""
    flags, overrides, rest = [], [], list(args)
    while rest:
        arg = rest.pop(0)
        name, eq, inline = arg.partition("=") if arg.startswith("--") else (arg, "", "")
        if not arg.startswith("-") or arg.startswith(("~", "+")):
            overrides.append(arg)
        elif name in _VALUED:
            value = inline if eq else (rest.pop(0) if rest else None)
            allowed = _VALUED[name]
            if value is None:
                raise SpikevlaError(
                    f"{name}=<missing>: the flag needs a value"
                    + (f" ({', '.join(allowed)})" if allowed else "")
                )
            if allowed and value not in allowed:
                raise SpikevlaError(f"{name}={value}: expected one of {', '.join(allowed)}")
            flags += [name, value]
        elif name in ("--info", "-i"):
            flags.append(name)
            if eq or (rest and rest[0] in _INFO):
                value = inline if eq else rest.pop(0)
                if value not in _INFO:
                    raise SpikevlaError(f"--info={value}: expected one of {', '.join(_INFO)}")
                flags.append(value)
        elif arg in _BARE:
            flags.append(arg)
        else:
            raise SpikevlaError(f"{arg}=<flag>: unknown option (Hydra flags: -m, --cfg job, --info, --help)")
    return flags, overrides


def _override_of(key: str, overrides: Sequence[str]) -> str:
    """The override the user typed for ``key`` (``snn.foo=1``), or ``key=?`` when none names it."""
    for o in reversed(overrides):
        if o.lstrip("~+").split("=", 1)[0].split("@")[0] == key:
            return o.lstrip("~+")
    return f"{key}=?"


def reword(exc: BaseException, overrides: Sequence[str], multirun: bool) -> str | None:
    """``<key>=<value>: <why>`` for a Hydra composition / start-up error, None for anything else."""
    from hydra.errors import ConfigCompositionException, MissingConfigException, OverrideParseException

    text = str(exc)
    first = text.splitlines()[0] if text else type(exc).__name__
    if isinstance(exc, MissingConfigException):
        m = re.search(r"Could not (?:find|load) '([^']+)'", text)
        path = m.group(1) if m else "?"
        group, _, option = path.rpartition("/")
        options = getattr(exc, "options", None) or re.findall(
            r"^\t(\S+)$", text.split("Config search path")[0], re.M
        )
        where = f"; available: {', '.join(options)}" if options else ""
        return f"{group or path}={option}: no such config option{where}"
    if isinstance(exc, OverrideParseException):
        bad = getattr(exc, "override", None) or (re.findall(r"override '([^']*)'", text) or ["?"])[0]
        detail = [line for line in text.splitlines()[1:] if line and not line.startswith("See https")]
        why = detail[0] if detail and first.startswith("Error parsing") else first
        bad = bad if "=" in bad else f"{bad}=<missing>"
        return f"{bad}: cannot parse this override ({why})"
    if isinstance(exc, ConfigCompositionException):
        m = re.search(r"Could not override '([^']+)'", text)
        if m:
            o = _override_of(m.group(1), overrides)
            return f"{o}: no such key (add a new key with +{o})"
        m = re.search(r"An item is already at '([^']+)'", text)
        if m:
            o = _override_of(m.group(1), overrides)
            return f"{o}: the key exists; drop the + (or use ++ to add or override)"
        m = re.search(r"'([^']+)' does not exist", text)
        if m:
            return f"~{m.group(1)}=<delete>: no such key to delete"
        cause = exc.__cause__
        detail = str(cause).splitlines()[0] if cause else first
        m = re.search(r"full_key: (\S+)", str(cause) if cause else text)
        key = m.group(1) if m else "config"
        return f"{_override_of(key, overrides)}: {detail}"
    if isinstance(exc, OSError) and getattr(exc, "filename", None):
        key = "hydra.sweep.dir" if multirun else "hydra.run.dir"
        return f"{key}={exc.filename}: cannot create the output directory ({exc.strerror})"
    return None
