"""Deterministic generation of the embedded benchmark: houses as MuJoCo scenes + an R2R-CE-format dataset.

Layout written under ``out_dir``::

    VERSION                                        dataset version (benchmark.version selects it)
    scenes/embedded/textures/*.png                 floor textures and wall photographs shared by the scenes
    scenes/embedded/house_XXXX/house_XXXX.xml      MJCF scene (rendering, legged physics)
    scenes/embedded/house_XXXX/house_XXXX.json     house layout (rooms, doors, obstacles) for the exact geometry
    {split}/{split}.json.gz, {split}/{split}_gt.json.gz   R2R-CE episodes and ground truth

Houses: train and val_seen share houses ``0 .. n-1``; val_unseen uses houses from index 1000 on, so they are
disjoint from every train size. Each house's episodes depend only on ``(seed, split, house index)``: a train
split of 5,000 episodes starts with the committed train split, and generation can run in parallel processes.
Episodes: the goal room is drawn uniformly (any room, the start room included, as in R2R), the goal is in front
of one of its pieces of furniture (60 %) or anywhere in it; the start is anywhere in the house; geodesic 4-18 m,
the goal room uniform among those in range (see _distance_weight); the start heading looks into the scene. The
ground-truth ``locations``/``actions`` are the shortest-path follower run through the discrete simulator
(consecutive duplicates from turns removed, as VLN-CE's nDTW dedups the agent path).
"""

from __future__ import annotations

import math
import multiprocessing as mp
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from spikevla_cli.vln.actions import STOP
from spikevla_cli.vln.dataset import VLNEpisode, write_r2r
from spikevla_cli.vln.embedded.geodesic import VisGraph
from spikevla_cli.vln.embedded.house import House, Obstacle, Room, generate_house
from spikevla_cli.vln.embedded.instructions import Route, describe_path, encode, generator_vocab
from spikevla_cli.vln.embedded.scene_xml import house_mjcf, write_textures
from spikevla_cli.vln.embedded.sim import DiscreteSim, EmbeddedScene, SimConfig
from spikevla_cli.vln.frames import quat_to_yaw, to_habitat, to_plan, yaw_to_quat

VERSION = "embedded-v3"  # v3: corridor houses of 9-20 rooms, exact geodesics, grounded instructions
UNSEEN_OFFSET = 1000  # val_unseen house indices start here
SPLIT_CODE = {"train": 0, "val_seen": 1, "val_unseen": 2}
GOAL_AT_FURNITURE = 0.6  # share of goals in front of a piece of furniture (the rest: anywhere in the room)
VISIBLE_PIXELS = 0.004  # a landmark is "visible" in a frame when it covers >= 0.4 % of a 96x96 segmentation


@dataclass
class EmbeddedSpec:
    """Sizes of the embedded benchmark (defaults: conf/benchmark/embedded.yaml ``generate``)."""

    seed: int = 0
    train_houses: int = 20
    unseen_houses: int = 20
    train_per_house: int = 40
    val_seen_per_house: int = 5
    val_unseen_per_house: int = 11
    min_geodesic: float = 4.0  # m
    max_geodesic: float = 18.0  # m; R2R-CE paths are 4-20 m, ~10 m on average
    max_steps: int = 500


def scene_id_of(house: House) -> str:
    return f"embedded/{house.scene}/{house.scene}.xml"


def write_scene(scenes_dir: Path, house: House) -> None:
    """The house's MJCF scene and layout JSON (and the shared textures, if not written yet)."""
    if not (Path(scenes_dir) / "embedded" / "textures" / "wood.png").is_file():
        write_textures(scenes_dir)
    d = Path(scenes_dir) / "embedded" / house.scene
    d.mkdir(parents=True, exist_ok=True)
    (d / f"{house.scene}.xml").write_text(house_mjcf(house))
    (d / f"{house.scene}.json").write_text(house.to_json())


def episode_id(split: str, house: int, k: int) -> int:
    """Unique int ids: split code, house index, episode number within the house."""
    return SPLIT_CODE[split] * 10_000_000 + house * 1000 + k


def _distance_weight(d: float) -> float:
    """Acceptance weight of a start-goal geodesic: 1 (uniform over the goal rooms in range). Any shaping of the
    distance makes some rooms likelier given the start, which an agent that never reads the instruction
    exploits (the blind prior); the range and the house size set the mean instead."""
    return 1.0


def _point_in(
    graph: VisGraph, room: Room, rng: np.random.Generator, clearance: float = 0.35
) -> np.ndarray | None:
    u0, v0, u1, v1 = room.bounds
    for _ in range(40):
        p = np.array([rng.uniform(u0 + 0.3, u1 - 0.3), rng.uniform(v0 + 0.3, v1 - 0.3)])
        if graph.geo.navigable(p[None], clearance)[0]:
            return p
    return None


