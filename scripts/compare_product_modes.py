#!/usr/bin/env python
"""Spike-V `snn.product_mode` telescoped vs expand, end to end on the embedded default tower.

    python scripts/compare_product_modes.py

Converts the tiny tower twice (same calibration), runs both at T = 16 on 8 evaluation photographs and prints,
at T = 4, 8, 16, each mode's feature MSE against the ANN and the MSE between the modes; then one product unit
alone on random operands (the two formulas agree up to float rounding there).
"""

from __future__ import annotations

import torch
from bench_convert import embedded_tower  # scripts/ is on sys.path when a script is run

from spikevla_cli.snn.converter import ConversionConfig, convert
from spikevla_cli.snn.graded import product_wire


def main() -> None:
    torch.set_num_threads(1)
    ann, batches, x, _ = embedded_tower(8)
    with torch.no_grad():
        ref = ann(**x).last_hidden_state
    outs = {}
    for mode in ("telescoped", "expand"):
        snn = convert(ann, batches, ConversionConfig(timesteps=16, product_mode=mode), progress=False)
        sim = snn.simulate(**x, timesteps=16)
        outs[mode] = {t: sim.decoded(t).last_hidden_state for t in (4, 8, 16)}
    for t in (4, 8, 16):
        a, b = outs["telescoped"][t], outs["expand"][t]
        print(f"T={t}: mse(telescoped, ann)={(a - ref).pow(2).mean():.3e}  mse(expand, ann)="
              f"{(b - ref).pow(2).mean():.3e}  mse(telescoped, expand)={(a - b).pow(2).mean():.3e}")  # fmt: skip
    g = torch.Generator().manual_seed(0)
    a, b = torch.randn(9, 2, 3, 5, 4, generator=g), torch.randn(9, 2, 3, 4, 6, generator=g)
    diff = (product_wire(a, b, "telescoped") - product_wire(a, b, "expand")).abs().max()
    print(f"one unit, random operands: max |telescoped - expand| = {diff:.2e}")


if __name__ == "__main__":
    main()
