"""Runs logged into a real (sqlite) MLflow store the way the stages log them: params flattened from the config,
the ``spikevla.*`` tags, metrics with steps. The report tests read them back through MLflow like any store."""

from __future__ import annotations

from collections.abc import Mapping

from mlflow.entities import Metric, Param
from mlflow.tracking import MlflowClient


def log_run(
    client: MlflowClient,
    experiment: str,
    stage: str,
    params: Mapping[str, object],
    metrics: Mapping[str, float | Mapping[int, float]] = (),
    tags: Mapping[str, str] | None = None,
    status: str = "FINISHED",
    parent: str | None = None,
) -> str:
    """Create one finished run; a metric given as ``{step: value}`` becomes a history. Returns the run id."""
    exp = client.get_experiment_by_name(experiment)
    exp_id = exp.experiment_id if exp else client.create_experiment(experiment)
    all_tags = {"spikevla.stage": stage, **(tags or {})}
    if parent:
        all_tags["mlflow.parentRunId"] = parent
    run = client.create_run(exp_id, tags=all_tags)
    rid = run.info.run_id
    rows = []
    for key, value in dict(metrics).items():
        series = value if isinstance(value, Mapping) else {0: value}
        rows += [Metric(key, float(v), 0, int(step)) for step, v in series.items()]
    client.log_batch(rid, metrics=rows, params=[Param(k, str(v)) for k, v in params.items()])
    client.set_terminated(rid, status=status)
    return rid


def vln_params(agent: str, bench: str = "embedded", mode: str = "discrete", **extra: object) -> dict:
    return {"agent.name": agent, "benchmark.name": bench, "backend.mode": mode, "benchmark.split": "val_unseen",
            **extra}  # fmt: skip


NAV = {"ne": 2.0, "os": 0.75, "sr": 0.5, "spl": 0.25, "ndtw": 0.6, "episodes": 4}
