"""R2R-style instructions generated from a reference path through a house, grounded in what the path sees.

The path is turned into ordered events (initial turn, leave the start room, walk down the hallway, enter a
room, turn, pass a landmark on one side, stop by the goal landmark or in the goal room); each event is phrased
with a randomly drawn template and synonyms (:mod:`.templates`), and phrases are joined into R2R-length
sentences (R2R averages 29 words). Grounding, by construction: a room is named only if the path enters it, a
landmark only if it is the goal or it stands in a room the path enters and was visible (segmentation render)
from some frame of the reference path (``visible``, computed by the generator). Referring expressions are
unambiguous in the house: "the sofa" when it is the only sofa, "the red sofa" when no other sofa is red, "the
red sofa in the kitchen" otherwise ((colour, kind) is unique within a room). Tokens follow R2R-CE's
preprocessed files: lowercase words and ``, .`` indexed into ``instruction_vocab.word_list``, padded to 200.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

import numpy as np

from spikevla_cli.vln.embedded import templates as T
from spikevla_cli.vln.embedded.catalogue import COLOURS, FURNITURE, HALLWAY, WALL_PAINTS
from spikevla_cli.vln.embedded.house import House, Obstacle, Room
from spikevla_cli.vln.frames import wrap

SPECIAL = ["<PAD>", "<UNK>", "<EOS>"]
MAX_TOKENS = 200  # R2R-CE preprocessed instruction_tokens length
MAX_WORDS = 30  # optional phrases are dropped while the instruction is longer (R2R: 29 words on average)


@dataclass
class Route:
    """What the instruction describes. ``path``: dense plan points ``(N, 2)`` of the reference path."""

    path: np.ndarray
    start_heading: float  # plan heading (rad) at the start
    goal: np.ndarray  # plan point
    goal_object: Obstacle | None = None
    visible: set[str] = field(default_factory=set)  # Obstacle.names seen from the reference frames
    mentioned: list[str] = field(default_factory=list)  # filled by describe_path: Obstacle.names it names


def _pick(rng: np.random.Generator, options: list[str]) -> str:
    return str(options[int(rng.integers(len(options)))])


def _turn_word(delta: float) -> tuple[str | None, bool]:
    """Heading change (rad, CCW positive) -> ('left'/'right'/'around'/None, slight?)."""
    deg = math.degrees(delta)
    if abs(deg) > 150:
        return "around", False
    if abs(deg) < 30:
        return None, False
    return ("left" if deg > 0 else "right"), abs(deg) < 55


class Namer:
    """Unambiguous, varied names for the rooms and furniture of one house."""

    def __init__(self, house: House, rng: np.random.Generator):
        self.house, self.rng = house, rng
        self.kind_count: dict[str, int] = {}
        for r in house.rooms:
            self.kind_count[r.kind] = self.kind_count.get(r.kind, 0) + 1

    def room(self, r: Room, article: bool = False) -> str:
        word = _pick(self.rng, T.ROOM_WORDS.get(r.kind, [r.kind]))
        if self.kind_count[r.kind] > 1 and r.kind != HALLWAY:
            s = _pick(self.rng, T.ROOM_WITH_PAINT).format(r=word, p=r.paint)
            return s if article else s.removeprefix("the ")
        return f"the {word}" if article else word

    def obj(self, o: Obstacle, in_room: bool = True) -> str:
        """Name without the article; adds the room when (colour, kind) repeats in the house."""
        word = _pick(self.rng, T.OBJECT_WORDS.get(o.kind, [o.kind]))
        _, length, _, height = FURNITURE.get(o.kind, ("", 1.0, 0.0, 1.0))
        size = "tall" if height >= 1.5 else "low" if height <= 0.6 else "large" if length >= 1.6 else None
        if size and self.rng.random() < 0.25:
            word = f"{_pick(self.rng, T.SIZE_WORDS[size])} {word}"
        same_kind = [x for x in self.house.landmarks if x.kind == o.kind]
        same_col = [x for x in same_kind if x.colour == o.colour]
        if len(same_kind) == 1 and self.rng.random() < 0.4:
            return word
        name = f"{o.colour} {word}"
        if len(same_col) > 1 and in_room:
            name += " in " + self.room(self.house.room(o.room), article=True)
        return name


def describe_path(house: House, route: Route, rng: np.random.Generator) -> str:
    """Instruction text for ``route`` (deterministic in ``rng``); ``route.mentioned`` gets the pieces named."""
    path, nm = np.asarray(route.path, dtype=np.float64), Namer(house, rng)
    rooms = [house.room_at(*p) for p in path]
    events: list[tuple] = []  # (position along path, phrase, droppable: 0 never, 1 first .. 3 last[, piece])
    k = min(len(path) - 1, 4)
    if k > 0:
        d0 = path[k] - path[0]
        w, _ = _turn_word(wrap(math.atan2(d0[1], d0[0]) - route.start_heading))
        if w == "around":
            events.append((0.0, _pick(rng, T.INITIAL_AROUND), 0))
        elif w is not None:
            events.append((0.0, _pick(rng, T.INITIAL_TURN).format(d=w), 0))
        elif rng.random() < 0.3:
            events.append((0.0, _pick(rng, T.INITIAL_STRAIGHT), 1))
    # turns: heading ~1 m before vs after each point of a coarse (every 4th) resampling
    coarse = path[::4]
    last, turns = -10, [0]
    for i in range(1, len(coarse) - 1):
        a, b = coarse[i] - coarse[i - 1], coarse[i + 1] - coarse[i]
        w, slight = _turn_word(wrap(math.atan2(b[1], b[0]) - math.atan2(a[1], a[0])))
        if w in ("left", "right") and i - last > 2:
            events.append(
                (i * 4 + 0.5, _pick(rng, T.TURN_SLIGHT if slight else T.TURN).format(d=w), int(slight))
            )
            last = i
            turns.append(i * 4)
    for a, b in zip(turns, [*turns[1:], len(path) - 1], strict=True):  # long straight stretches
        run = float(np.linalg.norm(np.diff(path[a : b + 1], axis=0), axis=1).sum())
        if run >= 3.0 and rng.random() < 0.35:
            n = T.NUMBER_WORDS[min(int(round(run)), len(T.NUMBER_WORDS) - 1)]
            events.append((a + 0.6, _pick(rng, T.STRAIGHT_FOR).format(n=n), 1))
    # rooms: leave the start room, then every room entered (the hallway is walked along)
    seq = [(0, rooms[0])]
    for i in range(1, len(rooms)):
        if rooms[i].name != seq[-1][1].name:
            seq.append((i, rooms[i]))
    if len(seq) > 1:
        events.append((0.1, _pick(rng, T.EXIT).format(r=nm.room(seq[0][1])), 2 if len(seq) > 2 else 0))
    for j, (i, r) in enumerate(seq[1:], start=1):
        final = j == len(seq) - 1
        if r.kind == HALLWAY:
            tpl = T.ALONG_HALL if rng.random() < 0.5 else T.ENTER_HALL
            events.append((i + 0.2, _pick(rng, tpl).format(r=nm.room(r)), 0 if final else 1))
        else:
            through = not final and rng.random() < 0.4
            events.append(
                (i + 0.2, _pick(rng, T.THROUGH if through else T.ENTER).format(r=nm.room(r)), 2 * through)
            )
    # landmarks passed: visible from the path, in an entered room, within 2.5 m of it
    entered = {r.name for _, r in seq}
    for ob in house.landmarks:
        if route.goal_object is not None and ob.name == route.goal_object.name:
            continue
        if ob.name not in route.visible or ob.room not in entered:
            continue
        d = np.linalg.norm(path - np.asarray(ob.center), axis=1) - max(ob.size[0], ob.size[1])
        i = int(np.argmin(d))
        if d[i] > 2.5 or not (1 < i < len(path) - 3):
            continue
        heading = path[min(i + 1, len(path) - 1)] - path[max(i - 1, 0)]
        rel = np.asarray(ob.center) - path[i]
        side = "left" if heading[0] * rel[1] - heading[1] * rel[0] > 0 else "right"
        u = rng.random()
        if u < 0.45:
            txt = _pick(rng, T.PASS_SIDE).format(o=nm.obj(ob), s=side)
        elif u < 0.85:
            txt = _pick(rng, T.PASS).format(o=nm.obj(ob))
        else:
            txt = _pick(rng, T.TOWARDS).format(o=nm.obj(ob))
        events.append((i + 0.3, txt, 3, ob.name))
    goal_room = house.room_at(*route.goal)
    if route.goal_object is not None:
        if rng.random() < 0.35:
            stop = _pick(rng, T.STOP_AT_ROOM).format(o=nm.obj(route.goal_object, False), r=nm.room(goal_room))
        else:
            stop = _pick(rng, T.STOP_AT).format(o=nm.obj(route.goal_object))
    elif len(seq) > 1 and rng.random() < 0.2:
        stop = _pick(rng, T.STOP_PLAIN)
    else:
        stop = _pick(rng, T.STOP_IN).format(r=nm.room(goal_room))
    events.sort(key=lambda e: e[0])
    phrases = _dedupe(events)
    if len(phrases) > 1 and rng.random() < 0.3:
        stop = "\x00" + stop  # joined with a "finally" connector
    seed = int(rng.integers(1 << 31))  # the wording is fixed first, then optional phrases go until it fits
    text = _sentences([p for p, _, _ in phrases] + [stop], np.random.default_rng(seed))
    while len(tokenize(text)) - text.count(".") - text.count(",") > MAX_WORDS:
        level = min(
            (o for _, o, _ in phrases if o), default=0
        )  # 1 filler, 2 rooms passed, 3 furniture passed
        opt = [k for k, (_, o, _) in enumerate(phrases) if o == level and level]
        if not opt:
            break
        phrases.pop(opt[int(rng.integers(len(opt)))])
        text = _sentences([p for p, _, _ in phrases] + [stop], np.random.default_rng(seed))
    route.mentioned = [m for _, _, m in phrases if m] + (
        [route.goal_object.name] if route.goal_object else []
    )
    return text


def _dedupe(events: list[tuple]) -> list[tuple[str, int, str | None]]:
    out: list[tuple[str, int, str | None]] = []
    for e in events:
        if not out or out[-1][0] != e[1]:
            out.append((e[1], e[2], e[3] if len(e) > 3 else None))
    return out


def _sentences(phrases: list[str], rng: np.random.Generator) -> str:
    """Join phrases with varied connectors into capitalised sentences."""
    text = phrases[0]
    for p in phrases[1:]:
        c = _pick(rng, T.CONNECT)
        if p.startswith("\x00"):
            p, c = p[1:], _pick(rng, T.FINALLY)
        if p.startswith("and ") or p.startswith("then "):
            c = " " if not c.startswith(".") else ". "
        text += c + p
    text = re.sub(r"\. ([a-z])", lambda m: ". " + m.group(1).upper(), text)
    return text[0].upper() + text[1:] + "."


def tokenize(text: str) -> list[str]:
    return re.findall(r"[a-z]+|[.,]", text.lower())


def generator_vocab() -> list[str]:
    """R2R-CE-style ``word_list`` of every word the generator can write: specials, then sorted words.

    Built from the templates and names (not from a split), so every split and every train size shares it.
    """
    texts = list(T.ALL_TEMPLATES) + T.CONNECT + T.FINALLY + T.ROOM_WITH_PAINT + T.NUMBER_WORDS[2:]
    texts += [w for ws in T.SIZE_WORDS.values() for w in ws]
    texts += [w for ws in T.ROOM_WORDS.values() for w in ws] + [
        w for ws in T.OBJECT_WORDS.values() for w in ws
    ]
    texts += (
        [c for c, _ in COLOURS] + [p for p, _ in WALL_PAINTS] + list(FURNITURE) + ["left right around in"]
    )
    words = sorted({w for t in texts for w in tokenize(re.sub(r"\{\w\}", " ", t))})
    return SPECIAL + words


def encode(text: str, word_list: list[str], max_len: int = MAX_TOKENS) -> list[int]:
    """Token ids (``<UNK>`` = 1 for unknown words), zero-padded/truncated to ``max_len``."""
    index = {w: i for i, w in enumerate(word_list)}
    ids = [index.get(w, 1) for w in tokenize(text)][:max_len]
    return ids + [0] * (max_len - len(ids))
