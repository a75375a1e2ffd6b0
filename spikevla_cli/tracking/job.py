"""Where the current job sits: inside a Hydra multirun or not, and the run id of its sweep's parent.

Read by ``run.py`` (a job becomes the parent's child) and by ``sweep.py`` (the callback that writes the parent's
id); it imports neither, so the two depend one way (``sweep -> run -> job``).
"""

from __future__ import annotations

import os
from pathlib import Path

from hydra.core.hydra_config import HydraConfig
from hydra.types import RunMode

PARENT_FILE = (
    ".mlflow_parent_run_id"  #: in ``<sweep dir>``: found by jobs in other processes and on other nodes
)
PARENT_ENV = "SPIKEVLA_MLFLOW_PARENT_RUN_ID"  #: same process (basic launcher) and forked workers
FAILED_FILE = (
    ".spikevla_failed"  #: in a job's output dir: the job failed (maybe before its MLflow run existed)
)


def in_multirun() -> bool:
    """True inside a job of a Hydra multirun (``-m``)."""
    return HydraConfig.initialized() and HydraConfig.get().mode == RunMode.MULTIRUN


def parent_run_id() -> str | None:
    """The sweep parent's run id when this job runs inside a Hydra multirun, else None."""
    if not in_multirun():
        return None
    hc = HydraConfig.get()
    for candidate in (Path(hc.sweep.dir), Path(hc.runtime.output_dir).parent):
        marker = candidate / PARENT_FILE
        if marker.is_file():
            return marker.read_text().strip() or None
    return os.environ.get(PARENT_ENV) or None


def mark_failed(message: str) -> None:
    """Record in the job's output dir that this sweep job failed (read by the parent at the sweep's end)."""
    if not in_multirun():
        return
    out = Path(HydraConfig.get().runtime.output_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
        (out / FAILED_FILE).write_text(f"{parent_run_id() or ''}\n{message}\n")
    except OSError:  # the dir itself is the problem; the job's exit status still says it failed
        pass
