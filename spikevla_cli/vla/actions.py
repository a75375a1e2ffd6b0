"""NaVILA's language-as-action interface: action sentences, a typed parser, primitive merging.

The VLA answers with one sentence, e.g. ``"The next action is move forward 75 cm."``,
``"The next action is turn left 30 degrees."`` or ``"The next action is stop."`` (NaVILA's SFT targets).
:func:`parse_action` turns any text into one :class:`NavAction` (never ``None``): it checks ``stop`` first, then
forward, left, right (NaVILA's VLN-CE evaluator order) and snaps the number to the grid (25/50/75 cm,
15/30/45 deg). Text matching none of them gives the deterministic fallback (move forward 25 cm, NaVILA-Bench's
fallback) with ``valid=False``, which the agent counts as ``invalid_actions``.

Both backends execute the same object: discrete mode queues ``primitives`` (VLN-CE's 0.25 m / 15 deg actions);
legged mode walks each primitive as NaVILA-Bench's velocity command (0.5 m/s or pi/6 rad/s) for 0.5 s, i.e.
:meth:`NavAction.velocity_command` for :attr:`NavAction.duration_s` in total.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass

STOP, FORWARD, LEFT, RIGHT = 0, 1, 2, 3  # VLN-CE action ids
KINDS = ("stop", "forward", "left", "right")  # index = VLN-CE action id
MIRRORED = {"left": "right", "right": "left"}  # a kind (or word) in the left-right mirrored scene
STEP_CM, TURN_DEG = 25, 15  # one VLN-CE primitive: FORWARD_STEP_SIZE 0.25 m, TURN_ANGLE 15 deg
MAX_REPEAT = 3  # NaVILA merges up to 3 primitives: 25/50/75 cm, 15/30/45 deg
FORWARD_SPEED = 0.5  # m/s, NaVILA-Bench get_vel_command
TURN_RATE = math.pi / 6  # rad/s, NaVILA-Bench get_vel_command
PREFIX = "The next action is "

_STOP = re.compile(r"\bstop\b", re.I)
_FWD = re.compile(r"move forward(?:\s+(\d+)\s*cm)?", re.I)
_LEFT = re.compile(r"turn left(?:\s+(\d+)\s*degree)?", re.I)
_RIGHT = re.compile(r"turn right(?:\s+(\d+)\s*degree)?", re.I)


def check_primitives(forward_step_m: float, turn_angle_deg: float, where: str) -> None:
    """The simulator's primitives must be the ones the action text counts in (25 cm, 15 deg): else "move forward
    75 cm" would walk 3 x ``forward_step`` and the VLA's distances and angles would silently be wrong.
    ``where`` names the config section (``benchmark.task``, ``data.sensor``) in the error."""
    from spikevla_cli.errors import SpikevlaError

    if round(float(forward_step_m) * 100, 6) != STEP_CM:
        raise SpikevlaError(
            f"{where}.forward_step={forward_step_m}: the VLA's actions are multiples of {STEP_CM} cm (NaVILA, VLN-CE)"
        )
    if float(turn_angle_deg) != TURN_DEG:
        raise SpikevlaError(
            f"{where}.turn_angle={turn_angle_deg}: the VLA's turns are multiples of {TURN_DEG} degrees (NaVILA, VLN-CE)"
        )


@dataclass(frozen=True)
class NavAction:
    """One VLA decision. ``kind`` in stop/forward/left/right, ``repeat`` primitives (1..3; 0 for stop)."""

    kind: str
    repeat: int = 1
    valid: bool = True  # False: the text was unparseable and this is the fallback

    @property
    def action_id(self) -> int:
        return KINDS.index(self.kind)

    @property
    def magnitude(self) -> int:
        """cm for forward, degrees for turns, 0 for stop."""
        return {"forward": STEP_CM, "left": TURN_DEG, "right": TURN_DEG}.get(self.kind, 0) * self.repeat

    @property
    def units(self) -> str:
        return {"forward": "cm", "left": "degrees", "right": "degrees"}.get(self.kind, "")

    def mirrored(self) -> NavAction:
        """The same decision in the left-right mirrored scene (left <-> right)."""
        return NavAction(MIRRORED.get(self.kind, self.kind), self.repeat, self.valid)

    @property
    def primitives(self) -> list[int]:
        """VLN-CE actions to execute (stop: ``[STOP]``)."""
        return [STOP] if self.kind == "stop" else [self.action_id] * self.repeat

    def velocity_command(
        self, forward_speed: float = FORWARD_SPEED, turn_rate: float = TURN_RATE
    ) -> tuple[float, float, float]:
        """NaVILA-Bench's (vx m/s, vy m/s, wz rad/s) for this action."""
        if self.kind == "forward":
            return (forward_speed, 0.0, 0.0)
        if self.kind in ("left", "right"):
            return (0.0, 0.0, turn_rate if self.kind == "left" else -turn_rate)
        return (0.0, 0.0, 0.0)

    @property
    def duration_s(self) -> float:
        """Seconds the velocity command is held: 0.5 s per primitive (NaVILA-Bench), 0 for stop."""
        return 0.0 if self.kind == "stop" else 0.5 * self.repeat

    def text(self) -> str:
        """NaVILA's answer sentence."""
        if self.kind == "stop":
            return PREFIX + "stop."
        if self.kind == "forward":
            return f"{PREFIX}move forward {self.magnitude} cm."
        return f"{PREFIX}turn {self.kind} {self.magnitude} degrees."


FALLBACK = NavAction("forward", 1, valid=False)


def _snap(value: str | None, unit: int) -> int:
    """Number of primitives for a distance/angle: nearest of 1..3 units (missing number: 1, as NaVILA)."""
    if not value:
        return 1
    return int(min(range(1, MAX_REPEAT + 1), key=lambda k: (abs(k * unit - int(value)), k)))


def parse_action(text: str) -> NavAction:
    """The action in a VLA answer; unparseable text gives :data:`FALLBACK` (``valid=False``)."""
    if _STOP.search(text):
        return NavAction("stop", 0)
    for kind, pattern, unit in (
        ("forward", _FWD, STEP_CM),
        ("left", _LEFT, TURN_DEG),
        ("right", _RIGHT, TURN_DEG),
    ):
        m = pattern.search(text)
        if m:
            return NavAction(kind, _snap(m.group(1), unit))
    return FALLBACK


def merge_primitives(actions: Sequence[int]) -> list[NavAction]:
    """NaVILA's SFT targets: runs of identical primitives merged into chunks of at most 3 (STOP alone).

    ``[1, 1, 1, 1, 2, 0] -> [forward 75 cm, forward 25 cm, turn left 15 deg, stop]``.
    """
    out: list[NavAction] = []
    i = 0
    while i < len(actions):
        a = int(actions[i])
        if a == STOP:
            out.append(NavAction("stop", 0))
            i += 1
            continue
        n = 1
        while n < MAX_REPEAT and i + n < len(actions) and int(actions[i + n]) == a:
            n += 1
        out.append(NavAction(KINDS[a], n))
        i += n
    return out


ALL_ACTIONS = [NavAction("stop", 0)] + [NavAction(k, n) for k in KINDS[1:] for n in range(1, MAX_REPEAT + 1)]
