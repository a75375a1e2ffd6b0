"""Procedural single-floor houses: a corridor spine with rows of rooms, doorways, furniture landmarks.

A :class:`House` is plain geometry in *plan coordinates* ``(u, v)`` metres, which are MuJoCo's world ``x, y``
(z up). The dataset stores positions in Habitat's frame (y up, agent forward = -Z); :mod:`spikevla_cli.vln.frames`
converts (``u = x_h``, ``v = -z_h``). Every obstacle is an axis-aligned box or a vertical cylinder, so collision
and shortest paths are exact (:mod:`.geodesic`) and the same geometry is written as an MJCF scene
(:mod:`.scene_xml`). Generation is deterministic in ``(house index, seed)``.

Layout (R2R houses are 8-20 rooms joined by hallways): a hallway of 1.8-2.2 m runs across the house; a row of
rooms lies on each side of it and, in most houses, a second row behind one or both, reached through its rooms.
Every room touching the hallway opens onto it; extra doors join neighbours. Every obstacle and room gets a
name made from its index, so names are unique by construction; what instructions say ("the red sofa in the
kitchen") is built from ``colour``, ``kind`` and the room's ``kind``.
"""

from __future__ import annotations

import math

import numpy as np

from spikevla_cli.vln.embedded.catalogue import (
    COLOURS,
    FURNITURE,
    HALLWAY,
    ROOM_FURNITURE,
    ROOM_KINDS,
    WALL_PAINTS,
    floor_material,
)
from spikevla_cli.vln.embedded.layout import DOOR_H, DOOR_W, WALL_H, WALL_T, Door, House, Obstacle, Room

__all__ = ["DOOR_H", "DOOR_W", "WALL_H", "WALL_T", "Door", "House", "Obstacle", "Room", "generate_house"]


def _wall(name: str, u0: float, v0: float, u1: float, v1: float) -> Obstacle:
    """A wall segment from (u0, v0) to (u1, v1) (axis-aligned), thickness WALL_T, centred on the segment."""
    cu, cv = (u0 + u1) / 2, (v0 + v1) / 2
    hu, hv = abs(u1 - u0) / 2 + WALL_T / 2, abs(v1 - v0) / 2 + WALL_T / 2
    return Obstacle(name, "box", (cu, cv), (hu, hv, WALL_H / 2), (0.9, 0.89, 0.86))


def _split(rng: np.random.Generator, total: float, lo: float, hi: float) -> list[float]:
    """Cut ``total`` metres into widths in ``[lo, hi]`` (as many as fit, randomly sized)."""
    n = max(1, int(round(total / rng.uniform(lo, hi))))
    while n > 1 and total / n < lo:
        n -= 1
    w = rng.uniform(0.8, 1.2, n)
    return list(w / w.sum() * total)


def _layout(rng: np.random.Generator) -> tuple[float, list[tuple[float, float, bool]], list[list[float]]]:
    """Width, bands ``(v0, v1, is_hallway)`` from south to north, and the u cuts of each band's rooms."""
    W = float(rng.uniform(18.0, 24.0))
    depths, hall = [rng.uniform(4.0, 5.4), rng.uniform(1.8, 2.2), rng.uniform(4.0, 5.4)], 1
    if rng.random() < 0.5:  # a second row behind the southern one
        depths.insert(0, rng.uniform(3.8, 5.0))
        hall = 2
    if rng.random() < 0.85:  # a second row behind the northern one
        depths.append(rng.uniform(3.8, 5.0))
    bands, v = [], 0.0
    for k, d in enumerate(depths):
        bands.append((v, v + float(d), k == hall))
        v += float(d)
    cuts = []
    for _, _, is_hall in bands:
        cuts.append(
            [0.0, W] if is_hall else list(np.concatenate([[0.0], np.cumsum(_split(rng, W, 3.9, 5.6))]))
        )
    return W, bands, cuts


