"""NaVILA token layout: linspace history sampling with black padding, one sentinel per frame."""

from __future__ import annotations

import numpy as np

from spikevla_cli.vla.prompt import IMAGE_ID, NAVILA_PROMPT, answer_ids, build_ids, history_indices


def test_history_left_pads_with_black_frames() -> None:
    assert history_indices(0, 8) == [-1] * 7
    assert history_indices(3, 8) == [-1, -1, -1, -1, 0, 1, 2]
    # NaVILA's formula as is: linspace(0, n-1, 7, endpoint=False) floors to a repeat at n = 7
    assert history_indices(7, 8) == [0, 0, 1, 2, 3, 4, 5]


def test_history_is_linspace_over_the_whole_past() -> None:
    idx = history_indices(71, 8)
    assert (
        idx
        == np.floor(np.linspace(0, 70, 7, endpoint=False)).astype(int).tolist()
        == [0, 10, 20, 30, 40, 50, 60]
    )
    assert history_indices(5, 1) == []  # frames=1: the current frame only


def test_prompt_has_one_sentinel_per_frame_and_the_instruction(tokenizer) -> None:
    ids = build_ids(tokenizer, NAVILA_PROMPT, "Stop next to the purple lamp.", 8)
    assert ids.count(IMAGE_ID) == 8
    text = tokenizer.decode([i for i in ids if i >= 0], skip_special_tokens=True)
    assert "purple lamp" in text and text.startswith("Imagine you are a robot")
    # history sentinels come before "current observation", the current frame right after it
    pos = [k for k, i in enumerate(ids) if i == IMAGE_ID]
    assert pos[:7] == list(range(pos[0], pos[0] + 7))
    ans = answer_ids(tokenizer, "The next action is stop.")
    assert ans[-1] == tokenizer.eos_token_id
