"""Import habitat-lab 0.3 with or without habitat-sim.

``import habitat`` fails without habitat-sim because four modules import ``magnum``/``habitat_sim`` at package
import time (the object state machine, the batch renderer, the rearrange task registration and a rearrange timing
decorator; see docs/vln.md). None of them is used by the VLN task, its dataset loader or the navigation measures,
so when ``habitat_sim`` is absent we register tiny stand-ins for exactly those four modules before the first
import. ``magnum`` and ``habitat_sim`` themselves are never faked: habitat-lab's own "is habitat-sim installed"
checks keep answering no, and ``Sim-v0`` stays registered as habitat's import-error stub.
"""

from __future__ import annotations

import importlib.util
import sys
import types

from spikevla_cli.errors import SpikevlaError

HABITAT_SIM_HINT = "conda install habitat-sim withbullet headless -c conda-forge -c aihabitat"


def has_habitat_sim() -> bool:
    return importlib.util.find_spec("habitat_sim") is not None


def _stub(name: str, **attrs) -> None:
    mod = types.ModuleType(name)
    mod.__dict__.update(attrs)
    if attrs.pop("_package", False):
        mod.__path__ = []
    sys.modules.setdefault(name, mod)


def import_habitat() -> types.ModuleType:
    """Return the ``habitat`` package, installing the stand-ins first when habitat-sim is missing."""
    if "habitat" in sys.modules:
        return sys.modules["habitat"]
    if importlib.util.find_spec("habitat") is None:
        raise SpikevlaError(
            "backend=habitat: habitat-lab is not installed (pip install 'spikevla-cli[habitat]'; "
            f"the simulator itself: {HABITAT_SIM_HINT})"
        )
    if not has_habitat_sim():

        class ObjectStateMachine:  # referenced by name only; VLN never builds one
            def __init__(self, *args, **kwargs):
                raise RuntimeError("ObjectStateMachine needs habitat-sim")

        _stub("habitat.sims.habitat_simulator.object_state_machine", ObjectStateMachine=ObjectStateMachine)
        _stub("habitat.core.batch_rendering.env_batch_renderer", EnvBatchRenderer=None)
        rearrange = types.ModuleType("habitat.tasks.rearrange")
        rearrange.__path__ = []  # a package, so `habitat.tasks.rearrange.x` imports resolve to our stubs
        rearrange._try_register_rearrange_task = lambda: None
        sys.modules.setdefault("habitat.tasks.rearrange", rearrange)
        _stub("habitat.tasks.rearrange.rearrange_sim", add_perf_timing_func=lambda name=None: lambda f: f)
    try:
        import habitat
    except ImportError as e:
        raise SpikevlaError(f"backend=habitat: habitat-lab failed to import ({e})") from e
    return habitat
