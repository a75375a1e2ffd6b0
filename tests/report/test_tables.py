"""The report's tables read runs from MLflow and fill the paper's layouts; empty cells say why."""

from __future__ import annotations

from pathlib import Path

import pytest
from mlflow.tracking import MlflowClient

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.report import build_tables
from spikevla_cli.report.model import Reason
from spikevla_cli.report.runs import collect
from tests.report.helpers import NAV, log_run, vln_params

CONF = Path(__file__).resolve().parents[2] / "conf" / "experiment"

VLN = "spikevla-eval-vln"


def _tables(uri: str, **filters):
    client = MlflowClient(uri)
    store = collect(client, filters.get("experiments"), filters.get("parent_run"), filters.get("tag"),
                    ["FINISHED"], "spikevla-report")  # fmt: skip
    return store, {t.key: t for t in build_tables(store)}


def _row(table, label: str):
    return next(r for r in table.rows if r.label.startswith(label))


def test_vln_rows_in_paper_units_and_reasons_without_the_vla(mlflow_uri: str) -> None:
    client = MlflowClient(mlflow_uri)
    log_run(client, VLN, "eval embedded", vln_params("oracle"), NAV)
    log_run(client, VLN, "eval embedded", vln_params("random"), {**NAV, "sr": 0.1})
    _, t = _tables(mlflow_uri)
    tab = t["table1_embedded"]
    oracle = _row(tab, "oracle")
    assert oracle.label == "oracle (n=4)"
    assert oracle.cells["ne"] == 2.0 and oracle.cells["sr"] == pytest.approx(50.0)
    assert oracle.cells["spl"] == pytest.approx(25.0) and oracle.cells["os"] == pytest.approx(75.0)
    assert oracle.cells["energy_j"] == Reason("n/a (no model)")  # a baseline has no network to charge
    assert [r.label.rsplit(" (n=", 1)[0] for r in tab.rows] == [
        "random",
        "oracle",
        "VLA (ANN)",
        "VLA (ANN, shuffled instructions)",
        "SpikeVLA",
    ]
    assert _row(tab, "SpikeVLA").cells["sr"] == Reason("needs the VLA (finetune)")
    r2r = _row(t["table1_r2r"], "SpikeVLA").cells["sr"]
    assert r2r == Reason("needs MP3D + R2R-CE (habitat-sim); needs the VLA (finetune)")
    assert _row(t["table2_embedded"], "oracle").cells["ndtw"] == pytest.approx(60.0)
    assert [r.label for r in tab.paper_rows][-2:] == ["MapNav", "SpikeVLA"] and all(
        r.paper for r in tab.paper_rows
    )


def _vla(spiking: bool, modules: str = "['vision', 'llm']", t: int = 16, quant: str = "None",
         instructions: str = "own") -> dict:  # fmt: skip
    """Params of an agent=vla eval run as the tracker logs the contract keys (step cap 100)."""
    return vln_params("vla", **{"agent.spiking": str(spiking), "agent.modules": modules, "agent.timesteps": t,
                                "agent.quant": quant, "agent.instructions": instructions,
                                "benchmark.task.max_steps": 100})  # fmt: skip


ENERGY = {"energy_j": 3.0, "energy/vision_j": 1.0, "energy/projector_j": 0.5, "energy/language_j": 1.5,
          "mem_mb": 40.0, "invalid_actions": 0.25, "firing_rate/vision": 0.1, "firing_rate/language": 0.2}  # fmt: skip


