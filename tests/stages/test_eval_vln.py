"""`spikevla eval embedded|rxr` through the real CLI: outputs, MLflow metrics, resume, errors, the Done-when numbers."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from mlflow.tracking import MlflowClient

from tests.conftest import run_cli

CONTRACT = {"ne", "os", "sr", "spl", "ndtw", "sdtw", "path_length", "steps", "episodes"}


def _metrics(uri: str) -> dict[str, float]:
    client = MlflowClient(uri)
    exp = client.get_experiment_by_name("spikevla-eval-vln")
    (run,) = client.search_runs([exp.experiment_id])
    return dict(run.data.metrics), run


def test_eval_embedded_oracle_outputs_and_resume(
    cli_overrides: list[str], tmp_path: Path, mlflow_uri: str
) -> None:
    args = ["eval", "embedded", "agent=oracle", "eval.episodes=3", "eval.progress=false", *cli_overrides]
    assert run_cli(args) == 0
    run_dir = tmp_path / "run"
    lines = (run_dir / "episodes.jsonl").read_text().splitlines()
    assert len(lines) == 3
    stats = json.loads((run_dir / "stats_oracle_val_unseen.json").read_text())
    assert set(stats) >= CONTRACT and stats["episodes"] == 3 and stats["sr"] == 1.0
    metrics, run = _metrics(mlflow_uri)
    assert set(metrics) >= CONTRACT and metrics["sr"] == 1.0
    series = MlflowClient(mlflow_uri).get_metric_history(run.info.run_id, "episode/spl")
    assert sorted(m.step for m in series) == [0, 1, 2]
    arts = {a.path for a in MlflowClient(mlflow_uri).list_artifacts(run.info.run_id)}
    assert {"episodes.jsonl", "trajectories.png", "stats_oracle_val_unseen.json"} <= arts
    assert any(a.endswith((".mp4", ".gif")) for a in arts)
    # same output dir, more episodes: the 3 done are reused, 2 added, none duplicated
    assert (
        run_cli([*args[: -len(cli_overrides) - 2], "eval.episodes=5", "eval.progress=false", *cli_overrides])
        == 0
    )
    ids = [json.loads(x)["episode_id"] for x in (run_dir / "episodes.jsonl").read_text().splitlines()]
    assert (
        len(ids) == 5 and len(set(ids)) == 5 and lines[0].startswith(json.dumps({"episode_id": ids[0]})[:-1])
    )


@pytest.mark.parametrize(
    ("override", "message"),
    [
        ("benchmark.split=val_nope", "benchmark.split=val_nope"),
        ("benchmark.data_dir=/nonexistent/R2R", "benchmark.data_dir=/nonexistent/R2R"),
    ],
)
def test_bad_input_is_one_line_exit_2(cli_overrides, capsys, override: str, message: str) -> None:
    bench = "r2r" if "data_dir" in override else "embedded"
    assert run_cli(["eval", bench, override, "eval.episodes=1", "eval.progress=false", *cli_overrides]) == 2
    err = capsys.readouterr().err
    lines = [x for x in err.splitlines() if "error:" in x]  # MLflow's own INFO lines may precede it
    assert len(lines) == 1 and message in lines[0] and "Traceback" not in err


def test_rxr_format_runs_on_the_embedded_backend(cli_overrides, tmp_path: Path) -> None:
    from spikevla_cli.vln.benchmark import PROJECT_ROOT
    from spikevla_cli.vln.dataset import load_r2r, write_rxr

    src = PROJECT_ROOT / "data" / "vln" / "embedded"
    eps, _ = load_r2r(src, "val_unseen")
    for i, e in enumerate(eps[:4]):
        e.instruction = {**e.instruction, "language": ["en-US", "hi-IN"][i % 2], "instruction_id": i}
    write_rxr(tmp_path / "rxr", "val_unseen", "guide", eps[:4])
    args = ["eval", "rxr", f"benchmark.data_dir={tmp_path / 'rxr'}", f"benchmark.scenes_dir={src / 'scenes'}",
            "backend=embedded", "eval.progress=false", *cli_overrides]  # fmt: skip
    assert run_cli(args) == 0
    assert len((tmp_path / "run" / "episodes.jsonl").read_text().splitlines()) == 2  # en-US + en-IN only


@pytest.mark.slow
def test_done_when_oracle_vs_baselines_on_val_unseen(cli_overrides, tmp_path: Path, mlflow_uri: str) -> None:
    """Oracle SR >= 0.98, SPL >= 0.95 on 50 val_unseen episodes (issue 7); baselines and the blind prior far
    below (the whole split: scripts/audit_embedded_vln.py)."""
    results = {}
    for agent in ("oracle", "forward", "random", "blind_prior"):
        over = [f"tracking.uri={mlflow_uri}", f"hydra.run.dir={tmp_path / agent}"]
        assert run_cli(["eval", "embedded", f"agent={agent}", "backend.render=false", "eval.plot_episodes=0",
                        "eval.episodes=50", "eval.progress=false", *over]) == 0  # fmt: skip
        results[agent] = json.loads((tmp_path / agent / f"stats_{agent}_val_unseen.json").read_text())
    o = results["oracle"]
    assert o["episodes"] == 50 and o["sr"] >= 0.98 and o["spl"] >= 0.95 and o["ndtw"] >= 0.8
    for b in ("forward", "random", "blind_prior"):
        assert results[b]["sr"] <= 0.2 and results[b]["spl"] < 0.3 * o["spl"]
        assert results[b]["ndtw"] < o["ndtw"] - 0.2


def test_noisy_oracle_sr_falls_with_its_error_rate_and_agreement_replays(
    tmp_path: Path, mlflow_uri: str
) -> None:
    """agent=noisy_oracle: SR and oracle_agreement fall with agent.error_rate (the full sweep is in docs/vla.md);
    scripts/vln_agreement.py replays the recorded actions to the same per-episode agreement."""
    import subprocess
    import sys

    stats = {}
    for rate in (0.0, 0.3):
        run = tmp_path / f"rate{rate}"
        assert run_cli(["eval", "embedded", "agent=noisy_oracle", f"agent.error_rate={rate}", "backend.render=false",
                        "eval.plot_episodes=0", "eval.video_episodes=0", "eval.episodes=40", "eval.progress=false",
                        f"tracking.uri={mlflow_uri}", f"hydra.run.dir={run}"]) == 0  # fmt: skip
        stats[rate] = json.loads((run / "stats_noisy_oracle_val_unseen.json").read_text())
    assert stats[0.0]["sr"] == 1.0 and stats[0.0]["oracle_agreement"] == 1.0
    assert stats[0.3]["sr"] < 0.8 and stats[0.3]["oracle_agreement"] == pytest.approx(0.7, abs=0.05)
    check = [sys.executable, "scripts/vln_agreement.py", "--check", str(tmp_path / "rate0.3")]
    out = subprocess.run(check, capture_output=True, text=True, cwd=Path(__file__).parents[2])
    assert out.returncode == 0, out.stderr
    assert f"oracle_agreement {stats[0.3]['oracle_agreement']:.4f} over 40 episodes" in out.stdout


def test_eval_embedded_legged_cli(cli_overrides, tmp_path: Path, mlflow_uri: str) -> None:
    args = ["eval", "embedded", "backend.mode=legged", "backend.legged.controller=scripted", "agent=oracle",
            "eval.episodes=1", "backend.render=false", "eval.plot_episodes=0", "eval.progress=false", *cli_overrides]  # fmt: skip
    assert run_cli(args) == 0
    rec = json.loads((tmp_path / "run" / "episodes.jsonl").read_text().splitlines()[0])
    assert (
        rec["controller"] == "scripted_trot" and rec["fell"] == 0.0
    )  # the scripted trot does not fall on flat floors
    metrics, _ = _metrics(mlflow_uri)
    assert {"fall_rate", "collisions", "lin_vel_error", "ang_vel_error"} <= set(metrics) and metrics[
        "sr"
    ] == 1.0


def test_bad_backend_and_metric_keys_name_themselves() -> None:
    from hydra import compose, initialize_config_module
    from hydra.core.global_hydra import GlobalHydra

    from spikevla_cli.errors import SpikevlaError
    from spikevla_cli.vln.benchmark import load_benchmark, make_env, metrics_kwargs

    GlobalHydra.instance().clear()
    with initialize_config_module("spikevla_cli.conf", version_base="1.3"):
        cfg = compose("eval_vln", overrides=["backend.mode=flying", "metrics.dtw=approx"])
    with pytest.raises(SpikevlaError, match="backend.mode=flying"):
        make_env(cfg, load_benchmark(cfg.benchmark))
    from spikevla_cli.vln.metrics import EpisodeMeasures

    with pytest.raises(SpikevlaError, match="metrics.dtw=approx"):
        EpisodeMeasures(lambda p: 0.0, None, **metrics_kwargs(cfg))


def test_eval_spiking_vla_cli_smoke_logs_energy_by_module(
    cli_overrides, tmp_path: Path, mlflow_uri: str
) -> None:
    """`spikevla eval embedded agent=vla agent.spiking=true` on the shipped VLA: converted at start-up from
    train-episode prompts, one episode of 10 steps, energy by module and firing rates in records and MLflow."""
    args = ["eval", "embedded", "agent=vla", "agent.spiking=true", "eval.episodes=1", "benchmark.task.max_steps=10",
            "agent.calibration.episodes=1", "agent.calibration.samples_per_episode=2", "eval.progress=false",
            "eval.video_episodes=0", "eval.plot_episodes=0", f"agent.cache_dir={tmp_path / 'cache'}",
            *cli_overrides]  # fmt: skip
    assert run_cli(args) == 0
    (rec,) = [json.loads(x) for x in (tmp_path / "run" / "episodes.jsonl").read_text().splitlines()]
    parts = rec["energy/vision_j"] + rec["energy/projector_j"] + rec["energy/language_j"]
    assert parts > 0 and rec["energy_j"] == pytest.approx(parts)
    assert rec["firing_rate/vision"] > 0 and 0 < rec["firing_rate/language"] <= 1 and rec["mem_mb"] > 0
    metrics, _ = _metrics(mlflow_uri)
    assert {"energy_j", "energy/language_j", "firing_rate/language", "mem_mb"} <= set(metrics)
    assert len(list((tmp_path / "cache").iterdir())) == 1  # the conversion was cached


def test_eval_vla_bad_spiking_keys_are_one_line_exit_2(cli_overrides, capsys) -> None:
    for override, message in [("agent.quant=int5", "agent.quant=int5: expected int4_rtn or int4_gptq"),
                              ("agent.modules=[tower]", "agent.modules=[tower]: expected vision or llm")]:  # fmt: skip
        assert run_cli(["eval", "embedded", "agent=vla", "agent.spiking=true", override, *cli_overrides]) == 2
        err = capsys.readouterr().err
        lines = [x for x in err.splitlines() if "error:" in x]
        assert len(lines) == 1 and message in lines[0] and "Traceback" not in err


def test_eval_vla_refuses_primitives_its_action_text_does_not_count_in(cli_overrides, capsys) -> None:
    assert run_cli(["eval", "embedded", "agent=vla", "benchmark.task.forward_step=0.5", *cli_overrides]) == 2
    err = capsys.readouterr().err
    assert "error: benchmark.task.forward_step=0.5: the VLA's actions are multiples of 25 cm" in err
