"""Shared fixtures: a tiny generated benchmark (1 train house, 1 unseen house) in a session tmp dir."""

from __future__ import annotations

from pathlib import Path

import pytest

from spikevla_cli.vln.embedded.generate import EmbeddedSpec, generate

TINY = EmbeddedSpec(
    train_houses=1, unseen_houses=1, train_per_house=3, val_seen_per_house=1, val_unseen_per_house=3
)


@pytest.fixture(scope="session")
def tiny_bench(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("emb")
    generate(out, TINY)
    return out
