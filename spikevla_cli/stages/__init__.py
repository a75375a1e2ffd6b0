"""Stage life cycle shared by every command: compose (Hydra) -> seed -> tracked run -> ``run(cfg, tracker)``.

Each stage module under this package exposes ``run(cfg: DictConfig, tracker: TrackedRun) -> dict[str, float]``
and stays short: it wires the parts (models, snn, envs, vln, energy) together. Errors meant for the user are
``SpikevlaError``s and leave as one line on stderr with exit status 2.
"""

from __future__ import annotations

import importlib
import logging
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from spikevla_cli.errors import SpikevlaError

if TYPE_CHECKING:  # hydra/omegaconf load only when a stage really runs: `spikevla --help` stays fast
    from omegaconf import DictConfig

log = logging.getLogger(__name__)
CONFIG_PATH = "pkg://spikevla_cli.conf"


@dataclass(frozen=True)
class Stage:
    """One command: ``name`` as typed, its primary config, its task ``"module:function"`` and a help line.

    The registry of commands (``spikevla_cli/cli.py``) holds these; the life cycle below runs them.
    """

    name: str
    config: str
    task: str
    help: str
    overrides: tuple[str, ...] = ()
    config_path: str = CONFIG_PATH  # a stage with its own groups puts its directory first (conf/finetune)


def load_task(stage: Stage) -> Callable:
    """Import the stage's task function lazily, so `spikevla --help` stays fast and light."""
    module, _, func = stage.task.partition(":")
    return getattr(importlib.import_module(module), func)


def execute(stage: Stage, cfg: DictConfig) -> dict[str, float]:
    """Run one job of ``stage`` with a composed config (also used by tests and sweeps).

    Order: validate the config (``spikevla_cli.schema``) -> seed -> device -> MLflow run -> ``run(cfg, tracker)``.
    SIGINT/SIGTERM (``spikevla_cli.signals``): before the run exists the process just exits 130/143; while it
    is created the signal waits; inside it the stage is interrupted, the run ends KILLED, exit 128 + signum.
    """
    from spikevla_cli import schema, signals, tracking
    from spikevla_cli.runtime import resolve_device, seed_everything

    _job["started"] = True
    logging.getLogger("mlflow").setLevel(logging.WARNING)  # no "creating tables" INFO lines on every run
    try:
        schema.validate(stage.config, cfg)  # every value typed and in range before any model, env or run
        task = load_task(stage)
        seed_everything(cfg.seed)
        resolve_device(cfg.device)  # fail on a bad device before any compute or run is created
        with (
            signals.deferred(),
            tracking.start_job_run(cfg, stage.name) as tracker,
        ):  # rank 0 only under torchrun
            try:
                signals.set_phase("run")
                metrics = task(cfg, tracker) or {}
            finally:
                signals.set_phase("deferred")  # the run's final status is written without interruption
        signals.set_phase("run")  # a signal that came while the run was being closed ends the job now
        signals.set_phase("startup")
    except SpikevlaError as err:
        print(f"spikevla {stage.name}: error: {err}", file=sys.stderr)
        if (
            tracking.in_multirun()
        ):  # the job failed (its run, if any, FAILED): the other jobs go on, exit 2 at the end
            from spikevla_cli.tracking import sweep

            sweep.mark_failed(str(err))
            return {}
        raise SystemExit(2) from None
    except KeyboardInterrupt as exc:
        code = signals.exit_code(exc)
        signals.set_phase("startup")
        print(f"spikevla {stage.name}: interrupted (signal {code - 128}, run marked KILLED)", file=sys.stderr)
        raise SystemExit(code) from None
    return metrics


_job = {"started": False}  # did a job start in this process (errors after that are not Hydra's)


def hydra_entry(stage: Stage, args: Sequence[str]) -> None:
    """Hand argv to a ``hydra.main`` bound to the stage's primary config; Hydra's errors become one line."""
    import os

    import hydra

    from spikevla_cli import hydra_argv, signals

    prog = "spikevla " + stage.name
    try:
        flags, overrides = hydra_argv.split(args)
    except SpikevlaError as err:
        print(f"{prog}: error: {err}", file=sys.stderr)
        raise SystemExit(2) from None
    overrides = [*stage.overrides, *overrides]

    @hydra.main(version_base="1.3", config_path=stage.config_path, config_name=stage.config)
    def _main(cfg: DictConfig) -> float | None:
        metrics = execute(stage, cfg)
        key = cfg.get("optimized_metric")  # lets Hydra sweepers (optuna, nevergrad) optimise a metric
        return float(metrics[key]) if key and key in metrics else None

    from spikevla_cli.tracking import sweep

    saved, saved_env = sys.argv, os.environ.get("HYDRA_FULL_ERROR")
    sys.argv = [prog, *flags, *overrides]
    os.environ["HYDRA_FULL_ERROR"] = (
        "1"  # Hydra re-raises its errors instead of printing them; reworded below
    )
    sweep.last_sweep.clear()
    _job["started"] = False
    status = "FAILED"
    signals.on_startup_exit(lambda: sweep.close_open_parents("KILLED"))
    try:
        _main()
    except KeyboardInterrupt as exc:  # between the jobs of a sweep
        status = "KILLED"
        print(f"{prog}: interrupted (sweep marked KILLED)", file=sys.stderr)
        raise SystemExit(signals.exit_code(exc)) from None
    except SystemExit as exc:
        status = "KILLED" if exc.code in (130, 143) else status
        raise
    except Exception as exc:
        multirun = "-m" in flags or "--multirun" in flags
        late = _job["started"] and isinstance(exc, OSError)  # a stage's own OSError is a bug: traceback
        msg = None if late else hydra_argv.reword(exc, overrides, multirun)
        if msg is None:
            raise
        print(f"{prog}: error: {msg}", file=sys.stderr)
        raise SystemExit(2) from None
    finally:
        sys.argv = saved
        if saved_env is None:
            os.environ.pop("HYDRA_FULL_ERROR", None)
        else:
            os.environ["HYDRA_FULL_ERROR"] = saved_env
        sweep.close_open_parents(status)
        signals.on_startup_exit(None)
    if sweep.last_sweep.get("failed"):
        n, k = sweep.last_sweep["jobs"], sweep.last_sweep["failed"]
        print(f"{prog}: error: {k} of {n} sweep jobs failed (see above)", file=sys.stderr)
        raise SystemExit(2)
