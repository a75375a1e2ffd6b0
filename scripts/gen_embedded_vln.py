"""Generate the embedded VLN benchmark (procedural MuJoCo houses + R2R-CE-format episodes), deterministically.

    python scripts/gen_embedded_vln.py                       # -> data/vln/embedded (the committed copy, all splits)
    python scripts/gen_embedded_vln.py --split train --episodes 5000 --out ~/.cache/spikevla/vln/embedded-v3
    python scripts/gen_embedded_vln.py --out /tmp/emb --seed 1 --unseen-houses 30 --workers 2

Sizes default to conf/benchmark/embedded.yaml `generate`. Re-running with the same arguments rewrites
byte-identical files (gzip mtime 0, seeded generators; each house's episodes depend only on the seed, the split
and the house index, so ``--workers`` does not change the output and a bigger train split extends the smaller).
Prints one JSON line: output directory, episodes per split, seconds.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

from omegaconf import OmegaConf

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
os.environ.setdefault("MUJOCO_GL", "osmesa")  # the landmark visibility test renders segmentation masks

from spikevla_cli.vln.embedded.generate import EmbeddedSpec, generate  # noqa: E402


def main() -> None:
    defaults = OmegaConf.load(ROOT / "conf" / "benchmark" / "embedded.yaml").generate
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=ROOT / "data" / "vln" / "embedded")
    ap.add_argument("--split", choices=["all", "train", "val_seen", "val_unseen"], default="all")
    ap.add_argument("--episodes", type=int, default=None, help="episodes of --split (default: from the spec)")
    ap.add_argument("--workers", type=int, default=1, help="parallel processes (output is the same)")
    for key, val in defaults.items():
        ap.add_argument("--" + key.replace("_", "-"), type=type(val), default=val)
    args = ap.parse_args()
    if args.episodes is not None and args.split == "all":
        ap.error("--episodes needs --split train|val_seen|val_unseen")
    spec = EmbeddedSpec(**{k: getattr(args, k) for k in defaults})
    splits = ("train", "val_seen", "val_unseen") if args.split == "all" else (args.split,)
    t = time.perf_counter()
    counts = generate(args.out.expanduser(), spec, splits, args.episodes, args.workers)
    print(json.dumps({"out": str(args.out), **counts, "seconds": round(time.perf_counter() - t, 1)}))


if __name__ == "__main__":
    main()
