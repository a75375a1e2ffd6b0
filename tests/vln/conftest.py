"""Shared fixtures: a tiny generated benchmark (2 train houses, 1 unseen) in a session tmp dir."""

from __future__ import annotations

from pathlib import Path

import pytest

from spikevla_cli.vln.embedded import EmbeddedSpec, generate

TINY = EmbeddedSpec(
    train_houses=2, unseen_houses=1, train_per_house=2, val_seen_per_house=1, val_unseen_per_house=4
)


@pytest.fixture(scope="session")
def tiny_bench(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("emb")
    generate(out, TINY)
    return out
