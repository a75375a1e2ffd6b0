"""A :class:`~.house.House` as an MJCF scene (z up, plan coordinates = MuJoCo x, y), plus its textures.

What the camera sees: textured floors per room (wood, tiles, carpet, stone), each room's walls painted in its
own colour (thin visual panels on the room side of every wall, so a shared wall has two faces; the
collision walls themselves are hidden: drawing both doubled the software-rendering cost), white door
frames with lintels, framed photographs on the walls (scikit-image's bundled sample photographs), a ceiling
lamp per room, furniture built from parts (:mod:`.furniture`). Collision: walls and furniture footprints are
group-1/3 geoms that collide (the legged Go2 bumps into them); everything else is visual only
(``contype=conaffinity=0``). Bodies group geoms for the segmentation render: ``walls``, ``lm_XXX`` per piece
of furniture, ``room_XX`` per room (floor, paint, lamp, pictures).
Shadows and multisampling are off: with software OSMesa rendering they cost ~20x per frame and add nothing a
navigation policy needs. The camera ``ego`` is posed per step by the simulator.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from spikevla_cli.vln.embedded.catalogue import FLOOR_MATERIALS, WALL_PAINTS
from spikevla_cli.vln.embedded.furniture import furniture_parts
from spikevla_cli.vln.embedded.house import DOOR_H, DOOR_W, WALL_H, WALL_T, House, Obstacle, Room

PICTURES = ("astronaut", "chelsea", "coffee", "rocket", "camera", "logo", "moon", "clock")
TEXTURES = ("wood", "tiles", "carpet", "stone")
FRAME_RGB = (0.95, 0.95, 0.93)


@dataclass
class Geom:
    """One geom of the scene, shared by the MJCF writer and the legged model builder."""

    body: str
    type: str  # box | cylinder | sphere
    pos: tuple[float, float, float]
    size: tuple[float, ...]
    rgb: tuple[float, float, float]
    name: str | None = None
    material: str | None = None
    collide: bool = False
    group: int = 1


def scene_geoms(house: House) -> list[Geom]:
    """Every geom of the house scene except the ground plane."""
    W, D = house.extent
    out = [
        Geom(
            "walls",
            "box",
            (W / 2, D / 2, WALL_H + 0.02),
            (W / 2 + 0.1, D / 2 + 0.1, 0.02),
            (0.95, 0.95, 0.93),
            "ceiling",
            group=2,
        )
    ]
    for o in house.obstacles:
        if o.kind == "wall":
            # hidden (group 3): the camera sees the rooms' painted panels, door frames and the ceiling instead
            out.append(Geom("walls", "box", (*o.center, o.size[2]), o.size, o.rgb, o.name, None, True, 3))
    paint = dict(WALL_PAINTS)
    for r in house.rooms:
        u0, v0, u1, v1 = r.bounds
        cu, cv, body = (u0 + u1) / 2, (v0 + v1) / 2, r.name
        out.append(Geom(body, "box", (cu, cv, 0.001), ((u1 - u0) / 2 + WALL_T / 2, (v1 - v0) / 2 + WALL_T / 2, 0.001),
                        FLOOR_MATERIALS[r.floor][1], f"floor_{r.name}", f"floor_{r.floor}", group=2))  # fmt: skip
        out.append(
            Geom(
                body,
                "cylinder",
                (cu, cv, WALL_H - 0.03),
                (0.25, 0.02),
                (1.0, 0.98, 0.85),
                None,
                "lamp",
                group=2,
            )
        )
        out += _paint(house, r, paint[r.paint])
    for d in house.doors:  # jambs and lintel, proud of the wall by 2 cm on both sides
        u, v = d.pos
        t = WALL_T / 2 + 0.02
        for s in (-1, 1):
            jp = (u + s * (DOOR_W / 2 + 0.03), v) if d.horizontal else (u, v + s * (DOOR_W / 2 + 0.03))
            js = (0.04, t, DOOR_H / 2) if d.horizontal else (t, 0.04, DOOR_H / 2)
            out.append(Geom("walls", "box", (*jp, DOOR_H / 2), js, FRAME_RGB))
        ls = (
            (DOOR_W / 2 + 0.07, t, (WALL_H - DOOR_H) / 2)
            if d.horizontal
            else (t, DOOR_W / 2 + 0.07, (WALL_H - DOOR_H) / 2)
        )
        out.append(Geom("walls", "box", (u, v, (WALL_H + DOOR_H) / 2), ls, FRAME_RGB))
    for i, r in enumerate(house.rooms):
        out += _pictures(house, r, i)
    for o in house.landmarks:
        size = o.size if o.shape == "box" else (o.size[0], o.size[2])
        out.append(Geom(o.name, o.shape, (*o.center, o.size[2]), size, o.rgb, o.name, None, True, 3))
        for typ, pos, psize, rgb in furniture_parts(o):
            out.append(Geom(o.name, typ, pos, psize, rgb))
    return out


def _wall_runs(house: House, r: Room, side: int) -> list[tuple[float, float]]:
    """Stretches ``(a, b)`` along side ``side`` (0 S, 1 N, 2 W, 3 E) of room ``r`` not cut by a doorway."""
    u0, v0, u1, v1 = r.bounds
    lo, hi = (u0, u1) if side < 2 else (v0, v1)
    line = (v0 - WALL_T / 2, v1 + WALL_T / 2, u0 - WALL_T / 2, u1 + WALL_T / 2)[side]
    cuts = sorted(
        (d.pos[0] if side < 2 else d.pos[1])
        for d in house.doors
        if d.horizontal == (side < 2) and abs((d.pos[1] if side < 2 else d.pos[0]) - line) < 1e-6
        and lo < (d.pos[0] if side < 2 else d.pos[1]) < hi
    )  # fmt: skip
    runs, a = [], lo
    for c in cuts:
        runs.append((a, c - DOOR_W / 2 - 0.07))
        a = c + DOOR_W / 2 + 0.07
    runs.append((a, hi))
    return [(x, y) for x, y in runs if y - x > 0.02]


def _paint(house: House, r: Room, rgb: tuple[float, float, float]) -> list[Geom]:
    """Painted panels 5 mm proud of the room's walls (its own colour on its side of a shared wall)."""
    u0, v0, u1, v1 = r.bounds
    out = []
    for side in range(4):
        for a, b in _wall_runs(house, r, side):
            if side < 2:
                v = v0 + 0.003 if side == 0 else v1 - 0.003
                out.append(
                    Geom(
                        r.name,
                        "box",
                        ((a + b) / 2, v, WALL_H / 2),
                        ((b - a) / 2, 0.003, WALL_H / 2),
                        rgb,
                        None,
                        "paint",
                    )
                )
            else:
                u = u0 + 0.003 if side == 2 else u1 - 0.003
                out.append(
                    Geom(
                        r.name,
                        "box",
                        (u, (a + b) / 2, WALL_H / 2),
                        (0.003, (b - a) / 2, WALL_H / 2),
                        rgb,
                        None,
                        "paint",
                    )
                )
    return out


