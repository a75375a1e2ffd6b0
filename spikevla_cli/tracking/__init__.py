"""MLflow tracking shared by every stage: one run per job, nested under a sweep's parent run.

Public API: ``start_run(cfg, stage)`` (context manager yielding a ``TrackedRun``) and ``TrackedRun``.
"""

from spikevla_cli.tracking.job import in_multirun
from spikevla_cli.tracking.run import TrackedRun, start_job_run, start_run

__all__ = ["TrackedRun", "in_multirun", "start_job_run", "start_run"]
