"""One MLflow run per stage job: connect (fail fast), log config/params/git, end with the right status."""

from __future__ import annotations

import contextlib
import json
import os
import socket
import tempfile
import time
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any
from urllib.parse import urlparse

import mlflow
from mlflow.entities import Metric, Param, RunStatus
from mlflow.tracking import MlflowClient
from omegaconf import DictConfig, OmegaConf

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.tracking.job import in_multirun, parent_run_id
from spikevla_cli.tracking.params import METRICS_PER_BATCH, PARAMS_PER_BATCH, chunks, flatten, git_state
from spikevla_cli.tracking.store import store_lock


class TrackedRun:
    """Handle a stage uses to log into its MLflow run (thread-safe: every call names the run id)."""

    def __init__(self, client: MlflowClient, run_id: str, output_dir: Path) -> None:
        self.client = client
        self.run_id = run_id
        self.output_dir = output_dir  #: the job's Hydra output dir; artifacts are written here first

    def log_metrics(self, metrics: Mapping[str, float], step: int | None = None) -> None:
        """Log scalars (names may contain ``/``) at ``step`` (0 when None)."""
        now = int(time.time() * 1000)
        rows = [Metric(k, float(v), now, int(step or 0)) for k, v in metrics.items()]
        for batch in chunks(rows, METRICS_PER_BATCH):
            self.client.log_batch(self.run_id, metrics=batch)

    def log_params(self, params: Mapping[str, Any]) -> None:
        """Log extra params (flattened, truncated to MLflow's limits)."""
        rows = [Param(k, v) for k, v in flatten(dict(params)).items()]
        for batch in chunks(rows, PARAMS_PER_BATCH):
            self.client.log_batch(self.run_id, params=batch)

    def set_tags(self, tags: Mapping[str, Any]) -> None:
        for key, value in tags.items():
            self.client.set_tag(self.run_id, key, str(value))

    def log_artifact(self, path: str | Path, artifact_path: str | None = None) -> None:
        """Upload a file or a directory."""
        path = Path(path)
        if path.is_dir():
            self.client.log_artifacts(self.run_id, str(path), artifact_path)
        else:
            self.client.log_artifact(self.run_id, str(path), artifact_path)

    def log_text(self, text: str, filename: str) -> None:
        self.client.log_text(self.run_id, text, filename)

    def log_dict(self, data: Mapping[str, Any], filename: str) -> None:
        self.client.log_dict(self.run_id, dict(data), filename)

    def log_figure(self, figure: Any, filename: str) -> None:
        self.client.log_figure(self.run_id, figure, filename)


def check_reachable(uri: str, timeout_s: float) -> None:
    """Fail in seconds (before any compute) when a tracking server or store location is unusable."""
    parsed = urlparse(uri)
    if parsed.scheme in ("http", "https"):
        import requests

        try:
            requests.get(uri.rstrip("/") + "/health", timeout=timeout_s).raise_for_status()
        except requests.RequestException as err:
            raise SpikevlaError(
                f"tracking.uri={uri}: MLflow server unreachable ({type(err).__name__}); "
                "start it with `mlflow server` or use a sqlite:/// URI"
            ) from None
    elif parsed.scheme == "sqlite":
        db = Path(uri[len("sqlite:///") :])
        try:
            db.parent.mkdir(parents=True, exist_ok=True)
        except OSError as err:
            raise SpikevlaError(f"tracking.uri={uri}: cannot create {db.parent} ({err.strerror})") from None


def _artifact_location(uri: str, name: str, configured: str | None) -> str | None:
    """Keep a sqlite store's artifacts beside its database file instead of in the current directory."""
    if configured:
        return str(configured)
    if uri.startswith("sqlite:///"):
        root = Path(uri[len("sqlite:///") :]).resolve().parent / "mlartifacts"
        return (root / name.replace("/", "_")).as_uri()
    return None


def _experiment_id(client: MlflowClient, uri: str, name: str, artifacts: str | None) -> str:
    exp = client.get_experiment_by_name(name)
    if exp is not None:
        return exp.experiment_id
    try:
        return client.create_experiment(name, artifact_location=_artifact_location(uri, name, artifacts))
    except mlflow.exceptions.MlflowException:  # created concurrently by a sibling sweep job
        return client.get_experiment_by_name(name).experiment_id


def _output_dir() -> Path:
    from hydra.core.hydra_config import HydraConfig

    if HydraConfig.initialized():
        out = OmegaConf.select(HydraConfig.get(), "runtime.output_dir", default=None, throw_on_missing=False)
        if out:
            return Path(out)
    return Path(tempfile.mkdtemp(prefix="spikevla-"))


def connect(cfg: DictConfig) -> tuple[MlflowClient, str]:
    """Point MLflow at ``tracking.uri`` (checked) and return a client plus the experiment id."""
    uri = str(cfg.tracking.uri)
    check_reachable(uri, float(cfg.tracking.get("connect_timeout_s", 5)))
    os.environ.setdefault("MLFLOW_HTTP_REQUEST_MAX_RETRIES", str(cfg.tracking.get("http_retries", 2)))
    mlflow.set_tracking_uri(uri)
    with store_lock(uri):  # a new sqlite store's schema is created by exactly one process
        client = MlflowClient(uri)
        try:
            exp_id = _experiment_id(
                client, uri, str(cfg.tracking.experiment), cfg.tracking.get("artifact_location")
            )
        except mlflow.exceptions.MlflowException as err:
            msg = str(err).splitlines()[0][:200]
            raise SpikevlaError(f"tracking.uri={uri}: the MLflow store cannot be used ({msg})") from None
    return client, exp_id


