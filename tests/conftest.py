"""Shared test set-up: offline Go2 model, headless rendering, a private MLflow store, the real CLI in-process."""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]

# Before any test module imports mujoco / mujoco_menagerie: the offline Go2 model (../shared/menagerie,
# beside the clone, as in CI) and a headless GL backend. Values already set by the caller win.
_menagerie = REPO.parent / "shared" / "menagerie"
if _menagerie.is_dir():
    os.environ.setdefault("MENAGERIE_ROOT", str(_menagerie))
os.environ.setdefault("MUJOCO_GL", "osmesa")
os.environ.setdefault("PYOPENGL_PLATFORM", os.environ["MUJOCO_GL"])
os.environ.pop("MLFLOW_TRACKING_URI", None)  # tests never log into a user's store


@pytest.fixture
def mlflow_uri(tmp_path: Path) -> str:
    """A fresh sqlite MLflow store under the test's tmp dir."""
    return f"sqlite:///{tmp_path / 'mlruns.db'}"


@pytest.fixture
def cli_overrides(tmp_path: Path, mlflow_uri: str) -> list[str]:
    """Overrides that keep a CLI run's outputs and MLflow store inside tmp_path."""
    return [
        f"tracking.uri={mlflow_uri}",
        f"hydra.run.dir={tmp_path / 'run'}",
        f"hydra.sweep.dir={tmp_path / 'sweep'}",
    ]


def run_cli(args: Sequence[str]) -> int:
    """Run ``spikevla <args>`` in-process through the real dispatcher and Hydra; returns the exit code."""
    from hydra.core.global_hydra import GlobalHydra
    from hydra.core.hydra_config import HydraConfig

    from spikevla_cli.cli import main

    GlobalHydra.instance().clear()
    try:
        main(list(args))
    except SystemExit as exc:
        return int(exc.code or 0)
    finally:
        GlobalHydra.instance().clear()
        HydraConfig.instance().cfg = None  # no stale job config leaks into the next test
    return 0
