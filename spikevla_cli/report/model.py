"""What a report table is: columns in the paper's units, our rows (from runs), the paper's rows, and reasons.

A cell holds a number or the reason it is empty ("needs MP3D + habitat-sim", "needs the VLA (finetune)", "n/a (no
model)"); the renderers turn reasons into footnotes, so every empty cell says why.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from importlib import resources
from typing import Any

import yaml

from spikevla_cli.report.runs import Run

PAPER_FILE = "paper_values.yaml"


@dataclass(frozen=True)
class Col:
    """A column: ``key`` (also the key of the paper's value), headers, the run metrics it reads, a scale."""

    key: str
    header: str  #: markdown header, e.g. "SR ↑"
    tex: str  #: LaTeX header, e.g. r"SR $\uparrow$"
    metrics: tuple[
        str, ...
    ] = ()  #: metric names tried in order; () = a config/label column filled by the builder
    scale: float = 1.0  #: ours * scale = the paper's unit (fraction -> %, J -> uJ, ACE -> 1e12)
    digits: int = 2
    group: str = ""  #: spanning header in LaTeX ("R2R Val-Unseen", "Resource Efficiency")


@dataclass
class Row:
    """One row: a label and ``{column key: number | str (a config value) | Reason}``."""

    label: str
    cells: dict[str, Any] = field(default_factory=dict)
    run_id: str | None = None
    paper: bool = False  #: a published number, not ours


@dataclass(frozen=True)
class Reason:
    """Why a cell is empty."""

    text: str


@dataclass
class Table:
    """One of the paper's tables, in its layout, filled from runs."""

    key: str  #: our id, e.g. ``table1_embedded``
    label: str  #: the paper's label, e.g. ``tab:table1``
    title: str
    row_header: str
    columns: list[Col]
    rows: list[Row] = field(default_factory=list)
    paper_rows: list[Row] = field(default_factory=list)
    paper_source: str = ""
    notes: list[str] = field(default_factory=list)

    @property
    def filled(self) -> int:
        """Number of our cells that hold a number."""
        return sum(isinstance(v, (int, float)) for r in self.rows for v in r.cells.values())

    @property
    def reasons(self) -> list[str]:
        """Distinct reasons of the empty cells, in order of appearance."""
        out: list[str] = []
        for r in self.rows:
            for c in self.columns:
                v = r.cells.get(c.key)
                if isinstance(v, Reason) and v.text not in out:
                    out.append(v.text)
        return out


def fill(run: Run, columns: list[Col], absent: str = "not logged") -> dict[str, Any]:
    """Cells of the metric columns from ``run`` (scaled to the paper's unit); a missing metric is a Reason."""
    cells: dict[str, Any] = {}
    for c in columns:
        if not c.metrics:
            continue
        v = run.metric(*c.metrics)
        cells[c.key] = Reason(absent) if v is None else float(v) * c.scale
    return cells


def empty(columns: list[Col], reason: str) -> dict[str, Any]:
    """Every metric column empty for the same reason."""
    return {c.key: Reason(reason) for c in columns if c.metrics}


@functools.lru_cache(maxsize=1)
def paper_values() -> dict[str, dict]:
    """The paper's published numbers (``paper_values.yaml``, one block per table, each citing its table)."""
    text = resources.files("spikevla_cli.report").joinpath(PAPER_FILE).read_text()
    return yaml.safe_load(text)


def paper_rows(key: str) -> tuple[list[Row], str]:
    """(rows, source) of the paper's table ``key``; ([], "") when the paper has no such table."""
    block = paper_values().get(key)
    if not block:
        return [], ""
    cols = block["columns"]
    rows = []
    for values in block["rows"]:
        cells = {c: v for c, v in zip(cols[1:], values[1:], strict=True) if v is not None}
        rows.append(Row(str(values[0]), cells, paper=True))
    return rows, str(block["source"])
