"""Generate the embedded VLN benchmark (procedural MuJoCo houses + R2R-CE-format episodes), deterministically.

    python scripts/gen_embedded_vln.py                       # -> data/vln/embedded (the committed copy)
    python scripts/gen_embedded_vln.py --out /tmp/emb --seed 1 --unseen-houses 10

Sizes default to conf/benchmark/embedded.yaml `generate`. Re-running with the same arguments rewrites
byte-identical files (gzip mtime 0, seeded generators).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from omegaconf import OmegaConf

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from spikevla_cli.vln.embedded import EmbeddedSpec, generate  # noqa: E402


def main() -> None:
    defaults = OmegaConf.load(ROOT / "conf" / "benchmark" / "embedded.yaml").generate
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=ROOT / "data" / "vln" / "embedded")
    for key, val in defaults.items():
        ap.add_argument("--" + key.replace("_", "-"), type=type(val), default=val)
    args = ap.parse_args()
    spec = EmbeddedSpec(**{k: getattr(args, k) for k in defaults})
    t = time.perf_counter()
    counts = generate(args.out, spec)
    print(json.dumps({"out": str(args.out), **counts, "seconds": round(time.perf_counter() - t, 1)}))


if __name__ == "__main__":
    main()
