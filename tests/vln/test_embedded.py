"""The embedded benchmark: deterministic generation, VLN-CE format, disjoint unseen scenes, instructions."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from spikevla_cli.vln.benchmark import PROJECT_ROOT
from spikevla_cli.vln.dataset import load_r2r
from spikevla_cli.vln.embedded import VERSION, generate
from spikevla_cli.vln.house import generate_house
from spikevla_cli.vln.instructions import build_vocab, describe_path, encode, tokenize

from .conftest import TINY

COMMITTED = PROJECT_ROOT / "data" / "vln" / "embedded"


def test_generation_is_byte_identical(tiny_bench: Path, tmp_path: Path) -> None:
    generate(tmp_path, TINY)
    for f in sorted(tiny_bench.rglob("*")):
        if f.is_file():
            assert (tmp_path / f.relative_to(tiny_bench)).read_bytes() == f.read_bytes(), f


def test_committed_benchmark_layout_and_splits() -> None:
    assert (COMMITTED / "VERSION").read_text().strip() == VERSION
    splits = {s: load_r2r(COMMITTED, s) for s in ("train", "val_seen", "val_unseen")}
    scenes = {s: {e.scene_id for e in eps} for s, (eps, _) in splits.items()}
    assert scenes["val_unseen"].isdisjoint(scenes["train"]) and scenes["val_seen"] <= scenes["train"]
    eps, vocab = splits["val_unseen"]
    assert len(eps) >= 50
    ids = [e.episode_id for s in splits.values() for e in s[0]]
    assert len(ids) == len(set(ids))
    for e in eps:
        assert e.gt_locations and e.gt_actions[-1] == 0 and len(e.reference_path) >= 2
        assert e.gt_locations[0] == e.start_position and e.goals[0]["radius"] == 3.0
        assert math.dist(e.gt_locations[-1], e.goal_position) < 0.3
        assert 4.0 <= e.info["geodesic_distance"] <= 16.0
        assert (COMMITTED / "scenes" / e.scene_id).is_file()
        toks = e.instruction["instruction_tokens"]
        assert len(toks) == 200 and [vocab[t] for t in toks if t][:3] == tokenize(e.instruction_text)[:3]


def test_instructions_are_varied_and_mention_the_route() -> None:
    eps, _ = load_r2r(COMMITTED, "val_unseen")
    texts = [e.instruction_text for e in eps]
    assert len(set(texts)) == len(texts)
    assert sum(("left" in t) or ("right" in t) for t in texts) > len(texts) // 2
    assert (
        sum(t.lower().count("into the") + t.lower().count("enter the") > 0 for t in texts) > len(texts) // 2
    )
    # the same path phrased with different seeds gives different wordings but the same goal landmark
    h = generate_house(0)
    ob = h.landmarks[0]
    path = np.linspace([0.5, 0.5], ob.center, 30)
    a = describe_path(h, path, 0.0, ob, np.random.default_rng(1))
    b = describe_path(h, path, 0.0, ob, np.random.default_rng(2))
    assert ob.name in a and ob.name in b
    assert len({describe_path(h, path, 0.0, ob, np.random.default_rng(s)) for s in range(8)}) > 2


def test_vocab_and_encoding() -> None:
    words = build_vocab(["Turn left, then stop.", "walk past the red sofa"])
    assert words[:3] == ["<PAD>", "<UNK>", "<EOS>"] and "sofa" in words
    ids = encode("turn left by the blue sofa", words, max_len=8)
    assert len(ids) == 8 and ids[-1] == 0 and words[ids[1]] == "left" and ids[4] == 1  # "blue" is unknown


@pytest.mark.slow
def test_committed_benchmark_is_what_the_script_generates(tmp_path: Path) -> None:
    from omegaconf import OmegaConf

    from spikevla_cli.vln.embedded import EmbeddedSpec

    spec = OmegaConf.load(PROJECT_ROOT / "conf" / "benchmark" / "embedded.yaml").generate
    generate(tmp_path, EmbeddedSpec(**spec))
    committed = sorted(p.relative_to(COMMITTED) for p in COMMITTED.rglob("*") if p.is_file())
    assert committed == sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*") if p.is_file())
    for rel in committed:
        assert (tmp_path / rel).read_bytes() == (COMMITTED / rel).read_bytes(), rel
