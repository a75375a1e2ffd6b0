"""Several processes starting on a NEW sqlite store at once: the schema is created once, every start works."""

from __future__ import annotations

import multiprocessing as mp
import subprocess
import sys
from pathlib import Path

import pytest
from mlflow.tracking import MlflowClient
from omegaconf import OmegaConf

REPO = Path(__file__).resolve().parents[2]


def _connect(uri: str, name: str, barrier, errors) -> None:
    from spikevla_cli.tracking.run import connect

    cfg = OmegaConf.create({"tracking": {"uri": uri, "experiment": name, "connect_timeout_s": 5}})
    barrier.wait()  # every process reaches MLflow's first connection at the same moment
    try:
        client, exp_id = connect(cfg)
        run = client.create_run(exp_id)
        client.set_terminated(run.info.run_id)
    except BaseException as exc:  # the point: count the crashes
        errors.put(f"{type(exc).__name__}: {str(exc).splitlines()[0][:200]}")


def _race(uri: str, n: int, lock: bool, monkeypatch) -> list[str]:
    import contextlib

    from spikevla_cli.tracking import run as run_mod

    if not lock:
        monkeypatch.setattr(run_mod, "store_lock", lambda uri: contextlib.nullcontext())
    ctx = mp.get_context("fork")
    barrier, errors = ctx.Barrier(n), ctx.Queue()
    procs = [ctx.Process(target=_connect, args=(uri, f"exp{i % 2}", barrier, errors)) for i in range(n)]
    for p in procs:
        p.start()
    for p in procs:
        p.join(120)
    out = []
    while not errors.empty():
        out.append(errors.get())
    return out


def test_concurrent_first_connections_to_a_new_store_all_succeed(tmp_path: Path, monkeypatch) -> None:
    uri = f"sqlite:///{tmp_path / 'new.db'}"
    assert _race(uri, 4, lock=True, monkeypatch=monkeypatch) == []
    client = MlflowClient(uri)
    runs = [r for e in client.search_experiments() for r in client.search_runs([e.experiment_id])]
    assert len(runs) == 4 and {r.info.status for r in runs} == {"FINISHED"}


@pytest.mark.slow
def test_without_the_lock_the_race_is_real(tmp_path: Path, monkeypatch) -> None:
    """The control: the same race without store_lock crashes some processes (MLflow's unlocked migrations)."""
    crashes = sum(len(_race(f"sqlite:///{tmp_path / f'n{i}.db'}", 6, False, monkeypatch)) for i in range(3))
    assert crashes > 0


@pytest.mark.slow
def test_stages_started_together_on_a_fresh_store(tmp_path: Path) -> None:
    """Four real CLI processes (two stages) start at once on one new store: all exit 0, all runs FINISHED."""
    uri = f"sqlite:///{tmp_path / 'fresh.db'}"
    common = [f"tracking.uri={uri}", "hydra.job.chdir=false"]
    cmds = [
        ["convert", "experiment=convert_smoke", "save_model=false", f"hydra.run.dir={tmp_path / 'c0'}"],
        ["convert", "experiment=convert_smoke", "save_model=false", f"hydra.run.dir={tmp_path / 'c1'}"],
        ["eval", "embedded", "agent=forward", "eval.episodes=1", "backend.render=false", "eval.plot_episodes=0",
         "eval.video_episodes=0", "eval.progress=false", f"hydra.run.dir={tmp_path / 'v0'}"],
        ["eval", "embedded", "agent=forward", "eval.episodes=1", "backend.render=false", "eval.plot_episodes=0",
         "eval.video_episodes=0", "eval.progress=false", f"hydra.run.dir={tmp_path / 'v1'}"],
    ]  # fmt: skip
    procs = [
        subprocess.Popen(
            [sys.executable, "-m", "spikevla_cli", *c, *common], cwd=REPO, stderr=subprocess.PIPE, text=True
        )
        for c in cmds
    ]
    codes = [(p.wait(600), p.stderr.read()) for p in procs]
    assert [c for c, _ in codes] == [0, 0, 0, 0], [e[-500:] for _, e in codes]
    client = MlflowClient(uri)
    runs = [r for e in client.search_experiments() for r in client.search_runs([e.experiment_id])]
    assert len(runs) == 4 and {r.info.status for r in runs} == {"FINISHED"}
