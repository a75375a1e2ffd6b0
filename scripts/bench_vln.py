"""Throughput of the embedded VLN backend: oracle agent steps/s with egocentric rendering on.

    MUJOCO_GL=osmesa python scripts/bench_vln.py                 # discrete mode, 20 val_unseen episodes
    MUJOCO_GL=egl python scripts/bench_vln.py --episodes 60 --width 224 --height 224 --json
    python scripts/bench_vln.py --repeats 3 --json              # spread over 3 runs (the machine may be busy)
    MENAGERIE_ROOT=/path/to/mujoco_menagerie python scripts/bench_vln.py --legged --episodes 5   # Go2 walks

Prints a table (steps/s, ms per step, render / simulation / metrics+agent shares of the wall time) and with
``--json`` one JSON line last with at least ``steps_per_s`` (the median of ``--repeats`` runs, each run's value
in ``steps_per_s_runs``), ``steps_per_cpu_s`` (steps per CPU second of this process: what a free core would
give) and the load average while it ran. Scene loading (visibility graphs, GL contexts) is
excluded from the step loop (``setup_s``); the geodesic per goal and per step is simulation time.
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
from spikevla_cli.vln.embedded.sim import DiscreteSim, SimConfig  # noqa: E402
from spikevla_cli.vln.evaluator import run_episode  # noqa: E402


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
    ap.add_argument("--repeats", type=int, default=1, help="timed runs over the same episodes")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    eps, _ = load_r2r(args.data_dir, args.split)
    eps = eps[: args.episodes]
    cfg = SimConfig(width=args.width, height=args.height, hfov=args.hfov, render=not args.no_render)
    t0 = time.perf_counter()
    if args.legged:
        from omegaconf import OmegaConf

        from spikevla_cli.stages.eval_vln import legged_controller
        from spikevla_cli.vln.embedded.legged import LeggedSim

        legged = OmegaConf.load(ROOT / "conf/backend/embedded.yaml").legged
        legged.checkpoint = str(ROOT / legged.checkpoint)
        sim = LeggedSim(args.data_dir / "scenes", cfg, legged, legged_controller(legged))
    else:
        sim = DiscreteSim(args.data_dir / "scenes", cfg)
        for sid in dict.fromkeys(e.scene_id for e in eps):  # graphs and GL contexts outside the timed loop
            scene = sim.load_scene(sid)
            if cfg.render:
                scene.render(scene.graph.nodes[0], 0.0, cfg.sensor_height)
    setup = time.perf_counter() - t0
    runs = []
    load0 = os.getloadavg()[0]
    for _ in range(max(1, args.repeats)):
        sim.timers = {"render": 0.0, "sim": 0.0}
        steps, t0, c0 = 0, time.perf_counter(), time.process_time()
        succ = sim_s = 0.0
        for ep in eps:
            rec = run_episode(sim, OracleAgent(), ep, 500, {})
            steps += rec["steps"]
            succ += rec["success"]
            sim_s += rec.get("sim_time_s", 0.0)
        wall, cpu = time.perf_counter() - t0, time.process_time() - c0
        runs.append((steps / wall, wall, dict(sim.timers), steps, succ, sim_s, steps / cpu))
    sim.close()  # free GL contexts before interpreter shutdown
    med = sorted(runs, key=lambda r: r[0])[len(runs) // 2]
    sps, wall, timers, steps, succ, sim_s, per_cpu = med
    render, simt = timers["render"], timers["sim"]
    row = {
        "steps_per_s": sps,
        "steps_per_s_runs": [round(r[0], 1) for r in runs],
        "ms_per_step": 1000 * wall / steps,
        # on a busy machine the wall clock measures the queue; CPU seconds of this process measure the work
        "steps_per_cpu_s": per_cpu,
        "steps_per_cpu_s_runs": [round(r[6], 1) for r in runs],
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
        "loadavg_1min": [round(load0, 2), round(os.getloadavg()[0], 2)],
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