def _goal_near(graph: VisGraph, house: House, ob: Obstacle, rng: np.random.Generator) -> np.ndarray | None:
    """A navigable point 0.5-0.9 m in front of a piece of furniture, inside its room."""
    f = np.array([math.cos(ob.facing), math.sin(ob.facing)])
    t = np.array([-f[1], f[0]])
    depth = ob.size[1] if abs(f[1]) > 0.5 else ob.size[0]
    for _ in range(20):
        p = np.asarray(ob.center) + f * (depth + rng.uniform(0.5, 0.9)) + t * rng.uniform(-0.4, 0.4)
        if graph.geo.navigable(p[None], 0.3)[0] and house.room_at(*p).name == ob.room:
            return p
    return None


def _start_heading(graph: VisGraph, p: np.ndarray, rng: np.random.Generator) -> float | None:
    """A random multiple of 15 deg with >= 2.5 m (else >= 1.5 m) of open view ahead (R2R starts face into
    the scene; a first frame that is a bare wall tells a follower nothing)."""
    hs = [math.radians(15 * int(k)) for k in rng.permutation(24)]
    dirs = np.array([[math.cos(h), math.sin(h)] for h in hs])
    for reach in (2.5, 1.5):
        ok = graph.geo.segments_clear(np.broadcast_to(p, dirs.shape), p + reach * dirs, 0.05)
        if ok.any():
            return hs[int(np.argmax(ok))]
    return None


def sample_pair(g: object, house: House, rng: np.random.Generator, spec: EmbeddedSpec) -> tuple | None:
    """One draw of (start, goal, goal furniture or None, geodesic, start heading), or None if rejected."""
    goal_room = house.rooms[int(rng.integers(len(house.rooms)))]
    here = [o for o in house.landmarks if o.room == goal_room.name]
    ob = here[int(rng.integers(len(here)))] if here and rng.random() < GOAL_AT_FURNITURE else None
    goal = _goal_near(g, house, ob, rng) if ob is not None else _point_in(g, goal_room, rng)
    start = _point_in(g, house.rooms[int(rng.integers(len(house.rooms)))], rng)
    if start is None or goal is None:
        return None
    d = g.geodesic(start, goal)
    if not (spec.min_geodesic <= d <= spec.max_geodesic) or rng.random() > _distance_weight(d):
        return None
    heading = _start_heading(g, start, rng)
    return None if heading is None else (start, goal, ob, d, heading)


def rollout_follower(
    sim: DiscreteSim, ep: VLNEpisode, max_steps: int
) -> tuple[list, list[int], list[float], bool]:
    """Run the shortest-path sensor's actions; (deduped positions, actions, plan headings per position, reached)."""
    obs = sim.reset(ep)
    locs, acts, heads = [sim.position.tolist()], [], [sim.heading]
    for _ in range(max_steps):
        a = int(obs["shortest_path_sensor"])
        acts.append(a)
        obs = sim.step(a)
        if sim.position.tolist() != locs[-1]:
            locs.append(sim.position.tolist())
            heads.append(sim.heading)
        else:
            heads[-1] = sim.heading  # a turn in place: the frame at this location looks the new way
        if a == STOP:
            break
    reached = (
        bool(acts) and acts[-1] == STOP and sim.geodesic_distance(sim.position, [ep.goal_position]) < 0.5
    )
    return locs, acts, heads, reached


def visible_landmarks(scene: EmbeddedScene, locs: list[list[float]], heads: list[float], sensor_height: float,
                      candidates: list) -> set[str]:  # fmt: skip
    """Names of the ``candidates`` covering >= VISIBLE_PIXELS of a segmentation render from some reference frame.

    Frames are tried nearest first among those that have the piece in their 90-degree field of view and in
    clear line of sight (a cheap plan-view test that only orders and prunes the renders; the render decides).
    """
    names = scene.body_names()
    body = {n: i for i, n in enumerate(names)}
    plan = np.array([to_plan(p) for p in locs])
    seen: set[str] = set()
    for ob in candidates:
        rel = np.asarray(ob.center) - plan
        dist = np.linalg.norm(rel, axis=1)
        ang = np.abs((np.arctan2(rel[:, 1], rel[:, 0]) - np.asarray(heads) + np.pi) % (2 * np.pi) - np.pi)
        ok = (ang < math.radians(50)) & (dist < 7.0)
        idx = np.nonzero(ok)[0]
        if len(idx):
            los = scene.graph.geo.segments_clear(plan[idx], np.broadcast_to(ob.center, (len(idx), 2)), 0.0)
            idx = idx[los | (dist[idx] < 1.0)]
        for i in idx[np.argsort(dist[idx])][:3]:
            seg = scene.segment(plan[i], heads[i], sensor_height)
            if (seg == body[ob.name]).sum() >= VISIBLE_PIXELS * seg.size:
                seen.add(ob.name)
                break
    return seen


