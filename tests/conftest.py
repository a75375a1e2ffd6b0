"""Shared test set-up: offline Go2 model, headless rendering, a private MLflow store, the real CLI in-process."""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]

# Before any test module imports mujoco / mujoco_menagerie: a headless GL backend, and the Go2 model from a
# local mujoco_menagerie copy at MENAGERIE_LOCAL when that folder exists (the Makefile's rule); values already
# set by the caller win. Without any, the Go2 tests skip (they never download: see go2_model_missing).
_menagerie = Path(os.environ.get("MENAGERIE_LOCAL", "/nonexistent"))
if (_menagerie / "unitree_go2").is_dir():
    os.environ.setdefault("MENAGERIE_ROOT", str(_menagerie.resolve()))
os.environ.setdefault("MUJOCO_GL", "osmesa")
os.environ.setdefault("PYOPENGL_PLATFORM", os.environ["MUJOCO_GL"])
os.environ.pop("MLFLOW_TRACKING_URI", None)  # tests never log into a user's store


# Test modules that build the MuJoCo Go2 (they skip, with the reason, when the model is not on this machine).
GO2_TESTS = {"test_go2_env.py", "test_distill.py", "test_train_policy.py", "test_eval_go2.py", "test_legged.py",
             "test_faults.py"}  # fmt: skip


def go2_model_missing() -> str | None:
    """Why the Go2 model cannot be loaded offline here, or None when it can (no network is ever tried)."""
    root = os.environ.get("MENAGERIE_ROOT")
    if root:
        ok = (Path(root) / "unitree_go2" / "scene.xml").is_file()
        return None if ok else f"MENAGERIE_ROOT={root} has no unitree_go2/scene.xml"
    try:
        import mujoco_menagerie as mm

        if mm.Cache().is_cached(mm.get("unitree_go2")):
            return None
    except Exception as exc:  # noqa: BLE001 - any failure means: not available offline
        return f"mujoco_menagerie cache unusable ({type(exc).__name__})"
    return (
        "Go2 model not available offline: MENAGERIE_ROOT is unset and mujoco_menagerie has not cached unitree_go2 "
        "(run `make demo` once online, which downloads it, or point MENAGERIE_ROOT at a menagerie checkout)"
    )


def pytest_collection_modifyitems(config, items) -> None:
    reason = None
    for item in items:
        if item.path.name in GO2_TESTS or item.get_closest_marker("go2"):
            reason = reason or go2_model_missing() or ""
            if reason:
                item.add_marker(pytest.mark.skip(reason=reason))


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
