"""How a VLN eval run is named in a table: its method (agent) and, for ``agent=vla``, which parts are spiking.

The report reads these run params (all logged by the tracker from the composed config):

- ``agent.name``: ``oracle``, ``random``, ``forward``, ``blind_prior``, ... or ``vla``;
- for ``agent=vla``: ``agent.spiking`` (true = the full SpikeVLA: Spike-V and Spike-L) or the finer
  ``agent.spiking.vision`` / ``agent.spiking.language`` (tab:vlt's "w/o V" = language only, "w/o L" = vision
  only); the spiking time steps ``agent.spiking.timesteps`` (or ``agent.timesteps``); ``agent.quantization``
  (null | int4 | int8, tab:quant);
- ``agent.instructions`` (own | shuffled): a run with another episode's instruction (the "does it read the
  instruction" ablation) gets its own row, ``VLA (ANN, shuffled instructions)``, and never fills a variant row;
- the tag ``spikevla.variant`` (``tracking.tags.variant="..."``) overrides the derived label.
"""

from __future__ import annotations

from dataclasses import dataclass

from spikevla_cli.report.runs import Run

BASELINES = ("random", "forward", "blind_prior", "oracle")  # display order; oracle last (privileged)
NO_MODEL = {"oracle", "random", "forward", "blind_prior"}  # agents without a network: no energy/memory
_TRUE = {"true", "1", "on", "yes"}


@dataclass(frozen=True)
class Variant:
    """What a VLA run is: spiking vision / language, T, quantization."""

    vision: bool
    language: bool
    timesteps: int | None
    quantization: str | None

    @property
    def label(self) -> str:
        t = f" (T={self.timesteps})" if self.timesteps else ""
        if self.quantization:
            return f"VLA ({self.quantization.upper()})"
        if self.vision and self.language:
            return f"SpikeVLA{t}"
        if self.language:
            return f"SpikeVLA w/o V{t}"
        if self.vision:
            return f"SpikeVLA w/o L{t}"
        return "VLA (ANN)"


def _flag(run: Run, *keys: str) -> bool | None:
    v = run.param(*keys)
    if v is None or v.startswith("{"):  # a mapping param (agent.spiking={...}) is not a flag
        return None
    return v.strip().lower() in _TRUE


def variant(run: Run) -> Variant:
    """The VLA variant of an ``agent=vla`` run (see the module docstring for the params read)."""
    whole = _flag(run, "agent.spiking")
    vision = _flag(run, "agent.spiking.vision")
    language = _flag(run, "agent.spiking.language")
    vision = whole if vision is None else vision
    language = whole if language is None else language
    t = run.param("agent.spiking.timesteps", "agent.timesteps")
    quant = run.param("agent.quantization")
    quant = None if quant in (None, "", "None", "null", "false", "fp", "none") else quant
    timesteps = int(float(t)) if t not in (None, "", "None", "null") and (vision or language) else None
    return Variant(bool(vision), bool(language), timesteps, quant)


def method(run: Run) -> str:
    """Row label of a VLN eval run."""
    if run.tags.get("spikevla.variant"):
        return run.tags["spikevla.variant"]
    agent = run.param("agent.name", default="?")
    if agent != "vla":
        return agent
    label = variant(run).label
    if not own_instructions(run):
        label = label[:-1] + f", {run.param('agent.instructions')} instructions)" if label.endswith(")") else (
            f"{label} ({run.param('agent.instructions')} instructions)")  # fmt: skip
    return label


def own_instructions(run: Run) -> bool:
    """False for the instruction ablation (each episode given another episode's instruction)."""
    return run.param("agent.instructions", default="own") == "own"


def order(label: str) -> tuple[int, str]:
    """Sort key: baselines first (oracle last of them), then the VLA variants."""
    if label in BASELINES:
        return 0, str(BASELINES.index(label))
    if label.startswith(("VLA", "SpikeVLA")):
        return 2, label
    return 1, label


def is_vla(run: Run) -> bool:
    return run.param("agent.name") == "vla"
