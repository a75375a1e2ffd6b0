"""R2R-CE and RxR-CE episode files exactly as VLN-CE lays them out (read and write).

R2R-CE: ``{data_dir}/{split}/{split}.json.gz`` = ``{"episodes": [...], "instruction_vocab": {"word_list": [...]}}``
and ``{split}_gt.json.gz`` = ``{"<episode_id>": {"locations": [[x,y,z],...], "actions": [...], "forward_steps": n}}``.
RxR-CE: ``{split}/{split}_{role}.json.gz`` (+ ``_gt``), role in {guide, follower}, filtered by language.
Positions are Habitat frame (y up), ``start_rotation`` is ``[x, y, z, w]``. VLN-CE casts ``episode_id`` and
``trajectory_id`` to ``str``; so do we (gt files are keyed by the str id).
"""

from __future__ import annotations

import gzip
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from spikevla_cli.errors import SpikevlaError

SPLITS = ("train", "val_seen", "val_unseen", "test", "test_challenge")
ROLES = ("guide", "follower")


@dataclass
class VLNEpisode:
    """One episode; ``raw`` keeps every field of the file's record so writing it back loses nothing."""

    episode_id: str
    trajectory_id: str
    scene_id: str
    start_position: list[float]
    start_rotation: list[float]
    goals: list[dict[str, Any]]  # [{"position": [x,y,z], "radius": 3.0}]
    instruction: dict[str, Any]  # instruction_text (+ instruction_tokens, language, ... for RxR)
    reference_path: list[list[float]]
    info: dict[str, Any] = field(default_factory=dict)
    gt_locations: list[list[float]] | None = None
    gt_actions: list[int] | None = None
    raw: dict[str, Any] = field(default_factory=dict, repr=False)

    @property
    def instruction_text(self) -> str:
        return str(self.instruction.get("instruction_text", ""))

    @property
    def goal_position(self) -> list[float]:
        return list(self.goals[0]["position"])

    def to_record(self) -> dict[str, Any]:
        """The episode as a JSON record (ids as ints where the source file had ints, as in R2R-CE)."""
        rec = dict(self.raw)

        def _id(v: str, key: str):
            return int(v) if isinstance(self.raw.get(key, 0), int) and v.lstrip("-").isdigit() else v

        rec.update(
            episode_id=_id(self.episode_id, "episode_id"),
            trajectory_id=_id(self.trajectory_id, "trajectory_id"),
            scene_id=self.scene_id,
            start_position=list(self.start_position),
            start_rotation=list(self.start_rotation),
            goals=self.goals,
            instruction=self.instruction,
            reference_path=self.reference_path,
            info=self.info,
        )
        return rec


def _read_gz_json(path: Path) -> Any:
    if not path.is_file():
        raise SpikevlaError(f"{path}: file not found")
    try:
        with gzip.open(path, "rt", encoding="utf-8") as f:
            return json.load(f)
    except (OSError, EOFError, json.JSONDecodeError, UnicodeDecodeError) as e:
        raise SpikevlaError(f"{path}: not a gzipped JSON file ({type(e).__name__}: {e})") from e


def write_gz_json(path: Path, obj: Any) -> None:
    """Deterministic gzip JSON (mtime 0) so a regenerated dataset is byte-identical."""
    path.parent.mkdir(parents=True, exist_ok=True)
    data = json.dumps(obj, separators=(",", ":")).encode()
    with open(path, "wb") as raw, gzip.GzipFile(fileobj=raw, mode="wb", mtime=0, filename="") as f:
        f.write(data)


def _vec(rec: dict, key: str, n: int, where: str) -> list[float]:
    v = rec.get(key)
    if not isinstance(v, list) or len(v) != n or not all(isinstance(x, (int, float)) for x in v):
        raise SpikevlaError(f"{where}: field {key!r} must be a list of {n} numbers, got {v!r:.60}")
    return [float(x) for x in v]


