"""Rewrite a VLA checkpoint directory with its LLM weights stored in fp16 (or bf16); the other parts are copied.

    python scripts/vla_store.py outputs/finetune/<run>/vla data/checkpoints/vla_embedded --llm-dtype fp16

The shipped embedded checkpoint is stored this way: its fp32 LLM file (2,048-token untied embedding and LM head)
was over the 5 MB a tracked file may have. Loading casts back to the compute dtype
(``NavilaVLA.from_pretrained(dtype=torch.float32)``), so the model computes with the fp16-rounded weights in
fp32; docs/vla.md says what that changed in closed loop.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import torch

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from spikevla_cli.errors import SpikevlaError  # noqa: E402
from spikevla_cli.vla.model import NavilaVLA  # noqa: E402

DTYPES = {"fp16": torch.float16, "bf16": torch.bfloat16, "fp32": torch.float32}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("src", type=Path, help="a VLA directory written by spikevla finetune")
    ap.add_argument("dst", type=Path, help="where to write the rewritten directory (may be src)")
    ap.add_argument("--llm-dtype", choices=sorted(DTYPES), default="fp16")
    a = ap.parse_args(argv)
    try:
        vla = NavilaVLA.from_pretrained(a.src, key="src")  # fully loaded before dst is written
    except SpikevlaError as e:
        print(f"vla_store: error: {e}", file=sys.stderr)
        return 2
    readme = (a.src / "README.md").read_text() if (a.src / "README.md").is_file() else None
    out = vla.save_pretrained(a.dst, llm_dtype=DTYPES[a.llm_dtype])
    if readme is not None and not (out / "README.md").exists():
        (out / "README.md").write_text(readme)
    size = sum(p.stat().st_size for p in out.rglob("*") if p.is_file())
    print(f"{out}: LLM stored as {a.llm_dtype}, {size / 1e6:.2f} MB in all")
    return 0


if __name__ == "__main__":
    sys.exit(main())
