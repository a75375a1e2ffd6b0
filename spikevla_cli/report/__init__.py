"""``spikevla report``: MLflow runs -> the paper's tables (markdown + LaTeX) and plots.

``runs`` reads and filters runs (MLflow only), ``tables_vln`` / ``tables_policy`` fill the paper's layouts,
``render`` writes them, ``plots`` draws the figures, ``paper_values.yaml`` holds the published numbers.
"""

from __future__ import annotations

from spikevla_cli.report import tables_policy, tables_vln
from spikevla_cli.report.model import Table
from spikevla_cli.report.runs import RunStore


def build_tables(store: RunStore) -> list[Table]:
    """Every table of the paper the project has a layout for, in the paper's order of appearance."""
    vln = {t.key: t for t in tables_vln.build(store)}
    pol = {t.key: t for t in tables_policy.build(store)}
    order = ["table1_embedded", "table2_embedded", "table3_legged", "table4", "table1_r2r", "table2_rxr", "table6",
             "quant_embedded", "quant", "ann2sn", "vlt_embedded", "vlt", "action_ablation_T", "action_ablation_P",
             "action_ablation_A", "action_ablation_C"]  # fmt: skip
    both = {**vln, **pol}
    return [both[k] for k in order]


__all__ = ["RunStore", "Table", "build_tables"]