def parse_episode(rec: Any, where: str) -> VLNEpisode:
    """Validate one record; errors name the file and the episode."""
    if not isinstance(rec, dict):
        raise SpikevlaError(f"{where}: episode record is not an object")
    if "episode_id" not in rec:
        raise SpikevlaError(f"{where}: episode record without 'episode_id'")
    where = f"{where} episode {rec['episode_id']}"
    for key in ("scene_id", "goals", "instruction", "start_position", "start_rotation"):
        if key not in rec:
            raise SpikevlaError(f"{where}: missing field {key!r}")
    goals = rec["goals"]
    if (
        not isinstance(goals, list)
        or not goals
        or not isinstance(goals[0], dict)
        or "position" not in goals[0]
    ):
        raise SpikevlaError(f"{where}: 'goals' must be a non-empty list of {{position, radius}}")
    goals = [
        {"position": _vec(g, "position", 3, where), "radius": float(g.get("radius", 3.0))} for g in goals
    ]
    instr = rec["instruction"]
    if not isinstance(instr, dict) or not isinstance(instr.get("instruction_text"), str):
        raise SpikevlaError(f"{where}: 'instruction' must be an object with a string 'instruction_text'")
    ref = rec.get("reference_path", [])
    if not isinstance(ref, list) or not all(isinstance(p, list) and len(p) == 3 for p in ref):
        raise SpikevlaError(f"{where}: 'reference_path' must be a list of [x, y, z]")
    return VLNEpisode(
        episode_id=str(rec["episode_id"]),
        trajectory_id=str(rec.get("trajectory_id", rec["episode_id"])),
        scene_id=str(rec["scene_id"]),
        start_position=_vec(rec, "start_position", 3, where),
        start_rotation=_vec(rec, "start_rotation", 4, where),
        goals=goals,
        instruction=instr,
        reference_path=[[float(x) for x in p] for p in ref],
        info=dict(rec.get("info") or {}),
        raw=rec,
    )


def _attach_gt(episodes: list[VLNEpisode], gt: Any, gt_path: Path) -> None:
    if not isinstance(gt, dict):
        raise SpikevlaError(f"{gt_path}: must map episode_id -> {{locations, actions, forward_steps}}")
    for ep in episodes:
        g = gt.get(ep.episode_id)
        if g is None:
            continue  # VLN-CE's gt may be missing for test splits; nDTW then reports nan for the episode
        locs = g.get("locations") if isinstance(g, dict) else None
        if not isinstance(locs, list) or not all(isinstance(p, list) and len(p) == 3 for p in locs):
            raise SpikevlaError(f"{gt_path} episode {ep.episode_id}: 'locations' must be a list of [x, y, z]")
        ep.gt_locations = locs
        ep.gt_actions = list(g.get("actions", []))


def inside_root(root: str | Path, rel: str, key: str) -> Path:
    """``root / rel``, refused with a one-line error when ``rel`` is absolute or climbs out of ``root`` (``..``)."""
    root_r = Path(root).resolve()
    path = (root_r / rel).resolve()
    if Path(rel).is_absolute() or not path.is_relative_to(root_r):
        raise SpikevlaError(f"{key}: path escapes its root {root} (absolute or '..' paths are refused)")
    return path


def unique_ids(episodes: list[VLNEpisode], where: str) -> list[VLNEpisode]:
    """Refuse a dataset with a repeated ``episode_id`` (gt files and resumed evaluations are keyed by it)."""
    seen: set[str] = set()
    for e in episodes:
        if e.episode_id in seen:
            raise SpikevlaError(f"{where}: duplicate episode_id {e.episode_id}")
        seen.add(e.episode_id)
    return episodes