def generate_house(index: int, seed: int = 0) -> House:
    """Deterministic house ``house_{index:04d}``: 10-21 rooms around a hallway, 2-4 furniture pieces per room."""
    rng = np.random.default_rng([seed, index, 7411])
    W, bands, cuts = _layout(rng)
    D = bands[-1][1]
    h = WALL_T / 2
    rooms: list[Room] = []
    grid: dict[tuple[int, int], Room] = {}  # (band, column) -> room
    paints = list(rng.permutation(len(WALL_PAINTS)))
    kinds = _room_kinds(rng, sum(len(c) - 1 for b, c in zip(bands, cuts, strict=True) if not b[2]))
    for b, ((v0, v1, hall), cu) in enumerate(zip(bands, cuts, strict=True)):
        for c in range(len(cu) - 1):
            kind = HALLWAY if hall else kinds.pop()
            paint = WALL_PAINTS[paints[len(rooms) % len(paints)]][0]
            r = Room(f"room_{len(rooms):02d}", (cu[c] + h, v0 + h, cu[c + 1] - h, v1 - h), kind, paint)
            r.floor = floor_material(kind, rng)
            rooms.append(r)
            grid[(b, c)] = r
    doors: list[Door] = []
    gaps_h: dict[int, list[float]] = {}  # horizontal line between band b-1 and b -> door u's
    gaps_v: dict[tuple[int, int], list[float]] = {}  # (band, cut index) -> door v's
    hall_band = next(b for b, band in enumerate(bands) if band[2])

    def door_h(b: int, ra: Room, rb: Room) -> None:  # on the line v = bands[b][0]
        lo, hi = max(ra.bounds[0], rb.bounds[0]) + 0.5, min(ra.bounds[2], rb.bounds[2]) - 0.5
        if hi - lo < DOOR_W:
            return
        u = float(rng.uniform(lo + DOOR_W / 2, hi - DOOR_W / 2))
        if any(abs(u - g) < DOOR_W + 0.6 for g in gaps_h.get(b, [])):
            return
        gaps_h.setdefault(b, []).append(u)
        doors.append(Door((u, bands[b][0]), True, (ra.name, rb.name)))

    def door_v(b: int, c: int) -> None:  # between columns c-1 and c of band b
        ra, rb = grid[(b, c - 1)], grid[(b, c)]
        v0, v1 = bands[b][0] + h + 0.5, bands[b][1] - h - 0.5
        v = float(rng.uniform(v0 + DOOR_W / 2, v1 - DOOR_W / 2))
        gaps_v.setdefault((b, c), []).append(v)
        doors.append(Door((cuts[b][c], v), False, (ra.name, rb.name)))

    for b in (hall_band - 1, hall_band + 1):  # every room beside the hallway opens onto it
        line = max(b, hall_band)
        for c in range(len(cuts[b]) - 1):
            door_h(line, grid[(b, c)], grid[(hall_band, 0)])
    far = [(b, b - 1, b) for b in range(hall_band + 2, len(bands))]  # (band, near band, door line)
    far += [(b, b + 1, b + 1) for b in range(hall_band - 2, -1, -1)]
    for b, nb, line in far:  # a far room opens onto an overlapping near room
        for c in range(len(cuts[b]) - 1):
            r = grid[(b, c)]
            near = [grid[(nb, k)] for k in range(len(cuts[nb]) - 1)]
            over = [
                n
                for n in near
                if min(n.bounds[2], r.bounds[2]) - max(n.bounds[0], r.bounds[0]) > DOOR_W + 1.2
            ]
            n0 = len(doors)
            for n in rng.permutation(len(over)):
                door_h(line, r, over[int(n)])
                if len(doors) > n0:
                    break
            if len(doors) == n0:  # no overlap wide enough: join the western neighbour instead
                door_v(b, c if c > 0 else 1)
    for b, band in enumerate(bands):  # extra doors between neighbours
        if band[2]:
            continue
        for c in range(1, len(cuts[b]) - 1):
            if rng.random() < 0.35 and (b, c) not in gaps_v:
                door_v(b, c)
    for _ in range(12):  # a far room left unreachable (no wide overlap) opens onto a reachable neighbour
        seen, todo = {grid[(hall_band, 0)].name}, [grid[(hall_band, 0)].name]
        while todo:
            a = todo.pop()
            for d in doors:
                for x, y in (d.rooms, d.rooms[::-1]):
                    if x == a and y not in seen:
                        seen.add(y)
                        todo.append(y)
        lost = [(b, c) for (b, c), r in grid.items() if r.name not in seen]
        if not lost:
            break
        b, c = lost[0]
        if c + 1 < len(cuts[b]) - 1 and grid[(b, c + 1)].name in seen and (b, c + 1) not in gaps_v:
            door_v(b, c + 1)
        elif c > 0 and (b, c) not in gaps_v:
            door_v(b, c)
        else:
            door_v(b, c + 1)
    obstacles = [_wall("wall_s", 0, 0, W, 0), _wall("wall_n", 0, D, W, D)]
    obstacles += [_wall("wall_w", 0, 0, 0, D), _wall("wall_e", W, 0, W, D)]
    for b in range(1, len(bands)):
        obstacles += _pieces(f"wall_h{b}", bands[b][0], 0.0, W, gaps_h.get(b, []), False)
    for b, band in enumerate(bands):
        for c in range(1, len(cuts[b]) - 1):
            obstacles += _pieces(f"wall_v{b}_{c}", cuts[b][c], band[0], band[1], gaps_v.get((b, c), []), True)
    house = House(f"house_{index:04d}", rooms, obstacles, doors, (W, D))
    _furnish(house, rng)
    return house


