"""Discrete simulator: VLN-CE motion (0.25 m, 15 deg, sliding), rendering, shortest-path sensor."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vln.dataset import load_r2r, parse_episode
from spikevla_cli.vln.embedded.generate import write_scene
from spikevla_cli.vln.embedded.house import House, Obstacle, Room
from spikevla_cli.vln.embedded.sim import DiscreteSim, SimConfig
from spikevla_cli.vln.frames import yaw_to_quat


@pytest.fixture
def box_sim(tmp_path: Path) -> DiscreteSim:
    obs = [
        Obstacle("s", "box", (3, 0), (3.05, 0.05, 1.25), (1, 1, 1)), Obstacle("n", "box", (3, 4), (3.05, 0.05, 1.25), (1, 1, 1)),
        Obstacle("w", "box", (0, 2), (0.05, 2.05, 1.25), (1, 1, 1)), Obstacle("e", "box", (6, 2), (0.05, 2.05, 1.25), (1, 1, 1)),
        Obstacle("red table", "box", (4.5, 2.0), (0.4, 0.4, 0.4), (0.9, 0.1, 0.1), "table", "red", "a"),
    ]  # fmt: skip
    write_scene(tmp_path, House("house_box", [Room("a", (0.05, 0.05, 5.95, 3.95))], obs, [], (6.0, 4.0)))
    return DiscreteSim(tmp_path, SimConfig(render=False))


def _episode(pos, yaw, goal=(5.0, 0.0, -3.5)):
    return parse_episode(
        {"episode_id": 1, "scene_id": "embedded/house_box/house_box.xml", "start_position": list(pos),
         "start_rotation": yaw_to_quat(yaw), "goals": [{"position": list(goal), "radius": 3.0}],
         "instruction": {"instruction_text": "go"}, "reference_path": []}, "mem")  # fmt: skip


def test_forward_and_turns_follow_habitat_conventions(box_sim: DiscreteSim) -> None:
    box_sim.reset(_episode([1.0, 0.0, -2.0], 0.0))  # identity rotation looks along -Z
    box_sim.step(1)
    assert box_sim.position == pytest.approx([1.0, 0.0, -2.25])
    box_sim.step(2)  # TURN_LEFT: +15 deg about +Y, forward now tilts towards -X
    assert box_sim.yaw == pytest.approx(math.radians(15))
    box_sim.step(1)
    assert box_sim.position == pytest.approx([1.0 - 0.25 * math.sin(math.radians(15)), 0.0,
                                             -2.25 - 0.25 * math.cos(math.radians(15))])  # fmt: skip
    box_sim.step(3)
    box_sim.step(3)
    assert box_sim.yaw == pytest.approx(math.radians(-15))
    pos = box_sim.position.copy()
    box_sim.step(0)
    assert box_sim.position == pytest.approx(pos) and not box_sim.collided
    with pytest.raises(SpikevlaError, match="action=7"):
        box_sim.step(7)


def test_sliding_along_a_wall_and_no_sliding(box_sim: DiscreteSim) -> None:
    # 0.2 m from the north wall (v = 3.95 inner face), heading 45 deg into it (towards +u, +v)
    start = [2.0, 0.0, -3.70]
    box_sim.reset(_episode(start, -math.pi / 4))
    box_sim.step(1)
    moved = box_sim.position - np.array(start)
    assert box_sim.collided
    assert -box_sim.position[2] <= 3.95 - 0.1 + 1e-9  # never closer than the radius
    assert moved[0] > 0.25 * math.cos(math.pi / 4) - 1e-6  # slid the full u component along the wall
    box_sim.cfg.allow_sliding = False
    box_sim.reset(_episode([2.0, 0.0, -3.84], -math.pi / 4))
    box_sim.step(1)
    assert box_sim.collided and box_sim.position[0] < 2.0 + 0.25 * math.cos(math.pi / 4) - 1e-3


def test_missing_scene_names_the_file(tmp_path: Path) -> None:
    sim = DiscreteSim(tmp_path, SimConfig(render=False))
    with pytest.raises(
        SpikevlaError, match=r"episode 1: scene_id=embedded/nope/nope.xml: scene file .*nope.xml not found"
    ):
        sim.reset(parse_episode({**_episode([0, 0, 0], 0).raw, "scene_id": "embedded/nope/nope.xml"}, "mem"))
    with pytest.raises(SpikevlaError, match=r"scene_id=mp3d/x/x.glb: .*need backend=habitat"):
        sim.reset(parse_episode({**_episode([0, 0, 0], 0).raw, "scene_id": "mp3d/x/x.glb"}, "mem"))
    for bad in ("embedded/../../../etc/x.xml", "/etc/x.xml"):  # a scene_id may not escape scenes_dir
        with pytest.raises(SpikevlaError, match=r"scene_id=.*path escapes its root"):
            sim.reset(parse_episode({**_episode([0, 0, 0], 0).raw, "scene_id": bad}, "mem"))


def test_render_shape_fov_and_content(tiny_bench: Path) -> None:
    eps, _ = load_r2r(tiny_bench, "val_unseen")
    sim = DiscreteSim(tiny_bench / "scenes", SimConfig(width=160, height=120, hfov=90))
    obs = sim.reset(eps[0])
    rgb = obs["rgb"]
    assert rgb.shape == (120, 160, 3) and rgb.dtype == np.uint8 and rgb.std() > 5
    scene = sim.scene
    fovy = math.radians(float(scene.model.cam_fovy[scene.cam]))
    assert 2 * math.atan(math.tan(fovy / 2) * 160 / 120) == pytest.approx(math.radians(90))
    sim.step(2)
    sim.step(2)
    assert np.abs(sim.observe()["rgb"].astype(int) - rgb.astype(int)).mean() > 3  # a turn changes the view
    sim.close()


def test_shortest_path_sensor_reaches_the_goal(tiny_bench: Path) -> None:
    eps, _ = load_r2r(tiny_bench, "val_unseen")
    sim = DiscreteSim(tiny_bench / "scenes", SimConfig(render=False))
    for ep in eps:
        obs = sim.reset(ep)
        for _ in range(500):
            a = obs["shortest_path_sensor"]
            obs = sim.step(a)
            if a == 0:
                break
        assert sim.geodesic_distance(sim.position, [ep.goal_position]) < 0.5  # VLN-CE's 0.5 m goal radius
