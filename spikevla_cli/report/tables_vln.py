"""VLN-CE tables from ``spikevla eval embedded|r2r|rxr`` runs: tab:table1, tab:table2, tab:table3, tab:vlt, tab:quant.

Rows are the latest run (FINISHED, ``benchmark.split=val_unseen``) per method on a benchmark and backend mode;
OS/SR/SPL/nDTW are shown in %, as in the paper. The VLA rows the paper has are always present: filled from runs
with ``agent=vla`` (see :mod:`spikevla_cli.report.vla_runs` for the params read), else saying what is missing.
"""

from __future__ import annotations

from dataclasses import dataclass

from spikevla_cli.report import vla_runs
from spikevla_cli.report.model import Col, Row, Table, empty, fill, paper_rows
from spikevla_cli.report.runs import Run, RunStore

SPLIT = "val_unseen"


@dataclass(frozen=True)
class Bench:
    """Where a block of columns comes from: a benchmark, a backend mode, and what running it needs."""

    name: str  #: benchmark.name
    mode: str  #: backend.mode
    title: str
    needs: str  #: reason shown when the store has no run of it
    command: str


EMBEDDED = Bench(
    "embedded", "discrete", "Embedded val-unseen", "no eval embedded run", "spikevla eval embedded"
)
LEGGED = Bench("embedded", "legged", "Embedded legged (Go2) val-unseen", "no legged eval run",
               "spikevla eval embedded experiment=paper_table3_legged")  # fmt: skip
R2R = Bench("r2r", "discrete", "R2R Val-Unseen", "needs MP3D + R2R-CE (habitat-sim)",
            "spikevla eval r2r experiment=paper_table1_r2r")  # fmt: skip
RXR = Bench("rxr", "discrete", "RxR Val-Unseen", "needs MP3D + RxR-CE (habitat-sim)",
            "spikevla eval rxr experiment=paper_table2_rxr")  # fmt: skip


def nav_cols(keys: list[str], group: str, prefix: str = "") -> list[Col]:
    """NE (m) and OS/SR/SPL/nDTW (%) columns."""
    spec = {
        "ne": ("NE ↓", r"NE $\downarrow$", 1.0),
        "os": ("OS ↑", r"OS $\uparrow$", 100.0),
        "sr": ("SR ↑", r"SR $\uparrow$", 100.0),
        "spl": ("SPL ↑", r"SPL $\uparrow$", 100.0),
        "ndtw": ("nDTW ↑", r"nDTW $\uparrow$", 100.0),
    }
    tag = prefix.rstrip("_").upper() + " " if prefix else ""  # two benchmark blocks: "R2R NE", "RXR NE"
    return [Col(prefix + k, tag + spec[k][0], spec[k][1], (k,), spec[k][2], 2, group) for k in keys]


def resource_cols(mem_gb: bool = False) -> list[Col]:
    g = "Resource Efficiency"
    mem = (
        Col("mem_gb", "Mem(GB) ↓", r"Mem(GB) $\downarrow$", ("mem_mb",), 1 / 1024, 2, g)
        if mem_gb
        else Col("mem_mb", "Mem(MB) ↓", r"Mem(MB) $\downarrow$", ("mem_mb",), 1.0, 2, g)
    )
    return [
        mem,
        Col("energy_j", "Eng(J) ↓", r"Eng(J) $\downarrow$", ("energy_j",), 1.0, 2, g),
        Col("ace", "ACEs(1e12) ↓", r"ACEs($10^{12}$) $\downarrow$", ("ace",), 1e-12, 2, g),
    ]


def vln_runs(store: RunStore, bench: Bench) -> list[Run]:
    """Latest-first eval runs of ``bench`` on val_unseen."""
    runs = store.select(None, benchmark__name=bench.name, backend__mode=bench.mode, benchmark__split=SPLIT)
    return [r for r in runs if r.stage.startswith("eval ")]


def latest_by_method(runs: list[Run]) -> dict[str, Run]:
    out: dict[str, Run] = {}
    for r in runs:  # newest first: the first seen per method wins
        out.setdefault(vla_runs.method(r), r)
    return out


def _label(run: Run, method: str, max_steps: int | None = None) -> str:
    """``method (n=<episodes>)``; ``, <= k steps`` too when the run capped episodes below the table's longest."""
    n = run.metric("episodes")
    cap = run.param("benchmark.task.max_steps")
    capped = cap is not None and max_steps is not None and int(float(cap)) < max_steps
    extra = [f"n={int(n)}"] if n is not None else []
    extra += [f"<= {int(float(cap))} steps"] if capped else []
    return f"{method} ({', '.join(extra)})" if extra else method


