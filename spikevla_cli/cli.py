"""``spikevla <stage> [benchmark] [hydra overrides]``: a thin dispatcher over one Hydra task per stage.

The registry below is the single place that maps a command to its primary config (``conf/<config>.yaml``)
and its task function (``spikevla_cli/stages/<module>.py:run``); ``spikevla --help`` is generated from it.
Hydra owns the rest of argv, so ``-m`` sweeps, launchers, ``--cfg job``, ``--help`` and output dirs work.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence

# The registry points down at the stages package (Stage, load_task, the life cycle); stages never import cli.
from spikevla_cli.stages import CONFIG_PATH, Stage, load_task

__all__ = ["CONFIG_PATH", "STAGES", "Stage", "load_task", "main", "resolve"]

# name -> Stage, or name -> {positional benchmark -> Stage} for commands like `spikevla eval r2r`.
STAGES: dict[str, Stage | dict[str, Stage]] = {
    "convert": Stage(
        "convert", "convert", "spikevla_cli.stages.convert:run", "Spike-V: ANN->SNN vision encoder conversion"
    ),
    "finetune": Stage(
        "finetune",
        "finetune",
        "spikevla_cli.stages.finetune:run",
        "VLA SFT: NaVILA-style SigLIP + projector + Llama on oracle trajectories",
        config_path=CONFIG_PATH + ".finetune",
    ),
    "train-policy": Stage(
        "train-policy",
        "train_policy",
        "spikevla_cli.stages.train_policy:run",
        "Spike-A: PPO training of the population-coded spiking actor (Go2, MuJoCo)",
    ),
    "report": Stage(
        "report",
        "report",
        "spikevla_cli.stages.report:run",
        "MLflow runs -> the paper's tables + plots (report.md/.tex)",
    ),
    "eval": {
        "go2": Stage(
            "eval go2", "eval_go2", "spikevla_cli.stages.eval_go2:run", "velocity tracking of a Go2 policy"
        ),
        **{
            bench: Stage(
                f"eval {bench}",
                "eval_vln",
                "spikevla_cli.stages.eval_vln:run",
                f"VLN-CE evaluation on {desc}",
                (f"benchmark={bench}",),
            )
            for bench, desc in [
                ("embedded", "the embedded MuJoCo houses"),
                ("r2r", "R2R-CE"),
                ("rxr", "RxR-CE"),
            ]
        },
    },
}


def _usage() -> str:
    lines = ["usage: spikevla <stage> [benchmark] [key=value ...] [-m] [--cfg job] [--help]", "", "stages:"]
    for name, entry in STAGES.items():
        if isinstance(entry, Stage):
            lines.append(f"  {name:<22} {entry.help}")
        else:
            for bench, stage in entry.items():
                lines.append(f"  {name + ' ' + bench:<22} {stage.help}")
    lines += ["", "`spikevla <stage> --help` shows the stage's config groups; see README.md for every key."]
    return "\n".join(lines)


def _fail(msg: str) -> None:
    print(f"spikevla: error: {msg}", file=sys.stderr)
    raise SystemExit(2)


def resolve(argv: Sequence[str]) -> tuple[Stage, list[str]]:
    """Split argv into the registered stage and the Hydra arguments that follow it."""
    name, rest = argv[0], list(argv[1:])
    entry = STAGES.get(name)
    if entry is None:
        _fail(f"unknown stage '{name}'; stages: {', '.join(STAGES)}")
    if isinstance(entry, Stage):
        return entry, rest
    names = ", ".join(entry)
    if not rest or rest[0].startswith("-") or "=" in rest[0]:
        _fail(
            f"'spikevla {name}' needs a benchmark first: {names} (e.g. spikevla {name} {next(iter(entry))})"
        )
    if rest[0] not in entry:
        _fail(f"unknown benchmark '{rest[0]}' for '{name}'; benchmarks: {names}")
    return entry[rest[0]], rest[1:]


def main(argv: Sequence[str] | None = None) -> None:
    """Console entry point (``spikevla``) and ``python -m spikevla_cli``."""
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] in ("-h", "--help", "help"):
        print(_usage())
        raise SystemExit(0 if argv else 2)
    from spikevla_cli import signals  # stdlib only: SIGINT/SIGTERM are clean from the first import on

    with signals.installed("spikevla " + " ".join(argv[: 2 if argv[0] == "eval" else 1])):
        stage, rest = resolve(argv)
        if stage.name == "convert":  # huge-page blocks for the spiking wires: c10 reads the switch at its
            from spikevla_cli.snn.alloc import request_huge_pages  # first tensor, so before torch loads

            request_huge_pages()
        from spikevla_cli.stages import hydra_entry  # imported here: hydra/torch load only for real stages

        hydra_entry(stage, rest)  # the stage's own overrides (benchmark=...) go after Hydra's flags


if __name__ == "__main__":
    main()
