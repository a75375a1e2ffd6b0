"""Deterministic generation of the embedded benchmark: houses as MuJoCo scenes + an R2R-CE-format dataset.

Layout written under ``out_dir``::

    scenes/embedded/house_XXX/house_XXX.xml   MJCF scene (rendering, legged physics)
    scenes/embedded/house_XXX/house_XXX.json  house layout (rooms, obstacles) for the exact geometry
    {split}/{split}.json.gz, {split}/{split}_gt.json.gz   R2R-CE episodes and ground truth

Scene splits: train and val_seen share the train houses; val_unseen uses disjoint houses. The ground-truth
``locations`` are the positions of the shortest-path follower run through the same discrete simulator at 0.25 m
steps (consecutive duplicates from turns removed, matching how VLN-CE's nDTW dedups the agent path); ``actions``
are that follower's actions (0 STOP, 1 FORWARD, 2 LEFT, 3 RIGHT), ending in STOP.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from spikevla_cli.vln.dataset import VLNEpisode, write_r2r
from spikevla_cli.vln.follower import STOP
from spikevla_cli.vln.frames import quat_to_yaw, to_habitat, yaw_to_quat
from spikevla_cli.vln.house import House, generate_house
from spikevla_cli.vln.instructions import build_vocab, describe_path, encode
from spikevla_cli.vln.scene_xml import house_mjcf
from spikevla_cli.vln.sim import DiscreteSim, SimConfig

VERSION = "embedded-v2"  # v2: furniture drawn from parts (seat, back, legs, ...)


@dataclass
class EmbeddedSpec:
    """Sizes of the embedded benchmark (defaults: conf/benchmark/embedded.yaml ``generate``)."""

    seed: int = 0
    train_houses: int = 12
    unseen_houses: int = 6
    train_per_house: int = 16
    val_seen_per_house: int = 4
    val_unseen_per_house: int = 10
    min_geodesic: float = 4.0  # m; R2R-CE paths average ~9.9 m
    max_geodesic: float = 16.0
    max_steps: int = 500


def scene_id_of(house: House) -> str:
    return f"embedded/{house.scene}/{house.scene}.xml"


def write_scene(scenes_dir: Path, house: House) -> None:
    d = Path(scenes_dir) / "embedded" / house.scene
    d.mkdir(parents=True, exist_ok=True)
    (d / f"{house.scene}.xml").write_text(house_mjcf(house))
    (d / f"{house.scene}.json").write_text(house.to_json())


def _sample_point(grid, room, rng, clearance: float = 0.35) -> np.ndarray | None:
    u0, v0, u1, v1 = room.bounds
    for _ in range(50):
        p = np.array([rng.uniform(u0 + 0.3, u1 - 0.3), rng.uniform(v0 + 0.3, v1 - 0.3)])
        if grid.navigable(p, clearance).all():
            return p
    return None


def _goal_near(grid, ob, rng) -> np.ndarray | None:
    """A navigable point 0.5-0.9 m in front of a landmark (the side facing the room interior)."""
    for _ in range(30):
        a = rng.uniform(0, 2 * math.pi)
        r = max(ob.size[0], ob.size[1]) + rng.uniform(0.5, 0.9)
        p = np.asarray(ob.center) + r * np.array([math.cos(a), math.sin(a)])
        if grid.navigable(p, 0.3).all() and grid.house.room_at(*p) == ob.room:
            return p
    return None


def rollout_follower(
    sim: DiscreteSim, ep: VLNEpisode, max_steps: int
) -> tuple[list[list[float]], list[int], bool]:
    """Run the shortest-path sensor's actions; returns (deduped positions, actions, reached)."""
    obs = sim.reset(ep)
    locs, acts = [sim.position.tolist()], []
    for _ in range(max_steps):
        a = int(obs["shortest_path_sensor"])
        acts.append(a)
        obs = sim.step(a)
        if sim.position.tolist() != locs[-1]:
            locs.append(sim.position.tolist())
        if a == STOP:
            break
    reached = (
        bool(acts) and acts[-1] == STOP and sim.geodesic_distance(sim.position, [ep.goal_position]) < 0.5
    )
    return locs, acts, reached


