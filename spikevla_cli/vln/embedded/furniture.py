"""Visual parts of furniture landmarks: a sofa has a seat, a back and arms, a table a top and four legs, ...

The collision footprint stays the obstacle's box/cylinder (exact geometry, :mod:`navgrid`); these parts are what
the camera sees, so landmarks differ in shape as well as colour. Parts are given in a local frame (``a`` along the
furniture's length, ``b`` towards its front, ``z`` up from the floor) and returned in plan/world coordinates.
"""

from __future__ import annotations

import math

from spikevla_cli.vln.embedded.house import Obstacle

DARK = 0.55  # shade factor for trims (shelves, drawer lines, pots)
WOOD = (0.45, 0.30, 0.18)
WHITE = (0.92, 0.92, 0.90)

Part = tuple[str, tuple[float, float, float], tuple[float, float, float], tuple[float, float, float]]


def _shade(rgb: tuple[float, float, float], k: float = DARK):
    """A trim colour: darker for light colours, lighter for near-black ones (so it stays visible)."""
    if sum(rgb) / 3 < 0.2:
        return tuple(min(1.0, c + 0.35) for c in rgb)
    return tuple(c * k for c in rgb)


def _local(o: Obstacle) -> tuple[float, float, float]:
    """(half length along the wall, half depth towards the front, full height)."""
    hu, hv, hz = o.size
    along_u = abs(math.sin(o.facing)) > 0.5  # facing +-v: the length runs along u
    return (hu, hv, 2 * hz) if along_u else (hv, hu, 2 * hz)


def _box(
    a: float, b: float, z: float, ha: float, hb: float, hz: float, rgb: tuple[float, float, float]
) -> tuple:
    return ("box", (a, b, z), (ha, hb, hz), rgb)


def _parts_local(o: Obstacle) -> list[tuple]:
    la, lb, h = _local(o)
    c, k = o.rgb, o.kind
    if k in ("sofa", "armchair"):
        seat = 0.42
        return [_box(0, 0.05, seat / 2, la, lb - 0.05, seat / 2, c), _box(0, -lb + 0.1, h / 2, la, 0.1, h / 2, c),
                _box(-la + 0.08, 0.05, 0.3, 0.08, lb - 0.05, 0.3, _shade(c, 0.8)),
                _box(la - 0.08, 0.05, 0.3, 0.08, lb - 0.05, 0.3, _shade(c, 0.8))]  # fmt: skip
    if k == "desk":  # top on two side panels
        return [_box(0, 0, h - 0.025, la, lb, 0.025, c)] + [
            _box(sa * (la - 0.02), 0, (h - 0.05) / 2, 0.02, lb * 0.9, (h - 0.05) / 2, _shade(c)) for sa in (-1, 1)]  # fmt: skip
    if k == "table":
        legs = [_box(sa * (la - 0.06), sb * (lb - 0.06), (h - 0.05) / 2, 0.03, 0.03, (h - 0.05) / 2, _shade(c))
                for sa in (-1, 1) for sb in (-1, 1)]  # fmt: skip
        return [_box(0, 0, h - 0.025, la, lb, 0.025, c), *legs]
    if k == "bed":
        return [_box(0, 0.05, 0.22, la, lb - 0.05, 0.22, c), _box(0, -lb + 0.04, 0.5, la, 0.04, 0.5, WOOD),
                _box(0, -lb + 0.3, 0.5, la * 0.7, 0.15, 0.06, WHITE)]  # fmt: skip
    if k in ("bookshelf", "dresser", "cabinet", "fridge"):
        n = {"bookshelf": 4, "dresser": 3, "cabinet": 1, "fridge": 1}[k]
        trims = [
            _box(0, lb + 0.01, h * (i + 1) / (n + 1), la * 0.95, 0.012, 0.015, _shade(c)) for i in range(n)
        ]
        return [_box(0, 0, h / 2, la, lb, h / 2, c), *trims]
    if k == "plant":
        r = la
        return [("cylinder", (0, 0, 0.18), (r * 0.6, 0.18, 0), WOOD), ("sphere", (0, 0, h - r), (r, 0, 0), c),
                ("cylinder", (0, 0, (h - r) / 2 + 0.18), (0.03, (h - r) / 2, 0), _shade(WOOD))]  # fmt: skip
    if k == "lamp":
        r = la
        return [("cylinder", (0, 0, 0.02), (r * 0.7, 0.02, 0), _shade(c)), ("cylinder", (0, 0, h / 2), (0.025, h / 2, 0), WHITE),
                ("cylinder", (0, 0, h - 0.15), (r, 0.15, 0), c)]  # fmt: skip
    if k == "barrel":
        r = la
        return [("cylinder", (0, 0, h / 2), (r, h / 2, 0), c)] + [
            ("cylinder", (0, 0, z), (r + 0.01, 0.025, 0), _shade(c)) for z in (0.15, h - 0.15)]  # fmt: skip
    return (
        [("box", (0, 0, h / 2), (la, lb, h / 2), c)]
        if o.shape == "box"
        else [("cylinder", (0, 0, h / 2), (la, h / 2, 0), c)]
    )


def furniture_parts(o: Obstacle) -> list[Part]:
    """Visual parts as ``(type, world pos (u, v, z), MuJoCo size, rgb)``; box sizes are rotated to the world axes.

    World position = centre + a * t + b * f with f = (cos facing, sin facing) the front and t = (-f_v, f_u).
    """
    out: list[Part] = []
    f = (round(math.cos(o.facing)), round(math.sin(o.facing)))  # axis-aligned: one of +-u, +-v
    t = (-f[1], f[0])
    along_u = f[1] != 0  # facing +-v: the length runs along u
    for typ, (a, b, z), size, rgb in _parts_local(o):
        u = o.center[0] + a * t[0] + b * f[0]
        v = o.center[1] + a * t[1] + b * f[1]
        if typ == "box" and not along_u:
            size = (size[1], size[0], size[2])
        out.append((typ, (u, v, z), tuple(size), tuple(rgb)))
    return out
