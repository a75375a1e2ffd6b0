"""Procedural single-floor houses: rooms on a grid, doorways, coloured furniture landmarks.

A :class:`House` is plain geometry in *plan coordinates* ``(u, v)`` metres, which are MuJoCo's world ``x, y``
(z up). The dataset stores positions in Habitat's frame (y up, agent forward = -Z); :mod:`spikevla_cli.vln.frames`
converts (``u = x_h``, ``v = -z_h``). Every obstacle is an axis-aligned box or a vertical cylinder, so collision
checks are exact (:mod:`spikevla_cli.vln.navgrid`) and the same geometry is written as an MJCF scene for rendering
(:mod:`spikevla_cli.vln.scene_xml`). Generation is deterministic in ``(scene index, seed)``.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from spikevla_cli.errors import SpikevlaError

ROOM_TYPES = (
    "living room", "kitchen", "bedroom", "bathroom", "dining room",
    "office", "hallway", "laundry room", "playroom",
)  # fmt: skip
# Floor colours per room type: distinct enough that a camera can tell rooms apart.
FLOOR_RGB = {
    "living room": (0.62, 0.48, 0.33), "kitchen": (0.80, 0.80, 0.74), "bedroom": (0.45, 0.36, 0.52),
    "bathroom": (0.60, 0.78, 0.82), "dining room": (0.55, 0.30, 0.22), "office": (0.40, 0.42, 0.46),
    "hallway": (0.72, 0.66, 0.50), "laundry room": (0.86, 0.86, 0.90), "playroom": (0.46, 0.62, 0.38),
}  # fmt: skip
COLOURS = {
    "red": (0.85, 0.12, 0.10), "green": (0.12, 0.62, 0.20), "blue": (0.12, 0.25, 0.85),
    "yellow": (0.95, 0.85, 0.10), "white": (0.96, 0.96, 0.96), "black": (0.06, 0.06, 0.06),
    "orange": (0.98, 0.50, 0.05), "purple": (0.50, 0.15, 0.65), "pink": (0.98, 0.55, 0.70),
}  # fmt: skip
# type -> (shape, footprint length along the wall, depth, height); sizes in metres, full extents.
FURNITURE = {
    "sofa": ("box", 1.9, 0.85, 0.8), "table": ("box", 1.3, 0.8, 0.75), "bed": ("box", 2.0, 1.5, 0.6),
    "bookshelf": ("box", 1.2, 0.4, 1.9), "cabinet": ("box", 1.0, 0.5, 1.0), "armchair": ("box", 0.9, 0.9, 0.9),
    "desk": ("box", 1.2, 0.6, 0.75), "dresser": ("box", 1.0, 0.5, 1.2), "plant": ("cylinder", 0.6, 0.6, 1.3),
    "lamp": ("cylinder", 0.4, 0.4, 1.7), "barrel": ("cylinder", 0.7, 0.7, 0.9), "fridge": ("box", 0.8, 0.7, 1.8),
}  # fmt: skip
WALL_T = 0.1  # wall thickness (m)
WALL_H = 2.5  # wall height (m); the R2R agent's camera sits at 1.25 m
DOOR_W = 1.0  # doorway width (m); leaves 0.8 m free for the 0.1 m-radius R2R agent


@dataclass
class Room:
    name: str  # unique per house, e.g. "kitchen"
    bounds: tuple[float, float, float, float]  # (u0, v0, u1, v1) inner area without walls


@dataclass
class Obstacle:
    """An axis-aligned box (``size`` = half extents u, v, z) or a cylinder (``size[0]`` = radius)."""

    name: str
    shape: str  # "box" | "cylinder"
    center: tuple[float, float]
    size: tuple[float, float, float]
    rgb: tuple[float, float, float]
    kind: str = "wall"  # "wall" or a FURNITURE type
    colour: str = ""
    room: str = ""
    facing: float = 0.0  # plan-frame direction (rad) the furniture's front faces (away from its wall)


@dataclass
class House:
    scene: str
    rooms: list[Room]
    obstacles: list[Obstacle]
    doors: list[tuple[float, float]] = field(default_factory=list)  # door centres
    extent: tuple[float, float] = (0.0, 0.0)  # (width u, depth v) of the outer shell

    @property
    def landmarks(self) -> list[Obstacle]:
        return [o for o in self.obstacles if o.kind != "wall"]

    def room_at(self, u: float, v: float) -> str:
        """Room containing the point, or the nearest room (doorways lie between two rooms)."""
        best, best_d = self.rooms[0].name, np.inf
        for r in self.rooms:
            du = max(r.bounds[0] - u, 0.0, u - r.bounds[2])
            dv = max(r.bounds[1] - v, 0.0, v - r.bounds[3])
            if du * du + dv * dv < best_d:
                best, best_d = r.name, du * du + dv * dv
        return best

    def to_json(self) -> str:
        return json.dumps(asdict(self), indent=1)

    @staticmethod
    def from_json(text: str, source: str = "<house>") -> House:
        try:
            d = json.loads(text)
            return House(
                scene=d["scene"],
                rooms=[Room(r["name"], tuple(r["bounds"])) for r in d["rooms"]],
                obstacles=[
                    Obstacle(
                        **{
                            **o,
                            "center": tuple(o["center"]),
                            "size": tuple(o["size"]),
                            "rgb": tuple(o["rgb"]),
                        }
                    )
                    for o in d["obstacles"]
                ],
                doors=[tuple(p) for p in d.get("doors", [])],
                extent=tuple(d["extent"]),
            )
        except (KeyError, TypeError, ValueError) as e:
            raise SpikevlaError(f"{source}: malformed house layout ({type(e).__name__}: {e})") from e

    @staticmethod
    def load(path: str | Path) -> House:
        path = Path(path)
        if not path.is_file():
            raise SpikevlaError(f"{path}: scene layout not found")
        return House.from_json(path.read_text(), str(path))


def _wall(name: str, u0: float, v0: float, u1: float, v1: float) -> Obstacle:
    """A wall segment from (u0, v0) to (u1, v1) (axis-aligned), thickness WALL_T, centred on the segment."""
    cu, cv = (u0 + u1) / 2, (v0 + v1) / 2
    hu, hv = abs(u1 - u0) / 2 + WALL_T / 2, abs(v1 - v0) / 2 + WALL_T / 2
    return Obstacle(name, "box", (cu, cv), (hu, hv, WALL_H / 2), (0.88, 0.86, 0.80))


def generate_house(
    index: int, seed: int = 0, rows: tuple[int, int] = (2, 3), cols: tuple[int, int] = (2, 3)
) -> House:
    """Deterministic house ``house_{index:03d}``: a rows x cols room grid, a spanning tree of doors plus extras.

    Rooms are 3.0-4.6 m on a side; every room gets 1-3 furniture pieces against its walls, each a unique
    (colour, type) pair in the house so that instructions naming them are unambiguous.
    """
    rng = np.random.default_rng([seed, index, 7411])
    nr, nc = int(rng.integers(rows[0], rows[1] + 1)), int(rng.integers(cols[0], cols[1] + 1))
    widths, depths = rng.uniform(3.0, 4.6, nc), rng.uniform(3.0, 4.6, nr)
    xs, ys = np.concatenate([[0.0], np.cumsum(widths)]), np.concatenate([[0.0], np.cumsum(depths)])
    types = [ROOM_TYPES[i] for i in rng.permutation(len(ROOM_TYPES))[: nr * nc]]
    rooms = {}
    for r in range(nr):
        for c in range(nc):
            h = WALL_T / 2
            rooms[(r, c)] = Room(types[r * nc + c], (xs[c] + h, ys[r] + h, xs[c + 1] - h, ys[r + 1] - h))
    # doors: random spanning tree over the room grid (randomised DFS) plus ~30% of the remaining adjacencies
    edges = [((r, c), (r, c + 1)) for r in range(nr) for c in range(nc - 1)]
    edges += [((r, c), (r + 1, c)) for r in range(nr - 1) for c in range(nc)]
    parent = {k: k for k in rooms}

    def find(k):
        while parent[k] != k:
            k = parent[k]
        return k

    door_edges = []
    for i in rng.permutation(len(edges)):
        a, b = edges[i]
        if find(a) != find(b):
            parent[find(a)] = find(b)
            door_edges.append(edges[i])
        elif rng.random() < 0.3:
            door_edges.append(edges[i])
    gaps_v: dict[tuple[int, int], list[float]] = {}  # vertical line (between col c and c+1) in row r
    gaps_h: dict[tuple[int, int], list[float]] = {}  # horizontal line (between row r and r+1) in col c
    doors = []
    for a, b in door_edges:
        if a[0] == b[0]:  # side by side: gap on the vertical line x = xs[c+1]
            lo, hi = ys[a[0]], ys[a[0] + 1]
            g = float(rng.uniform(lo + 0.5 + DOOR_W / 2, hi - 0.5 - DOOR_W / 2))
            gaps_v.setdefault((a[0], a[1]), []).append(g)
            doors.append((float(xs[a[1] + 1]), g))
        else:
            lo, hi = xs[a[1]], xs[a[1] + 1]
            g = float(rng.uniform(lo + 0.5 + DOOR_W / 2, hi - 0.5 - DOOR_W / 2))
            gaps_h.setdefault((a[0], a[1]), []).append(g)
            doors.append((g, float(ys[a[0] + 1])))
    obstacles: list[Obstacle] = []
    W, D = float(xs[-1]), float(ys[-1])
    obstacles += [_wall("wall_s", 0, 0, W, 0), _wall("wall_n", 0, D, W, D)]
    obstacles += [_wall("wall_w", 0, 0, 0, D), _wall("wall_e", W, 0, W, D)]
    for r in range(nr):
        for c in range(nc - 1):
            obstacles += _pieces(
                f"wall_v{r}{c}", float(xs[c + 1]), ys[r], ys[r + 1], gaps_v.get((r, c), []), True
            )
    for r in range(nr - 1):
        for c in range(nc):
            obstacles += _pieces(
                f"wall_h{r}{c}", float(ys[r + 1]), xs[c], xs[c + 1], gaps_h.get((r, c), []), False
            )
    pairs = [(col, kind) for col in COLOURS for kind in FURNITURE]
    order = rng.permutation(len(pairs))
    used = 0
    for room in rooms.values():
        placed: list[Obstacle] = []
        for _ in range(int(rng.integers(1, 4))):
            for _try in range(12):
                colour, kind = pairs[order[used % len(pairs)]]
                ob = _place(rng, room, colour, kind, doors, placed)
                if ob is not None:
                    used += 1
                    placed.append(ob)
                    break
                used += 1
        obstacles += placed
    return House(f"house_{index:03d}", list(rooms.values()), obstacles, doors, (W, D))


def _pieces(
    prefix: str, fixed: float, lo: float, hi: float, gaps: list[float], vertical: bool
) -> list[Obstacle]:
    out, start = [], float(lo)
    for k, g in enumerate(sorted(gaps)):
        out += _seg(f"{prefix}_{k}", fixed, start, g - DOOR_W / 2, vertical)
        start = g + DOOR_W / 2
    return out + _seg(f"{prefix}_{len(gaps)}", fixed, start, float(hi), vertical)


def _seg(name: str, fixed: float, a: float, b: float, vertical: bool) -> list[Obstacle]:
    if b - a < 1e-6:
        return []
    return [_wall(name, fixed, a, fixed, b) if vertical else _wall(name, a, fixed, b, fixed)]


def _place(rng, room: Room, colour: str, kind: str, doors, placed: list[Obstacle]) -> Obstacle | None:
    """Furniture against a random wall of ``room``; None if it would block a door or touch another piece."""
    shape, length, depth, height = FURNITURE[kind]
    u0, v0, u1, v1 = room.bounds
    side = int(rng.integers(4))
    gap = 0.05  # clearance to the wall
    if side in (0, 1):  # along the south/north wall: length spans u
        hu, hv = length / 2, depth / 2
        if u1 - u0 < 2 * hu + 0.2:
            return None
        cu = float(rng.uniform(u0 + hu + 0.1, u1 - hu - 0.1))
        cv = v0 + gap + hv if side == 0 else v1 - gap - hv
    else:
        hu, hv = depth / 2, length / 2
        if v1 - v0 < 2 * hv + 0.2:
            return None
        cv = float(rng.uniform(v0 + hv + 0.1, v1 - hv - 0.1))
        cu = u0 + gap + hu if side == 2 else u1 - gap - hu
    # keep a 1.3 m clear square in front of every door, and 0.7 m between pieces so corridors stay open
    for du, dv in doors:
        if abs(du - cu) < hu + 1.3 and abs(dv - cv) < hv + 1.3:
            return None
    for p in placed:
        if abs(p.center[0] - cu) < hu + p.size[0] + 0.7 and abs(p.center[1] - cv) < hv + p.size[1] + 0.7:
            return None
    size = (hu, hv, height / 2) if shape == "box" else (min(hu, hv), min(hu, hv), height / 2)
    facing = (math.pi / 2, -math.pi / 2, 0.0, math.pi)[side]  # south wall -> faces +v, north -> -v, ...
    return Obstacle(
        f"{colour} {kind}", shape, (cu, cv), size, COLOURS[colour], kind, colour, room.name, facing
    )
