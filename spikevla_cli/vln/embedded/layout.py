"""Plain geometry of a house: rooms, doors, obstacles (boxes and cylinders), as stored in ``house_XXXX.json``.

Plan coordinates ``(u, v)`` metres are MuJoCo's world ``x, y`` (z up); :mod:`spikevla_cli.vln.frames` converts
to Habitat's frame. Generation lives in :mod:`.house`.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from spikevla_cli.errors import SpikevlaError

WALL_T = 0.1  # wall thickness (m)
WALL_H = 2.5  # wall height (m); the R2R agent's camera sits at 1.25 m
DOOR_W = 1.0  # doorway width (m); leaves 0.8 m free for the 0.1 m-radius R2R agent
DOOR_H = 2.1  # doorway height (m): a lintel fills the wall above


@dataclass
class Room:
    name: str  # unique per house: "room_03"
    bounds: tuple[float, float, float, float]  # (u0, v0, u1, v1) inner area without walls
    kind: str = "room"  # "kitchen", "bedroom", "hallway", ...
    paint: str = "cream"  # wall paint name (catalogue.WALL_PAINTS)
    floor: str = "wood"  # floor material (catalogue.FLOOR_MATERIALS)


@dataclass
class Obstacle:
    """An axis-aligned box (``size`` = half extents u, v, z) or a cylinder (``size[0]`` = radius)."""

    name: str  # unique per house: "wall_h1_0", "lm_07"
    shape: str  # "box" | "cylinder"
    center: tuple[float, float]
    size: tuple[float, float, float]
    rgb: tuple[float, float, float]
    kind: str = "wall"  # "wall" or a FURNITURE kind
    colour: str = ""
    room: str = ""  # Room.name
    facing: float = 0.0  # plan-frame direction (rad) the furniture's front faces (away from its wall)

    @property
    def label(self) -> str:
        """What a person calls it: ``"red sofa"``."""
        return f"{self.colour} {self.kind}".strip()


@dataclass
class Door:
    pos: tuple[float, float]  # centre of the opening
    horizontal: bool  # on a wall along u (people walk through it along v)
    rooms: tuple[str, str]  # the two Room.names it joins


@dataclass
class House:
    scene: str
    rooms: list[Room]
    obstacles: list[Obstacle]
    doors: list[Door] = field(default_factory=list)
    extent: tuple[float, float] = (0.0, 0.0)  # (width u, depth v) of the outer shell

    @property
    def landmarks(self) -> list[Obstacle]:
        return [o for o in self.obstacles if o.kind != "wall"]

    def room(self, name: str) -> Room:
        return next(r for r in self.rooms if r.name == name)

    def room_at(self, u: float, v: float) -> Room:
        """Room containing the point, or the nearest room (doorways lie between two rooms)."""
        best, best_d = self.rooms[0], np.inf
        for r in self.rooms:
            du = max(r.bounds[0] - u, 0.0, u - r.bounds[2])
            dv = max(r.bounds[1] - v, 0.0, v - r.bounds[3])
            if du * du + dv * dv < best_d:
                best, best_d = r, du * du + dv * dv
        return best

    def to_json(self) -> str:
        return json.dumps(_rounded(asdict(self)), separators=(",", ":"))

    @staticmethod
    def from_json(text: str, source: str = "<house>") -> House:
        try:
            d = json.loads(text)
            return House(
                scene=d["scene"],
                rooms=[Room(**{**r, "bounds": tuple(r["bounds"])}) for r in d["rooms"]],
                obstacles=[
                    Obstacle(**{**o, "center": tuple(o["center"]), "size": tuple(o["size"]), "rgb": tuple(o["rgb"])})
                    for o in d["obstacles"]
                ],
                doors=[Door(tuple(x["pos"]), bool(x["horizontal"]), tuple(x["rooms"])) for x in d.get("doors", [])],
                extent=tuple(d["extent"]),
            )  # fmt: skip
        except (KeyError, TypeError, ValueError, AttributeError) as e:
            raise SpikevlaError(f"{source}: malformed house layout ({type(e).__name__}: {e})") from e

    @staticmethod
    def load(path: str | Path) -> House:
        path = Path(path)
        if not path.is_file():
            raise SpikevlaError(f"{path}: scene layout not found")
        return House.from_json(path.read_text(), str(path))


def _rounded(x: Any) -> Any:
    """Floats rounded to mm (compact, platform-independent JSON); the geometry is defined by the rounded values."""
    if isinstance(x, float):
        return round(x, 4)
    if isinstance(x, (list, tuple)):
        return [_rounded(y) for y in x]
    if isinstance(x, dict):
        return {k: _rounded(v) for k, v in x.items()}
    return x
