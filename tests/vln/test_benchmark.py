"""benchmark.data_dir / benchmark.version: a user's folder is used or refused in one line, never replaced."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
from omegaconf import OmegaConf

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vln.benchmark import PROJECT_ROOT, load_benchmark

BENCH = OmegaConf.load(PROJECT_ROOT / "conf" / "benchmark" / "embedded.yaml")


def _bench(**over):
    return OmegaConf.merge(BENCH, over)


def test_versioned_dir_is_used_and_a_wrong_version_refused(tiny_bench: Path, tmp_path: Path) -> None:
    b = load_benchmark(_bench(data_dir=str(tiny_bench)))
    assert b.data_dir == tiny_bench and len(b.episodes) == 3
    old = tmp_path / "old"
    shutil.copytree(tiny_bench / "val_unseen", old / "val_unseen")
    (old / "VERSION").write_text("embedded-v2\n")
    with pytest.raises(
        SpikevlaError, match=r"^benchmark.data_dir=.*old: holds embedded-v2, benchmark.version=embedded-v3"
    ):
        load_benchmark(_bench(data_dir=str(old)))


def test_dir_without_version_is_used_as_r2r_or_refused(tiny_bench: Path, tmp_path: Path) -> None:
    mine = tmp_path / "mine"
    shutil.copytree(tiny_bench / "val_unseen", mine / "val_unseen")
    b = load_benchmark(_bench(data_dir=str(mine), scenes_dir=str(tiny_bench / "scenes")))
    assert b.data_dir == mine and len(b.episodes) == 3  # used as is, not swapped for the cache
    (tmp_path / "empty").mkdir()
    with pytest.raises(
        SpikevlaError, match=r"^benchmark.data_dir=.*empty: no VERSION file and no val_unseen"
    ):
        load_benchmark(_bench(data_dir=str(tmp_path / "empty")))
    with pytest.raises(SpikevlaError, match=r"^benchmark.data_dir=/no/such/dir: directory not found"):
        load_benchmark(_bench(data_dir="/no/such/dir"))