def house_episodes(args: tuple) -> tuple[House, list[VLNEpisode]]:
    """``(scenes_dir, split, house index, n, spec)`` -> the house and its ``n`` episodes (deterministic)."""
    scenes_dir, split, index, n, spec = args
    house = generate_house(index, spec.seed)
    write_scene(scenes_dir, house)
    sim = DiscreteSim(scenes_dir, SimConfig(render=False))
    scene = sim.load_scene(scene_id_of(house))
    g = scene.graph
    rng = np.random.default_rng([spec.seed, SPLIT_CODE[split], index, 99])
    out: list[VLNEpisode] = []
    tries = 0
    while len(out) < n and tries < 60 * n:
        tries += 1
        pair = sample_pair(g, house, rng, spec)
        if pair is None:
            continue
        start, goal, ob, d, heading = pair
        eid = episode_id(split, index, len(out))
        ep = VLNEpisode(
            episode_id=str(eid), trajectory_id=str(eid), scene_id=scene_id_of(house),
            start_position=to_habitat(start).tolist(), start_rotation=yaw_to_quat(heading - math.pi / 2),
            goals=[{"position": to_habitat(goal).tolist(), "radius": 3.0}], instruction={"instruction_text": ""},
            reference_path=[], info={"geodesic_distance": float(d)}, raw={"episode_id": 0, "trajectory_id": 0},
        )  # fmt: skip
        locs, acts, heads, ok = rollout_follower(sim, ep, spec.max_steps)
        if not ok:
            continue
        ep.gt_locations, ep.gt_actions = locs, acts
        ep.reference_path = _sparse_reference(locs)
        plan = np.array([[p[0], -p[2]] for p in locs])
        rooms = {house.room_at(*p).name for p in plan}
        cands = [o for o in house.landmarks if o.room in rooms and o is not ob
                 and (np.linalg.norm(plan - np.asarray(o.center), axis=1) - max(o.size[:2])).min() <= 2.5]  # fmt: skip
        seen = visible_landmarks(scene, locs, heads, sim.cfg.sensor_height, cands)
        heading0 = quat_to_yaw(ep.start_rotation) + math.pi / 2
        route = Route(plan, heading0, goal, ob, seen)
        words_rng = np.random.default_rng([spec.seed, SPLIT_CODE[split], index, len(out), 7])  # text only
        ep.instruction = {"instruction_text": describe_path(house, route, words_rng)}
        ep.info["goal_object"] = ob.name if ob is not None else ""
        ep.info["landmarks"] = route.mentioned  # Obstacle names the instruction refers to (audit, tests)
        out.append(ep)
    sim.close()
    return house, out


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


def split_plan(split: str, spec: EmbeddedSpec, episodes: int | None = None) -> list[tuple[int, int]]:
    """``[(house index, episode count)]`` of a split; ``episodes`` overrides the total (train: more houses)."""
    if split == "val_unseen":
        per, houses = spec.val_unseen_per_house, [UNSEEN_OFFSET + i for i in range(spec.unseen_houses)]
    elif split == "val_seen":
        per, houses = spec.val_seen_per_house, list(range(spec.train_houses))
    else:
        per, houses = spec.train_per_house, list(range(spec.train_houses))
    if episodes is not None:
        if split == "train":
            houses = list(range(math.ceil(episodes / per)))
        else:
            per = math.ceil(episodes / len(houses))
    plan = [(h, per) for h in houses]
    extra = per * len(plan) - (episodes if episodes is not None else per * len(plan))
    while extra > 0:
        h, c = plan.pop()
        if c > extra:
            plan.append((h, c - extra))
        extra -= c
    return plan


def generate(out_dir: str | Path, spec: EmbeddedSpec | None = None, splits: Sequence[str] = ("train", "val_seen", "val_unseen"),
             episodes: int | None = None, workers: int = 1) -> dict[str, int]:  # fmt: skip
    """Write the embedded benchmark's ``splits``; returns ``{split: episode count}``. Deterministic in the args."""
    spec = spec or EmbeddedSpec()
    out_dir = Path(out_dir)
    scenes_dir = out_dir / "scenes"
    write_textures(scenes_dir)
    words = generator_vocab()
    counts = {}
    for split in splits:
        jobs = [(scenes_dir, split, h, n, spec) for h, n in split_plan(split, spec, episodes)]
        if workers > 1:
            # spawn, not fork: a forked child of a process that holds an OSMesa/llvmpipe context (a test session
            # that rendered before) deadlocks, as the SFT cache's render workers would (vla/sft/cache.py)
            with ProcessPoolExecutor(workers, mp_context=mp.get_context("spawn")) as pool:
                results = list(pool.map(house_episodes, jobs))
        else:
            results = [house_episodes(j) for j in jobs]
        eps = [e for _, es in results for e in es]
        for e in eps:
            e.instruction["instruction_tokens"] = encode(e.instruction_text, words)
        write_r2r(out_dir, split, eps, words)
        counts[split] = len(eps)
    (out_dir / "VERSION").write_text(VERSION + "\n")
    return counts
