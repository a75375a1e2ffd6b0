"""A :class:`~spikevla_cli.vln.house.House` as an MJCF scene (z up, plan coordinates = MuJoCo x, y).

Visual-only parts (room floors, ceiling) have ``contype=conaffinity=0`` and geom group 2; walls and furniture are
collidable group-1 geoms so the legged backend's Go2 bumps into them. Shadows and multisampling are off: with
software OSMesa rendering they cost ~20x (50 ms vs 2-4 ms per 224x224 frame, measured here) and add nothing a
navigation policy needs. The camera ``ego`` is posed per step by the simulator.
"""

from __future__ import annotations

from xml.sax.saxutils import quoteattr

from spikevla_cli.vln.furniture import furniture_parts
from spikevla_cli.vln.house import FLOOR_RGB, WALL_H, House


def _rgba(rgb) -> str:
    return f"{rgb[0]:.3f} {rgb[1]:.3f} {rgb[2]:.3f} 1"


def _size(typ: str, s) -> str:
    n = {"box": 3, "cylinder": 2, "sphere": 1}[typ]
    return " ".join(f"{x:.3f}" for x in s[:n])


def house_mjcf(house: House, width: int = 224, height: int = 224, robot_xml: str = "") -> str:
    """MJCF text of the house; ``robot_xml`` (body elements) is inserted into the worldbody when given."""
    W, D = house.extent
    cu, cv = W / 2, D / 2
    geoms = [
        f'<geom name="ground" type="plane" pos="{cu:.3f} {cv:.3f} 0" size="{W / 2 + 2:.3f} {D / 2 + 2:.3f} 0.1" '
        f'rgba="0.3 0.3 0.3 1" group="1"/>',
        f'<geom name="ceiling" type="box" pos="{cu:.3f} {cv:.3f} {WALL_H + 0.02:.3f}" '
        f'size="{W / 2 + 0.1:.3f} {D / 2 + 0.1:.3f} 0.02" rgba="0.95 0.95 0.93 1" contype="0" conaffinity="0" group="2"/>',
    ]
    for r in house.rooms:
        u0, v0, u1, v1 = r.bounds
        geoms.append(
            f'<geom name={quoteattr("floor " + r.name)} type="box" pos="{(u0 + u1) / 2:.3f} {(v0 + v1) / 2:.3f} 0.001" '
            f'size="{(u1 - u0) / 2 + 0.05:.3f} {(v1 - v0) / 2 + 0.05:.3f} 0.001" rgba="{_rgba(FLOOR_RGB.get(r.name, (0.6, 0.6, 0.6)))}" '
            'contype="0" conaffinity="0" group="2"/>'
        )
    for o in house.obstacles:
        z = o.size[2]
        size = f"{o.size[0]:.3f} {o.size[1]:.3f} {z:.3f}" if o.shape == "box" else f"{o.size[0]:.3f} {z:.3f}"
        # walls are seen as they collide; furniture collides with its footprint (hidden group 3) and is seen
        # through its parts (seat, back, legs, ...)
        look = f'rgba="{_rgba(o.rgb)}" group="1"' if o.kind == "wall" else 'rgba="0 0 0 0" group="3"'
        geoms.append(
            f'<geom name={quoteattr(o.name)} type="{o.shape}" pos="{o.center[0]:.3f} {o.center[1]:.3f} {z:.3f}" '
            f'size="{size}" {look}/>'
        )
        if o.kind != "wall":
            for k, (typ, pos, psize, rgb) in enumerate(furniture_parts(o)):
                geoms.append(
                    f'<geom name={quoteattr(f"{o.name}/{k}")} type="{typ}" pos="{pos[0]:.3f} {pos[1]:.3f} {pos[2]:.3f}" '
                    f'size="{_size(typ, psize)}" rgba="{_rgba(rgb)}" contype="0" conaffinity="0" group="1"/>'
                )
    body = "\n    ".join(geoms)
    return f"""<mujoco model="{house.scene}">
  <compiler angle="radian"/>
  <option timestep="0.005"/>
  <visual>
    <global offwidth="{max(width, 64)}" offheight="{max(height, 64)}"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>
  <worldbody>
    <light name="sun" pos="{cu:.3f} {cv:.3f} 6" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.5 0.5 0.5"/>
    {body}
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
    {robot_xml}
  </worldbody>
</mujoco>
"""
