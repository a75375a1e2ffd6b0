"""How a VLN eval run is named in a table: its method (agent) and, for ``agent=vla``, which parts are spiking.

The report reads these run params (all logged by the tracker from the composed config), the ``agent=vla`` contract:

- ``agent.name``: ``oracle``, ``random``, ``forward``, ``blind_prior``, ... or ``vla``;
- ``agent.spiking`` (false | true): the spiking VLA; ``agent.modules`` (default ``[vision, llm]``): which modules
  spike when ``spiking=true`` (``[llm]`` = tab:vlt's "w/o V", ``[vision]`` = "w/o L", both = the full SpikeVLA);
  ``agent.timesteps``: T of the spiking modules (tab:vlt uses 8 and 16);
- ``agent.quant`` (null | int4_rtn | int4_gptq): the quantized ANN VLA of tab:quant;
- ``agent.instructions`` (own | shuffled): a run with another episode's instruction (the "does it read the
  instruction" ablation) gets its own row, ``VLA (ANN, shuffled instructions)``, and never fills a variant row;
- the tag ``spikevla.variant`` (``tracking.tags.variant="..."``) overrides the derived label.

Older runs that logged ``agent.spiking.vision`` / ``agent.spiking.language`` / ``agent.spiking.timesteps`` or
``agent.quantization`` are still read (fallbacks only).
"""

from __future__ import annotations

from dataclasses import dataclass

from spikevla_cli.report.runs import Run

BASELINES = ("random", "forward", "blind_prior", "oracle")  # display order; oracle last (privileged)
NO_MODEL = {"oracle", "random", "forward", "blind_prior"}  # agents without a network: no energy/memory
MODULES = ("vision", "llm")  # agent.modules values; "language" is read as "llm"
_TRUE = {"true", "1", "on", "yes"}
_NONE = {"", "none", "null", "false", "fp", "fp16", "fp32"}


@dataclass(frozen=True)
class Variant:
    """What a VLA run is: spiking vision / language, T (spiking runs only), quantization (``int4_rtn``...)."""

    vision: bool
    language: bool
    timesteps: int | None
    quant: str | None

    @property
    def full(self) -> bool:
        """The whole SpikeVLA (Spike-V and Spike-L)."""
        return self.vision and self.language and not self.quant

    @property
    def ann(self) -> bool:
        return not (self.vision or self.language or self.quant)

    @property
    def label(self) -> str:
        t = f" (T={self.timesteps})" if self.timesteps else ""
        if self.quant:
            return f"VLA ({self.quant.upper().replace('_', ' ')})"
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


def modules(run: Run) -> set[str]:
    """``agent.modules`` as a set (the param is the list's text, e.g. ``['vision', 'llm']``); absent: both."""
    text = run.param("agent.modules")
    if text is None:
        return set(MODULES)
    names = {v.strip().strip("'\"").lower() for v in text.strip("[]() ").split(",") if v.strip()}
    return {"llm" if n == "language" else n for n in names}


def variant(run: Run) -> Variant:
    """The VLA variant of an ``agent=vla`` run (see the module docstring for the params read)."""
    spiking = bool(_flag(run, "agent.spiking"))
    mods = modules(run) if spiking else set()
    old_v, old_l = _flag(run, "agent.spiking.vision"), _flag(run, "agent.spiking.language")  # fallbacks
    vision = ("vision" in mods) if old_v is None else old_v
    language = ("llm" in mods) if old_l is None else old_l
    t = run.param("agent.timesteps", "agent.spiking.timesteps")
    timesteps = int(float(t)) if t not in (None, "", "None", "null") and (vision or language) else None
    quant = run.param("agent.quant", "agent.quantization")
    quant = None if quant is None or quant.strip().lower() in _NONE else quant.strip().lower()
    return Variant(vision, language, timesteps, quant)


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
    """Sort key: baselines first (oracle last of them), then the VLA variants (ANN before its ablation)."""
    if label in BASELINES:
        return 0, str(BASELINES.index(label))
    if label.startswith("VLA"):
        return 2, label
    if label.startswith("SpikeVLA"):
        return 3, label
    return 1, label


def is_vla(run: Run) -> bool:
    return run.param("agent.name") == "vla"
