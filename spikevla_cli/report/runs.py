"""The runs a report is made of, read from MLflow only (never from files the stages left on disk).

Filters (``report.*``): ``experiments`` (names; null = every experiment but the report's own), ``parent_run``
(only descendants of that run: a sweep parent, your own parent run), ``tag`` (``key=value``: tag
``spikevla.<key>`` as ``tracking.tags.<key>`` logs it, or the literal tag key when it contains a dot) and
``status`` (default FINISHED only: a FAILED or KILLED run never fills a cell).
"""

from __future__ import annotations

import tempfile
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path

from mlflow.tracking import MlflowClient

from spikevla_cli.errors import SpikevlaError

REPORT_STAGE = "report"


@dataclass
class Run:
    """One MLflow run as the report sees it (latest metric values; histories fetched on demand)."""

    run_id: str
    experiment: str
    name: str
    status: str
    start_time: int
    params: dict[str, str]
    tags: dict[str, str]
    metrics: dict[str, float]

    @property
    def stage(self) -> str:
        return self.tags.get("spikevla.stage", "")

    @property
    def parent(self) -> str | None:
        return self.tags.get("mlflow.parentRunId")

    def param(self, *keys: str, default: str | None = None) -> str | None:
        """The first of ``keys`` this run has as a param."""
        for key in keys:
            if key in self.params:
                return self.params[key]
        return default

    def metric(self, *keys: str) -> float | None:
        """The first of ``keys`` this run logged (its latest value)."""
        for key in keys:
            if key in self.metrics:
                return self.metrics[key]
        return None


@dataclass
class RunStore:
    """The filtered runs plus the client they came from (for histories and artifacts)."""

    client: MlflowClient
    runs: list[Run]
    filters: dict[str, str] = field(default_factory=dict)

    def select(self, stage: str | None = None, **params: str) -> list[Run]:
        """Runs of ``stage`` whose params equal ``params`` (keys with ``__`` for ``.``), newest first."""
        want = {k.replace("__", "."): str(v) for k, v in params.items()}
        out = [
            r
            for r in self.runs
            if (stage is None or r.stage == stage)
            and r.tags.get("spikevla.sweep") != "parent"  # a sweep's parent holds no results of its own
            and all(r.params.get(k) == v for k, v in want.items())
        ]
        return sorted(out, key=lambda r: r.start_time, reverse=True)

    def children(self, parent_id: str) -> list[Run]:
        """The selected runs whose MLflow parent is ``parent_id``."""
        return [r for r in self.runs if r.parent == parent_id]

    def history(self, run: Run, key: str) -> list[tuple[int, float]]:
        """``[(step, value)]`` of a metric, sorted by step (the last value per step)."""
        by_step = {m.step: m.value for m in self.client.get_metric_history(run.run_id, key)}
        return sorted(by_step.items())

    def artifact(self, run: Run, path: str) -> Path | None:
        """Download one artifact of ``run`` into a temporary dir; None when the run has no such artifact."""
        try:
            where = self.client.download_artifacts(
                run.run_id, path, tempfile.mkdtemp(prefix="spikevla-report-")
            )
        except Exception:  # absent artifact, or a store that cannot serve it
            return None
        return Path(where) if Path(where).is_file() else None


def parse_tag(tag: str | None) -> tuple[str, str] | None:
    """``"table:ann2sn"`` or ``"table=ann2sn"`` -> ``("spikevla.table", "ann2sn")``; a dotted key stays literal.

    ``key:value`` needs no quoting on Hydra's command line (``report.tag=demo:1``); ``key=value`` must be quoted
    there (``'report.tag="demo=1"'``).
    """
    if tag in (None, "", "null"):
        return None
    text = str(tag)
    sep_at = min((i for i in (text.find("="), text.find(":")) if i >= 0), default=-1)
    key, value = (text[:sep_at], text[sep_at + 1 :]) if sep_at > 0 else ("", "")
    if not key:
        raise SpikevlaError(f"report.tag={tag}: expected key:value (e.g. report.tag=demo:1)")
    return (key if "." in key else f"spikevla.{key}"), value


def _descendants(client: MlflowClient, exp_ids: list[str], root: str) -> set[str]:
    seen, frontier = {root}, [root]
    while frontier:
        parent = frontier.pop()
        for r in client.search_runs(exp_ids, filter_string=f"tags.mlflow.parentRunId = '{parent}'"):
            if r.info.run_id not in seen:
                seen.add(r.info.run_id)
                frontier.append(r.info.run_id)
    return seen


def collect(
    client: MlflowClient,
    experiments: Iterable[str] | None,
    parent_run: str | None,
    tag: str | None,
    status: Iterable[str],
    exclude_experiment: str | None = None,
    max_runs: int = 5000,
) -> RunStore:
    """Read the runs the filters select (report runs themselves never count)."""
    all_exps = {e.name: e for e in client.search_experiments()}
    if experiments:
        missing = [n for n in experiments if n not in all_exps]
        if missing:
            known = ", ".join(sorted(all_exps)) or "none"
            raise SpikevlaError(
                f"report.experiments={list(experiments)}: no experiment {missing[0]!r} in this store (has: {known})"
            )
        exps = [all_exps[n] for n in experiments]
    else:
        exps = [e for n, e in all_exps.items() if n != exclude_experiment]
    ids = [e.experiment_id for e in exps]
    names = {e.experiment_id: e.name for e in exps}
    raw = client.search_runs(ids, max_results=max_runs) if ids else []
    keep = None
    if parent_run:
        try:
            client.get_run(str(parent_run))
        except Exception:
            raise SpikevlaError(f"report.parent_run={parent_run}: no such run in this store") from None
        keep = _descendants(client, ids, str(parent_run))
    tag_kv = parse_tag(tag)
    wanted = {str(s).upper() for s in status}
    runs = []
    for r in raw:
        tags = dict(r.data.tags)
        if tags.get("spikevla.stage") == REPORT_STAGE or r.info.status not in wanted:
            continue
        if keep is not None and r.info.run_id not in keep:
            continue
        if tag_kv and tags.get(tag_kv[0]) != tag_kv[1]:
            continue
        runs.append(
            Run(
                r.info.run_id,
                names.get(r.info.experiment_id, r.info.experiment_id),
                r.info.run_name or "",
                r.info.status,
                int(r.info.start_time or 0),
                dict(r.data.params),
                tags,
                dict(r.data.metrics),
            )
        )
    filters = {"experiments": ", ".join(names.values()) or "none", "parent_run": str(parent_run or "any")}
    filters.update(tag=str(tag or "any"), status=", ".join(sorted(wanted)))
    return RunStore(client, runs, filters)