def _room_kinds(rng: np.random.Generator, n: int) -> list[str]:
    """Room kinds for ``n`` rooms: one living room and kitchen, the rest drawn with repeats (bedrooms...)."""
    names = [k for k, _ in ROOM_KINDS]
    p = np.array([w for _, w in ROOM_KINDS], dtype=float)
    out = ["living room", "kitchen"] + [
        names[i] for i in rng.choice(len(names), size=max(0, n - 2), p=p / p.sum())
    ]
    return [out[i] for i in rng.permutation(len(out))][:n]


def _pieces(
    prefix: str, fixed: float, lo: float, hi: float, gaps: list[float], vertical: bool
) -> list[Obstacle]:
    out, start = [], float(lo)
    for g in sorted(gaps):
        out += _seg(f"{prefix}_{len(out)}", fixed, start, g - DOOR_W / 2, vertical)
        start = g + DOOR_W / 2
    return out + _seg(f"{prefix}_{len(out)}", fixed, start, float(hi), vertical)


def _seg(name: str, fixed: float, a: float, b: float, vertical: bool) -> list[Obstacle]:
    if b - a < 1e-6:
        return []
    return [_wall(name, fixed, a, fixed, b) if vertical else _wall(name, a, fixed, b, fixed)]


def _furnish(house: House, rng: np.random.Generator) -> None:
    """2-4 pieces per room (1-2 small ones in the hallway), (colour, kind) unique within a room."""
    centres = [d.pos for d in house.doors]
    for room in house.rooms:
        kinds = ROOM_FURNITURE[room.kind]
        area = (room.bounds[2] - room.bounds[0]) * (room.bounds[3] - room.bounds[1])
        want = int(rng.integers(1, 3)) if room.kind == HALLWAY else int(rng.integers(2, 4)) + (area > 24)
        placed: list[Obstacle] = []
        for _ in range(6 * want):
            if len(placed) >= want:
                break
            kind = kinds[int(rng.integers(len(kinds)))]
            colour = COLOURS[int(rng.integers(len(COLOURS)))][0]
            if any(p.kind == kind and p.colour == colour for p in placed):
                continue
            ob = _place(
                rng, room, colour, kind, centres, placed, f"lm_{len(house.obstacles) + len(placed):03d}"
            )
            if ob is not None:
                placed.append(ob)
        house.obstacles += placed


def _place(
    rng: np.random.Generator,
    room: Room,
    colour: str,
    kind: str,
    doors: list[tuple[float, float]],
    placed: list[Obstacle],
    name: str,
) -> Obstacle | None:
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
    if min(u1 - u0 - 2 * hu, v1 - v0 - 2 * hv) < 1.0:  # keep 1 m of floor beside it (hallways)
        return None
    # keep a 1.2 m clear square in front of every door, and 0.7 m between pieces so passages stay open
    for du, dv in doors:
        if abs(du - cu) < hu + 1.2 and abs(dv - cv) < hv + 1.2:
            return None
    for p in placed:
        if abs(p.center[0] - cu) < hu + p.size[0] + 0.7 and abs(p.center[1] - cv) < hv + p.size[1] + 0.7:
            return None
    size = (hu, hv, height / 2) if shape == "box" else (min(hu, hv), min(hu, hv), height / 2)
    facing = (math.pi / 2, -math.pi / 2, 0.0, math.pi)[side]  # south wall -> faces +v, north -> -v, ...
    rgb = dict(COLOURS)[colour]
    return Obstacle(name, shape, (cu, cv), size, rgb, kind, colour, room.name, facing)
