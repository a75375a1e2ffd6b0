"""SIGINT and SIGTERM end every stage the same way, at every point of its life (stdlib only, imported first).

Phases (set by the CLI and the stage life cycle in ``stages/__init__.py``):

* ``startup`` (imports, Hydra composition, validation): nothing to clean up yet, so a signal prints one line and
  exits at once with 128 + signum (130 for Ctrl-C, 143 for SIGTERM), before any library can turn the
  interrupt into an ImportError traceback.
* ``deferred`` (the MLflow run and its schema are being created): the signal is remembered and raised as
  :class:`Interrupted` as soon as the run exists, so no half-created run or store is left behind.
* ``run``: :class:`Interrupted` (a ``KeyboardInterrupt``) is raised where the stage is; the stage checkpoints
  where it has one, the tracking context ends the run KILLED, the CLI exits 128 + signum.
"""

from __future__ import annotations

import contextlib
import os
import signal
import threading
import types
from collections.abc import Callable, Iterator

SIGNALS = (signal.SIGINT, signal.SIGTERM)


class Interrupted(KeyboardInterrupt):
    """The KeyboardInterrupt a SIGINT or SIGTERM becomes; ``signum`` says which."""

    def __init__(self, signum: int) -> None:
        super().__init__(f"signal {signum}")
        self.signum = signum


_state = {"phase": "startup", "prog": "spikevla", "pending": 0, "cleanup": None}


def exit_code(exc: BaseException) -> int:
    """128 + signum for an interrupt (SIGTERM -> 143), 130 for a plain KeyboardInterrupt."""
    signum = getattr(exc, "signum", None)
    if signum is None:  # a stage's own handler raising KeyboardInterrupt("signal 15")
        text = str(exc)
        signum = int(text.split()[-1]) if text.startswith("signal ") and text.split()[-1].isdigit() else 2
    return 128 + int(signum)


def _handler(signum: int, _frame: types.FrameType | None) -> None:
    phase = _state["phase"]
    if phase == "deferred":
        _state["pending"] = signum
        return
    if phase == "run":
        raise Interrupted(signum)
    name = signal.Signals(signum).name
    cleanup, _state["cleanup"] = _state["cleanup"], None
    if cleanup is not None:  # e.g. a sweep's parent run, open between two jobs
        with contextlib.suppress(Exception):  # exiting anyway; a failing cleanup must not be a traceback
            cleanup()
    os.write(2, f"{_state['prog']}: interrupted by {name} before a run started\n".encode())
    os._exit(128 + signum)


@contextlib.contextmanager
def installed(prog: str) -> Iterator[None]:
    """Route SIGINT/SIGTERM through this module for the duration of one CLI call (handlers restored after)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = {s: signal.getsignal(s) for s in SIGNALS}
    _state.update(phase="startup", prog=prog, pending=0)
    for s in SIGNALS:
        signal.signal(s, _handler)
    try:
        yield
    finally:
        for s, h in previous.items():
            signal.signal(s, h)
        _state.update(phase="startup", pending=0)


def set_phase(phase: str) -> None:
    """``startup`` | ``deferred`` | ``run``; entering ``run`` raises a signal that arrived while deferred."""
    _state["phase"] = phase
    if phase == "run" and _state["pending"]:
        signum, _state["pending"] = _state["pending"], 0
        raise Interrupted(signum)


@contextlib.contextmanager
def deferred() -> Iterator[None]:
    """Hold signals while a run is being created; the caller calls ``set_phase("run")`` once it exists."""
    previous = _state["phase"]
    _state["phase"] = "deferred"
    try:
        yield
    finally:
        if _state["phase"] == "deferred":
            _state["phase"] = previous


def on_startup_exit(cleanup: Callable[[], None] | None) -> None:
    """Register what to close if a signal ends the process outside a run (None: nothing)."""
    _state["cleanup"] = cleanup


def installed_here() -> bool:
    """True when the CLI installed the handlers in this process (not in tests calling ``execute`` directly)."""
    return signal.getsignal(signal.SIGTERM) is _handler


__all__ = [
    "Interrupted",
    "deferred",
    "exit_code",
    "installed",
    "installed_here",
    "on_startup_exit",
    "set_phase",
]
