"""Trainer glue: contract metric names, signal/time checkpointing, resume resolution, accuracy per kind."""

from __future__ import annotations

import json
import os
import signal
from types import SimpleNamespace

import numpy as np
import pytest
from transformers import TrainerControl

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.vla.sft.train import SaveAndStopCallback, TrackerCallback, action_metrics, resolve_resume


def test_accuracy_overall_and_per_kind() -> None:
    pred = SimpleNamespace(predictions=np.array([[1, 0], [0, 0], [1, 1], [1, 1], [0, 3]], float))
    m = action_metrics(pred)
    assert m == {"action_accuracy": 0.6, "action_accuracy_stop": 0.5, "action_accuracy_forward": 1.0,
                 "action_accuracy_right": 0.0}  # fmt: skip


def test_tracker_callback_uses_the_contract_names() -> None:
    logged = []
    tracker = SimpleNamespace(log_metrics=lambda m, step: logged.append((m, step)))
    state = SimpleNamespace(is_world_process_zero=True, global_step=7)
    logs = {"loss": 1.5, "learning_rate": 1e-4, "tokens_per_s": 900.0, "eval_loss": 1.2,
            "eval_action_accuracy": 0.4, "eval_action_accuracy_stop": 0.9, "train_runtime": "12s"}  # fmt: skip
    TrackerCallback(tracker).on_log(None, state, None, logs=logs)
    assert logged == [({"train/loss": 1.5, "train/lr": 1e-4, "train/tokens_per_s": 900.0, "eval/loss": 1.2,
                        "eval/action_accuracy": 0.4, "eval/action_accuracy/stop": 0.9}, 7)]  # fmt: skip


def test_sigterm_checkpoints_and_stops_after_the_step() -> None:
    cb = SaveAndStopCallback(every_s=None)
    cb.install()
    try:
        os.kill(os.getpid(), signal.SIGTERM)  # handled: no exception, only a flag
        control = cb.on_step_end(None, None, TrainerControl())
    finally:
        cb.uninstall()
    assert control.should_save and control.should_training_stop and cb.stop_signal == signal.SIGTERM
    assert signal.getsignal(signal.SIGTERM) is not cb._handle


def test_wall_budget_and_periodic_saves() -> None:
    cb = SaveAndStopCallback(every_s=1e-9, max_wall_s=3600)
    c = cb.on_step_end(None, None, TrainerControl())
    assert c.should_save and not c.should_training_stop
    cb = SaveAndStopCallback(every_s=None, max_wall_s=1e-9)
    c = cb.on_step_end(None, None, TrainerControl())
    assert c.should_save and c.should_training_stop and cb.out_of_time


def test_resume_takes_the_latest_checkpoint_of_a_run(tmp_path) -> None:
    for step in (2, 10, 4):
        d = tmp_path / "checkpoints" / f"checkpoint-{step}"
        d.mkdir(parents=True)
        (d / "trainer_state.json").write_text(json.dumps({"global_step": step}))
        (d / "model.safetensors").write_bytes(b"")  # only its presence is checked here (Trainer loads it)
    assert resolve_resume(str(tmp_path)).endswith("checkpoint-10")
    assert resolve_resume(str(tmp_path / "checkpoints" / "checkpoint-4")).endswith("checkpoint-4")
    assert resolve_resume(None) is None
    with pytest.raises(SpikevlaError, match="train.resume="):
        resolve_resume(str(tmp_path / "empty"))
    ckpt = tmp_path / "checkpoints" / "checkpoint-10"
    (ckpt / "trainer_state.json").write_text(
        "{not json"
    )  # cut by kill -9: the run dir resumes from the one before
    assert resolve_resume(str(tmp_path)).endswith("checkpoint-4")
    with pytest.raises(SpikevlaError, match=r"train.resume=.*checkpoint-10/trainer_state.json is unreadable"):
        resolve_resume(str(ckpt))
    (ckpt / "trainer_state.json").write_text(json.dumps({"global_step": 10}))
    (ckpt / "model.safetensors").unlink()
    with pytest.raises(SpikevlaError, match=r"train.resume=.*checkpoint-10 has no model weights"):
        resolve_resume(str(ckpt))


def test_tied_embeddings_checkpoint_and_resume(tokenizer, tmp_path) -> None:
    """Trainer writes a VLA whose lm_head is embed_tokens (tie_word_embeddings) and resumes from it."""
    import copy

    import torch

    from spikevla_cli.vla.build import build_vla
    from spikevla_cli.vla.sft.dataset import Collator, SFTDataset
    from spikevla_cli.vla.sft.train import VLATrainer, training_args, unique_tensors
    from tests.vla.conftest import TINY

    spec = copy.deepcopy(TINY)
    spec["llm"]["config"]["tie_word_embeddings"] = True
    vla = build_vla(spec, tokenizer, seed=0)
    llm = vla.llm
    assert llm.lm_head.weight.data_ptr() == llm.model.embed_tokens.weight.data_ptr()
    sd = vla.state_dict()
    kept = unique_tensors(sd)
    assert set(sd) - set(kept) == {"llm.lm_head.weight"}
    frames = [np.zeros((2, 32, 32, 3), np.uint8)]
    samples = {"frames": np.tile(np.array([-1, -1, 0, 1], np.int32), (8, 1)), "kind": np.ones(8, np.int8),
               "repeat": np.ones(8, np.int8), "instruction": np.zeros(8, np.int32), "shard": np.zeros(8, np.int32)}  # fmt: skip
    ds = SFTDataset(frames, samples, ["Walk to the lamp."], vla)
    t = {"max_steps": 2, "epochs": 1, "lr": 1e-3, "batch_size": 4, "save_steps": 2, "eval_steps": None}

    def trainer(steps: int) -> VLATrainer:
        args = training_args({**t, "max_steps": steps}, tmp_path, "cpu", "fp32", False, 0)
        return VLATrainer(
            model=vla, args=args, train_dataset=ds, data_collator=Collator(tokenizer.pad_token_id)
        )

    trainer(2).train()
    ckpt = tmp_path / "checkpoints" / "checkpoint-2"
    assert (ckpt / "model.safetensors").is_file()
    trainer(4).train(resume_from_checkpoint=str(ckpt))
    assert llm.lm_head.weight.data_ptr() == llm.model.embed_tokens.weight.data_ptr()
    assert torch.isfinite(llm.lm_head.weight).all()
    from spikevla_cli.vla.model import NavilaVLA

    back = NavilaVLA.from_pretrained(vla.save_pretrained(tmp_path / "vla"))
    assert back.llm.lm_head.weight.data_ptr() == back.llm.model.embed_tokens.weight.data_ptr()
    assert torch.equal(back.llm.lm_head.weight, llm.lm_head.weight)


def test_finished_step_is_the_checkpoint_step_once_max_steps_is_reached(tmp_path) -> None:
    from spikevla_cli.vla.sft.train import finished_step

    (tmp_path / "trainer_state.json").write_text('{"global_step": 6}')
    assert finished_step(str(tmp_path), 6) == 6 and finished_step(str(tmp_path), 4) == 6
    assert finished_step(str(tmp_path), 7) is None
    assert finished_step(None, 6) is None and finished_step(str(tmp_path), None) is None
