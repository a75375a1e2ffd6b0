"""NaVILA action text: parser order and snapping, the fallback, primitive merging, velocity commands."""

from __future__ import annotations

import math

import pytest

from spikevla_cli.vla.actions import (
    ALL_ACTIONS,
    FALLBACK,
    FORWARD,
    LEFT,
    RIGHT,
    STOP,
    NavAction,
    merge_primitives,
    parse_action,
)


def test_every_action_sentence_parses_back_to_itself() -> None:
    assert len(ALL_ACTIONS) == 10  # stop + 3 kinds x 3 magnitudes (NaVILA's vocabulary)
    for a in ALL_ACTIONS:
        assert parse_action(a.text()) == a and a.valid


@pytest.mark.parametrize(
    ("text", "kind", "repeat"),
    [
        ("The next action is move forward 60 cm.", "forward", 2),  # 60 -> nearest 50
        ("The next action is move forward 200 cm.", "forward", 3),  # clipped to 75
        ("The next action is move forward.", "forward", 1),  # no number: 25 cm (NaVILA default)
        ("The next action is turn right 40 degrees.", "right", 3),  # 40 -> 45
        ("turn left 22 degrees", "left", 1),  # tie 15/30 -> the smaller
        ("I would stop, not move forward 75 cm", "stop", 0),  # stop is checked first
        ("The next action is turn left 30 degrees then turn right", "left", 2),  # left before right
    ],
)
def test_parser_order_and_grid(text: str, kind: str, repeat: int) -> None:
    a = parse_action(text)
    assert (a.kind, a.repeat, a.valid) == (kind, repeat, True)


def test_unparseable_text_gives_the_deterministic_fallback() -> None:
    for text in ("", "go to the kitchen", "The next action is fly 3 m."):
        a = parse_action(text)
        assert a is FALLBACK and not a.valid and a.primitives == [FORWARD]


def test_merge_primitives_into_navila_chunks() -> None:
    merged = merge_primitives([1, 1, 1, 1, 2, 2, 3, 1, 0])
    assert [(m.kind, m.magnitude) for m in merged] == [
        ("forward", 75), ("forward", 25), ("left", 30), ("right", 15), ("forward", 25), ("stop", 0)
    ]  # fmt: skip
    flat = [p for m in merged for p in m.primitives]
    assert flat == [1, 1, 1, 1, 2, 2, 3, 1, 0]  # executing the chunks replays the primitives exactly


def test_velocity_command_covers_the_same_distance_and_angle() -> None:
    for n in (1, 2, 3):
        fwd, left, right = NavAction("forward", n), NavAction("left", n), NavAction("right", n)
        vx, vy, wz = fwd.velocity_command()
        assert (vy, wz) == (0.0, 0.0) and vx * fwd.duration_s == pytest.approx(0.25 * n)  # m
        assert left.velocity_command()[2] * left.duration_s == pytest.approx(math.radians(15 * n))
        assert right.velocity_command()[2] == -left.velocity_command()[2]
        assert left.primitives == [LEFT] * n and right.primitives == [RIGHT] * n
    stop = NavAction("stop", 0)
    assert stop.velocity_command() == (0.0, 0.0, 0.0) and stop.duration_s == 0 and stop.primitives == [STOP]
