"""The project's own malformed-input test: every bad input of tests/data/bad_inputs.yaml, through the real CLI,
must end in ONE line ``spikevla <stage>: error: <key>=<value>: <why>`` and exit status 2.

Outcomes are counted as clean (one line, exit 2, names the key), traceback (an exception escaped or a traceback
was printed), accepted (exit 0: the bad input ran) or other (another exit status, several lines, the key not
named). The full set is ``slow``, one test per stage (``pytest -m slow tests/test_bad_inputs.py``, one stage:
``-k finetune``; set SPIKEVLA_BAD_INPUTS_REPORT to a path to get the counts as JSON, one entry per stage); a
sample of every 25th case runs in the default suite.

Bad files are made from real ones: a shipped policy checkpoint (``{ckpt:<kind>}``), the shipped VLA
checkpoint (``{vla:<kind>}``), the SFT cache and ``checkpoint-1`` of one real tiny ``spikevla finetune`` run
(``{sft:<kind>}``, made on first use: about a minute) and NaVILA-schema annotation folders (``{vlnce:<kind>}``).
"""

from __future__ import annotations

import json
import os
import re
import shlex
import shutil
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
SHIPPED_VLA = REPO / "data" / "checkpoints" / "vla_embedded"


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


def _bad_vla_checkpoints(tmp: Path) -> dict[str, Path]:
    """Copies of the shipped VLA checkpoint (data/checkpoints/vla_embedded), each broken one way."""
    from safetensors.torch import load_file, save_file
    from transformers import AutoTokenizer

    def variant(name: str, edit) -> None:
        d = tmp / name
        shutil.copytree(SHIPPED_VLA, d, ignore=shutil.ignore_patterns("README.md"))
        edit(d)

    def meta(**kw):
        def edit(d: Path) -> None:
            m = json.loads((d / "vla.json").read_text())
            m.update(kw)
            (d / "vla.json").write_text(json.dumps(m))

        return edit

    def nan_in(rel: str):
        def edit(d: Path) -> None:
            w = load_file(d / rel)
            first = sorted(w)[0]
            w[first] = torch.full_like(w[first], float("nan"))
            save_file(w, d / rel)

        return edit

    def more_tokens(d: Path) -> None:  # a tokenizer from another run: more ids than the LLM embeds
        tok = AutoTokenizer.from_pretrained(d / "tokenizer")
        n = json.loads((d / "llm" / "config.json").read_text())["vocab_size"]
        tok.add_tokens([f"extra_token_{i}" for i in range(n)])
        tok.save_pretrained(d / "tokenizer")

    variant("no_llm", lambda d: shutil.rmtree(d / "llm"))
    variant("no_tokenizer", lambda d: shutil.rmtree(d / "tokenizer"))
    variant("no_llm_weights", lambda d: (d / "llm" / "model.safetensors").unlink())
    variant("llm_config_garbage", lambda d: (d / "llm" / "config.json").write_text("{not json"))
    variant("vision_config_garbage", lambda d: (d / "vision" / "config.json").write_text("[1, 2]"))
    variant("json_garbage", lambda d: (d / "vla.json").write_text("{not json"))
    variant("json_list", lambda d: (d / "vla.json").write_text("[8, 64]"))
    variant("json_unknown_key", meta(colour="red"))
    variant("json_frames_string", meta(frames="eight"))
    variant("json_frames_zero", meta(frames=0))
    variant("json_image_size", meta(image_size=48))
    variant("json_select_layer", meta(select_layer=9))
    variant("json_prompt", meta(prompt="no placeholders"))
    variant("json_hidden", meta(vision_hidden=32))
    variant("projector_garbage", lambda d: (d / "projector.safetensors").write_text("garbage"))
    variant("projector_nan", nan_in("projector.safetensors"))
    variant("llm_nan", nan_in("llm/model.safetensors"))
    variant("tokenizer_mismatch", more_tokens)
    return {p.name: p for p in tmp.iterdir()}


def _bad_vlnce_roots(tmp: Path) -> dict[str, Path]:
    """data=vlnce folders (data.root) whose train.json lies one way each."""
    good = {"video_id": "v0", "q": "walk to the sofa", "a": "The next action is stop.", "frames": ["f0.png"]}
    bad = {
        "garbage": "{not json",
        "empty_list": "[]",
        "no_frames": json.dumps([{**good, "frames": []}]),
        "bad_answer": json.dumps([{**good, "a": "dance"}]),
        "missing_image": json.dumps([good]),
    }
    for name, text in bad.items():
        (tmp / name).mkdir()
        (tmp / name / "train.json").write_text(text)
    return {name: tmp / name for name in bad}


