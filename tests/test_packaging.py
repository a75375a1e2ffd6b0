"""The wheel ships every package and the configs (an installed, non-editable app finds conf/)."""

from __future__ import annotations

import subprocess
import sys
import zipfile
from pathlib import Path

import tomllib

REPO = Path(__file__).resolve().parents[1]


def test_every_package_is_listed_in_pyproject() -> None:
    listed = set(tomllib.loads((REPO / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"])
    found = {".".join(p.parent.relative_to(REPO).parts) for p in (REPO / "spikevla_cli").rglob("__init__.py")}
    assert found - {"spikevla_cli.conf"} <= listed, f"add to [tool.setuptools] packages: {found - listed}"


def test_wheel_contains_configs(tmp_path: Path) -> None:
    subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "wheel",
            "--no-deps",
            "--no-build-isolation",
            "-q",
            "-w",
            str(tmp_path),
            str(REPO),
        ],
        check=True,
        capture_output=True,
    )
    (wheel,) = tmp_path.glob("*.whl")
    names = set(zipfile.ZipFile(wheel).namelist())
    for path in (REPO / "conf").rglob("*.yaml"):
        if "local" in path.parts:
            continue
        assert f"spikevla_cli/conf/{path.relative_to(REPO / 'conf').as_posix()}" in names
    assert "spikevla_cli/cli.py" in names
    assert "spikevla_cli/report/paper_values.yaml" in names  # the paper values `spikevla report` reads