def split_dir(data_dir: str | Path, split: str) -> Path:
    data_dir = Path(data_dir)
    if not data_dir.is_dir():
        raise SpikevlaError(f"benchmark.data_dir={data_dir}: directory not found")
    d = data_dir / split
    if not d.is_dir():
        have = sorted(p.name for p in data_dir.iterdir() if p.is_dir())
        raise SpikevlaError(
            f"benchmark.split={split}: no such split in {data_dir} (found: {', '.join(have) or 'none'})"
        )
    return d


def load_r2r(data_dir: str | Path, split: str) -> tuple[list[VLNEpisode], list[str]]:
    """R2R-CE split -> (episodes with gt attached when the gt file exists, instruction word list)."""
    d = split_dir(data_dir, split)
    path = d / f"{split}.json.gz"
    obj = _read_gz_json(path)
    if not isinstance(obj, dict) or not isinstance(obj.get("episodes"), list):
        raise SpikevlaError(f"{path}: top level must be {{'episodes': [...], 'instruction_vocab': ...}}")
    eps = unique_ids([parse_episode(r, str(path)) for r in obj["episodes"]], str(path))
    vocab = (obj.get("instruction_vocab") or {}).get("word_list", [])
    gt_path = d / f"{split}_gt.json.gz"
    if gt_path.is_file():
        _attach_gt(eps, _read_gz_json(gt_path), gt_path)
    return eps, list(vocab)


def load_rxr(
    data_dir: str | Path,
    split: str,
    roles: list[str] | tuple[str, ...] = ("guide",),
    languages: list[str] | tuple[str, ...] = ("en-US", "en-IN"),
) -> list[VLNEpisode]:
    """RxR-CE split for the given roles, keeping instructions whose ``language`` is in ``languages`` (all if empty)."""
    d = split_dir(data_dir, split)
    out: list[VLNEpisode] = []
    for role in roles:
        if role not in ROLES:
            raise SpikevlaError(f"benchmark.roles={role}: unknown RxR role (choose from {', '.join(ROLES)})")
        path = d / f"{split}_{role}.json.gz"
        obj = _read_gz_json(path)
        if not isinstance(obj, dict) or not isinstance(obj.get("episodes"), list):
            raise SpikevlaError(f"{path}: top level must be {{'episodes': [...]}}")
        eps = [parse_episode(r, str(path)) for r in obj["episodes"]]
        if languages:
            eps = [e for e in eps if e.instruction.get("language") in set(languages)]
        gt_path = d / f"{split}_{role}_gt.json.gz"
        if gt_path.is_file():
            _attach_gt(eps, _read_gz_json(gt_path), gt_path)
        out += eps
    return unique_ids(out, f"{d} ({', '.join(roles)})")


def gt_record(ep: VLNEpisode) -> dict[str, Any]:
    acts = ep.gt_actions or []
    return {
        "locations": ep.gt_locations or [],
        "actions": acts,
        "forward_steps": int(sum(a == 1 for a in acts)),
    }


def write_r2r(data_dir: str | Path, split: str, episodes: list[VLNEpisode], word_list: list[str]) -> Path:
    """Write ``{split}.json.gz`` and ``{split}_gt.json.gz``; returns the split directory."""
    d = Path(data_dir) / split
    write_gz_json(d / f"{split}.json.gz", {"episodes": [e.to_record() for e in episodes],
                                            "instruction_vocab": {"word_list": word_list}})  # fmt: skip
    write_gz_json(d / f"{split}_gt.json.gz", {e.episode_id: gt_record(e) for e in episodes})
    return d


def write_rxr(data_dir: str | Path, split: str, role: str, episodes: list[VLNEpisode]) -> Path:
    """Write ``{split}_{role}.json.gz`` and ``{split}_{role}_gt.json.gz``; returns the split directory."""
    d = Path(data_dir) / split
    write_gz_json(d / f"{split}_{role}.json.gz", {"episodes": [e.to_record() for e in episodes]})
    write_gz_json(d / f"{split}_{role}_gt.json.gz", {e.episode_id: gt_record(e) for e in episodes})
    return d
