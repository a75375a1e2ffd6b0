"""A Hydra callback that gives a multirun (``-m``) one MLflow parent run; every job becomes its child.

The parent's id is written to ``<sweep dir>/.mlflow_parent_run_id`` and exported as an environment variable,
so jobs find it in the same process (basic launcher), in worker processes (joblib/loky) and on other
nodes that share the sweep dir (submitit/SLURM).
"""

from __future__ import annotations

import atexit
import os
from pathlib import Path
from typing import Any

from hydra.experimental.callback import Callback
from omegaconf import DictConfig

# One way only: the callback (launching side) uses run.py to connect; run.py and the jobs read where they sit
# in a sweep from job.py, which imports neither.
from spikevla_cli.tracking.job import (
    FAILED_FILE,
    PARENT_ENV,
    PARENT_FILE,
    in_multirun,
    mark_failed,
    parent_run_id,
)
from spikevla_cli.tracking.params import git_state
from spikevla_cli.tracking.run import connect

__all__ = [
    "PARENT_ENV",
    "PARENT_FILE",
    "MlflowSweepCallback",
    "close_open_parents",
    "in_multirun",
    "mark_failed",
    "parent_run_id",
]

_open: list[MlflowSweepCallback] = []  # parents of this process not yet ended
last_sweep: dict[str, int] = {}  # {"jobs": n, "failed": k} of the last multirun ended in this process


def close_open_parents(status: str = "FAILED") -> None:
    """End parents whose multirun stopped early (a job raised); called by the CLI and at exit."""
    for callback in list(_open):
        callback._finish(status)


def failed_jobs(sweep_dir: Path, run_id: str | None) -> set[str]:
    """Output dirs of this sweep's jobs that left a failure marker."""
    out = set()
    for marker in sweep_dir.rglob(FAILED_FILE):
        if marker.read_text().splitlines()[:1] == [run_id or ""]:
            out.add(str(marker.parent.resolve()))
    return out


class MlflowSweepCallback(Callback):
    """Creates the parent run on multirun start and ends it on multirun end (or FAILED at interpreter exit)."""

    def __init__(self, enabled: bool = True) -> None:
        self.enabled = enabled
        self._client: Any = None
        self._run_id: str | None = None

    def on_multirun_start(self, config: DictConfig, **kwargs: Any) -> None:
        if not self.enabled:
            return
        client, exp_id = connect(config)
        stage = str(config.hydra.job.name)
        run = client.create_run(
            exp_id,
            run_name=f"{stage}-sweep",
            tags={"spikevla.stage": stage, "spikevla.sweep": "parent", **git_state()},
        )
        self._client, self._run_id = client, run.info.run_id
        sweep_dir = Path(str(config.hydra.sweep.dir))
        sweep_dir.mkdir(parents=True, exist_ok=True)
        (sweep_dir / PARENT_FILE).write_text(self._run_id)
        os.environ[PARENT_ENV] = self._run_id
        client.set_tag(self._run_id, "spikevla.sweep_dir", str(sweep_dir))
        _open.append(self)
        atexit.register(self._finish, "FAILED")  # a job that raised skips on_multirun_end

    def on_multirun_end(self, config: DictConfig, **kwargs: Any) -> None:
        # Children may have run in other processes or nodes: MLflow itself is the shared record of how they ended.
        children = self._client.search_runs(
            [self._client.get_run(self._run_id).info.experiment_id],
            filter_string=f"tags.mlflow.parentRunId = '{self._run_id}'",
        )
        # A job can fail before its run exists (bad config): its marker file counts it (every job failed -> n of n).
        dirs = {
            str(Path(r.data.tags.get("spikevla.output_dir", r.info.run_id)).resolve()): r for r in children
        }
        bad = {d for d, r in dirs.items() if r.info.status != "FINISHED"}
        bad |= failed_jobs(Path(str(config.hydra.sweep.dir)), self._run_id)
        failed = len(bad)
        last_sweep.clear()
        last_sweep.update(jobs=len(set(dirs) | bad), failed=failed)
        self._finish("FAILED" if failed else "FINISHED")

    def _finish(self, status: str) -> None:
        if self._run_id is None:
            return
        run_id, self._run_id = self._run_id, None
        if self in _open:
            _open.remove(self)
        os.environ.pop(PARENT_ENV, None)
        self._client.set_terminated(run_id, status=status)
