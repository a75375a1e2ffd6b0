"""SFT dataset: answer-only labels, stop duplication, padding."""

from __future__ import annotations

import numpy as np
import torch

from spikevla_cli.vla.actions import KINDS
from spikevla_cli.vla.prompt import IGNORE, IMAGE_ID
from spikevla_cli.vla.sft.dataset import Collator, SFTDataset


def _samples(kinds: list[int]) -> dict:
    m = len(kinds)
    return {"frames": np.tile(np.array([-1, -1, 0, 1], np.int32), (m, 1)), "kind": np.array(kinds, np.int8),
            "repeat": np.array([0 if k == 0 else 2 for k in kinds], np.int8),
            "instruction": np.array([i % 2 for i in range(m)], np.int32), "shard": np.zeros(m, np.int32)}  # fmt: skip


def test_items_mask_everything_but_the_answer(tiny_vla) -> None:
    frames = [np.full((2, 32, 32, 3), 200, np.uint8)]
    ds = SFTDataset(frames, _samples([1, 0, 2]), ["Go to the kitchen.", "Stop by the lamp."], tiny_vla)
    item = ds[0]
    n_img = item["input_ids"].count(IMAGE_ID)
    assert n_img == 4 * tiny_vla.tokens_per_frame
    answer = [t for t in item["labels"] if t != IGNORE]
    assert (
        tiny_vla.tokenizer.decode(answer, skip_special_tokens=True).strip()
        == "The next action is move forward 50 cm."
    )
    assert item["labels"][: len(item["labels"]) - len(answer)] == [IGNORE] * (
        len(item["labels"]) - len(answer)
    )
    assert item["pixel_values"][:2].sum() == 0 and (item["pixel_values"][2:] == 200).all()  # black padding


def test_stop_samples_are_duplicated(tiny_vla) -> None:
    frames = [np.zeros((2, 32, 32, 3), np.uint8)]
    ds = SFTDataset(frames, _samples([1, 0, 2, 0]), ["a", "b"], tiny_vla, stop_duplicates=3)
    assert len(ds) == 4 + 2 * 2 and ds.kind_counts()["stop"] == 6 and ds.kind_counts()[KINDS[1]] == 1


def test_collator_pads_right(tiny_vla) -> None:
    frames = [np.zeros((2, 32, 32, 3), np.uint8)]
    ds = SFTDataset(
        frames, _samples([1, 0]), ["a short one", "a much longer instruction than the other"], tiny_vla
    )
    batch = Collator(tiny_vla.tokenizer.pad_token_id)([ds[0], ds[1]])
    lens = [len(ds[0]["input_ids"]), len(ds[1]["input_ids"])]
    assert batch["input_ids"].shape == (2, max(lens)) and batch["pixel_values"].shape == (2, 4, 32, 32, 3)
    assert batch["attention_mask"].sum(1).tolist() == lens
    short = int(np.argmin(lens))
    assert (batch["labels"][short, min(lens) :] == IGNORE).all()
    out = tiny_vla(**batch)
    assert torch.isfinite(out["loss"]) and out["logits"].shape == (2, 2)


def test_turn_samples_are_duplicated(tiny_vla) -> None:
    frames = [np.zeros((2, 32, 32, 3), np.uint8)]
    ds = SFTDataset(frames, _samples([1, 2, 3, 0]), ["a", "b"], tiny_vla, turn_duplicates=3)
    assert ds.kind_counts() == {"stop": 1, "forward": 1, "left": 3, "right": 3}


def test_mirror_text_swaps_left_and_right_only() -> None:
    from spikevla_cli.vla.prompt import mirror_text

    text = "Turn left, then right at the leftover Right door; go straight."
    assert mirror_text(text) == "Turn right, then left at the leftover Left door; go straight."
    assert mirror_text(mirror_text(text)) == text


def test_mirrored_copy_flips_frames_and_swaps_the_turn(tiny_vla) -> None:
    frames = [np.zeros((2, 32, 32, 3), np.uint8)]
    frames[0][:, :, :8] = 255  # a bright left edge
    ds = SFTDataset(frames, _samples([2, 1]), ["turn left here", "walk right past it"], tiny_vla, mirror=True)
    assert len(ds) == 4 and ds.kind_counts() == {"stop": 0, "forward": 2, "left": 1, "right": 1}
    plain, mirrored = ds[0], ds[2]  # sample 0 and its mirrored copy
    assert plain["kind"] == KINDS.index("left") and mirrored["kind"] == KINDS.index("right")
    px, mx = plain["pixel_values"][-1].numpy(), mirrored["pixel_values"][-1].numpy()
    assert (px[:, :8] == 255).all() and (mx[:, -8:] == 255).all() and (mx[:, :-8] == 0).all()
    tok = tiny_vla.tokenizer

    def answer(item: dict) -> str:
        return tok.decode([t for t in item["labels"] if t != IGNORE], skip_special_tokens=True).strip()

    assert answer(plain) == "The next action is turn left 30 degrees."
    assert answer(mirrored) == "The next action is turn right 30 degrees."
    text = tok.decode([t for t in mirrored["input_ids"] if t >= 0], skip_special_tokens=True)
    assert "turn right here" in text.lower() and "turn left here" not in text.lower()
    assert (
        ds[3]["kind"] == KINDS.index("forward")
        and "walk left past it"
        in tok.decode([t for t in ds[3]["input_ids"] if t >= 0], skip_special_tokens=True).lower()
    )