def _pictures(house: House, r: Room, index: int) -> list[Geom]:
    """0-2 framed photographs at eye height on free stretches of the room's walls (not behind furniture)."""
    if r.kind == "hallway" and index % 2:
        return []
    rng = np.random.default_rng([index, len(house.rooms), int(1000 * house.extent[0])])
    u0, v0, u1, v1 = r.bounds
    out = []
    for side in rng.permutation(4)[: int(rng.integers(0, 3))]:
        for a, b in _wall_runs(house, r, int(side)):
            mid = (a + b) / 2
            tall = [o for o in house.landmarks if o.room == r.name and o.size[2] > 0.6]
            if b - a < 1.6 or any(_in_front(o, int(side), mid, r) for o in tall):
                continue
            pic = PICTURES[int(rng.integers(len(PICTURES)))]
            if side < 2:
                v = v0 + 0.02 if side == 0 else v1 - 0.02
                pos, size, fs = (mid, v, 1.55), (0.4, 0.012, 0.3), (0.46, 0.01, 0.36)
            else:
                u = u0 + 0.02 if side == 2 else u1 - 0.02
                pos, size, fs = (u, mid, 1.55), (0.012, 0.4, 0.3), (0.01, 0.46, 0.36)
            out.append(Geom(r.name, "box", pos, fs, (0.25, 0.16, 0.08)))
            out.append(Geom(r.name, "box", pos, size, (1, 1, 1), None, f"pic_{pic}"))
            break
    return out


def _in_front(o: Obstacle, side: int, mid: float, r: Room) -> bool:
    along = o.center[0] if side < 2 else o.center[1]
    ext = o.size[0] if side < 2 else o.size[1]
    near = abs(
        (o.center[1] - r.bounds[1 if side == 0 else 3])
        if side < 2
        else (o.center[0] - r.bounds[0 if side == 2 else 2])
    )
    return abs(along - mid) < ext + 0.5 and near < 1.2


def _f(x: Iterable[float]) -> str:
    return " ".join(f"{v:.3f}" for v in x)


