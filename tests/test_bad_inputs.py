"""The project's own malformed-input test: every bad input of tests/data/bad_inputs.yaml, through the real CLI,
must end in ONE line ``spikevla <stage>: error: <key>=<value>: <why>`` and exit status 2.

Outcomes are counted as clean (one line, exit 2, names the key), traceback (an exception escaped or a traceback
was printed), accepted (exit 0: the bad input ran) or other (another exit status, several lines, the key not
named). The full set is ``slow`` (``pytest -m slow tests/test_bad_inputs.py``; set SPIKEVLA_BAD_INPUTS_REPORT
to a path to get the counts as JSON); a sample of every 25th case runs in the default suite.
"""

from __future__ import annotations

import json
import os
import re
import shlex
from pathlib import Path

import pytest
import torch
import yaml
from mlflow.tracking import MlflowClient

from tests.conftest import run_cli

REPO = Path(__file__).resolve().parents[1]
SPEC = yaml.safe_load((REPO / "tests" / "data" / "bad_inputs.yaml").read_text())
CASES = [(stage, args, key) for stage, cases in SPEC["cases"].items() for args, key in cases]
SHIPPED = REPO / "data" / "checkpoints" / "ann_go2_flat.pt"


def _bad_checkpoints(tmp: Path) -> dict[str, Path]:
    """Corrupted copies of a shipped policy checkpoint, one per way a file can lie."""
    good = torch.load(SHIPPED, weights_only=True)

    def variant(name: str, edit) -> None:
        ckpt = torch.load(SHIPPED, weights_only=True)
        edit(ckpt, ckpt["infos"]["spikevla"])
        torch.save(ckpt, tmp / f"{name}.pt")

    (tmp / "junk.pt").write_text("not a checkpoint")
    torch.save({"weights": torch.zeros(2)}, tmp / "plain.pt")
    first = next(k for k in good["actor_state_dict"] if k.endswith("weight"))
    variant("nan", lambda c, m: c["actor_state_dict"][first].fill_(float("nan")))
    variant("inf", lambda c, m: c["actor_state_dict"][first].view(-1)[0].fill_(float("inf")))
    variant("no_env", lambda c, m: m.pop("env"))
    variant("no_policy", lambda c, m: m.pop("policy"))
    variant("unknown_policy", lambda c, m: m["policy"].update(name="transformer"))
    variant("evil_class", lambda c, m: m["actor"].update(class_name="builtins:print"))
    variant("os_system", lambda c, m: m["actor"].update(class_name="os:system"))
    variant("mismatched_class", lambda c, m: m["policy"].update(name="spike_a"))
    variant("wrong_shapes", lambda c, m: c["actor_state_dict"].pop(first))
    variant("string_weights", lambda c, m: c["actor_state_dict"].update({first: "weights"}))
    variant("list_meta", lambda c, m: m.update(env=[1, 2]))
    variant("bad_env", lambda c, m: m["env"].update(episode_length_s="abc"))
    return {p.stem: p for p in tmp.glob("*.pt")}


@pytest.fixture(scope="module")
def bad_files(tmp_path_factory) -> dict[str, Path]:
    return _bad_checkpoints(tmp_path_factory.mktemp("bad_ckpt"))


def run_case(stage: str, args: str, key: str, tmp: Path, files: dict[str, Path], capsys) -> tuple[str, str]:
    """Run one case; returns (outcome, stderr)."""
    text = args.replace("{tmp}", str(tmp))
    text = re.sub(r"\{ckpt:(\w+)\}", lambda m: str(files[m.group(1)]), text)
    argv = [*stage.split(), *SPEC["base"][stage], f"tracking.uri=sqlite:///{tmp / 'mlruns.db'}",
            f"hydra.run.dir={tmp / 'run'}", f"hydra.sweep.dir={tmp / 'sweep'}", *shlex.split(text)]  # fmt: skip
    try:
        code = run_cli(argv)
    except BaseException as exc:  # noqa: BLE001 - what the test counts
        return "traceback", f"{type(exc).__name__}: {exc}"
    err = capsys.readouterr().err
    lines = [line for line in err.splitlines() if line.strip()]
    if "Traceback" in err:
        return "traceback", err
    if code == 0:
        return "accepted", err
    pattern = rf"spikevla {re.escape(stage)}: error: .*{re.escape(key)}.*=.*: .+"
    if code == 2 and len(lines) == 1 and re.fullmatch(pattern, lines[0]):
        return "clean", err
    return "other", f"exit {code}: {err}"


def _running(tmp: Path) -> int:
    db = tmp / "mlruns.db"
    if not db.exists():
        return 0
    client = MlflowClient(f"sqlite:///{db}")
    return sum(
        r.info.status == "RUNNING"
        for e in client.search_experiments()
        for r in client.search_runs([e.experiment_id])
    )


def test_the_case_list_is_big_enough() -> None:
    assert len(CASES) >= 150
    assert {s for s, _, _ in CASES} >= {
        "convert",
        "train-policy",
        "eval go2",
        "eval embedded",
        "eval r2r",
        "eval rxr",
    }


@pytest.mark.parametrize(("stage", "args", "key"), CASES[::25], ids=[f"{s}:{a}" for s, a, _ in CASES[::25]])
def test_a_sample_of_bad_inputs_is_one_clean_line(stage, args, key, tmp_path, bad_files, capsys) -> None:
    outcome, err = run_case(stage, args, key, tmp_path, bad_files, capsys)
    assert outcome == "clean", err
    assert _running(tmp_path) == 0


@pytest.mark.slow
def test_every_bad_input_is_one_clean_line(tmp_path, bad_files, capsys) -> None:
    counts: dict[str, int] = {"clean": 0, "traceback": 0, "accepted": 0, "other": 0}
    failures, running = [], 0
    for i, (stage, args, key) in enumerate(CASES):
        tmp = tmp_path / f"case{i}"
        tmp.mkdir()
        outcome, err = run_case(stage, args, key, tmp, bad_files, capsys)
        counts[outcome] += 1
        running += _running(tmp)
        if outcome != "clean":
            failures.append(f"{outcome}: spikevla {stage} {args}: {err.strip()[-300:]}")
    report = {"cases": len(CASES), **counts, "runs_left_running": running}
    if os.environ.get("SPIKEVLA_BAD_INPUTS_REPORT"):
        Path(os.environ["SPIKEVLA_BAD_INPUTS_REPORT"]).write_text(
            json.dumps({**report, "failures": failures}, indent=1)
        )
    assert counts["clean"] == len(CASES) and running == 0, (report, failures)
