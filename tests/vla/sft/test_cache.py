"""SFT data: ground-truth replay = merged oracle labels, noisy rollouts keep oracle labels, the cache resumes."""

from __future__ import annotations

from functools import partial
from pathlib import Path

import numpy as np
import pytest

from spikevla_cli.vla.actions import merge_primitives
from spikevla_cli.vla.sft.cache import build_cache, load_shards, oracle_action, replay, rollout
from spikevla_cli.vln.dataset import load_r2r
from spikevla_cli.vln.embedded.sim import DiscreteSim, SimConfig

DATA = Path(__file__).resolve().parents[3] / "data" / "vln" / "embedded"


@pytest.fixture(scope="module")
def episodes():
    return load_r2r(DATA, "train")[0][:2]


def _sim(sensor: bool = False) -> DiscreteSim:
    return DiscreteSim(DATA / "scenes", SimConfig(width=48, height=48, shortest_path_sensor=sensor))


def test_replay_labels_are_the_merged_ground_truth(episodes) -> None:
    ep = episodes[0]
    frames, samples = replay(_sim(), ep, 32, 8)
    merged = merge_primitives(ep.gt_actions)
    assert [s[1] for s in samples] == merged
    assert len(frames) == len(ep.gt_actions)  # one frame per executed primitive + the start frame
    assert frames[0].shape == (32, 32, 3) and frames[0].dtype == np.uint8
    for idx, _ in samples:  # the current frame is last, history strictly before it
        assert len(idx) == 8 and all(i < idx[-1] for i in idx[:-1])


def test_oracle_look_ahead_matches_ground_truth_and_restores_the_pose(episodes) -> None:
    sim, ep = _sim(sensor=True), episodes[1]
    sim.reset(ep)
    uv, heading = sim.uv.copy(), sim.heading
    assert oracle_action(sim) == merge_primitives(ep.gt_actions)[0]
    assert np.array_equal(sim.uv, uv) and sim.heading == heading and sim.cfg.shortest_path_sensor is True


def test_noisy_rollout_labels_are_oracle_actions_from_the_visited_state(episodes) -> None:
    sim, rng = _sim(sensor=True), np.random.default_rng(0)
    frames, samples = rollout(sim, episodes[0], 32, 8, noise=0.5, rng=rng, max_steps=60)
    assert len(samples) > 1 and samples[-1][1].kind in ("stop", "forward", "left", "right")
    clean = [s[1] for s in replay(_sim(), episodes[0], 32, 8)[1]]
    assert [s[1] for s in samples] != clean  # the random moves changed the states visited


def test_cache_is_built_once_and_resumes_by_shard(episodes, tmp_path: Path) -> None:
    spec = {"image_size": 32, "frames": 8, "noise": [0.0], "seed": 0, "max_steps": 100, "tag": "test"}
    dirs = build_cache(episodes, _sim, tmp_path, spec, shard_episodes=1, progress=False)
    assert len(dirs) == 2 and all((d / "done").is_file() for d in dirs)
    frames, samples = load_shards(dirs, 32)
    n = sum(len(merge_primitives(e.gt_actions)) for e in episodes)
    assert len(samples["kind"]) == n and set(samples["shard"]) == {0, 1}
    assert samples["frames"].max() < max(len(f) for f in frames)
    stamp = (dirs[1] / "frames.u8").stat().st_mtime_ns
    (dirs[0] / "done").unlink()  # an interrupted build: shard 0 is redone, shard 1 is kept
    build_cache(episodes, _sim, tmp_path, spec, shard_episodes=1, progress=False)
    assert (dirs[1] / "frames.u8").stat().st_mtime_ns == stamp and (dirs[0] / "done").is_file()


def test_forked_render_workers_write_the_same_cache(episodes, tmp_path: Path) -> None:
    spec = {"image_size": 32, "frames": 8, "noise": [0.0, 0.5], "seed": 0, "max_steps": 60, "tag": "workers"}
    sim = partial(DiscreteSim, DATA / "scenes", SimConfig(width=48, height=48, shortest_path_sensor=True))
    one = build_cache(episodes, sim, tmp_path / "a", spec, shard_episodes=1, progress=False)
    two = build_cache(episodes, sim, tmp_path / "b", spec, shard_episodes=1, progress=False, workers=2)
    assert len(one) == len(two) == 4
    for a, b in zip(one, two, strict=True):
        assert (a / "frames.u8").read_bytes() == (b / "frames.u8").read_bytes()
        sa, sb = np.load(a / "samples.npz"), np.load(b / "samples.npz")
        assert all(np.array_equal(sa[k], sb[k]) for k in sa.files)


@pytest.mark.parametrize(
    ("damage", "why"),
    [
        (lambda d: (d / "frames.u8").write_bytes((d / "frames.u8").read_bytes()[:-100]), "holds"),
        (lambda d: (d / "frames.u8").write_bytes((d / "frames.u8").read_bytes()[: 32 * 32 * 3 * 2]), "holds"),
        (lambda d: (d / "samples.npz").write_text("garbage"), "unreadable"),
        (lambda d: (d / "frames.u8").unlink(), "unreadable"),
        (lambda d: (d / "done").write_text('{"frames": 1}'), "unreadable"),
    ],
    ids=["cut-bytes", "cut-whole-frames", "samples-garbage", "no-frames", "done-garbage"],
)
def test_a_damaged_shard_is_one_error_naming_the_cache(episodes, tmp_path: Path, damage, why) -> None:
    from spikevla_cli.errors import SpikevlaError

    spec = {"image_size": 32, "frames": 8, "noise": [0.0], "seed": 0, "max_steps": 100, "tag": "damaged"}
    dirs = build_cache(episodes[:1], _sim, tmp_path, spec, shard_episodes=1, progress=False)
    load_shards(dirs, 32)  # intact: loads
    damage(dirs[0])
    with pytest.raises(SpikevlaError, match=rf"^data\.cache_dir={tmp_path}: SFT cache shard .*{why}.*delete"):
        load_shards(dirs, 32)
