"""`spikevla report` end to end through the CLI: MLflow runs in, report.md / report.tex / plots out, itself a run."""

from __future__ import annotations

from pathlib import Path

import pytest
from mlflow.tracking import MlflowClient

from tests.conftest import run_cli
from tests.report.conftest import _template_store, mlflow_uri  # noqa: F401 (fixtures: a migrated store per test)
from tests.report.helpers import NAV, log_run, tex_problems, vln_params


@pytest.fixture
def store(mlflow_uri: str) -> str:  # noqa: F811
    """Two eval runs (oracle tagged demo=d1, random d0) and a convert run with per-T histories."""
    uri = mlflow_uri
    client = MlflowClient(uri)
    log_run(
        client, "spikevla-eval-vln", "eval embedded", vln_params("oracle"), NAV, tags={"spikevla.demo": "d1"}
    )
    log_run(
        client, "spikevla-eval-vln", "eval embedded", vln_params("random"), NAV, tags={"spikevla.demo": "d0"}
    )
    vla = vln_params("vla", **{"agent.spiking": "False", "agent.modules": "['vision', 'llm']", "agent.quant": "None",
                                "agent.timesteps": 16, "benchmark.task.max_steps": 100})  # fmt: skip
    energy = {"energy_j": 3.0, "energy/vision_j": 1.0, "energy/projector_j": 0.5, "energy/language_j": 1.5,
              "mem_mb": 6.1, "invalid_actions": 0.5}  # fmt: skip
    log_run(
        client, "spikevla-eval-vln", "eval embedded", vla, {**NAV, **energy}, tags={"spikevla.demo": "d1"}
    )
    steps = {
        "mse": {2: 0.5, 4: 0.25},
        "ifr": {2: 0.3, 4: 0.2},
        "afr": {2: 0.3, 4: 0.25},
        "energy_j": {2: 1e-7, 4: 2e-7},
    }
    log_run(client, "spikevla-convert", "convert", {"model.name": "tiny_siglip"}, {**steps, "ann_energy_j": 1e-6},
            tags={"spikevla.demo": "d1"})  # fmt: skip
    return uri


def test_report_writes_md_tex_plots_and_is_a_run(store: str, tmp_path: Path, capsys) -> None:
    out = tmp_path / "rep"
    code = run_cli(["report", f"tracking.uri={store}", f"hydra.run.dir={tmp_path / 'run'}", f"report.out={out}",
                    "report.tag=demo:d1"])  # fmt: skip
    assert code == 0
    printed = capsys.readouterr().out
    assert (
        "### tab:table1 layout on the embedded benchmark" in printed
        and f"report: {out / 'report.md'}" in printed
    )
    assert "random" not in printed.split("report:")[0]  # filtered out by the tag
    md = (out / "report.md").read_text()
    assert "| **oracle (n=4)** | 2.00 | 75.00 | 50.00 | 25.00 | (a) | (a) | (a) |" in md
    assert "| **VLA (ANN) (n=4, <= 100 steps)** | 2.00 | 75.00 | 50.00 | 25.00 | 6.10 | 3.00 | (b) |" in md
    assert (
        "(a) n/a (no model)" in md and "(b) not logged" in md and "**What is missing:** needs Spike-L" in md
    )
    assert "| *paper: NaVILA* | 5.28 | 61.50 | 53.90 | 49.30 | 16119.98 | 141.25 | 3930.21 |" in md
    assert "| **4** | 0.2500 | 0.2000 | 0.2500 | 2e-07 |" in md  # tab:ann2sn from the metric history
    tex = (out / "report.tex").read_text()
    assert tex.count(r"\begin{table}") == tex.count(r"\end{table}") == 16
    assert tex_problems(tex) == []  # what would stop pdflatex (no TeX engine installs via pip here)
    assert (out / "mse_energy_vs_T.png").is_file() and (
        out / "energy_modules.png"
    ).is_file()  # vision ANN vs SNN
    client = MlflowClient(store)
    exp = client.get_experiment_by_name("spikevla-report")
    (run,) = client.search_runs([exp.experiment_id])
    assert run.info.status == "FINISHED" and run.data.metrics["runs_read"] == 3
    names = {a.path for a in client.list_artifacts(run.info.run_id)}
    assert {"report.md", "report.tex", "plots"} <= names


def test_paper_values_off_and_formats(store: str, tmp_path: Path) -> None:
    out = tmp_path / "rep"
    code = run_cli(["report", f"tracking.uri={store}", f"hydra.run.dir={tmp_path / 'run'}", f"report.out={out}",
                    "report.paper_values=off", "report.formats=[md]", "report.plots=false"])  # fmt: skip
    assert code == 0
    assert "paper:" not in (out / "report.md").read_text() and not (out / "report.tex").exists()


@pytest.mark.parametrize(
    "override, message",
    [
        ("report.paper_values=maybe", "report.paper_values=maybe: expected on or off"),
        ("report.formats=[pdf]", "report.formats=['pdf']: expected a non-empty subset of [md, tex]"),
        ("report.experiments=[nope]", "report.experiments=['nope']: no experiment 'nope' in this store"),
        ("report.parent_run=0123abc", "report.parent_run=0123abc: no such run in this store"),
        ("report.main=table9", "report.main=table9: no such table"),
    ],
)
def test_bad_report_input_is_one_line(
    store: str, tmp_path: Path, capsys, override: str, message: str
) -> None:
    code = run_cli(["report", f"tracking.uri={store}", f"hydra.run.dir={tmp_path / 'run'}", override])
    err = capsys.readouterr().err
    assert code == 2 and f"spikevla report: error: {message}" in err and "Traceback" not in err
