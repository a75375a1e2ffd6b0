"""Stage life cycle shared by every command: compose (Hydra) -> seed -> tracked run -> ``run(cfg, tracker)``.

Each stage module under this package exposes ``run(cfg: DictConfig, tracker: TrackedRun) -> dict[str, float]``
and stays short: it wires the parts (models, snn, envs, vln, energy) together. Errors meant for the user are
``SpikevlaError``s and leave as one line on stderr with exit status 2.
"""

from __future__ import annotations

import logging
import sys
from collections.abc import Sequence

import hydra
from omegaconf import DictConfig

from spikevla_cli.cli import Stage, load_task
from spikevla_cli.errors import SpikevlaError

log = logging.getLogger(__name__)


def execute(stage: Stage, cfg: DictConfig) -> dict[str, float]:
    """Run one job of ``stage`` with a composed config (also used by tests and sweeps)."""
    from spikevla_cli import tracking
    from spikevla_cli.runtime import resolve_device, seed_everything

    task = load_task(stage)
    logging.getLogger("mlflow").setLevel(logging.WARNING)  # no "creating tables" INFO lines on every run
    try:
        seed_everything(cfg.seed)
        resolve_device(cfg.device)  # fail on a bad device before any compute or run is created
        with tracking.start_job_run(cfg, stage.name) as tracker:  # rank 0 only under torchrun
            metrics = task(cfg, tracker) or {}
    except SpikevlaError as err:
        print(f"spikevla {stage.name}: error: {err}", file=sys.stderr)
        if tracking.in_multirun():  # the run is FAILED; let the sweep's other jobs go on, exit 2 at the end
            return {}
        raise SystemExit(2) from None
    except KeyboardInterrupt:
        print(f"spikevla {stage.name}: interrupted (run marked KILLED)", file=sys.stderr)
        raise SystemExit(130) from None
    return metrics


def hydra_entry(stage: Stage, args: Sequence[str]) -> None:
    """Hand argv to a ``hydra.main`` bound to the stage's primary config."""

    @hydra.main(version_base="1.3", config_path=stage.config_path, config_name=stage.config)
    def _main(cfg: DictConfig) -> float | None:
        metrics = execute(stage, cfg)
        key = cfg.get("optimized_metric")  # lets Hydra sweepers (optuna, nevergrad) optimise a metric
        return float(metrics[key]) if key and key in metrics else None

    from spikevla_cli.tracking import sweep

    prog = "spikevla " + stage.name
    saved = sys.argv
    sys.argv = [prog, *args]
    sweep.last_sweep.clear()
    try:
        _main()
    finally:
        sys.argv = saved
        sweep.close_open_parents("FAILED")
    if sweep.last_sweep.get("failed"):
        n, k = sweep.last_sweep["jobs"], sweep.last_sweep["failed"]
        print(f"spikevla {stage.name}: error: {k} of {n} sweep jobs failed (see above)", file=sys.stderr)
        raise SystemExit(2)
