"""Report figures from MLflow runs: the VLA's per-module energy, ANN beside SpikeVLA on the same episodes."""

from __future__ import annotations

from pathlib import Path

from mlflow.tracking import MlflowClient

from spikevla_cli.report import plots
from spikevla_cli.report.runs import collect
from tests.report.helpers import NAV, log_run, vln_params

VLN = "spikevla-eval-vln"
MODULE_J = {"energy/vision_j": 1.0, "energy/projector_j": 0.5, "energy/language_j": 1.5, "energy_j": 3.0}


def _vla(spiking: bool, episodes: int) -> dict:
    return vln_params("vla", **{"agent.spiking": str(spiking), "agent.modules": "['vision', 'llm']",
                                "agent.timesteps": 16, "agent.quant": "None", "eval.episodes": episodes})  # fmt: skip


def _store(uri: str):
    return collect(MlflowClient(uri), None, None, None, ["FINISHED"], "spikevla-report")


def test_module_energy_pairs_the_ann_and_spikevla_runs_of_the_same_episodes(
    mlflow_uri: str, tmp_path: Path
) -> None:
    client = MlflowClient(mlflow_uri)
    ann = log_run(client, VLN, "eval embedded", _vla(False, 8), {**NAV, **MODULE_J})
    ann, snn = plots.vla_pair(_store(mlflow_uri))
    assert ann is not None and snn is None  # the ANN alone: its bars, the SNN's marked "not run"
    log_run(client, VLN, "eval embedded", _vla(True, 4), {**NAV, **{k: v / 4 for k, v in MODULE_J.items()}})
    assert plots.vla_pair(_store(mlflow_uri))[1] is None  # other episodes: no pair
    snn_id = log_run(
        client, VLN, "eval embedded", _vla(True, 8), {**NAV, **{k: v / 2 for k, v in MODULE_J.items()}}
    )
    ann, snn = plots.vla_pair(_store(mlflow_uri))
    assert snn.run_id == snn_id and ann.param("eval.episodes") == "8"
    figs = plots.module_energy(_store(mlflow_uri), tmp_path)
    assert (
        figs == [("energy_modules.png", figs[0][1])] and (tmp_path / "energy_modules.png").stat().st_size > 0
    )
