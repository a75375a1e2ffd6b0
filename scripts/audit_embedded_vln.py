"""Audit the embedded VLN benchmark: can an agent succeed without reading the instruction?

    MUJOCO_GL=osmesa python scripts/audit_embedded_vln.py --json          # committed data, val_unseen
    python scripts/audit_embedded_vln.py --data-dir ~/.cache/spikevla/vln/embedded-v3 --split val_unseen

Measures (spikevla_cli/vln/embedded/audit.py): chance fraction, random-landmark walker SR, landmark visibility,
geodesic error bound, blank first frames, instruction statistics, and runs the oracle, random, forward and
blind-prior agents through the evaluator (discrete backend, rendering off: none of them looks at the image).
Prints a table and, with ``--json``, one JSON line last with at least ``chance_fraction``, ``blind_prior_sr``,
``val_unseen_episodes``, ``oracle_sr`` and ``geodesic_error``.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
os.environ.setdefault("MUJOCO_GL", "osmesa")

from spikevla_cli.agents.baselines import ForwardAgent, OracleAgent, RandomAgent  # noqa: E402
from spikevla_cli.agents.blind_prior import BlindPriorAgent  # noqa: E402
from spikevla_cli.vln.dataset import load_r2r  # noqa: E402
from spikevla_cli.vln.embedded import audit as A  # noqa: E402
from spikevla_cli.vln.embedded.geodesic import VisGraph  # noqa: E402
from spikevla_cli.vln.embedded.instructions import tokenize  # noqa: E402
from spikevla_cli.vln.embedded.sim import DiscreteSim, SimConfig  # noqa: E402
from spikevla_cli.vln.embedded.templates import ALL_TEMPLATES  # noqa: E402
from spikevla_cli.vln.evaluator import evaluate  # noqa: E402
from spikevla_cli.vln.frames import to_plan  # noqa: E402
from spikevla_cli.vln.metrics import aggregate  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data-dir", type=Path, default=ROOT / "data" / "vln" / "embedded")
    ap.add_argument("--split", default="val_unseen")
    ap.add_argument("--episodes", type=int, default=None, help="first N episodes (default: all)")
    ap.add_argument("--no-agents", action="store_true", help="skip the agent runs")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    t0 = time.perf_counter()
    eps, words = load_r2r(args.data_dir, args.split)
    eps = eps[: args.episodes] if args.episodes else eps
    scenes = args.data_dir / "scenes"
    sim = DiscreteSim(scenes, SimConfig(render=False))
    cf, rl, blank, grounded, mentions, pairs_err = [], [], [], 0, 0, 0.0
    per_scene: dict[str, list] = {}
    for e in eps:
        per_scene.setdefault(e.scene_id, []).append(e)
    rooms = []
    for sid, es in per_scene.items():
        scene = sim.load_scene(sid)
        g = scene.graph
        lower = VisGraph(scene.house, g.radius, arc_segments=16, inscribed=True)
        pts, tg = A.lattice(g), A.targets(scene.house, g)
        rooms.append(len(scene.house.rooms))
        pairs = []
        for e in es:
            goal = to_plan(e.goal_position)
            cf.append(A.chance_fraction(g, goal, pts))
            rl.append(A.random_landmark_sr(g, goal, tg))
            blank.append(A.blank_first_frame(scene, e, sim.cfg.sensor_height))
            ok, n = A.mention_visibility(scene, e, sim.cfg.sensor_height)
            grounded, mentions = grounded + ok, mentions + n
            pairs.append((to_plan(e.start_position), goal))
            pairs.append((to_plan(e.gt_locations[len(e.gt_locations) // 2]), goal))
        pairs_err = max(pairs_err, A.geodesic_error(g, lower, pairs))
    sim.close()
    texts = [e.instruction_text for e in eps]
    dist = np.array([e.info["geodesic_distance"] for e in eps])
    row = {
        "split": args.split,
        f"{args.split}_episodes": len(eps),
        "val_unseen_episodes": len(load_r2r(args.data_dir, "val_unseen")[0]),
        "houses": len(per_scene),
        "rooms_per_house": float(np.mean(rooms)),
        "geodesic_mean": float(dist.mean()),
        "geodesic_min": float(dist.min()),
        "geodesic_max": float(dist.max()),
        "chance_fraction": float(np.mean(cf)),
        "chance_fraction_max": float(np.max(cf)),
        "random_landmark_sr": float(np.mean(rl)),
        "landmark_visibility": grounded / max(1, mentions),
        "landmark_mentions": mentions,
        "geodesic_error": pairs_err,
        "blank_first_frame": float(np.mean(blank)),
        "words_per_instruction": float(
            np.mean([len(tokenize(t)) - t.count(".") - t.count(",") for t in texts])
        ),
        "vocab_size": len(words) - 3,
        "vocab_used": len({w for t in texts for w in tokenize(t)} - {".", ","}),
        "templates": len(set(ALL_TEMPLATES)),
        "distinct_instructions": len(set(texts)),
    }
    if not args.no_agents:
        prior = BlindPriorAgent()
        prior.prepare(args.data_dir, scenes)
        agents = {
            "oracle": OracleAgent(),
            "random": RandomAgent(),
            "forward": ForwardAgent(),
            "blind_prior": prior,
        }
        sim = DiscreteSim(scenes, SimConfig(render=False))
        with tempfile.TemporaryDirectory() as tmp:
            for name, agent in agents.items():
                recs, _ = evaluate(sim, agent, eps, Path(tmp) / f"{name}.jsonl", resume=False, progress=False)
                stats = aggregate(recs)
                row[f"{name}_sr"], row[f"{name}_spl"] = stats["sr"], stats["spl"]
                row[f"{name}_os"], row[f"{name}_ne"] = stats["os"], stats["ne"]
        sim.close()
    row["seconds"] = round(time.perf_counter() - t0, 1)
    print(f"{'metric':<24}{'value':>14}")
    for k, v in row.items():
        print(f"{k:<24}{v:>14.4f}" if isinstance(v, float) else f"{k:<24}{v!s:>14}")
    if args.json:
        print(json.dumps(row))


if __name__ == "__main__":
    main()
