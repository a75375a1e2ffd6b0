"""``oracle_agreement`` of eval runs written before the evaluator logged it, by replaying their actions.

    python scripts/vln_agreement.py outputs/vla_eval/<run> [<run> ...]          # one line per run
    python scripts/vln_agreement.py --check outputs/vla_eval/<new run>          # replay == the logged value
    python scripts/vln_agreement.py --config <run>/.hydra/config.yaml <dir with only episodes.jsonl>
    python scripts/vln_agreement.py --confusion <run>      # + the on-policy confusion (the agent.confusion layout)

Each run dir's own ``.hydra/config.yaml`` rebuilds its benchmark and discrete backend (rendering off: the sensor
does not need images); every episode's recorded actions are replayed from its start pose, and the share of steps
that took the shortest-path sensor's action is that episode's agreement (the discrete simulator is deterministic,
so the replay visits the states the agent visited). The mean over episodes is what ``spikevla eval`` logs.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def replay(run: Path, config: Path | None = None) -> tuple[float, list[float], list[float], np.ndarray]:
    """(mean agreement, per-episode agreement by replay, per-episode logged values where present, confusion).

    The confusion counts steps: row = the sensor's action, column = the agent's (STOP, FORWARD, LEFT, RIGHT).

    ``config``: the eval config to rebuild the backend from (default: the run's own ``.hydra/config.yaml``).
    """
    from omegaconf import OmegaConf

    from spikevla_cli.errors import SpikevlaError
    from spikevla_cli.vln.benchmark import load_benchmark, make_env

    cfg = OmegaConf.load(config or run / ".hydra" / "config.yaml")
    if str(cfg.backend.get("mode", "discrete")) != "discrete" or str(cfg.backend.name) != "embedded":
        raise SpikevlaError(f"{run}: only embedded discrete runs replay exactly (backend={cfg.backend.name})")
    cfg.backend.render = False
    bench = load_benchmark(cfg.benchmark)
    env = make_env(cfg, bench)
    by_id = {e.episode_id: e for e in bench.episodes}
    got, logged, confusion = [], [], np.zeros((4, 4), dtype=np.int64)
    for line in (run / "episodes.jsonl").read_text().splitlines():
        rec = json.loads(line)
        obs, agree = env.reset(by_id[rec["episode_id"]]), 0
        for a in rec["actions"]:
            agree += int(a) == int(obs["shortest_path_sensor"])
            confusion[int(obs["shortest_path_sensor"]), int(a)] += 1
            obs = env.step(int(a))
        got.append(agree / max(len(rec["actions"]), 1))
        if "oracle_agreement" in rec:
            logged.append(float(rec["oracle_agreement"]))
    return sum(got) / len(got), got, logged, confusion


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", type=Path, help="eval run dirs (episodes.jsonl + .hydra/config.yaml)")
    ap.add_argument("--config", type=Path, help="an eval config.yaml for runs without their own .hydra/")
    ap.add_argument("--confusion", action="store_true", help="also print the on-policy confusion matrix")
    ap.add_argument("--check", action="store_true", help="fail unless the replay equals the logged values")
    args = ap.parse_args()
    for run in args.runs:
        mean, got, logged, confusion = replay(run, args.config)
        print(f"{run}: oracle_agreement {mean:.4f} over {len(got)} episodes")
        if args.confusion:
            print(f"  confusion (rows: sensor STOP/FORWARD/LEFT/RIGHT, columns: agent): {confusion.tolist()}")
        same = len(logged) == len(got) and all(abs(a - b) <= 1e-9 for a, b in zip(got, logged, strict=True))
        if args.check and not same:
            sys.exit(f"{run}: the replay differs from the logged oracle_agreement")


if __name__ == "__main__":
    main()
