"""McNemar's exact test on paired successes."""

from __future__ import annotations

import json

import pytest

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vla.evaluate.stats import paired_sr_test, read_success


def test_mcnemar_exact_values() -> None:
    a = {str(i): 1.0 for i in range(6)} | {str(i): 0.0 for i in range(6, 10)}
    b = {str(i): 0.0 for i in range(10)} | {"0": 1.0}
    r = paired_sr_test(a, b)  # discordant: 5 only in a, 0 only in b
    assert (r["sr_a"], r["sr_b"], r["only_a"], r["only_b"]) == (0.6, 0.1, 5.0, 0.0)
    assert r["p_value"] == pytest.approx(2 * 0.5**5)
    assert paired_sr_test(a, a)["p_value"] == 1.0


def test_only_common_episodes_count_and_bad_files(tmp_path) -> None:
    r = paired_sr_test({"1": 1.0, "2": 1.0}, {"2": 0.0, "3": 1.0})
    assert r["episodes"] == 1.0 and r["sr_a"] == 1.0 and r["sr_b"] == 0.0
    p = tmp_path / "episodes.jsonl"
    p.write_text(json.dumps({"episode_id": 7, "success": 1.0}) + "\n")
    assert read_success(p) == {"7": 1.0}
    p.write_text("{not json\n")
    with pytest.raises(SpikevlaError, match="not an episodes.jsonl"):
        read_success(p)
    with pytest.raises(SpikevlaError, match="share no episode"):
        paired_sr_test({"1": 1.0}, {"2": 1.0})


def test_wilcoxon_on_a_continuous_metric_detects_a_consistent_shift() -> None:
    from spikevla_cli.vla.evaluate.stats import paired_metric_test

    a = {str(i): 0.5 + 0.01 * i for i in range(20)}
    b = {k: v - 0.1 for k, v in a.items()}  # every pair differs by the same sign
    r = paired_metric_test(a, b)
    assert r["episodes"] == 20 and abs(r["mean_a"] - r["mean_b"] - 0.1) < 1e-9
    assert r["p_value"] < 1e-4  # exact two-sided signed-rank: 2 / 2**20
    assert paired_metric_test(a, a)["p_value"] == 1.0
    b["3"] = float("inf")  # an episode that ended off the navigable graph: its pair is dropped
    assert paired_metric_test(a, b)["episodes"] == 19


def test_paired_test_table_row_against_the_reference(tmp_path) -> None:
    """scripts/vla_paired_test.py --table: energy ratios per episode and per step, identical action sequences."""
    import importlib.util
    from pathlib import Path

    spec = importlib.util.spec_from_file_location(
        "vla_paired_test", Path(__file__).resolve().parents[3] / "scripts" / "vla_paired_test.py"
    )
    script = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(script)

    def write(name: str, rows: list[tuple]) -> str:
        p = tmp_path / name
        keys = ("success", "energy_j", "steps", "actions")
        base = {"ne": 5.0, "oracle_success": 0.0, "spl": 0.0, "ndtw": 0.5, "mem_mb": 1.0, "ace": 2e9}
        p.write_text("\n".join(json.dumps({"episode_id": str(i), **base, **dict(zip(keys, r, strict=True))})
                               for i, r in enumerate(rows)))  # fmt: skip
        return str(p)

    ref = write("ann.jsonl", [(1.0, 4.0, 4, [1, 1]), (0.0, 2.0, 2, [2, 0])])
    row = write("snn.jsonl", [(1.0, 1.0, 4, [1, 1]), (0.0, 2.0, 4, [3, 0])])
    cells = [c.strip() for c in script.table_row("snn", row, ref).strip("|").split("|")]
    header = [c.strip() for c in script.COLUMNS.strip("|").split("|")]
    got = dict(zip(header, cells, strict=True))
    # energy 1.5 vs 3.0 J per episode; per step (1/4)/(4/4) and (2/4)/(2/2): mean 0.375
    assert (got["× ANN"], got["J/step × ANN"], got["same actions"]) == ("0.50", "0.38", "1")
    assert got["SR p vs ANN"] == "1 (0 vs 0)" and got["FR vision"] == "-"
