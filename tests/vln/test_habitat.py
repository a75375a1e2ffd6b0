"""habitat backend: the import shim, habitat-lab's VLN task + loader + measures on EmbeddedSim-v0, errors.

habitat-lab pins numpy 1.26 and gym, so it lives in its own environment (extra ``habitat``); the tests that need it
skip elsewhere. Run them with: ``<habitat venv>/bin/python -m pytest tests/vln/test_habitat.py`` (docs/vln.md).
"""

from __future__ import annotations

import importlib.util
import math
import sys
from pathlib import Path

import numpy as np
import pytest
from hydra import compose, initialize_config_dir, initialize_config_module
from hydra.core.global_hydra import GlobalHydra

from spikevla_cli.agents.baselines import OracleAgent, RandomAgent
from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vln.benchmark import load_benchmark, make_env
from spikevla_cli.vln.evaluator import evaluate

HAS_HABITAT = importlib.util.find_spec("habitat") is not None
needs_habitat = pytest.mark.skipif(not HAS_HABITAT, reason="habitat-lab not installed (extra `habitat`)")


def _cfg(bench: Path, *extra: str):
    """The stage's config; from the checkout's conf/ when spikevla_cli.conf is not importable (a non-editable
    install shadowed by this source tree, where conf/ sits beside the package)."""
    GlobalHydra.instance().clear()
    overrides = [f"benchmark.data_dir={bench}", "backend=habitat", *extra]
    if importlib.util.find_spec("spikevla_cli.conf") is None:
        with initialize_config_dir(str(Path(__file__).resolve().parents[2] / "conf"), version_base="1.3"):
            return compose("eval_vln", overrides=overrides)
    with initialize_config_module("spikevla_cli.conf", version_base="1.3"):
        return compose("eval_vln", overrides=overrides)


@pytest.mark.skipif(HAS_HABITAT, reason="habitat-lab is installed here")
@pytest.mark.parametrize("sim", ["Sim-v0", "EmbeddedSim-v0"])
def test_without_habitat_lab_the_backend_says_so_in_one_line(tiny_bench: Path, sim: str) -> None:
    cfg = _cfg(tiny_bench, f"backend.simulator={sim}")
    with pytest.raises(SpikevlaError, match=r"backend=habitat: habitat-lab is not installed") as e:
        make_env(cfg, load_benchmark(cfg.benchmark))
    assert "\n" not in str(e.value)


@needs_habitat
def test_shim_imports_habitat_without_habitat_sim() -> None:
    from spikevla_cli.vln.habitat.shim import has_habitat_sim, import_habitat

    import_habitat()
    from habitat.core.registry import registry

    import spikevla_cli.vln.habitat.ext  # noqa: F401 - registers our parts

    assert registry.get_task("VLN-v0") is not None and registry.get_dataset("R2RVLN-v1") is not None
    assert (
        registry.get_simulator("EmbeddedSim-v0") is not None
        and registry.get_measure("SpikevlaNDTW") is not None
    )
    if not has_habitat_sim():
        assert "magnum" not in sys.modules and "habitat_sim" not in sys.modules


@needs_habitat
@pytest.mark.skipif(importlib.util.find_spec("habitat_sim") is not None, reason="habitat-sim present")
def test_sim_v0_without_habitat_sim_says_so(tiny_bench: Path) -> None:
    cfg = _cfg(tiny_bench)
    with pytest.raises(SpikevlaError, match=r"habitat-sim is not installed .*EmbeddedSim-v0"):
        make_env(cfg, load_benchmark(cfg.benchmark))


@needs_habitat
@pytest.mark.parametrize("agent", [OracleAgent(), RandomAgent(seed=1)], ids=["oracle", "random"])
def test_habitat_lab_measures_match_ours_on_the_embedded_sim(tiny_bench: Path, tmp_path: Path, agent) -> None:
    """Same episodes, same agent: habitat-lab's Env/VLN-v0/R2RVLN-v1 + measures vs. the native evaluator."""
    native_cfg = _cfg(tiny_bench, "backend=embedded", "backend.render=false")
    bench = load_benchmark(native_cfg.benchmark)
    native, _ = evaluate(
        make_env(native_cfg, bench), agent, bench.episodes, tmp_path / "n.jsonl", progress=False
    )
    cfg = _cfg(tiny_bench, "backend.simulator=EmbeddedSim-v0")
    env = make_env(cfg, bench)
    hab, _ = evaluate(env, agent, bench.episodes, tmp_path / "h.jsonl", progress=False)
    env.close()
    for n, h in zip(native, hab, strict=True):
        assert h["actions"] == n["actions"]
        assert np.allclose(h["agent_path"], n["agent_path"], atol=1e-5)
        hm = h["habitat_metrics"]
        assert hm["distance_to_goal"] == pytest.approx(n["ne"], abs=1e-4)
        assert hm["success"] == n["success"] and hm["oracle_success"] == n["oracle_success"]
        assert hm["spl"] == pytest.approx(n["spl"], abs=1e-4)
        assert hm["path_length"] == pytest.approx(n["path_length"], abs=1e-4)
        assert hm["steps_taken"] == n["steps"]
        assert hm["ndtw"] == pytest.approx(n["ndtw"], abs=1e-5) and not math.isnan(hm["ndtw"])
        assert hm["sdtw"] == pytest.approx(n["sdtw"], abs=1e-5)


@needs_habitat
def test_rxr_format_through_habitat(tiny_bench: Path, tmp_path: Path) -> None:
    from spikevla_cli.vln.dataset import load_r2r, write_rxr

    eps, _ = load_r2r(tiny_bench, "val_unseen")
    for e in eps:
        e.instruction = {**e.instruction, "language": "en-US"}
    write_rxr(tmp_path / "rxr", "val_unseen", "guide", eps)
    cfg = _cfg(tmp_path / "rxr", "benchmark=rxr", f"benchmark.data_dir={tmp_path / 'rxr'}",
               f"benchmark.scenes_dir={tiny_bench / 'scenes'}", "backend=habitat", "backend.simulator=EmbeddedSim-v0")  # fmt: skip
    bench = load_benchmark(cfg.benchmark)
    env = make_env(cfg, bench)
    recs, _ = evaluate(env, OracleAgent(), bench.episodes, tmp_path / "h.jsonl", progress=False)
    env.close()
    assert len(recs) == len(eps) and all(r["habitat_metrics"]["success"] == 1.0 for r in recs)
    assert all(r["habitat_metrics"]["ndtw"] > 0.99 for r in recs)
