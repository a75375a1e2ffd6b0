"""Fault injection: kill -9, SIGINT and SIGTERM at random points of `eval embedded`, `train-policy` and `finetune`, rerun until
done, compare with an uninterrupted run: no episode lost or duplicated, at most one checkpoint interval of
training lost per kill, no MLflow run left RUNNING (a rerun in the same output dir ends what kill -9 left).

Slow (real CLI processes): ``pytest -m slow tests/test_faults.py``; SPIKEVLA_FAULTS_REPORT=<path> writes the
figures as JSON (docs/reliability.md quotes them); SPIKEVLA_FAULTS_SEED picks the kill points.
"""

from __future__ import annotations

import json
import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import torch
from mlflow.tracking import MlflowClient

REPO = Path(__file__).resolve().parents[1]
SIGNALS = [signal.SIGKILL, signal.SIGINT, signal.SIGTERM]
EXPECTED_CODE = {signal.SIGKILL: -9, signal.SIGINT: 130, signal.SIGTERM: 143}
EVAL = ["eval", "embedded", "agent=oracle", "eval.episodes=30", "backend.render=false", "eval.plot_episodes=0",
        "eval.video_episodes=0", "eval.progress=false"]  # fmt: skip
TRAIN = ["train-policy", "experiment=policy_smoke", "train.save_interval=1", "env.episode_length_s=0.2"]
ITERATIONS = 6
KILLS = int(os.environ.get("SPIKEVLA_FAULTS_KILLS", "6"))  # per stage, signals in turn (6: each twice)


def _launch(args: list[str], uri: str, run_dir: Path) -> subprocess.Popen:
    argv = [sys.executable, "-m", "spikevla_cli", *args, f"tracking.uri={uri}", f"hydra.run.dir={run_dir}"]
    return subprocess.Popen(argv, cwd=REPO, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)


def _timed(args: list[str], uri: str, run_dir: Path) -> float:
    t0 = time.time()
    proc = _launch(args, uri, run_dir)
    _, err = proc.communicate(timeout=900)
    assert proc.returncode == 0, err[-2000:]
    return time.time() - t0


def _kill_when(proc: subprocess.Popen, progress, target: int, delay: float, signum: int) -> tuple[int, str]:
    """Send ``signum`` ``delay`` s after ``progress()`` reached ``target`` (unless the process ended first).

    Kill points are placed by progress (episodes written, checkpoints saved), not by wall time: on a loaded box
    start-up time varies by minutes. Returns (exit code, stderr).
    """
    while proc.poll() is None and not _handlers_installed(
        proc.pid
    ):  # the CLI's own code runs (start-up phase)
        time.sleep(0.005)
    while proc.poll() is None and progress() < target:
        time.sleep(0.05)
    try:
        proc.wait(delay)
    except subprocess.TimeoutExpired:
        proc.send_signal(signum)
    _, err = proc.communicate(timeout=900)
    return proc.returncode, err


def _handlers_installed(pid: int) -> bool:
    """True once the CLI routes SIGTERM (a signal before that meets a bare interpreter, not spikevla)."""
    try:
        caught = int(Path(f"/proc/{pid}/status").read_text().split("SigCgt:")[1].split()[0], 16)
    except (OSError, IndexError):
        return False
    return bool(caught & (1 << (signal.SIGTERM - 1)))


def _check_exit(code: int, signum: int, new_runs: list, err: str) -> None:
    """128 + signum from the CLI; -signum only when the signal came after the run had ended FINISHED (Python
    resets handlers while it shuts down); 0 when the job ended before the signal."""
    _traceback_free(err)
    late = code == -signum and new_runs and all(r.info.status == "FINISHED" for r in new_runs)
    assert code in (EXPECTED_CODE[signum], 0) or late, (signum, code, err[-500:])


def _runs(uri: str) -> list:
    client = MlflowClient(uri)
    return [r for e in client.search_experiments() for r in client.search_runs([e.experiment_id])]


def _traceback_free(err: str) -> None:
    assert "Traceback" not in err, err[-2000:]


@pytest.fixture(scope="module")
def rng() -> random.Random:
    return random.Random(int(os.environ.get("SPIKEVLA_FAULTS_SEED", "12")))


