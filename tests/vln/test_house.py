"""Procedural houses: size, corridors, connectivity, unique names by construction, every scene loads in MuJoCo."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from spikevla_cli.vln.embedded.catalogue import HALLWAY
from spikevla_cli.vln.embedded.geodesic import VisGraph
from spikevla_cli.vln.embedded.house import House, generate_house
from spikevla_cli.vln.embedded.scene_xml import house_mjcf, write_textures


def _load_all(n: int, tmp_path, start: int = 0) -> None:
    tex = write_textures(tmp_path)
    for i in range(start, start + n):
        h = generate_house(i)
        names = [o.name for o in h.obstacles] + [r.name for r in h.rooms]
        assert len(names) == len(set(names)), h.scene
        xml = tex.parent / h.scene / f"{h.scene}.xml"
        xml.parent.mkdir(parents=True, exist_ok=True)
        xml.write_text(house_mjcf(h))
        m = mujoco.MjModel.from_xml_path(str(xml))  # raises on a repeated name or a bad attribute
        assert m.nbody == 2 + len(h.rooms) + len(h.landmarks)  # world, walls, rooms, one body per piece
        assert House.from_json(h.to_json()).to_json() == h.to_json()


def test_houses_load_as_scenes(tmp_path) -> None:
    _load_all(2, tmp_path)
    _load_all(1, tmp_path, start=1000)  # the val_unseen range


@pytest.mark.slow
def test_three_hundred_houses_load_as_scenes(tmp_path) -> None:
    _load_all(300, tmp_path)


def test_houses_have_corridors_many_rooms_and_repeated_furniture() -> None:
    for i in range(8):
        h = generate_house(i)
        kinds = [r.kind for r in h.rooms]
        assert kinds.count(HALLWAY) == 1 and len(h.rooms) - 1 >= 8, kinds
        lm = h.landmarks
        assert len(lm) >= 2 * (len(h.rooms) - 1)
        by_kind: dict[str, int] = {}
        for o in lm:
            by_kind[o.kind] = by_kind.get(o.kind, 0) + 1
        assert max(by_kind.values()) >= 2  # several instances of a kind: colour/room words disambiguate
        for r in h.rooms:  # (colour, kind) is unique within a room
            here = [(o.colour, o.kind) for o in lm if o.room == r.name]
            assert len(here) == len(set(here))


def test_every_room_is_reachable_from_the_hallway() -> None:
    for i in (0, 5, 1003):
        h = generate_house(i)
        g = VisGraph(h, 0.1)
        hall = next(r for r in h.rooms if r.kind == HALLWAY)
        src = np.array([(hall.bounds[0] + hall.bounds[2]) / 2, (hall.bounds[1] + hall.bounds[3]) / 2])
        for r in h.rooms:
            c = np.array([(r.bounds[0] + r.bounds[2]) / 2, (r.bounds[1] + r.bounds[3]) / 2])
            pts = [c + d for d in ([0, 0], [0.8, 0], [-0.8, 0], [0, 0.8], [0, -0.8])]
            p = next(p for p in pts if g.navigable(p[None])[0])
            assert math.isfinite(g.geodesic(src, p)), (h.scene, r.name)


def test_generation_is_deterministic() -> None:
    assert generate_house(7).to_json() == generate_house(7).to_json()
    assert generate_house(7).to_json() != generate_house(8).to_json()
