"""R2R-CE / RxR-CE readers and writers: layout, round trip, filters and one-line errors."""

from __future__ import annotations

import gzip
import json
from pathlib import Path

import pytest

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vln.dataset import VLNEpisode, load_r2r, load_rxr, parse_episode, write_r2r, write_rxr


def _record(i: int, lang: str = "en-US") -> dict:
    return {
        "episode_id": i,
        "trajectory_id": 100 + i,
        "scene_id": "mp3d/abc/abc.glb",
        "start_position": [1.0, 0.0, -2.0],
        "start_rotation": [0.0, 0.7071, 0.0, 0.7071],
        "info": {"geodesic_distance": 5.5},
        "goals": [{"position": [3.0, 0.0, -6.0], "radius": 3.0}],
        "instruction": {"instruction_text": f"walk {i}", "instruction_tokens": [5, 6], "language": lang},
        "reference_path": [[1.0, 0.0, -2.0], [3.0, 0.0, -6.0]],
    }


def _eps(n: int, **kw) -> list[VLNEpisode]:
    out = []
    for i in range(n):
        e = parse_episode(_record(i, **kw), "mem")
        e.gt_locations, e.gt_actions = [[1.0, 0.0, -2.0], [1.0, 0.0, -2.25]], [1, 2, 0]
        out.append(e)
    return out


def test_r2r_round_trip_keeps_layout_and_int_ids(tmp_path: Path) -> None:
    write_r2r(tmp_path, "val_unseen", _eps(3), ["<PAD>", "<UNK>", "walk"])
    with gzip.open(tmp_path / "val_unseen" / "val_unseen.json.gz", "rt") as f:
        raw = json.load(f)
    assert raw["instruction_vocab"]["word_list"] == ["<PAD>", "<UNK>", "walk"]
    assert raw["episodes"][1]["episode_id"] == 1 and raw["episodes"][1]["trajectory_id"] == 101
    with gzip.open(tmp_path / "val_unseen" / "val_unseen_gt.json.gz", "rt") as f:
        gt = json.load(f)
    assert gt["2"] == {
        "locations": [[1.0, 0.0, -2.0], [1.0, 0.0, -2.25]],
        "actions": [1, 2, 0],
        "forward_steps": 1,
    }
    eps, vocab = load_r2r(tmp_path, "val_unseen")
    assert [e.episode_id for e in eps] == ["0", "1", "2"] and vocab[-1] == "walk"
    assert eps[0].start_rotation == [0.0, 0.7071, 0.0, 0.7071] and eps[0].info["geodesic_distance"] == 5.5
    assert eps[0].gt_locations[1] == [1.0, 0.0, -2.25]


def test_rxr_roles_and_language_filter(tmp_path: Path) -> None:
    guide = _eps(2, lang="en-US") + [parse_episode(_record(7, "hi-IN"), "mem")]
    write_rxr(tmp_path, "val_unseen", "guide", guide)
    write_rxr(tmp_path, "val_unseen", "follower", _eps(1, lang="en-IN"))
    assert len(load_rxr(tmp_path, "val_unseen", ["guide"], ["en-US", "en-IN"])) == 2
    assert len(load_rxr(tmp_path, "val_unseen", ["guide"], [])) == 3
    assert len(load_rxr(tmp_path, "val_unseen", ["guide", "follower"], ["en-IN"])) == 1
    with pytest.raises(SpikevlaError, match="benchmark.roles=leader"):
        load_rxr(tmp_path, "val_unseen", ["leader"])


def test_unknown_split_and_missing_dir(tmp_path: Path) -> None:
    write_r2r(tmp_path, "val_unseen", _eps(1), [])
    with pytest.raises(SpikevlaError, match=r"benchmark.split=val_sen: .*found: val_unseen"):
        load_r2r(tmp_path, "val_sen")
    with pytest.raises(SpikevlaError, match="benchmark.data_dir="):
        load_r2r(tmp_path / "nope", "val_unseen")


def test_malformed_files_name_file_and_episode(tmp_path: Path) -> None:
    d = tmp_path / "val_unseen"
    d.mkdir()
    (d / "val_unseen.json.gz").write_bytes(b"not gzip")
    with pytest.raises(SpikevlaError, match=r"val_unseen.json.gz: not a gzipped JSON"):
        load_r2r(tmp_path, "val_unseen")
    bad = _record(42)
    bad["start_position"] = [1.0, 2.0]
    with gzip.open(d / "val_unseen.json.gz", "wt") as f:
        json.dump({"episodes": [_record(1), bad]}, f)
    with pytest.raises(SpikevlaError, match=r"val_unseen.json.gz episode 42: field 'start_position'"):
        load_r2r(tmp_path, "val_unseen")
    del bad["goals"]
    with pytest.raises(SpikevlaError, match=r"episode 42: missing field 'goals'"):
        parse_episode(bad, "f.json.gz")


def test_duplicate_episode_ids_are_refused(tmp_path: Path) -> None:
    eps = _eps(3)
    eps[2].episode_id = eps[0].episode_id
    write_r2r(tmp_path, "val_unseen", eps, ["<PAD>"])
    with pytest.raises(SpikevlaError, match=r"val_unseen.json.gz: duplicate episode_id 0$"):
        load_r2r(tmp_path, "val_unseen")
    write_rxr(tmp_path, "val_seen", "guide", _eps(2))
    write_rxr(tmp_path, "val_seen", "follower", _eps(2))  # the same ids under both roles
    with pytest.raises(SpikevlaError, match="duplicate episode_id 0"):
        load_rxr(tmp_path, "val_seen", ["guide", "follower"], [])


def test_paths_that_escape_their_root_are_refused(tmp_path: Path) -> None:
    from spikevla_cli.vln.dataset import inside_root

    assert inside_root(tmp_path, "a/b.xml", "k") == (tmp_path / "a" / "b.xml").resolve()
    for bad in ("../x.xml", "a/../../x.xml", "/etc/passwd"):
        with pytest.raises(SpikevlaError, match=r"^scene_id=.*: path escapes its root"):
            inside_root(tmp_path, bad, f"scene_id={bad}")
