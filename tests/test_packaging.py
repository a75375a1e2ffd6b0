"""The wheel ships every package and the configs (an installed, non-editable app finds conf/)."""

from __future__ import annotations

import shutil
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
    """Built from a copy of the tracked files, so no build/ or egg-info folder appears in the source tree."""
    files = subprocess.run(
        ["git", "ls-files"], cwd=REPO, capture_output=True, text=True, check=True
    ).stdout.split()
    src = tmp_path / "src"
    for name in files:
        if (REPO / name).is_file():
            (src / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(REPO / name, src / name)
    before = sorted(p.name for p in REPO.iterdir())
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
            str(src),
        ],
        check=True,
        capture_output=True,
        cwd=tmp_path,
    )
    assert sorted(p.name for p in REPO.iterdir()) == before  # nothing written into the checkout
    (wheel,) = tmp_path.glob("*.whl")
    names = set(zipfile.ZipFile(wheel).namelist())
    for path in (REPO / "conf").rglob("*.yaml"):
        if "local" in path.parts:
            continue
        assert f"spikevla_cli/conf/{path.relative_to(REPO / 'conf').as_posix()}" in names
    assert "spikevla_cli/cli.py" in names and "spikevla_cli/schema/__init__.py" in names
    assert "spikevla_cli/report/paper_values.yaml" in names  # the paper values `spikevla report` reads
