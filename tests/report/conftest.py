"""A migrated empty sqlite MLflow store made once per session and copied per test (creating the tables takes
seconds; copying the file takes milliseconds)."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest


@pytest.fixture(scope="session")
def _template_store(tmp_path_factory: pytest.TempPathFactory) -> Path:
    from mlflow.tracking import MlflowClient

    db = tmp_path_factory.mktemp("mlflow-template") / "mlruns.db"
    MlflowClient(f"sqlite:///{db}").search_experiments()  # creates and migrates the schema
    return db


@pytest.fixture
def mlflow_uri(tmp_path: Path, _template_store: Path) -> str:
    """A fresh, already migrated sqlite store under the test's tmp dir (overrides tests/conftest.py's)."""
    db = tmp_path / "mlruns.db"
    shutil.copyfile(_template_store, db)
    return f"sqlite:///{db}"