def _max_steps(runs: list[Run]) -> int | None:
    caps = [int(float(c)) for r in runs if (c := r.param("benchmark.task.max_steps")) is not None]
    return max(caps) if caps else None


def vla_reason(store: RunStore, need: vla_runs.Variant | None, bench: Bench, bench_runs: list[Run],
               command: str = "agent=vla ...") -> str:  # fmt: skip
    """Why a VLA row of ``bench`` is empty: the benchmark, the VLA, Spike-L, the INT4 baselines, or not run yet.

    ``command``: what to add to ``spikevla eval <benchmark>`` to run it (a preset, or the agent overrides).
    """
    reasons = [] if bench_runs else [bench.needs]
    vla = [r for r in store.runs if vla_runs.is_vla(r)]
    if not vla and not store.select("finetune"):
        reasons.append("needs the VLA (finetune)")
    elif need is not None and need.language and not any(vla_runs.variant(r).language for r in vla):
        reasons.append("needs Spike-L")
    elif need is not None and need.vision and not any(vla_runs.variant(r).vision for r in vla):
        reasons.append("needs Spike-V in the VLA")
    elif need is not None and need.quant and not any(vla_runs.variant(r).quant for r in vla):
        reasons.append("needs the INT4 baselines (agent.quant)")
    if not reasons:
        reasons.append(f"not run: `{bench.command.split(' experiment=')[0]} {command}`")
    return "; ".join(reasons)


# tab:table1/2/3 rows for the VLA: the ANN, its shuffled-instruction ablation, the full SpikeVLA (each T found)
_ANN = vla_runs.Variant(False, False, None, None)
METHOD_VLA_ROWS = {
    "VLA (ANN)": (_ANN, "agent=vla"),
    "VLA (ANN, shuffled instructions)": (_ANN, "agent=vla agent.instructions=shuffled"),
    "SpikeVLA": (vla_runs.Variant(True, True, None, None), "agent=vla agent.spiking=true"),
}


def _in_method_table(run: Run) -> bool:
    """VLA runs in tab:table1/2/3: the ANN and the full SpikeVLA; the partial/quantized ones are tab:vlt/quant's."""
    if not vla_runs.is_vla(run) or run.tags.get("spikevla.variant"):
        return True
    v = vla_runs.variant(run)
    return v.ann or v.full


def method_table(
    store: RunStore, key: str, paper_key: str, title: str, bench: Bench, nav: list[str]
) -> Table:
    """tab:table1 / tab:table2 / tab:table3 layout: one row per method found, plus the VLA rows."""
    cols = nav_cols(nav, bench.title) + resource_cols()
    prows, source = paper_rows(paper_key)
    table = Table(key, f"tab:{paper_key}", title, "Method", cols, paper_rows=prows, paper_source=source)
    runs = vln_runs(store, bench)
    found = latest_by_method([r for r in runs if _in_method_table(r)])
    cap = _max_steps(list(found.values()))
    for method in sorted(found, key=vla_runs.order):
        run = found[method]
        no_model = run.param("agent.name") in vla_runs.NO_MODEL
        cells = fill(run, cols, "n/a (no model)" if no_model else "not logged")
        table.rows.append(Row(_label(run, method, cap), cells, run.run_id))
        invalid = run.metric("invalid_actions")
        if vla_runs.is_vla(run) and invalid is not None:
            table.notes.append(f"{method}: {invalid:.2f} invalid actions per episode (unparseable answers).")
    for label, (need, command) in METHOD_VLA_ROWS.items():
        if not any(m == label or m.startswith(label + " (") for m in found):
            table.rows.append(Row(label, empty(cols, vla_reason(store, need, bench, runs, command))))
    if not runs:
        table.notes.append(f"No {bench.title} run in this store ({bench.needs}); run `{bench.command}`.")
    return table


