"""A real `mlflow server` on a free loopback port: a stage and `spikevla report` log to it, and parallel joblib
sweep jobs log through it with no lost metric (the case a shared sqlite file answers with "database is locked")."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest
import requests
from mlflow.tracking import MlflowClient

from tests.conftest import run_cli

SMOKE = ["experiment=convert_smoke", "save_model=false"]
PER_T = ("mse", "cosine", "ifr", "afr", "energy_j", "ace")  # logged at step=T by convert
STEPS = [1, 2, 4]  # convert_smoke's snn.timesteps


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def server(tmp_path: Path):
    """`mlflow server` (what `make mlflow-server` runs) on 127.0.0.1:<free port>; yields its URI."""
    port = _free_port()
    mlflow_bin = Path(sys.executable).with_name("mlflow")
    cmd = [str(mlflow_bin), "server", "--host", "127.0.0.1", "--port", str(port), "--workers", "2",
           "--backend-store-uri", f"sqlite:///{tmp_path / 'server.db'}",
           "--artifacts-destination", str(tmp_path / "server-artifacts")]  # fmt: skip
    log = open(tmp_path / "server.log", "w")  # noqa: SIM115 (closed below)
    proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    uri = f"http://127.0.0.1:{port}"
    try:
        deadline = time.time() + 180  # migrations + workers on a busy 2-core box
        while True:
            try:
                if requests.get(uri + "/health", timeout=2).ok:
                    break
            except requests.RequestException:
                pass
            if proc.poll() is not None or time.time() > deadline:
                pytest.fail(f"mlflow server did not start: {(tmp_path / 'server.log').read_text()[-2000:]}")
            time.sleep(1)
        yield uri
    finally:
        os.killpg(proc.pid, signal.SIGTERM)  # the server and its workers, started in their own session above
        try:
            proc.wait(timeout=60)  # uvicorn workers finish their requests first; slow on a busy box
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(timeout=30)
        log.close()


@pytest.mark.slow
def test_stage_report_and_parallel_sweep_through_a_real_server(server: str, tmp_path: Path) -> None:
    base = [f"tracking.uri={server}", f"hydra.sweep.dir={tmp_path / 'sweep'}"]
    assert run_cli(["convert", *SMOKE, *base, f"hydra.run.dir={tmp_path / 'run'}"]) == 0
    pct = "98.0,99.0,99.5,99.9"
    launcher = ["hydra/launcher=joblib", "hydra.launcher.n_jobs=4"]
    assert run_cli(["convert", "-m", *SMOKE, f"snn.percentile={pct}", *launcher, *base]) == 0
    client = MlflowClient(server)
    exp = client.get_experiment_by_name("spikevla-convert")
    runs = client.search_runs([exp.experiment_id])
    (parent,) = [r for r in runs if r.data.tags.get("spikevla.sweep") == "parent"]
    children = [r for r in runs if r.data.tags.get("mlflow.parentRunId") == parent.info.run_id]
    assert sorted(r.data.params["snn.percentile"] for r in children) == pct.split(",")
    for run in (r for r in runs if r.info.run_id != parent.info.run_id):  # 4 children + the single run
        assert run.info.status == "FINISHED"
        for key in PER_T:  # every job's every per-T value arrived
            assert [m.step for m in client.get_metric_history(run.info.run_id, key)] == STEPS, key
        assert {"mem_mb", "ann_energy_j", "ann_mem_mb"} <= set(run.data.metrics)
    out = tmp_path / "report"
    code = run_cli(["report", f"tracking.uri={server}", f"hydra.run.dir={tmp_path / 'rrun'}", f"report.out={out}",
                    "report.experiments=[spikevla-convert]"])  # fmt: skip
    assert code == 0
    md = (out / "report.md").read_text()
    assert "| **4** |" in md and "runs (experiments: spikevla-convert" in md
    (rep,) = client.search_runs([client.get_experiment_by_name("spikevla-report").experiment_id])
    assert rep.data.metrics["runs_read"] == 6  # the single run, the sweep's parent and its 4 children
    assert {a.path for a in client.list_artifacts(rep.info.run_id)} >= {"report.md", "report.tex"}
