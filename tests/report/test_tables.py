"""The report's tables read runs from MLflow and fill the paper's layouts; empty cells say why."""

from __future__ import annotations

import pytest
from mlflow.tracking import MlflowClient

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.report import build_tables
from spikevla_cli.report.model import Reason
from spikevla_cli.report.runs import collect
from tests.report.helpers import NAV, log_run, vln_params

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
    assert [r.label.rsplit(" (n=", 1)[0] for r in tab.rows] == ["random", "oracle", "VLA (ANN)", "SpikeVLA"]
    assert _row(tab, "SpikeVLA").cells["sr"] == Reason("needs the VLA (finetune)")
    r2r = _row(t["table1_r2r"], "SpikeVLA").cells["sr"]
    assert r2r == Reason("needs MP3D + R2R-CE (habitat-sim); needs the VLA (finetune)")
    assert _row(t["table2_embedded"], "oracle").cells["ndtw"] == pytest.approx(60.0)
    assert [r.label for r in tab.paper_rows][-2:] == ["MapNav", "SpikeVLA"] and all(
        r.paper for r in tab.paper_rows
    )


def test_vla_runs_fill_table1_vlt_and_quant_by_variant(mlflow_uri: str) -> None:
    client = MlflowClient(mlflow_uri)
    ann = {"agent.spiking": "False", "agent.timesteps": "16"}
    log_run(client, VLN, "eval embedded", vln_params("vla", **ann), {**NAV, "energy_j": 3.0, "mem_mb": 40.0})
    _, t = _tables(mlflow_uri)
    assert _row(t["table1_embedded"], "VLA (ANN)").cells["energy_j"] == 3.0
    assert _row(t["table1_embedded"], "SpikeVLA").cells["sr"] == Reason("needs Spike-L")
    spiking = {
        "agent.spiking.vision": "True",
        "agent.spiking.language": "True",
        "agent.spiking.timesteps": "16",
    }
    log_run(client, VLN, "eval embedded", vln_params("vla", **spiking), {**NAV, "sr": 0.4, "energy_j": 1.0})
    log_run(
        client, VLN, "eval embedded", vln_params("vla", **{"agent.quantization": "int4"}), {**NAV, "sr": 0.3}
    )
    shuffled = {
        **ann,
        "agent.instructions": "shuffled",
    }  # the instruction ablation: its own row, never "VLA (ANN)"
    log_run(client, VLN, "eval embedded", vln_params("vla", **shuffled), {**NAV, "sr": 0.05})
    _, t = _tables(mlflow_uri)
    vlt = t["vlt_embedded"]
    assert _row(vlt, "SpikeVLA (T=16)").cells["sr"] == pytest.approx(40.0)
    assert _row(vlt, "VLA (ANN)").cells["energy_j"] == 3.0
    assert (
        _row(vlt, "SpikeVLA (T=8)").cells["sr"].text.startswith("not run: `spikevla eval embedded agent=vla")
    )
    assert _row(vlt, "SpikeVLA w/o V").cells["sr"].text.startswith("not run")
    quant = t["quant_embedded"]
    assert _row(quant, "VLA (INT4)").cells["sr"] == pytest.approx(30.0)
    assert _row(quant, "VLA (FP)").cells["mem_gb"] == pytest.approx(40.0 / 1024)
    assert _row(quant, "SpikeVLA").cells["sr"] == pytest.approx(40.0)  # any T when the row names none
    labels = [r.label for r in t["table1_embedded"].rows]
    assert "SpikeVLA (T=16) (n=4)" in labels and "VLA (ANN, shuffled instructions) (n=4)" in labels
    assert _row(t["table1_embedded"], "VLA (ANN) (n=4)").cells["sr"] == pytest.approx(50.0)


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
    assert len(t["table4"].rows) == 3  # two evaluated checkpoints + the standing-still reference
