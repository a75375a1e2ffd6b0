"""MLflow ``LogWriter`` for rsl-rl-lib 5.x: every iteration's scalars, the configs, checkpoints and videos
land in the stage's MLflow run.

rsl_rl (>= 5.4, PR #211) builds any ``LogWriter`` subclass named in ``train_cfg["logger"]`` as
``cls(log_dir=..., **kwargs)``; the kwargs here are plain strings (the runner deep-copies its config), so
the writer re-opens the stage's run by id instead of receiving the ``TrackedRun`` object.

Tag mapping: ``Train/mean_reward`` -> ``train/mean_reward``, ``Loss/value`` -> ``train/loss/value``,
``Perf/collection_time`` -> ``train/perf/collection_time``, env extras ``reward/<term>`` ->
``train/reward/<term>`` and ``metrics/<m>`` -> ``train/metrics/<m>``. rsl_rl's duplicate ``.../time``
series (wall-clock x-axis) are dropped: MLflow already stores a timestamp with every value.
"""

from __future__ import annotations

import json
import logging
import pathlib
import shutil
import time
from collections.abc import Callable
from dataclasses import asdict, is_dataclass

from mlflow.tracking import MlflowClient
from rsl_rl.utils import LogWriter

from spikevla_cli.tracking import TrackedRun

log = logging.getLogger(__name__)


def _retry(what: str, fn: Callable[[], None], tries: int = 3, wait_s: float = 1.0) -> None:
    """Run ``fn``; on a tracking error retry, then warn and give up: logging never ends a training run
    (a shared sqlite store answers "database is locked" while another process writes)."""
    for attempt in range(tries):
        try:
            fn()
            return
        except Exception as exc:  # MlflowException, sqlite OperationalError, HTTP errors, ...
            if attempt == tries - 1:
                log.warning(
                    "MLflow %s failed %d times, dropped (%s: %s)", what, tries, type(exc).__name__, exc
                )
            else:
                time.sleep(wait_s * (attempt + 1))


def mlflow_tag(tag: str, prefix: str = "train/") -> str | None:
    """Map an rsl_rl scalar tag to the MLflow metric name (None: not logged)."""
    if tag.endswith("/time"):
        return None
    tag = tag.strip("/")
    head, _, rest = tag.partition("/")
    if head in ("Episode", "Train"):  # extras without a "/" in their key; rsl_rl's own Train/ namespace
        tag = rest
    elif rest:
        tag = f"{head.lower()}/{rest}"
    return prefix + tag


class MlflowLogWriter(LogWriter):
    """Buffers one iteration's scalars and sends them to MLflow in a single batch when the step changes."""

    def __init__(self, log_dir: str, run_id: str, tracking_uri: str, prefix: str = "train/") -> None:
        self.log_dir = pathlib.Path(log_dir)
        self.run = TrackedRun(MlflowClient(tracking_uri), run_id, self.log_dir)
        self.prefix = prefix
        self._step: int | None = None
        self._buffer: dict[str, float] = {}

    def add_scalar(self, tag: str, scalar_value: float, global_step: int) -> None:
        name = mlflow_tag(tag, self.prefix)
        if name is None:
            return
        if self._step is not None and global_step != self._step:
            self.flush()
        self._step = int(global_step)
        self._buffer[name] = float(scalar_value)

    def flush(self) -> None:
        """Send the buffered scalars of the current step."""
        if self._buffer:
            buf, step = dict(self._buffer), self._step
            _retry("log_metrics", lambda: self.run.log_metrics(buf, step=step))
        self._buffer = {}

    def store_config(self, env_cfg: dict | object, train_cfg: dict) -> None:
        env = asdict(env_cfg) if is_dataclass(env_cfg) else env_cfg
        self.run.log_text(json.dumps(env, indent=1, default=str), "rsl_rl/env_cfg.json")
        self.run.log_text(json.dumps(train_cfg, indent=1, default=str), "rsl_rl/train_cfg.json")

    def save_model(self, model_path: str, it: int) -> None:
        """Upload the newest checkpoint as ``checkpoints/last.pt`` (overwritten: keeps the store small)."""
        self.flush()
        last = self.log_dir / "last.pt"
        if pathlib.Path(model_path).resolve() != last.resolve():
            shutil.copyfile(model_path, last)
        _retry("log_artifact", lambda: self.run.log_artifact(last, "checkpoints"))
        _retry("set_tags", lambda: self.run.set_tags({"spikevla.last_checkpoint_iteration": it}))

    def save_file(self, path: str) -> None:
        _retry("log_artifact", lambda: self.run.log_artifact(path, "rsl_rl"))

    def save_video(self, video: pathlib.Path, it: int) -> None:
        _retry("log_artifact", lambda: self.run.log_artifact(video, "videos"))

    def stop(self) -> None:
        self.flush()