def test_ann_vla_alone_fills_its_rows_and_says_what_the_others_need(mlflow_uri: str) -> None:
    client = MlflowClient(mlflow_uri)
    log_run(client, VLN, "eval embedded", vln_params("random", **{"benchmark.task.max_steps": 500}), NAV)
    log_run(client, VLN, "eval embedded", _vla(False), {**NAV, **ENERGY})
    _, t = _tables(mlflow_uri)
    tab = t["table1_embedded"]
    assert [r.label for r in tab.rows] == ["random (n=4)", "VLA (ANN) (n=4, <= 100 steps)",
                                           "VLA (ANN, shuffled instructions)", "SpikeVLA"]  # fmt: skip
    ann = _row(tab, "VLA (ANN)")
    assert (ann.cells["energy_j"], ann.cells["mem_mb"], ann.cells["sr"]) == (3.0, 40.0, pytest.approx(50.0))
    assert _row(tab, "VLA (ANN, shuffled").cells["sr"] == Reason(
        "not run: `spikevla eval embedded agent=vla agent.instructions=shuffled`")  # fmt: skip
    assert _row(tab, "SpikeVLA").cells["sr"] == Reason("needs Spike-L")
    assert "VLA (ANN): 0.25 invalid actions per episode (unparseable answers)." in tab.notes
    vlt, quant = t["vlt_embedded"], t["quant_embedded"]
    assert _row(vlt, "SpikeVLA w/o L (T=8)").cells["sr"] == Reason("needs Spike-V in the VLA")
    assert _row(vlt, "VLA (INT4 RTN)").cells["ndtw"] == Reason("needs the INT4 baselines (agent.quant)")
    assert _row(quant, "VLA (FP)").cells["mem_gb"] == pytest.approx(40.0 / 1024)


def test_contract_runs_fill_vlt_quant_and_table1_by_variant(mlflow_uri: str) -> None:
    client = MlflowClient(mlflow_uri)
    runs = [  # (params, SR): each variant its own SR, so a cell shows which run filled it
        (_vla(False), 0.50), (_vla(False, instructions="shuffled"), 0.05), (_vla(True, "['llm']", 8), 0.41),
        (_vla(True, "['vision']", 8), 0.42), (_vla(True, "['vision']", 16), 0.43), (_vla(True, t=8), 0.44),
        (_vla(True, t=16), 0.45), (_vla(False, quant="int4_rtn"), 0.30), (_vla(False, quant="int4_gptq"), 0.35),
    ]  # fmt: skip
    for params, sr in runs:
        log_run(client, VLN, "eval embedded", params, {**NAV, **ENERGY, "sr": sr})
    _, t = _tables(mlflow_uri)
    vlt = t["vlt_embedded"]
    got = {r.label: r.cells["sr"] for r in vlt.rows}
    assert got == {
        "VLA (ANN) (n=4)": pytest.approx(50.0), "SpikeVLA w/o V (T=8) (n=4)": pytest.approx(41.0),
        "SpikeVLA w/o V (T=16)": Reason("not run: `spikevla eval embedded experiment=paper_modules`"),
        "SpikeVLA w/o L (T=8) (n=4)": pytest.approx(42.0), "SpikeVLA w/o L (T=16) (n=4)": pytest.approx(43.0),
        "SpikeVLA (T=8) (n=4)": pytest.approx(44.0), "SpikeVLA (T=16) (n=4)": pytest.approx(45.0),
        "VLA (INT4 RTN) (n=4)": pytest.approx(30.0), "VLA (INT4 GPTQ) (n=4)": pytest.approx(35.0),
    }  # fmt: skip
    cols = [c.key for c in vlt.columns]
    assert cols == ["ne", "os", "sr", "spl", "ndtw", "mem_mb", "energy_j", "ace"]
    assert (
        _row(vlt, "SpikeVLA (T=16)").cells["energy_j"] == 3.0 and _row(vlt, "VLA (ANN)").cells["ndtw"] == 60.0
    )
    quant = {r.label: r.cells["sr"] for r in t["quant_embedded"].rows}
    assert quant == {
        "VLA (FP) (n=4)": pytest.approx(50.0),
        "VLA (INT4 RTN) (n=4)": pytest.approx(30.0),
        "VLA (INT4 GPTQ) (n=4)": pytest.approx(35.0),
        "SpikeVLA (T=16) (n=4)": pytest.approx(45.0),
    }  # the latest full SpikeVLA, its T named
    table1 = {r.label: r.cells["sr"] for r in t["table1_embedded"].rows}
    assert table1 == {"VLA (ANN) (n=4)": pytest.approx(50.0),
                      "VLA (ANN, shuffled instructions) (n=4)": pytest.approx(5.0),
                      "SpikeVLA (T=16) (n=4)": pytest.approx(45.0),
                      "SpikeVLA (T=8) (n=4)": pytest.approx(44.0)}  # no partial / INT4 rows: tab:vlt's  # fmt: skip
    r2r = _row(t["vlt"], "SpikeVLA (T=8)").cells["r2r_sr"]
    assert r2r == Reason("needs MP3D + R2R-CE (habitat-sim)")  # the store has VLA runs, none on R2R-CE