@contextlib.contextmanager
def start_run(cfg: DictConfig, stage: str) -> Iterator[TrackedRun]:
    """Open the job's MLflow run; end it FINISHED, FAILED (exception) or KILLED (Ctrl-C), never RUNNING.

    Nesting: inside an active fluent run (a user's own parent run) the job becomes its child; inside a Hydra
    multirun it becomes a child of the sweep's parent run (``tracking/sweep.py``), also across processes.
    """
    client, exp_id = connect(cfg)
    tags = {
        "spikevla.stage": stage,
        **git_state(),
        **{f"spikevla.{k}": v for k, v in cfg.tracking.tags.items()},
    }
    active = mlflow.active_run()
    parent = active.info.run_id if active else parent_run_id()
    if parent:
        tags["mlflow.parentRunId"] = parent
    output_dir = _output_dir()
    # where and by whom: a rerun in the same output dir ends a run a kill -9 left RUNNING (reap_stale_runs)
    tags.update({"spikevla.output_dir": str(output_dir), "spikevla.host": socket.gethostname(),
                 "spikevla.pid": str(os.getpid())})  # fmt: skip
    run = client.create_run(
        exp_id, run_name=cfg.tracking.get("run_name") or _default_run_name(stage), tags=tags
    )
    reap_stale_runs(client, exp_id, output_dir, run.info.run_id)
    tracked = TrackedRun(client, run.info.run_id, output_dir)
    status = RunStatus.to_string(RunStatus.FINISHED)
    try:
        resolved = OmegaConf.to_container(cfg, resolve=True)
        tracked.log_params(resolved)
        tracked.log_text(OmegaConf.to_yaml(resolved), "config.yaml")
        tracked.set_tags({"spikevla.output_dir": tracked.output_dir})
        overrides = _overrides()
        if overrides is not None:
            tracked.log_text(json.dumps(overrides, indent=1), "overrides.json")
        yield tracked
    except KeyboardInterrupt:
        status = RunStatus.to_string(RunStatus.KILLED)
        raise
    except BaseException:
        status = RunStatus.to_string(RunStatus.FAILED)
        raise
    finally:
        client.set_terminated(tracked.run_id, status=status)


def reap_stale_runs(client: MlflowClient, exp_id: str, output_dir: Path, new_run: str) -> list[str]:
    """End KILLED the runs a kill -9 left RUNNING in the same output dir (the rerun that resumes them).

    Only runs started on this host whose process no longer exists are touched, so a live job elsewhere or a
    concurrent one is never ended. Returns the ids it ended (each tagged ``spikevla.reaped_by``).
    """
    host, out = socket.gethostname(), str(output_dir)
    try:
        runs = client.search_runs(
            [exp_id],
            filter_string="attributes.status = 'RUNNING'",
            max_results=200,
            order_by=["attributes.start_time DESC"],
        )
    except mlflow.exceptions.MlflowException:
        return []
    reaped = []
    for r in runs:
        tags = r.data.tags
        if (
            r.info.run_id == new_run
            or tags.get("spikevla.output_dir") != out
            or tags.get("spikevla.host") != host
        ):
            continue
        if _alive(int(tags.get("spikevla.pid", "0") or 0)):
            continue
        client.set_tag(r.info.run_id, "spikevla.reaped_by", new_run)
        client.set_terminated(r.info.run_id, status=RunStatus.to_string(RunStatus.KILLED))
        reaped.append(r.info.run_id)
    return reaped


def _alive(pid: int) -> bool:
    if pid <= 0:
        return False
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # exists, owned by someone else
        return True
    return True


def _default_run_name(stage: str) -> str:
    """``convert 12:03:55`` or, in a sweep, ``convert #1 snn.percentile=99.9`` (MLflow's own random names
    repeat across jobs because every job seeds Python's RNG with the same ``seed``)."""
    from hydra.core.hydra_config import HydraConfig

    if in_multirun():
        job = HydraConfig.get().job
        return f"{stage} #{job.num} {job.override_dirname}".strip()[:250]
    return f"{stage} {time.strftime('%Y-%m-%d %H:%M:%S')}"


def _overrides() -> list[str] | None:
    from hydra.core.hydra_config import HydraConfig

    return list(HydraConfig.get().overrides.task) if HydraConfig.initialized() else None


class LocalRun(TrackedRun):
    """A non-zero rank of a multi-process job (torchrun): same output dir, logs nothing (rank 0 owns the run)."""

    def __init__(self, output_dir: Path) -> None:
        self.client, self.run_id, self.output_dir = None, None, output_dir

    def log_metrics(self, metrics: Mapping[str, float], step: int | None = None) -> None:
        pass

    def log_params(self, params: Mapping[str, Any]) -> None:
        pass

    def set_tags(self, tags: Mapping[str, Any]) -> None:
        pass

    def log_artifact(self, path: str | Path, artifact_path: str | None = None) -> None:
        pass

    def log_text(self, text: str, filename: str) -> None:
        pass

    def log_dict(self, data: Mapping[str, Any], filename: str) -> None:
        pass

    def log_figure(self, figure: Any, filename: str) -> None:
        pass


def process_rank() -> int:
    """Global rank of this process under torchrun/accelerate (``RANK``); 0 for a single process."""
    return int(os.environ.get("RANK", "0") or 0)


@contextlib.contextmanager
def start_job_run(cfg: DictConfig, stage: str) -> Iterator[TrackedRun]:
    """``start_run`` on rank 0; other ranks of a distributed job get a :class:`LocalRun` (one MLflow run per job)."""
    if process_rank() == 0:
        with start_run(cfg, stage) as tracked:
            yield tracked
    else:
        yield LocalRun(_output_dir())