def _size(typ: str, s: Sequence[float]) -> str:
    return _f(s[: {"box": 3, "cylinder": 2, "sphere": 1}[typ]])


def house_mjcf(house: House, width: int = 224, height: int = 224) -> str:
    """MJCF text of the house (textures in ``../textures`` next to the scene folder, see write_textures)."""
    W, D = house.extent
    bodies: dict[str, list[str]] = {}
    for g in scene_geoms(house):
        attrs = f'type="{g.type}" pos="{_f(g.pos)}" size="{_size(g.type, g.size)}"'
        if g.name:
            attrs = f'name="{g.name}" ' + attrs
        attrs += f' material="{g.material}"' if g.material else ""
        if g.material in (None, "paint") or g.material.startswith("floor"):
            attrs += f' rgba="{_f(g.rgb)} {0 if g.group == 3 else 1}"'
        cls = "col" if g.collide else "vis"
        bodies.setdefault(g.body, []).append(f'<geom class="{cls}" group="{g.group}" {attrs}/>')
    body_xml = "\n".join(
        f'    <body name="{b}">\n      ' + "\n      ".join(gs) + "\n    </body>" for b, gs in bodies.items()
    )
    floor_mats = "\n".join(
        f'    <material name="floor_{name}" texture="{Path(tex).stem}" texrepeat="{rep:.2f} {rep:.2f}" texuniform="true"/>'
        for name, (tex, _, rep) in FLOOR_MATERIALS.items()
    )
    pics = "\n".join(
        f'    <texture name="pic_{p}" type="2d" file="pic_{p}.png"/>\n    <material name="pic_{p}" texture="pic_{p}"/>'
        for p in PICTURES
    )
    texs = "\n".join(f'    <texture name="{t}" type="2d" file="{t}.png"/>' for t in TEXTURES)
    return f"""<mujoco model="{house.scene}">
  <compiler angle="radian" texturedir="../textures"/>
  <option timestep="0.005"/>
  <visual>
    <global offwidth="{max(width, 64)}" offheight="{max(height, 64)}"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.42 0.42 0.42" diffuse="0.30 0.30 0.30" specular="0 0 0"/>
  </visual>
  <default>
    <default class="vis"><geom contype="0" conaffinity="0"/></default>
    <default class="col"><geom contype="1" conaffinity="1"/></default>
  </default>
  <asset>
{texs}
    <material name="paint" specular="0.1"/>
    <material name="lamp" emission="0.8" rgba="1 0.98 0.85 1"/>
{floor_mats}
{pics}
  </asset>
  <worldbody>
    <light name="sun" pos="{W / 2:.3f} {D / 2:.3f} 8" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.35 0.35 0.33"/>
    <light name="fill" pos="{W / 2:.3f} {D / 2:.3f} 8" dir="-0.3 -0.2 -1" directional="true" castshadow="false" diffuse="0.2 0.2 0.22"/>
{body_xml}
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
  </worldbody>
</mujoco>
"""


def write_textures(scenes_dir: str | Path) -> Path:
    """Greyscale material textures (tinted per material) and the wall photographs, as PNG files (deterministic)."""
    from PIL import Image

    d = Path(scenes_dir) / "embedded" / "textures"
    d.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(5)
    n = 128
    y, x = np.mgrid[0:n, 0:n]
    planks = (
        0.78 + 0.12 * np.sin(x / 3.0 + 2 * np.sin(y / 17.0)) * 0.5 + 0.08 * rng.random((n, 1))[y // 16, 0]
    )
    planks[(y % 16) == 0] = 0.45
    tiles = np.full((n, n), 0.92)
    tiles[(x % 64 < 3) | (y % 64 < 3)] = 0.55
    carpet = 0.75 + 0.12 * rng.random((n, n))
    stone = 0.7 + 0.1 * rng.random((n // 8, n // 8)).repeat(8, 0).repeat(8, 1) + 0.05 * rng.random((n, n))
    for name, img in zip(TEXTURES, (planks, tiles, carpet, stone), strict=True):
        Image.fromarray((np.clip(img, 0, 1) * 255).astype(np.uint8), "L").convert("RGB").save(
            d / f"{name}.png", optimize=False
        )
    import skimage.data
    from skimage import img_as_float
    from skimage.transform import resize

    for p in PICTURES:
        img = getattr(skimage.data, p)()
        img = np.stack([img] * 3, -1) if img.ndim == 2 else img[..., :3]
        small = (resize(img_as_float(img), (48, 64), anti_aliasing=True) * 255).round().astype(np.uint8)
        Image.fromarray(small, "RGB").save(d / f"pic_{p}.png", optimize=False)
    return d