def _variant_rows(store: RunStore, wanted: dict[str, vla_runs.Variant], benches: list[tuple[Bench, list[str]]],
                  key: str, paper_key: str, title: str, preset: str, mem_gb: bool = False) -> Table:  # fmt: skip
    """tab:vlt / tab:quant layout: fixed VLA variants as rows, one block of columns per benchmark."""
    prefix = len(benches) > 1
    cols: list[Col] = []
    for bench, nav in benches:
        cols += nav_cols(nav, bench.title, f"{bench.name}_" if prefix else "")
    res = resource_cols(mem_gb)
    cols += res
    prows, source = paper_rows(paper_key)
    if not prefix and paper_key == "vlt":  # one embedded block: show the paper's R2R-CE block beside it
        prows = [
            Row(r.label, {k.removeprefix("r2r_"): v for k, v in r.cells.items()}, paper=True) for r in prows
        ]
    table = Table(key, f"tab:{paper_key}", title, "Variant", cols, paper_rows=prows, paper_source=source)
    for label, need in wanted.items():
        cells: dict = {}
        first: Run | None = None
        why = ""
        for bench, nav in benches:
            runs = vln_runs(store, bench)
            match = [r for r in runs if vla_runs.is_vla(r) and vla_runs.own_instructions(r)
                     and _matches(vla_runs.variant(r), need)]  # fmt: skip
            bcols = nav_cols(nav, bench.title, f"{bench.name}_" if prefix else "")
            if match:
                cells.update(fill(match[0], bcols))
                first = first or match[0]
            else:
                reason = vla_reason(store, need, bench, runs, f"experiment={preset}")
                why = why or reason
                cells.update(empty(bcols, reason))
        cells.update(fill(first, res) if first else empty(res, why))
        if first is None:
            table.rows.append(Row(label, cells))
            continue
        t = vla_runs.variant(first).timesteps
        shown = (
            f"{label} (T={t})" if t and need.timesteps is None else label
        )  # a row open to any T says which
        table.rows.append(Row(_label(first, shown), cells, first.run_id))
    table.notes.append("Eng(J): energy per episode (mean over the run's episodes).")
    return table


def _matches(v: vla_runs.Variant, need: vla_runs.Variant) -> bool:
    same = (v.vision, v.language, v.quant) == (need.vision, need.language, need.quant)
    return same and (need.timesteps is None or v.timesteps == need.timesteps)


V = vla_runs.Variant
VLT_ROWS = {  # tab:vlt's rows (w/o V at both T: the paper gives no T for it), then the INT4 ANN baselines
    "VLA (ANN)": V(False, False, None, None),
    "SpikeVLA w/o V (T=8)": V(False, True, 8, None),
    "SpikeVLA w/o V (T=16)": V(False, True, 16, None),
    "SpikeVLA w/o L (T=8)": V(True, False, 8, None),
    "SpikeVLA w/o L (T=16)": V(True, False, 16, None),
    "SpikeVLA (T=8)": V(True, True, 8, None),
    "SpikeVLA (T=16)": V(True, True, 16, None),
    "VLA (INT4 RTN)": V(False, False, None, "int4_rtn"),
    "VLA (INT4 GPTQ)": V(False, False, None, "int4_gptq"),
}
QUANT_ROWS = {"VLA (FP)": V(False, False, None, None), "VLA (INT4 RTN)": V(False, False, None, "int4_rtn"),
              "VLA (INT4 GPTQ)": V(False, False, None, "int4_gptq"),
              "SpikeVLA": V(True, True, None, None)}  # fmt: skip


def build(store: RunStore) -> list[Table]:
    """Every VLN table: the paper's layouts on the embedded benchmark and on R2R-CE / RxR-CE at full scale."""
    t1, t2 = ["ne", "os", "sr", "spl"], ["ne", "sr", "spl", "ndtw"]
    return [
        method_table(store, "table1_embedded", "table1", "tab:table1 layout on the embedded benchmark", EMBEDDED, t1),
        method_table(store, "table2_embedded", "table2", "tab:table2 layout on the embedded benchmark", EMBEDDED, t2),
        method_table(store, "table3_legged", "table3", "tab:table3 layout: VLN with the Go2 walking (embedded legged)",
                     LEGGED, t1),
        method_table(store, "table1_r2r", "table1", "tab:table1: R2R-CE val-unseen", R2R, t1),
        method_table(store, "table2_rxr", "table2", "tab:table2: RxR-CE val-unseen", RXR, t2),
        _variant_rows(store, VLT_ROWS, [(EMBEDDED, t1 + ["ndtw"])], "vlt_embedded", "vlt",
                      "tab:vlt layout on the embedded benchmark (spiking modules ablation)", "paper_modules"),
        _variant_rows(store, VLT_ROWS, [(R2R, t1), (RXR, t2)], "vlt", "vlt", "tab:vlt: R2R-CE and RxR-CE",
                      "paper_modules"),
        _variant_rows(store, QUANT_ROWS, [(EMBEDDED, t1)], "quant_embedded", "quant",
                      "tab:quant layout on the embedded benchmark (vs a quantized VLA)", "paper_quant", mem_gb=True),
        _variant_rows(store, QUANT_ROWS, [(R2R, t1)], "quant", "quant", "tab:quant: R2R-CE", "paper_quant",
                      mem_gb=True),
    ]  # fmt: skip