def _episodes_for_house(sim: DiscreteSim, house: House, n: int, rng, spec: EmbeddedSpec, next_id: int):
    scene = sim.load_scene(scene_id_of(house))
    grid, out, tries = scene.grid, [], 0
    while len(out) < n and tries < 40 * n:
        tries += 1
        start_room, ob = house.rooms[int(rng.integers(len(house.rooms)))], None
        start = _sample_point(grid, start_room, rng)
        if rng.random() < 0.75 and house.landmarks:
            ob = house.landmarks[int(rng.integers(len(house.landmarks)))]
            goal = _goal_near(grid, ob, rng)
        else:
            goal = _sample_point(grid, house.rooms[int(rng.integers(len(house.rooms)))], rng)
        if start is None or goal is None or house.room_at(*goal) == start_room.name:
            continue
        d = grid.geodesic(start, goal)
        if not (spec.min_geodesic <= d <= spec.max_geodesic):
            continue
        yaw = float(np.deg2rad(15 * rng.integers(24)))  # R2R-CE starts are arbitrary; multiples of the turn
        goal_h = to_habitat(goal).tolist()
        ep = VLNEpisode(
            episode_id=str(next_id + len(out)),
            trajectory_id=str(next_id + len(out)),
            scene_id=scene_id_of(house),
            start_position=to_habitat(start).tolist(),
            start_rotation=yaw_to_quat(yaw),
            goals=[{"position": goal_h, "radius": 3.0}],
            instruction={"instruction_text": ""},
            reference_path=[],
            info={"geodesic_distance": float(d)},
            raw={"episode_id": 0, "trajectory_id": 0},  # R2R-CE stores ids as ints
        )
        locs, acts, ok = rollout_follower(sim, ep, spec.max_steps)
        if not ok:
            continue
        ep.gt_locations, ep.gt_actions = locs, acts
        plan = np.array([[p[0], -p[2]] for p in locs])
        ep.reference_path = _sparse_reference(locs)
        heading0 = quat_to_yaw(ep.start_rotation) + math.pi / 2
        ep.instruction = {"instruction_text": describe_path(house, plan, heading0, ob, rng)}
        out.append(ep)
    return out


def _sparse_reference(locs: list[list[float]], spacing: float = 2.0) -> list[list[float]]:
    """R2R-like sparse reference path: start, points every ~``spacing`` m along the gt path, goal."""
    out, acc = [locs[0]], 0.0
    for a, b in zip(locs, locs[1:], strict=False):
        acc += math.dist(a, b)
        if acc >= spacing:
            out.append(b)
            acc = 0.0
    if out[-1] != locs[-1]:
        out.append(locs[-1])
    return out


def generate(out_dir: str | Path, spec: EmbeddedSpec | None = None) -> dict[str, int]:
    """Write the whole embedded benchmark; returns ``{split: episode count}``. Deterministic in ``spec``."""
    spec = spec or EmbeddedSpec()
    out_dir = Path(out_dir)
    scenes_dir = out_dir / "scenes"
    houses = [generate_house(i, spec.seed) for i in range(spec.train_houses + spec.unseen_houses)]
    for h in houses:
        write_scene(scenes_dir, h)
    sim = DiscreteSim(scenes_dir, SimConfig(render=False))
    rng = np.random.default_rng([spec.seed, 99])
    splits: dict[str, list[VLNEpisode]] = {"train": [], "val_seen": [], "val_unseen": []}
    plan = [("train", houses[: spec.train_houses], spec.train_per_house),
            ("val_seen", houses[: spec.train_houses], spec.val_seen_per_house),
            ("val_unseen", houses[spec.train_houses :], spec.val_unseen_per_house)]  # fmt: skip
    next_id = 1
    for split, hs, n in plan:
        for h in hs:
            eps = _episodes_for_house(sim, h, n, rng, spec, next_id)
            next_id += len(eps)
            splits[split] += eps
    words = build_vocab([e.instruction_text for e in splits["train"]])
    for split, eps in splits.items():
        for e in eps:
            e.instruction["instruction_tokens"] = encode(e.instruction_text, words)
        write_r2r(out_dir, split, eps, words)
    (out_dir / "VERSION").write_text(VERSION + "\n")
    return {k: len(v) for k, v in splits.items()}
