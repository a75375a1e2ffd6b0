"""Flatten a config into MLflow params within MLflow's limits, and read git state for provenance."""

from __future__ import annotations

import subprocess
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

# MLflow's server-side limits (mlflow/utils/validation.py): param value 6000 chars, key 250 chars,
# at most 100 params per log_batch request and 1000 metrics per request.
MAX_PARAM_VALUE = 6000
MAX_PARAM_KEY = 250
PARAMS_PER_BATCH = 100
METRICS_PER_BATCH = 1000


def flatten(tree: Any, prefix: str = "") -> dict[str, str]:
    """``{"a": {"b": 1}, "c": [1, 2]}`` -> ``{"a.b": "1", "c": "[1, 2]"}``; values are truncated strings."""
    out: dict[str, str] = {}
    if isinstance(tree, Mapping):
        for key, value in tree.items():
            out.update(flatten(value, f"{prefix}{key}."))
        if not tree and prefix:
            out[prefix[:-1][:MAX_PARAM_KEY]] = "{}"
        return out
    value = str(tree)
    if len(value) > MAX_PARAM_VALUE:
        value = value[: MAX_PARAM_VALUE - 3] + "..."
    out[prefix[:-1][:MAX_PARAM_KEY]] = value
    return out


def chunks(items: list, size: int) -> Iterator[list]:
    """Consecutive slices of ``items`` of at most ``size`` elements."""
    for start in range(0, len(items), size):
        yield items[start : start + size]


def _git(args: list[str], cwd: Path) -> str | None:
    try:
        res = subprocess.run(["git", *args], cwd=cwd, capture_output=True, text=True, timeout=5, check=False)
    except (OSError, subprocess.TimeoutExpired):
        return None
    return res.stdout.strip() if res.returncode == 0 else None


def git_state(cwd: Path | None = None) -> dict[str, str]:
    """Commit and dirty flag of the project checkout (falls back to the package's own directory)."""
    for where in (cwd or Path.cwd(), Path(__file__).resolve().parents[2]):
        commit = _git(["rev-parse", "HEAD"], where)
        if commit:
            dirty = _git(["status", "--porcelain", "--untracked-files=no"], where)
            return {
                "git.commit": commit,
                "git.dirty": str(bool(dirty)).lower(),
                "mlflow.source.git.commit": commit,
            }
    return {"git.commit": "unknown", "git.dirty": "unknown"}