def test_filters_by_tag_parent_status_and_experiment(mlflow_uri: str) -> None:
    client = MlflowClient(mlflow_uri)
    parent = log_run(client, VLN, "eval_vln", {}, tags={"spikevla.sweep": "parent"})
    child = log_run(client, VLN, "eval embedded", vln_params("oracle"), NAV, parent=parent)
    grandchild = log_run(client, VLN, "eval embedded", vln_params("forward"), NAV, parent=child)
    log_run(client, VLN, "eval embedded", vln_params("random"), NAV, tags={"spikevla.demo": "x"})
    log_run(client, VLN, "eval embedded", vln_params("forward", mode="legged"), NAV, status="FAILED")
    log_run(client, "spikevla-report", "report", {}, {"tables": 16})
    store, _ = _tables(mlflow_uri)
    assert {r.param("agent.name") for r in store.runs if r.params} == {"oracle", "forward", "random"}
    assert all(r.stage != "report" and r.status == "FINISHED" for r in store.runs)
    store, _ = _tables(mlflow_uri, parent_run=parent)
    assert {r.run_id for r in store.runs} == {parent, child, grandchild}
    store, t = _tables(mlflow_uri, tag="demo:x")
    assert [r.param("agent.name") for r in store.runs] == ["random"]
    assert (
        t["table3_legged"].rows[0].cells["sr"].text.startswith("no legged eval run")
    )  # the FAILED run is ignored
    with pytest.raises(SpikevlaError, match=r"report.experiments=\['nope'\]: no experiment 'nope'"):
        _tables(mlflow_uri, experiments=["nope"])
    with pytest.raises(SpikevlaError, match="report.tag=demo: expected key:value"):
        _tables(mlflow_uri, tag="demo")


def test_ablation_rows_come_from_the_sweep_and_its_eval_runs(mlflow_uri: str, tmp_path) -> None:
    client = MlflowClient(mlflow_uri)
    exp = "spikevla-train-policy"
    parent = log_run(client, exp, "train_policy", {}, tags={"spikevla.sweep": "parent"})
    for t in (5, 2, 3):  # logged out of order: rows sort by value
        out = tmp_path / f"job{t}"
        params = {"policy.name": "spike_a", "policy.timesteps": t, "policy.pop_dim": 5, "policy.kernel": "laplacian",
                  "policy.actor_dims": "[128, 128]", "policy.critic_dims": "[512, 256, 128]"}  # fmt: skip
        curves = {"train/mean_reward": {0: 1.0, 1: 2.0 * t}}
        log_run(
            client, exp, "train-policy", params, curves, tags={"spikevla.output_dir": str(out)}, parent=parent
        )
        if t != 5:  # the T=5 checkpoint was never evaluated
            ev = {
                "lin_vel_error": 0.1 * t,
                "ang_vel_error": 0.2,
                "energy_uj": 0.01 * t,
                "ace": 2e6,
                "mem_mb": 0.25,
            }
            log_run(client, "spikevla-eval-go2", "eval go2", {"checkpoint": out / "checkpoints" / "last.pt",
                    "eval.commands": "uniform"}, ev, tags={"spikevla.policy": "spike_a"})  # fmt: skip
    _, t = _tables(mlflow_uri)
    tab = t["action_ablation_T"]
    assert [r.label for r in tab.rows] == ["T=2", "T=3", "T=5"]
    assert tab.rows[0].cells["lin_vel_error"] == pytest.approx(0.2) and tab.rows[0].cells[
        "ace"
    ] == pytest.approx(2.0)
    assert tab.rows[1].cells["energy_uj"] == pytest.approx(0.03) and tab.rows[1].cells["timesteps"] == "3"
    assert tab.rows[2].cells["lin_vel_error"] == Reason("needs eval go2 of its checkpoint")
    assert t["action_ablation_P"].rows[0].cells["lin_vel_error"].text.startswith("no train-policy sweep over")
    for key, preset in (("action_ablation_A", "actor"), ("action_ablation_C", "critic")):
        why = t[key].rows[0].cells["lin_vel_error"].text  # the command names a preset file that exists
        assert (
            f"experiment=paper_spike_a_{preset}`" in why and (CONF / f"paper_spike_a_{preset}.yaml").is_file()
        )
    assert len(t["table4"].rows) == 3  # two evaluated checkpoints + the standing-still reference
