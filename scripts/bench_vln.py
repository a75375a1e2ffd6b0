"""Throughput of the embedded VLN backend: oracle agent steps/s with egocentric rendering on.

    MUJOCO_GL=osmesa python scripts/bench_vln.py                 # discrete mode, 20 val_unseen episodes
    MUJOCO_GL=egl python scripts/bench_vln.py --episodes 60 --width 224 --height 224 --json
    MENAGERIE_ROOT=../shared/menagerie python scripts/bench_vln.py --legged --episodes 5   # Go2 walks each action

Prints a table (steps/s, ms per step, render / simulation / metrics+agent shares of the wall time) and with
``--json`` one JSON line last with at least ``steps_per_s``. Scene loading (grid build) is excluded from the
step loop (``setup_s``); the geodesic field per goal is simulation time.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
os.environ.setdefault("MUJOCO_GL", "osmesa")

from spikevla_cli.agents.baselines import OracleAgent  # noqa: E402
from spikevla_cli.vln.dataset import load_r2r  # noqa: E402
from spikevla_cli.vln.evaluator import run_episode  # noqa: E402
from spikevla_cli.vln.sim import DiscreteSim, SimConfig  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data-dir", type=Path, default=ROOT / "data" / "vln" / "embedded")
    ap.add_argument("--split", default="val_unseen")
    ap.add_argument("--episodes", type=int, default=20)
    ap.add_argument("--width", type=int, default=224)
    ap.add_argument("--height", type=int, default=224)
    ap.add_argument("--hfov", type=float, default=90.0)
    ap.add_argument("--no-render", action="store_true")
    ap.add_argument("--legged", action="store_true", help="backend.mode=legged (conf/backend/embedded.yaml)")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    eps, _ = load_r2r(args.data_dir, args.split)
    eps = eps[: args.episodes]
    cfg = SimConfig(width=args.width, height=args.height, hfov=args.hfov, render=not args.no_render)
    t0 = time.perf_counter()
    if args.legged:
        from omegaconf import OmegaConf

        from spikevla_cli.vln.legged import LeggedSim

        sim = LeggedSim(
            args.data_dir / "scenes", cfg, OmegaConf.load(ROOT / "conf/backend/embedded.yaml").legged
        )
    else:
        sim = DiscreteSim(args.data_dir / "scenes", cfg)
        for sid in dict.fromkeys(
            e.scene_id for e in eps
        ):  # build grids and GL contexts outside the timed loop
            scene = sim.load_scene(sid)
            if cfg.render:
                scene.render(scene.grid.centers[0, 0], 0.0, cfg.sensor_height)
    setup = time.perf_counter() - t0
    sim.timers = {"render": 0.0, "sim": 0.0}
    steps, t0 = 0, time.perf_counter()
    succ = sim_s = 0.0
    for ep in eps:
        rec = run_episode(sim, OracleAgent(), ep, 500, {})
        steps += rec["steps"]
        succ += rec["success"]
        sim_s += rec.get("sim_time_s", 0.0)
    wall = time.perf_counter() - t0
    sim.close()  # free GL contexts before interpreter shutdown
    render, simt = sim.timers["render"], sim.timers["sim"]
    row = {
        "steps_per_s": steps / wall,
        "ms_per_step": 1000 * wall / steps,
        "render_share": render / wall,
        "sim_share": simt / wall,
        "other_share": max(0.0, 1 - (render + simt) / wall),
        "steps": steps,
        "episodes": len(eps),
        "oracle_sr": succ / len(eps),
        "setup_s": setup,
        "render": cfg.render,
        "resolution": f"{args.width}x{args.height}",
        "mujoco_gl": os.environ.get("MUJOCO_GL"),
        "mode": "legged" if args.legged else "discrete",
    }
    if args.legged:  # simulated seconds per wall second (the Go2 walks 0.5 s per action)
        row["real_time_factor"] = sim_s / wall
    print(f"{'metric':<14}{'value':>12}")
    for k, v in row.items():
        print(f"{k:<14}{v:>12.3f}" if isinstance(v, float) else f"{k:<14}{v!s:>12}")
    if args.json:
        print(json.dumps(row))


if __name__ == "__main__":
    main()
