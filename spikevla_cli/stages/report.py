"""``spikevla report``: the runs of an MLflow store -> the paper's tables (report.md, report.tex) and plots.

Life cycle: read the runs the ``report.*`` filters select, from MLflow only (spikevla_cli/report/runs.py) -> fill
every table layout of the paper (a cell we cannot fill says why) -> draw the plots -> write report.md / report.tex
into ``report.out`` -> log them and the plots as this run's artifacts (the report is itself a run) -> print the
main table and the report's path.
"""

from __future__ import annotations

import logging
import os
import time
from pathlib import Path
from typing import Any

from omegaconf import DictConfig, OmegaConf

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.report import build_tables, plots, render
from spikevla_cli.report.model import Table
from spikevla_cli.report.runs import RunStore, collect
from spikevla_cli.tracking import TrackedRun

log = logging.getLogger(__name__)
FORMATS = ("md", "tex")


def _paper_on(value: object) -> bool:
    if isinstance(value, bool):
        return value
    if str(value).lower() in ("on", "true", "1", "yes"):
        return True
    if str(value).lower() in ("off", "false", "0", "no"):
        return False
    raise SpikevlaError(f"report.paper_values={value}: expected on or off")


def _list(value: Any, key: str) -> list[str]:
    if value is None:
        return []
    if OmegaConf.is_list(value) or isinstance(value, (list, tuple)):
        return [str(v) for v in value]
    if isinstance(value, str):
        return [v.strip() for v in value.split(",") if v.strip()]
    raise SpikevlaError(f"{key}={value}: expected a list, e.g. {key}=[a,b]")


def run(cfg: DictConfig, tracker: TrackedRun) -> dict[str, float]:
    """Write the report; returns counts (tables, filled cells, runs read)."""
    rc = cfg.report
    os.environ.setdefault(
        "MLFLOW_ENABLE_ARTIFACTS_PROGRESS_BAR", "false"
    )  # one bar per downloaded plot otherwise
    paper = _paper_on(rc.paper_values)
    formats = _list(rc.formats, "report.formats")
    bad = [f for f in formats if f not in FORMATS]
    if bad or not formats:
        raise SpikevlaError(f"report.formats={rc.formats}: expected a non-empty subset of [md, tex]")
    out = Path(str(rc.out)) if rc.out else Path(tracker.output_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise SpikevlaError(f"report.out={rc.out}: cannot create the directory ({err.strerror})") from None
    store = collect(tracker.client, _list(rc.experiments, "report.experiments"), rc.parent_run, rc.tag,
                    _list(rc.status, "report.status"), str(cfg.tracking.experiment), int(rc.max_runs))  # fmt: skip
    tables = build_tables(store)
    keys = [t.key for t in tables]
    if str(rc.main) not in keys:
        raise SpikevlaError(f"report.main={rc.main}: no such table; tables: {', '.join(keys)}")
    figures = []
    if bool(rc.plots):
        figures += plots.mse_energy(store, out, paper)
        figures += plots.module_energy(store, out)
        figures += plots.training_curves(store, out)
        figures += plots.trajectories(store, tables, out, int(rc.trajectories))
    title = "SpikeVLA report"
    header = _header(cfg, store, tables, paper)
    files = []
    if "md" in formats:
        body = [f"# {title}", "", *header, ""]
        body += [render.markdown(t, paper) for t in tables]
        body += [f"![{cap}]({name})\n\n*{cap}*\n" for name, cap in figures]
        files.append(_write(out / "report.md", "\n".join(body)))
    if "tex" in formats:
        tex = [
            render.tex_escape(line.replace("**", "").replace("`", "")) + r"\par" for line in header if line
        ]
        tex += [render.latex(t, paper) for t in tables]
        tex += [render.figure_tex(name, cap) for name, cap in figures]
        files.append(_write(out / "report.tex", render.tex_document(tex, title)))
    for f in files:
        tracker.log_artifact(f)
    for name, _ in figures:
        tracker.log_artifact(out / name, "plots")
    tracker.set_tags({"spikevla.report_dir": out.resolve()})
    main = next(t for t in tables if t.key == str(rc.main))
    print(render.markdown(main, paper=False), end="")  # the paper's rows beside ours: in report.md
    print(f"report: {files[0].resolve()}" + "".join(f"\n        {f.resolve()}" for f in files[1:]))
    metrics = {"tables": float(len(tables)), "filled_cells": float(sum(t.filled for t in tables)),
               "runs_read": float(len(store.runs)), "figures": float(len(figures))}  # fmt: skip
    tracker.log_metrics(metrics)
    return metrics


def _header(cfg: DictConfig, store: RunStore, tables: list[Table], paper: bool) -> list[str]:
    missing: list[str] = []
    for t in tables:
        for reason in t.reasons:
            if reason.startswith("needs") and reason not in missing:
                missing += [r for r in reason.split("; ") if r.startswith("needs") and r not in missing]
    lines = [
        f"Generated {time.strftime('%Y-%m-%d %H:%M:%S')} from MLflow `{cfg.tracking.uri}`: {len(store.runs)} runs "
        f"(experiments: {store.filters['experiments']}; parent run: {store.filters['parent_run']}; tag: "
        f"{store.filters['tag']}; status: {store.filters['status']}).",
        "",
        "Rows are the latest matching run per method; (a), (b)... mark cells we cannot fill and say why. "
        + (
            "Rows prefixed *paper:* are the paper's published numbers (source under each table), never ours. "
            if paper
            else "The paper's published numbers are off (report.paper_values=off). "
        )
        + "OS/SR/SPL/nDTW in %, NE in m; the embedded benchmark is not R2R-CE, so its numbers are not comparable "
        "with the paper's R2R-CE rows, only laid out the same way.",
    ]
    if missing:
        lines += ["", "**What is missing:** " + "; ".join(sorted(set(missing), key=missing.index)) + "."]
    return lines


def _write(path: Path, text: str) -> Path:
    path.write_text(text)
    log.info("wrote %s", path)
    return path
