"""Resumable JSONL: no episode duplicated or lost across reruns, torn lines and a real kill -9."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from spikevla_cli.agents.baselines import OracleAgent, RandomAgent
from spikevla_cli.vln.dataset import load_r2r
from spikevla_cli.vln.embedded.sim import DiscreteSim, SimConfig
from spikevla_cli.vln.evaluator import evaluate, read_done

REQUIRED = {"episode_id", "agent_path", "actions", "ne", "oracle_success", "success", "spl", "ndtw", "sdtw",
            "path_length", "steps", "geodesic_distance", "reference_locations"}  # fmt: skip


def _setup(bench: Path):
    eps, _ = load_r2r(bench, "train") if (bench / "train").is_dir() else load_r2r(bench, "val_unseen")
    return eps, DiscreteSim(bench / "scenes", SimConfig(render=False))


def test_records_hold_what_recomputes_spl(tiny_bench: Path, tmp_path: Path) -> None:
    eps, sim = _setup(tiny_bench)
    recs, _ = evaluate(sim, OracleAgent(), eps, tmp_path / "e.jsonl", progress=False)
    lines = (tmp_path / "e.jsonl").read_text().splitlines()
    assert len(lines) == len(eps)
    for line, ep in zip(lines, eps, strict=True):
        r = json.loads(line)
        assert set(r) >= REQUIRED and r["episode_id"] == ep.episode_id
        assert r["reference_locations"] == ep.gt_locations
        assert r["spl"] == pytest.approx(
            r["success"] * r["geodesic_distance"] / max(r["geodesic_distance"], r["path_length"])
        )
        assert r["success"] == 1.0


def test_resume_skips_done_and_cuts_a_torn_line(tiny_bench: Path, tmp_path: Path) -> None:
    eps, sim = _setup(tiny_bench)
    out = tmp_path / "e.jsonl"
    full, _ = evaluate(sim, RandomAgent(seed=3), eps, tmp_path / "ref.jsonl", progress=False)
    evaluate(sim, RandomAgent(seed=3), eps[:2], out, progress=False)
    with open(out, "a") as f:
        f.write('{"episode_id": "99", "trunc')  # a write torn by kill -9
    assert list(read_done(out)) == [eps[0].episode_id, eps[1].episode_id]
    assert out.read_text().endswith("\n")
    recs, _ = evaluate(sim, RandomAgent(seed=3), eps, out, progress=False)
    ids = [json.loads(line)["episode_id"] for line in out.read_text().splitlines()]
    assert ids == [e.episode_id for e in eps]  # once each, in order
    assert [r["actions"] for r in recs] == [r["actions"] for r in full]  # resumed episodes reproduce exactly
    evaluate(sim, RandomAgent(seed=3), eps, out, resume=False, progress=False)
    assert len(out.read_text().splitlines()) == len(eps)


_CHILD = """
import sys, time
from spikevla_cli.agents.baselines import OracleAgent
from spikevla_cli.vln.dataset import load_r2r
from spikevla_cli.vln.evaluator import evaluate
from spikevla_cli.vln.embedded.sim import DiscreteSim, SimConfig
eps, _ = load_r2r(sys.argv[1], "train")
class Slow(OracleAgent):
    def act(self, obs):
        time.sleep(float(sys.argv[3]))
        return super().act(obs)
evaluate(DiscreteSim(sys.argv[1] + "/scenes", SimConfig(render=False)), Slow(), eps, sys.argv[2], progress=False)
"""


def test_kill_9_then_resume_loses_and_duplicates_nothing(tiny_bench: Path, tmp_path: Path) -> None:
    out = tmp_path / "e.jsonl"
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[2])}
    proc = subprocess.Popen([sys.executable, "-c", _CHILD, str(tiny_bench), str(out), "0.01"], env=env)
    deadline = time.time() + 60
    while time.time() < deadline and (not out.exists() or len(out.read_bytes().splitlines()) < 1):
        time.sleep(0.05)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    eps, sim = _setup(tiny_bench)
    n_before = len(read_done(out))
    assert 1 <= n_before < len(eps)
    evaluate(sim, OracleAgent(), eps, out, progress=False)
    ids = [json.loads(line)["episode_id"] for line in out.read_text().splitlines()]
    assert sorted(ids) == sorted(e.episode_id for e in eps) and len(ids) == len(set(ids))


def test_resuming_a_different_evaluation_is_refused(tiny_bench: Path, tmp_path: Path) -> None:
    from spikevla_cli.errors import SpikevlaError

    eps, sim = _setup(tiny_bench)
    out = tmp_path / "e.jsonl"
    evaluate(sim, OracleAgent(), eps[:1], out, progress=False, signature={"agent": "oracle"})
    evaluate(sim, OracleAgent(), eps[:2], out, progress=False, signature={"agent": "oracle"})  # same: resumes
    with pytest.raises(SpikevlaError, match=r"different evaluation \(differs in agent\)"):
        evaluate(sim, RandomAgent(), eps, out, progress=False, signature={"agent": "random"})
    recs, _ = evaluate(
        sim, RandomAgent(), eps[:1], out, resume=False, progress=False, signature={"agent": "random"}
    )
    assert len(out.read_text().splitlines()) == 1


def test_a_damaged_jsonl_or_meta_file_is_a_one_line_error(tiny_bench: Path, tmp_path: Path) -> None:
    from spikevla_cli.errors import SpikevlaError

    eps, sim = _setup(tiny_bench)
    out = tmp_path / "e.jsonl"
    evaluate(sim, OracleAgent(), eps[:2], out, progress=False, signature={"agent": "oracle"})
    good = out.read_text().splitlines(keepends=True)
    out.write_text("not json\n" + good[1])  # a broken line that is not the torn last one
    with pytest.raises(SpikevlaError, match=r"e.jsonl line 1 is not a JSON record"):
        evaluate(sim, OracleAgent(), eps, out, progress=False, signature={"agent": "oracle"})
    assert out.read_text() == "not json\n" + good[1]  # nothing was cut away
    out.write_text('{"no_id": 1}\n')
    with pytest.raises(SpikevlaError, match="line 1 has no episode_id"):
        read_done(out)
    out.write_text("".join(good))
    meta = out.with_name(out.name + ".meta.json")
    meta.write_text("{broken")
    with pytest.raises(SpikevlaError, match=r"meta.json is not valid JSON"):
        evaluate(sim, OracleAgent(), eps, out, progress=False, signature={"agent": "oracle"})


def test_oracle_agreement_is_the_share_of_steps_that_took_the_sensors_action(
    tiny_bench: Path, tmp_path: Path
) -> None:
    eps, sim = _setup(tiny_bench)
    recs, _ = evaluate(sim, OracleAgent(), eps, tmp_path / "o.jsonl", progress=False)
    assert all(r["oracle_agreement"] == 1.0 for r in recs)
    recs, _ = evaluate(sim, RandomAgent(seed=1), eps, tmp_path / "r.jsonl", progress=False)
    for r, ep in zip(recs, eps, strict=True):  # replay the random actions beside the sensor
        obs, agree = sim.reset(ep), 0
        for a in r["actions"]:
            agree += a == obs["shortest_path_sensor"]
            obs = sim.step(a)
        assert r["oracle_agreement"] == pytest.approx(agree / len(r["actions"]))
    assert 0.0 < sum(r["oracle_agreement"] for r in recs) / len(recs) < 1.0
