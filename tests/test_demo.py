"""`make demo`'s commands, read from `make -n demo`: each job of each command composes with its stage's config,
as Hydra will run it (so a typo in the Makefile fails here, not ten minutes into the demo)."""

from __future__ import annotations

import itertools
import shlex
import subprocess

from hydra import compose, initialize_config_module
from hydra.core.global_hydra import GlobalHydra
from hydra.core.override_parser.overrides_parser import OverridesParser

from spikevla_cli.cli import resolve
from tests.conftest import REPO


def _demo_commands() -> list[list[str]]:
    text = subprocess.run(["make", "-n", "demo", "DEMO_ID=test"], cwd=REPO, capture_output=True, text=True,
                          check=True).stdout.replace("\\\n", " ")  # fmt: skip
    cmds = [shlex.split(line) for line in text.splitlines() if line.split(" ", 1)[0].endswith("/spikevla")]
    return [c[1:] for c in cmds]


def _jobs(config: str, overrides: list[str]) -> list[list[str]]:
    """The job overrides of one command: its command-line sweeps, then the preset's hydra.sweeper.params."""
    parsed = OverridesParser.create().parse_overrides(overrides)
    for o in parsed:  # Hydra refuses these at launch ("Sweeping over Hydra's configuration is not supported")
        assert not (o.key_or_group.startswith("hydra.") and o.is_sweep_override()), o.input_line
    sweeps = {o.key_or_group: [f"{o.key_or_group}={v}" for v in o.sweep_string_iterator()]
              for o in parsed if o.is_sweep_override()}  # fmt: skip
    fixed = [o.input_line for o in parsed if not o.is_sweep_override()]
    with initialize_config_module("spikevla_cli.conf", version_base="1.3"):
        hydra_cfg = compose(config, overrides=fixed, return_hydra_config=True).hydra
    for key, values in (hydra_cfg.sweeper.get("params") or {}).items():
        sweeps.setdefault(key, [f"{key}={v.strip()}" for v in str(values).split(",")])
    return [fixed + list(combo) for combo in itertools.product(*sweeps.values())] or [fixed]


def test_every_demo_job_composes() -> None:
    commands = _demo_commands()
    assert [c[0] for c in commands] == ["convert", "convert", "eval", "eval", "eval", "eval", "eval", "eval", "eval",
                                        "report"]  # fmt: skip
    seen = []
    for argv in commands:
        stage, rest = resolve(argv)
        overrides = [*stage.overrides, *(a for a in rest if "=" in a and not a.startswith("-"))]
        GlobalHydra.instance().clear()
        try:
            for job in _jobs(stage.config, overrides):
                with initialize_config_module("spikevla_cli.conf", version_base="1.3"):
                    cfg = compose(stage.config, overrides=job)
                assert stage.config == "report" or cfg.tracking.tags.demo == "test"
                if stage.config == "eval_vln":
                    seen.append((cfg.agent.name, bool(cfg.agent.get("spiking")), cfg.backend.mode))
        finally:
            GlobalHydra.instance().clear()
    # the chain the issue names: the ANN VLA and SpikeVLA in discrete and legged mode
    for want in [("vla", False, "discrete"), ("vla", True, "discrete"), ("vla", False, "legged"),
                 ("vla", True, "legged"), ("oracle", False, "legged")]:  # fmt: skip
        assert want in seen, want