def _bad_sft_files(tmp: Path, capsys) -> dict[str, Path]:
    """One real tiny finetune run (the harness's base config), then copies of its cache / checkpoint, broken."""
    cache, run = tmp / "cache", tmp / "run"
    base = [a.replace("{tmp}/sft_cache", str(cache)) for a in SPEC["base"]["finetune"]]
    argv = ["finetune", *base, "train.save_steps=1", f"tracking.uri=sqlite:///{tmp / 'mlruns.db'}",
            f"hydra.run.dir={run}"]  # fmt: skip
    assert run_cli(argv) == 0, capsys.readouterr().err[-2000:]
    capsys.readouterr()
    out = {}

    def cache_variant(name: str, edit) -> None:
        shutil.copytree(cache, tmp / name)
        edit(next((tmp / name).glob("*/shard_0000")))
        out[name] = tmp / name

    def cut(n_bytes):
        def edit(shard: Path) -> None:
            f = shard / "frames.u8"
            f.write_bytes(f.read_bytes()[: n_bytes(f.stat().st_size)])

        return edit

    frame = 64 * 64 * 3  # model.image_size of vla_tiny
    cache_variant("cut_bytes", cut(lambda n: n - 100))
    cache_variant("cut_frames", cut(lambda n: (n // frame // 2) * frame))
    cache_variant("samples_garbage", lambda s: (s / "samples.npz").write_text("garbage"))
    cache_variant("no_frames", lambda s: (s / "frames.u8").unlink())

    ckpt = run / "checkpoints" / "checkpoint-1"
    for name, edit in {
        "checkpoint_no_tokenizer": lambda d: [f.unlink() for f in d.glob("tokenizer*")],
        "checkpoint_state_garbage": lambda d: (d / "trainer_state.json").write_text("{not json"),
    }.items():
        shutil.copytree(ckpt, tmp / name)
        edit(tmp / name)
        out[name] = tmp / name
    return out


class BadFiles:
    """``{kind:name}`` placeholders -> paths; each kind's files are made on first use (module scope)."""

    def __init__(self, factory, capsys) -> None:
        self.factory, self.capsys, self.made = factory, capsys, {}

    def empty_store(self) -> Path:
        """A new sqlite MLflow store with its schema created (copied per case: migrating one costs seconds)."""
        if "store" not in self.made:
            db = self.factory.mktemp("empty_store") / "mlruns.db"
            MlflowClient(f"sqlite:///{db}").search_experiments()
            self.made["store"] = db
        return self.made["store"]

    def __call__(self, kind: str, name: str) -> Path:
        if kind not in self.made:
            tmp = self.factory.mktemp(f"bad_{kind}")
            make = {"ckpt": _bad_checkpoints, "vla": _bad_vla_checkpoints, "vlnce": _bad_vlnce_roots,
                    "sft": lambda t: _bad_sft_files(t, self.capsys)}[kind]  # fmt: skip
            self.made[kind] = make(tmp)
        return self.made[kind][name]


@pytest.fixture(scope="module")
def bad_files(tmp_path_factory) -> BadFiles:
    return BadFiles(tmp_path_factory, None)


def _expand(text: str, tmp: Path, files: BadFiles) -> str:
    text = text.replace("{tmp}", str(tmp))
    return re.sub(r"\{(ckpt|vla|sft|vlnce):(\w+)\}", lambda m: str(files(m.group(1), m.group(2))), text)


def run_case(stage: str, args: str, key: str, tmp: Path, files: BadFiles, capsys) -> tuple[str, str]:
    """Run one case; returns (outcome, stderr)."""
    files.capsys = capsys
    base = [_expand(a, tmp, files) for a in SPEC["base"][stage]]
    text = _expand(args, tmp, files)
    store = files.empty_store()  # made on first use: MLflow logs its migration to stderr
    capsys.readouterr()  # output of fixtures made on first use (the store, a finetune run) is not this case's
    shutil.copy(store, tmp / "mlruns.db")  # each case its own store, migrated once (CPU)
    argv = [*stage.split(), *base, f"tracking.uri=sqlite:///{tmp / 'mlruns.db'}",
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
        "finetune",
        "report",
    }


@pytest.mark.parametrize(("stage", "args", "key"), CASES[::25], ids=[f"{s}:{a}" for s, a, _ in CASES[::25]])
def test_a_sample_of_bad_inputs_is_one_clean_line(stage, args, key, tmp_path, bad_files, capsys) -> None:
    outcome, err = run_case(stage, args, key, tmp_path, bad_files, capsys)
    assert outcome == "clean", err
    assert _running(tmp_path) == 0


@pytest.mark.slow
@pytest.mark.parametrize("stage", list(SPEC["cases"]))
def test_every_bad_input_is_one_clean_line(stage, tmp_path, bad_files, capsys) -> None:
    counts: dict[str, int] = {"clean": 0, "traceback": 0, "accepted": 0, "other": 0}
    failures, running = [], 0
    cases = [(a, k) for s, a, k in CASES if s == stage]
    for i, (args, key) in enumerate(cases):
        tmp = tmp_path / f"case{i}"
        tmp.mkdir()
        outcome, err = run_case(stage, args, key, tmp, bad_files, capsys)
        counts[outcome] += 1
        running += _running(tmp)
        if outcome != "clean":
            failures.append(f"{outcome}: spikevla {stage} {args}: {err.strip()[-300:]}")
    report = {"cases": len(cases), **counts, "runs_left_running": running}
    path = os.environ.get("SPIKEVLA_BAD_INPUTS_REPORT")
    if path:
        data = json.loads(Path(path).read_text()) if Path(path).is_file() else {}
        data[stage] = {**report, "failures": failures}
        Path(path).write_text(json.dumps(data, indent=1))
    assert counts["clean"] == len(cases) and running == 0, (report, failures)
