"""Every conf/experiment preset opens with the command that runs it, and composes with that command's stage;
the paper-table presets run end to end with a tiny budget (`debug=...`), or end in one line where they need
data this machine does not have."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from hydra import compose, initialize_config_module
from hydra.core.global_hydra import GlobalHydra
from omegaconf import OmegaConf

from spikevla_cli.cli import resolve
from spikevla_cli.report import vla_runs
from tests.conftest import run_cli

CONF = Path(__file__).resolve().parents[1] / "conf"
EXPERIMENTS = sorted(p.stem for p in (CONF / "experiment").glob("*.yaml"))
COMMAND = re.compile(r"`(spikevla [^`]*experiment=(\w+)[^`]*)`")


def _command(name: str) -> list[str]:
    """The `spikevla ... experiment=<name> ...` command in the file's opening comment, as argv (without 'spikevla')."""
    head = []
    for line in (CONF / "experiment" / f"{name}.yaml").read_text().splitlines():
        if not line.startswith("#"):
            break
        head.append(line)
    for cmd, exp in COMMAND.findall("\n".join(head)):
        if exp == name:
            return cmd.split()[1:]
    pytest.fail(
        f"conf/experiment/{name}.yaml does not open with the command that runs it (`spikevla ... experiment={name}`)"
    )


@pytest.mark.parametrize("name", EXPERIMENTS)
def test_preset_opens_with_its_command_and_composes_with_that_stage(name: str) -> None:
    stage, rest = resolve(_command(name))
    overrides = [*stage.overrides, *(a for a in rest if "=" in a and not a.startswith("-"))]
    GlobalHydra.instance().clear()
    with initialize_config_module("spikevla_cli.conf", version_base="1.3"):
        cfg = compose(stage.config, overrides=overrides, return_hydra_config=True)
    GlobalHydra.instance().clear()
    assert cfg.hydra.job.name == stage.config


VARIANT_PRESETS = {  # tab:vlt / tab:quant presets: their jobs (conf/vla_variant/*) -> the report's rows
    "paper_modules": "VLT_ROWS",
    "paper_quant": "QUANT_ROWS",
}


@pytest.mark.parametrize("name", sorted(VARIANT_PRESETS))
def test_variant_preset_jobs_set_the_agent_contract_keys_and_fill_every_row(name: str) -> None:
    """Each job of the multirun composes to agent=vla with agent.spiking/modules/timesteps/quant, and the report
    reads the params it logs back as exactly one row of the table (every row covered, none twice)."""
    from spikevla_cli.report import tables_vln
    from spikevla_cli.report.runs import Run
    from spikevla_cli.tracking.params import flatten

    stage, rest = resolve(_command(name))
    overrides = [*stage.overrides, *(a for a in rest if "=" in a and not a.startswith("-"))]
    GlobalHydra.instance().clear()
    rows = getattr(tables_vln, VARIANT_PRESETS[name])
    covered = []
    with initialize_config_module("spikevla_cli.conf", version_base="1.3"):
        sweep = compose(stage.config, overrides=overrides, return_hydra_config=True).hydra.sweeper.params
        ((key, values),) = sweep.items()
        for value in values.split(","):
            cfg = compose(stage.config, overrides=[*overrides, f"{key}={value}"])
            agent = cfg.agent
            assert agent.name == "vla" and isinstance(agent.spiking, bool) and agent.timesteps in (8, 16)
            assert set(agent.modules) <= {"vision", "llm"} and agent.quant in (None, "int4_rtn", "int4_gptq")
            params = flatten({"agent": OmegaConf.to_container(agent, resolve=False)})
            v = vla_runs.variant(Run("r", "e", "", "FINISHED", 0, params, {}, {}))
            hits = [label for label, need in rows.items() if tables_vln._matches(v, need)]
            assert len(hits) == 1, (value, hits)
            covered += hits
    GlobalHydra.instance().clear()
    assert sorted(covered) == sorted(rows)


# preset -> (argv with a tiny budget, expected exit status, text the output must hold)
PAPER_RUNS = {
    "paper_ann2sn": (["convert", "experiment=paper_ann2sn", "debug=convert", "save_model=false"], 0, ""),
    "paper_tables12_embedded": (
        ["eval", "embedded", "experiment=paper_tables12_embedded", "debug=eval_vln"],
        0,
        "",
    ),
    "paper_table3_legged": (
        [
            "eval",
            "embedded",
            "experiment=paper_table3_legged",
            "debug=eval_vln",
            "eval.episodes=1",
            "benchmark.task.max_steps=8",  # every agent of the sweep, the VLA and SpikeVLA included
        ],
        0,
        "",
    ),  # fmt: skip
    "paper_table4": (["eval", "go2", "experiment=paper_table4", "debug=eval_go2"], 0, ""),
    # the Spike-A ablations: every job of the multirun, one tiny PPO iteration each
    **{
        f"paper_spike_a_{k}": (
            ["train-policy", "-m", f"experiment=paper_spike_a_{k}", "debug=train_policy"],
            0,
            "",
        )
        for k in ("T", "P", "kernels", "actor", "critic")
    },
    # every job of tab:vlt / tab:quant: 1 episode of 8 steps each (passes once Spike-L and the INT4 baselines land)
    "paper_modules": (
        [
            "eval",
            "embedded",
            "experiment=paper_modules",
            "debug=eval_vln",
            "eval.episodes=1",
            "benchmark.task.max_steps=8",
        ],
        0,
        "",
    ),
    "paper_quant": (
        [
            "eval",
            "embedded",
            "experiment=paper_quant",
            "debug=eval_vln",
            "eval.episodes=1",
            "benchmark.task.max_steps=8",
        ],
        0,
        "",
    ),
    # full scale only: R2R-CE / RxR-CE data and habitat-sim are not on this machine -> one line per job, exit 2
    "paper_table1_r2r": (
        ["eval", "r2r", "experiment=paper_table1_r2r", "debug=eval_vln"],
        2,
        "spikevla eval r2r: error: ",
    ),
    "paper_table2_rxr": (
        ["eval", "rxr", "experiment=paper_table2_rxr", "debug=eval_vln"],
        2,
        "spikevla eval rxr: error: ",
    ),
}


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(PAPER_RUNS))
def test_paper_preset_runs_with_a_tiny_budget(
    name: str, cli_overrides: list[str], mlflow_uri: str, capsys
) -> None:
    argv, status, text = PAPER_RUNS[name]
    assert run_cli([*argv, *cli_overrides]) == status
    err = capsys.readouterr().err
    assert text in err and "Traceback" not in err
    if status == 0:
        from mlflow.tracking import MlflowClient

        runs = MlflowClient(mlflow_uri).search_runs(
            [e.experiment_id for e in MlflowClient(mlflow_uri).search_experiments()]
        )
        failed = [(r.info.run_name, r.info.status) for r in runs if r.info.status != "FINISHED"]
        assert not failed, failed  # every job of a multirun (and its parent) ran to the end
        finished = [r for r in runs if r.data.tags.get("spikevla.sweep") != "parent"]
        assert finished and all(
            r.data.tags.get("spikevla.table") for r in finished
        )  # the report finds them by tag
