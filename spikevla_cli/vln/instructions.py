"""R2R-style instructions generated from a reference path through a house.

The path is turned into ordered events (leave the start room, turn left/right, enter a room, pass a landmark,
stop by the goal landmark or in the goal room) and each event is phrased with a randomly chosen template, so the
same route gets different wordings and different routes differ in the words that matter (direction, room,
colour, object). Tokens follow R2R-CE's preprocessed files: lowercase words and ``, .`` indexed into the
``instruction_vocab.word_list``, padded with 0 (``<PAD>``) to 200.
"""

from __future__ import annotations

import math
import re

import numpy as np

from spikevla_cli.vln.frames import wrap
from spikevla_cli.vln.house import House, Obstacle

SPECIAL = ["<PAD>", "<UNK>", "<EOS>"]
MAX_TOKENS = 200  # R2R-CE preprocessed instruction_tokens length

_LEAVE = ["walk out of the {r}", "exit the {r}", "leave the {r}", "head out of the {r}"]
_TURN = ["turn {d}", "take a {d}", "make a {d} turn", "go {d}"]
_AROUND = ["turn around", "turn around to face the other way"]
_ENTER = [
    "walk into the {r}",
    "enter the {r}",
    "go through the doorway into the {r}",
    "continue into the {r}",
]
_PASS = ["walk past the {o}", "go past the {o}", "pass the {o}", "continue past the {o}"]
_STOP_AT = [
    "stop next to the {o}",
    "wait by the {o}",
    "stop in front of the {o}",
    "stop when you reach the {o}",
]
_STOP_IN = ["stop in the {r}", "wait in the {r}", "stop once you are inside the {r}"]
_JOIN = [", ", " and ", ", then "]


def _turn_word(delta: float) -> str | None:
    """Plan-frame heading change (rad, CCW positive) -> 'left' / 'right' / 'around' / None (straight)."""
    deg = math.degrees(delta)
    if abs(deg) > 150:
        return "around"
    if abs(deg) < 35:
        return None
    return "left" if deg > 0 else "right"


def describe_path(
    house: House,
    path: np.ndarray,
    start_heading: float,
    goal_object: Obstacle | None,
    rng: np.random.Generator,
) -> str:
    """Instruction for a dense plan path ``(N, 2)`` starting at plan heading ``start_heading`` (rad)."""
    rooms = [house.room_at(*p) for p in path]
    events: list[tuple[float, str]] = []  # (position along path, phrase)
    # initial orientation: tell the follower to turn if the path starts behind or beside it
    k = min(len(path) - 1, 4)
    if k > 0:
        d0 = path[k] - path[0]
        w = _turn_word(wrap(math.atan2(d0[1], d0[0]) - start_heading))
        if w == "around":
            events.append((0.0, str(rng.choice(_AROUND))))
        elif w is not None:
            events.append((0.0, str(rng.choice(_TURN)).format(d=w)))
    # turns: compare headings ~1 m before and after each point of a coarse (every 4th) resampling
    coarse = path[:: max(1, 4)]
    last_turn = -10
    for i in range(1, len(coarse) - 1):
        a, b = coarse[i] - coarse[max(0, i - 1)], coarse[min(len(coarse) - 1, i + 1)] - coarse[i]
        if np.linalg.norm(a) < 1e-6 or np.linalg.norm(b) < 1e-6:
            continue
        w = _turn_word(wrap(math.atan2(b[1], b[0]) - math.atan2(a[1], a[0])))
        if w in ("left", "right") and i - last_turn > 2:
            events.append((i * 4 + 0.5, str(rng.choice(_TURN)).format(d=w)))
            last_turn = i
    # room changes
    for i in range(1, len(rooms)):
        if rooms[i] != rooms[i - 1]:
            if not any(p == 0.1 for p, _ in events):
                events.append((0.1, str(rng.choice(_LEAVE)).format(r=rooms[0])))
            events.append((i + 0.2, str(rng.choice(_ENTER)).format(r=rooms[i])))
    # landmarks within 1.3 m of the path (not the goal one), at their closest point
    for ob in house.landmarks:
        if goal_object is not None and ob.name == goal_object.name:
            continue
        d = np.linalg.norm(path - np.asarray(ob.center), axis=1) - max(ob.size[0], ob.size[1])
        i = int(np.argmin(d))
        if d[i] < 1.3 and 0 < i < len(path) - 3:
            events.append((i + 0.3, str(rng.choice(_PASS)).format(o=ob.name)))
    if goal_object is not None:
        stop = str(rng.choice(_STOP_AT)).format(o=goal_object.name)
        if rng.random() < 0.5:
            stop += f" in the {rooms[-1]}"
    else:
        stop = str(rng.choice(_STOP_IN)).format(r=rooms[-1])
    events.sort(key=lambda e: e[0])
    phrases = _dedupe([p for _, p in events]) + [stop]
    # group into sentences of 2-3 phrases, R2R style
    sentences, i = [], 0
    while i < len(phrases):
        n = int(rng.integers(2, 4))
        chunk = phrases[i : i + n]
        s = chunk[0]
        for p in chunk[1:]:
            s += str(rng.choice(_JOIN)) + p
        sentences.append(s[0].upper() + s[1:] + ".")
        i += n
    return " ".join(sentences)


def _dedupe(phrases: list[str]) -> list[str]:
    out: list[str] = []
    for p in phrases:
        if not out or out[-1] != p:
            out.append(p)
    return out


def tokenize(text: str) -> list[str]:
    return re.findall(r"[a-z]+|[.,]", text.lower())


def build_vocab(texts: list[str]) -> list[str]:
    """R2R-CE-style ``word_list``: special tokens first, then the sorted words of ``texts``."""
    words = sorted({w for t in texts for w in tokenize(t)})
    return SPECIAL + words


def encode(text: str, word_list: list[str], max_len: int = MAX_TOKENS) -> list[int]:
    """Token ids (``<UNK>`` = 1 for unknown words), zero-padded/truncated to ``max_len``."""
    index = {w: i for i, w in enumerate(word_list)}
    ids = [index.get(w, 1) for w in tokenize(text)][:max_len]
    return ids + [0] * (max_len - len(ids))
