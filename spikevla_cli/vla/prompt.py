"""NaVILA's token layout: [history frames, current frame, text], the prompt, and history frame sampling.

The prompt (NaVILA's, training and evaluation identical) holds one ``<image>`` placeholder per frame: ``F - 1``
history frames then the current one. :func:`build_ids` tokenizes the text around the placeholders and puts one
:data:`IMAGE_ID` sentinel per frame; the model replaces each sentinel by that frame's projector tokens (196 per
frame at full scale), so the LLM sees ``[V_h (t*T), V_c (T), text]`` exactly as SpikeVLA's Eq. 6.
"""

from __future__ import annotations

import re
from typing import TYPE_CHECKING

import numpy as np

from spikevla_cli.vla.actions import MIRRORED

if TYPE_CHECKING:
    from transformers import PreTrainedTokenizerBase

IMAGE_ID = -200  # sentinel for one frame's visual tokens (LLaVA's IMAGE_TOKEN_INDEX)
IGNORE = -100  # label ignored by the cross-entropy (HF convention)
PLACEHOLDER = "<image>"
# NaVILA's navigation prompt (llava/mm_utils.py / navila_trainer.py); {history} = "<image>" x (F-1).
NAVILA_PROMPT = (
    "Imagine you are a robot programmed for navigation tasks. You have been given a video of historical "
    'observations {history}, and current observation <image>. Your assigned task is: "{instruction}" '
    "Analyze this series of images to decide your next action, which could be turning left or right by a "
    "specific degree, moving forward a certain distance, or stop if the task is completed."
)


def history_indices(n_past: int, frames: int) -> list[int]:
    """Indices of the ``frames - 1`` history frames among ``n_past`` past frames; ``-1`` = black padding.

    NaVILA: fewer past frames than slots -> left-pad with black; else ``linspace(0, n-1, frames-1,
    endpoint=False)`` over the whole history (floored). The current frame is appended by the caller.
    """
    k = frames - 1
    if k <= 0:
        return []
    if n_past < k:
        return [-1] * (k - n_past) + list(range(n_past))
    return np.linspace(0, n_past - 1, k, endpoint=False).astype(int).tolist()


def render_prompt(template: str, instruction: str, frames: int) -> str:
    return template.format(history=" ".join([PLACEHOLDER] * (frames - 1)), instruction=instruction.strip())


def build_ids(tokenizer: PreTrainedTokenizerBase, template: str, instruction: str, frames: int) -> list[int]:
    """Prompt token ids with one :data:`IMAGE_ID` per frame (BOS first when the tokenizer has one)."""
    text = render_prompt(template, instruction, frames)
    pieces = text.split(PLACEHOLDER)
    if len(pieces) != frames + 1:
        raise ValueError(f"prompt has {len(pieces) - 1} {PLACEHOLDER} placeholders, expected {frames}")
    ids: list[int] = [tokenizer.bos_token_id] if tokenizer.bos_token_id is not None else []
    for i, piece in enumerate(pieces):
        if piece.strip():
            ids += tokenizer(piece.strip(), add_special_tokens=False)["input_ids"]
        if i < frames:
            ids.append(IMAGE_ID)
    return ids


def answer_ids(tokenizer: PreTrainedTokenizerBase, text: str) -> list[int]:
    """Answer token ids, ending in EOS (the only positions the SFT loss is computed on)."""
    return tokenizer(text, add_special_tokens=False)["input_ids"] + [tokenizer.eos_token_id]


_LR = re.compile(r"\b(left|right)\b", re.I)


def mirror_text(text: str) -> str:
    """``text`` with the words "left" and "right" swapped (case kept). "right" meaning "correct" is swapped
    too: rare in navigation instructions, and then a noisy sample, not a wrong label."""

    def swap(m: re.Match) -> str:
        w = MIRRORED[m.group(0).lower()]
        return w.capitalize() if m.group(0)[0].isupper() else w

    return _LR.sub(swap, text)