def _report(key: str, value: dict) -> None:
    path = os.environ.get("SPIKEVLA_FAULTS_REPORT")
    if path:
        data = json.loads(Path(path).read_text()) if Path(path).is_file() else {}
        data[key] = value
        Path(path).write_text(json.dumps(data, indent=1))


@pytest.mark.slow
def test_eval_embedded_survives_random_kills(tmp_path: Path, rng: random.Random) -> None:
    uri = f"sqlite:///{tmp_path / 'mlruns.db'}"
    _timed(EVAL, uri, tmp_path / "ref")
    ref = {
        json.loads(x)["episode_id"]: json.loads(x)
        for x in (tmp_path / "ref" / "episodes.jsonl").read_text().splitlines()
    }
    run_dir, kills = tmp_path / "faulty", []
    jsonl = run_dir / "episodes.jsonl"

    def episodes() -> int:
        return len(jsonl.read_bytes().splitlines()) if jsonl.exists() else 0

    for i in range(KILLS):
        signum, before = SIGNALS[i % 3], episodes()
        target, delay = before + rng.randint(0, (len(ref) - before) // 2), rng.uniform(0.0, 0.1)
        known = {r.info.run_id for r in _runs(uri)}
        code, err = _kill_when(_launch(EVAL, uri, run_dir), episodes, target, delay, signum)
        _check_exit(code, signum, [r for r in _runs(uri) if r.info.run_id not in known], err)
        kills.append({"signal": signal.Signals(signum).name, "after_episode": target, "delay_s": round(delay, 2),
                      "exit": code, "episodes_before": before, "episodes_after": episodes()})  # fmt: skip
        if episodes() >= len(ref):
            break
    code, err = _kill_when(
        _launch(EVAL, uri, run_dir), lambda: 0, 1, 900, signal.SIGKILL
    )  # the last rerun ends
    assert code == 0, err[-2000:]
    lines = [json.loads(x) for x in (run_dir / "episodes.jsonl").read_text().splitlines()]
    ids = [r["episode_id"] for r in lines]
    lost, dup = len(set(ref) - set(ids)), len(ids) - len(set(ids))
    same = sum(
        all(r[k] == ref[r["episode_id"]][k] for k in ("actions", "ne", "success", "spl", "ndtw"))
        for r in lines
    )
    runs = _runs(uri)
    running = sum(r.info.status == "RUNNING" for r in runs)
    figures = {"kills": kills, "episodes": len(ref), "lost": lost, "duplicated": dup, "identical_to_uninterrupted": same,
               "runs": {s: sum(r.info.status == s for r in runs) for s in ("FINISHED", "KILLED", "FAILED", "RUNNING")}}  # fmt: skip
    _report("eval_embedded", figures)
    assert lost == 0 and dup == 0 and same == len(ref) and running == 0, figures


def _latest_checkpoint(ckpt_dir: Path) -> tuple[Path | None, int]:
    best, it = None, -1
    for p in ckpt_dir.glob("*.pt"):
        try:
            c = torch.load(p, weights_only=True)
        except Exception:  # noqa: BLE001 - a file cut by kill -9 is skipped, as a user would
            continue
        if int(c["iter"]) > it:
            best, it = p, int(c["iter"])
    return best, it


def _checkpoints(ckpt_dir: Path) -> int:
    return len(list(ckpt_dir.glob("model_*.pt")))


def _logged_iterations(uri: str, run_id: str) -> set[int]:
    return set(_losses(uri, run_id))


def _losses(uri: str, run_id: str) -> dict[int, float]:
    """{iteration: value loss} logged by a train-policy run (step = the global iteration, across resumes)."""
    return {m.step: m.value for m in MlflowClient(uri).get_metric_history(run_id, "train/loss/value")}


@pytest.mark.slow
def test_train_policy_survives_random_kills(tmp_path: Path, rng: random.Random) -> None:
    uri = f"sqlite:///{tmp_path / 'mlruns.db'}"
    _timed([*TRAIN, f"train.iterations={ITERATIONS}"], uri, tmp_path / "ref")
    (ref_run,) = _runs(uri)
    ref_loss = _losses(uri, ref_run.info.run_id)
    run_dir, kills, done = tmp_path / "faulty", [], 0  # done: iterations kept in the newest checkpoint
    for i in range(KILLS):
        if done >= ITERATIONS:
            break
        ckpt, it = _latest_checkpoint(run_dir / "checkpoints")
        args = [*TRAIN, f"train.iterations={ITERATIONS - done}", *([f"train.resume={ckpt}"] if ckpt else [])]
        signum, delay = SIGNALS[i % 3], rng.uniform(0.0, 1.0)
        target = rng.randint(
            0, ITERATIONS - done - 1
        )  # new checkpoints (one per iteration) before the signal
        known = {r.info.run_id for r in _runs(uri)}
        saved = _checkpoints(run_dir / "checkpoints")

        def progress(saved: int = saved) -> int:
            return _checkpoints(run_dir / "checkpoints") - saved

        code, err = _kill_when(_launch(args, uri, run_dir), progress, target, delay, signum)
        new = [r for r in _runs(uri) if r.info.run_id not in known]
        _check_exit(code, signum, new, err)
        trained = max((max(_logged_iterations(uri, r.info.run_id), default=-1) for r in new), default=-1) + 1
        _, kept = _latest_checkpoint(run_dir / "checkpoints")
        kills.append({"signal": signal.Signals(signum).name, "after_checkpoints": target, "delay_s": round(delay, 2),
                      "exit": code, "trained_to": trained, "checkpoint_iter": kept, "lost": max(0, trained - (kept + 1))})  # fmt: skip
        done = kept + 1
    if done < ITERATIONS:
        ckpt, _ = _latest_checkpoint(run_dir / "checkpoints")
        args = [*TRAIN, f"train.iterations={ITERATIONS - done}", *([f"train.resume={ckpt}"] if ckpt else [])]
        code, err = _kill_when(_launch(args, uri, run_dir), lambda: 0, 1, 900, signal.SIGKILL)
        assert code == 0, err[-2000:]
    final = torch.load(run_dir / "checkpoints" / "last.pt", weights_only=True)
    runs = _runs(uri)
    # reported, not asserted: rsl_rl resets the envs on resume (env state and RNG are not in a checkpoint), so
    # the iterations after a resume are new samples, not a replay of the uninterrupted run's
    diffs = [abs(v - ref_loss[it]) for r in runs if r.info.run_id != ref_run.info.run_id
             for it, v in _losses(uri, r.info.run_id).items() if it in ref_loss]  # fmt: skip
    figures = {"kills": kills, "iterations": ITERATIONS, "final_iter": int(final["iter"]),
               "loss_max_abs_diff_vs_uninterrupted": max(diffs, default=None),
               "max_lost": max((k["lost"] for k in kills), default=0), "save_interval": 1,
               "runs": {s: sum(r.info.status == s for r in runs) for s in ("FINISHED", "KILLED", "FAILED", "RUNNING")}}  # fmt: skip
    _report("train_policy", figures)
    assert final["iter"] == ITERATIONS - 1 and figures["max_lost"] <= 1 and figures["runs"]["RUNNING"] == 0, (
        figures
    )


def _ft_args(cache: Path, *extra: str) -> list[str]:
    """A tiny SFT (4 episodes, ground-truth replays, 9 steps, a checkpoint every step), cache shared by all runs."""
    return ["finetune", "data.episodes=4", "data.eval_episodes=0", "data.noise=[0.0]", "data.render_workers=1",
            f"data.cache_dir={cache}", f"train.max_steps={FT_STEPS}", "train.save_steps=1", "train.log_steps=1",
            "train.batch_size=2", "train.save_every_s=null", "progress=false", "log_checkpoint_artifact=false",
            *extra]  # fmt: skip


FT_STEPS = 9  # three kills of 1-2 checkpoints each (+ the step a handler finishes) before the last


def _ft_checkpoints(run_dir: Path) -> dict[int, int]:
    """{checkpoint step: trainer_state.json global_step} of the complete checkpoints of a finetune run dir."""
    out = {}
    for c in (run_dir / "checkpoints").glob("checkpoint-*"):
        try:
            out[int(c.name.split("-")[1])] = int(
                json.loads((c / "trainer_state.json").read_text())["global_step"]
            )
        except (OSError, ValueError, KeyError, IndexError):  # being written, or cut by kill -9
            continue
    return out


def _ft_losses(uri: str, run_id: str) -> dict[int, float]:
    return {m.step: m.value for m in MlflowClient(uri).get_metric_history(run_id, "train/loss")}


@pytest.mark.slow
def test_finetune_survives_sigterm_sigint_and_kill9(tmp_path: Path, rng: random.Random) -> None:
    """SIGTERM / SIGINT mid-SFT: checkpoint, run KILLED, exit 143 / 130, ``train.resume=<run dir>`` continues at
    the same global step; kill -9 mid-SFT: the next run ends the stale run KILLED and resumes from the last
    checkpoint; the SFT then finishes at train.max_steps with the same losses as an uninterrupted run."""
    uri, cache = f"sqlite:///{tmp_path / 'mlruns.db'}", tmp_path / "cache"
    _timed(_ft_args(cache), uri, tmp_path / "ref")  # renders the cache once
    (ref_run,) = _runs(uri)
    ref = _ft_losses(uri, ref_run.info.run_id)
    assert sorted(ref) == list(range(1, FT_STEPS + 1)), ref  # one loss per step (train.log_steps=1)
    run_dir, kills, resume = tmp_path / "faulty", [], []

    def newest() -> int:
        return max(_ft_checkpoints(run_dir), default=0)

    for signum in (signal.SIGTERM, signal.SIGINT, signal.SIGKILL):
        start = newest()
        target, delay = start + rng.randint(1, 2), rng.uniform(0.0, 0.3)
        known = {r.info.run_id for r in _runs(uri)}
        code, err = _kill_when(_launch(_ft_args(cache, *resume), uri, run_dir), newest, target, delay, signum)
        _traceback_free(err)
        assert code == EXPECTED_CODE[signum], (signum, code, err[-1500:])
        (new,) = [r for r in _runs(uri) if r.info.run_id not in known]
        ckpts = _ft_checkpoints(run_dir)
        assert all(step == gs for step, gs in ckpts.items()), ckpts  # checkpoint-N holds global step N
        trained = max(_ft_losses(uri, new.info.run_id), default=start)
        kills.append({"signal": signal.Signals(signum).name, "after_checkpoint": target, "delay_s": round(delay, 2),
                      "exit": code, "status": new.info.status, "trained_to": trained, "checkpoint": newest(),
                      "lost_steps": trained - newest()})  # fmt: skip
        if signum != signal.SIGKILL:  # the handler's checkpoint is the step it stopped at: nothing lost
            assert new.info.status == "KILLED" and newest() == trained and newest() < FT_STEPS, kills
        resume = [f"train.resume={run_dir}"]
    known = {r.info.run_id for r in _runs(uri)}
    _timed(_ft_args(cache, *resume), uri, run_dir)
    (last,) = [r for r in _runs(uri) if r.info.run_id not in known]
    losses = _ft_losses(uri, last.info.run_id)
    runs = _runs(uri)
    figures = {"kills": kills, "steps": FT_STEPS, "resumed_at": min(losses) - 1, "final_checkpoint": newest(),
               "max_loss_diff_vs_uninterrupted": max(abs(v - ref[s]) for s, v in losses.items()),
               "max_lost_steps": max(k["lost_steps"] for k in kills), "save_steps": 1,
               "runs": {s: sum(r.info.status == s for r in runs) for s in ("FINISHED", "KILLED", "FAILED", "RUNNING")}}  # fmt: skip
    _report("finetune", figures)
    assert min(losses) - 1 == kills[-1]["checkpoint"], figures  # resumed at the kill -9 run's last checkpoint
    assert newest() == FT_STEPS and last.info.status == "FINISHED", figures
    assert figures["max_lost_steps"] <= 1 and figures["runs"]["RUNNING"] == 0, figures
    assert figures["runs"]["KILLED"] == 3, (
        figures
    )  # SIGTERM's, SIGINT's, and the kill -9 run ended by the rerun
    assert figures["max_loss_diff_vs_uninterrupted"] < 1e-4, figures
