"""The embedded benchmark: deterministic generation, VLN-CE format, sizes, disjoint unseen scenes, grounding."""

from __future__ import annotations

import gzip
import json
import math
import os
from pathlib import Path

import numpy as np
import pytest

from spikevla_cli.vln.benchmark import PROJECT_ROOT
from spikevla_cli.vln.dataset import load_r2r
from spikevla_cli.vln.embedded.generate import VERSION, EmbeddedSpec, generate, split_plan
from spikevla_cli.vln.embedded.instructions import tokenize
from spikevla_cli.vln.embedded.templates import OBJECT_WORDS

from .conftest import TINY

COMMITTED = PROJECT_ROOT / "data" / "vln" / "embedded"
os.environ.setdefault("MUJOCO_GL", "osmesa")


def test_generation_is_byte_identical(tiny_bench: Path, tmp_path: Path) -> None:
    generate(tmp_path, TINY, splits=("val_unseen",))
    for f in sorted((tiny_bench / "val_unseen").iterdir()):
        assert (tmp_path / "val_unseen" / f.name).read_bytes() == f.read_bytes(), f
    for f in sorted((tmp_path / "scenes").rglob("*")):
        if f.is_file():
            assert (tiny_bench / f.relative_to(tmp_path)).read_bytes() == f.read_bytes(), f


def test_a_bigger_train_split_extends_the_smaller_one() -> None:
    spec = EmbeddedSpec(train_houses=2, train_per_house=40)
    assert split_plan("train", spec) == [(0, 40), (1, 40)]
    assert (
        split_plan("train", spec, 5000)[:2] == [(0, 40), (1, 40)]
        and len(split_plan("train", spec, 5000)) == 125
    )
    assert sum(n for _, n in split_plan("train", spec, 5010)) == 5010
    unseen = {h for h, _ in split_plan("val_unseen", EmbeddedSpec())}
    assert unseen.isdisjoint(h for h, _ in split_plan("train", spec, 100_000 // 40))


def test_committed_benchmark_layout_sizes_and_splits() -> None:
    assert (COMMITTED / "VERSION").read_text().strip() == VERSION
    splits = {s: load_r2r(COMMITTED, s) for s in ("train", "val_seen", "val_unseen")}
    scenes = {s: {e.scene_id for e in eps} for s, (eps, _) in splits.items()}
    assert scenes["val_unseen"].isdisjoint(scenes["train"]) and scenes["val_seen"] <= scenes["train"]
    eps, vocab = splits["val_unseen"]
    assert len(eps) >= 200 and len(scenes["val_unseen"]) >= 20 and len(splits["val_seen"][0]) >= 100
    assert len(vocab) - 3 >= 250
    ids = [e.episode_id for s in splits.values() for e in s[0]]
    assert len(ids) == len(set(ids))
    dist = np.array([e.info["geodesic_distance"] for e in eps])
    # R2R-CE averages ~10 m; the flat acceptance (blind-prior trade-off, docs/vln.md) gives ~11.5 m here
    assert dist.min() >= 4.0 and dist.max() <= 18.0 and 9.0 <= dist.mean() <= 12.5
    for e in eps:
        assert e.gt_locations and e.gt_actions[-1] == 0 and len(e.reference_path) >= 2
        assert e.gt_locations[0] == e.start_position and e.goals[0]["radius"] == 3.0
        assert math.dist(e.gt_locations[-1], e.goal_position) < 0.6
        assert (COMMITTED / "scenes" / e.scene_id).is_file()
        toks = e.instruction["instruction_tokens"]
        assert len(toks) == 200 and [vocab[t] for t in toks if t] == tokenize(e.instruction_text)
    size = sum(f.stat().st_size for f in COMMITTED.rglob("*") if f.is_file())
    assert size <= 5 * 2**20, f"committed benchmark is {size / 2**20:.1f} MB"


def test_instructions_are_varied_r2r_length_and_name_what_they_mean() -> None:
    eps, _ = load_r2r(COMMITTED, "val_unseen")
    texts = [e.instruction_text for e in eps]
    assert len(set(texts)) == len(texts)
    words = [len(tokenize(t)) - t.count(".") - t.count(",") for t in texts]
    assert 22 <= np.mean(words) <= 36  # R2R: 29 words on average
    assert sum(("left" in t) or ("right" in t) for t in texts) > len(texts) // 2
    from spikevla_cli.vln.embedded.house import House

    for e in eps[:60]:
        house = House.load((COMMITTED / "scenes" / e.scene_id).with_suffix(".json"))
        by_name = {o.name: o for o in house.landmarks}
        low = e.instruction_text.lower()
        for name in e.info["landmarks"]:
            ob = by_name[name]
            assert any(w in low for w in OBJECT_WORDS[ob.kind])  # the piece's kind is said


@pytest.mark.slow
def test_every_named_landmark_is_visible_from_the_reference_path() -> None:
    """Segmentation renders along every reference path: each named piece is the goal or is seen (>= 0.4 %)."""
    from spikevla_cli.vln.embedded.audit import mention_visibility
    from spikevla_cli.vln.embedded.sim import DiscreteSim, SimConfig

    eps, _ = load_r2r(COMMITTED, "val_unseen")
    sim = DiscreteSim(COMMITTED / "scenes", SimConfig(render=False))
    ok = total = 0
    for e in eps:
        a, n = mention_visibility(sim.load_scene(e.scene_id), e, sim.cfg.sensor_height)
        ok, total = ok + a, total + n
    sim.close()
    # v3 names a piece of furniture in 134 of its 220 episodes (rooms carry most instructions; README audit table);
    # the bound was "more than one per episode" before v3 and had failed on the committed v3 data since it landed
    assert total > len(eps) // 2 and ok == total


@pytest.mark.slow
def test_committed_benchmark_is_what_the_script_generates(tmp_path: Path) -> None:
    from omegaconf import OmegaConf

    spec = OmegaConf.load(PROJECT_ROOT / "conf" / "benchmark" / "embedded.yaml").generate
    generate(tmp_path, EmbeddedSpec(**spec), workers=2)
    committed = sorted(p.relative_to(COMMITTED) for p in COMMITTED.rglob("*") if p.is_file())
    assert committed == sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*") if p.is_file())
    for rel in committed:
        new, old = (tmp_path / rel).read_bytes(), (COMMITTED / rel).read_bytes()
        if new != old and rel.suffix == ".gz":  # the episode files: equal up to the last bit of a float
            _assert_same(json.loads(gzip.decompress(new)), json.loads(gzip.decompress(old)), str(rel))
        else:
            assert new == old, rel


def _assert_same(a, b, where: str) -> None:
    """Equal JSON, floats within 1e-12 relative: on another CPU or numpy build a geodesic's sum can round
    differently in its last bit (27 of the committed floats did on the 2026-12-18 VM, at most 3.3e-16 relative);
    on one machine regeneration is byte-identical (test_generation_is_byte_identical)."""
    if isinstance(a, float) or isinstance(b, float):
        assert math.isclose(a, b, rel_tol=1e-12, abs_tol=1e-12), (where, a, b)
    elif isinstance(a, dict):
        assert isinstance(b, dict) and a.keys() == b.keys(), where
        for k in a:
            _assert_same(a[k], b[k], f"{where}.{k}")
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            _assert_same(x, y, f"{where}[{i}]")
    else:
        assert a == b, (where, a, b)
