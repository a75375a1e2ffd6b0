"""SpikeVLA from a fine-tuned VLA: Spike-V on the vision tower, Spike-L on the LLM, or the INT4 baselines.

``agent.spiking=true`` (and ``spikevla convert target=vla``) run, for the modules in ``agent.modules``:
- ``vision``: Spike-V (:func:`spikevla_cli.snn.converter.convert`) of the SigLIP tower, thresholds calibrated on
  the calibration frames, T = ``agent.timesteps``; the projector stays dense (it is counted as MACs);
- ``llm``: Spike-L (:func:`spikevla_cli.snn.spike_l.convert_llm`) of the causal LM on the calibration prompts
  (NaVILA's prompt with the frames' projector tokens spliced in, ``modality_mask`` = the visual positions),
  T = ``agent.timesteps`` with ``agent.spike_l`` over conf/spike_l/default.yaml.
Calibration data: the first ``agent.calibration.episodes`` episodes of the *train* split (ground-truth replay
in the discrete simulator, ``samples_per_episode`` decision points each), never the evaluated split.
``agent.quant=int4_rtn|int4_gptq`` quantises the LLM's block Linears (weight-only INT4) on the same prompts.
A conversion is saved (:func:`save_converted`) and cached under ``agent.cache_dir`` keyed by the checkpoint's
files and every setting, so a second start-up loads it instead of converting.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import tempfile
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import torch
from torch import nn

from spikevla_cli.errors import SpikevlaError
from spikevla_cli.snn.converter import ConversionConfig
from spikevla_cli.snn.spike_l import SpikeLConfig
from spikevla_cli.snn.spike_l.quant import METHODS as QUANT_METHODS
from spikevla_cli.vla.spiking.calib import calibration_samples, llm_batches

if TYPE_CHECKING:
    from spikevla_cli.vla.model import NavilaVLA

MODULES = ("vision", "llm")
FORMAT, META = 1, "spikevla_vla.json"


@dataclass
class SpikeSettings:
    """What defines the evaluated model besides the checkpoint (validated by :func:`settings`)."""

    spiking: bool = False
    modules: tuple[str, ...] = MODULES
    timesteps: int = 16
    spike_l: SpikeLConfig = field(default_factory=SpikeLConfig)
    spike_v: ConversionConfig = field(default_factory=ConversionConfig)
    quant: str | None = None
    calibration: dict = field(default_factory=dict)

    @property
    def active(self) -> bool:
        return self.spiking or self.quant is not None

    def spiking_modules(self) -> tuple[str, ...]:
        return self.modules if self.spiking else ()

    def key(self) -> dict:
        """Everything that determines the converted weights (hashed into the cache key)."""
        return {"modules": list(self.spiking_modules()), "timesteps": self.timesteps, "quant": self.quant,
                "spike_l": self.spike_l.to_dict(), "spike_v": self.spike_v.to_dict(),
                "calibration": self.calibration}  # fmt: skip


def _prefixed(fn: Callable[[], Any], where: str):
    try:
        return fn()
    except SpikevlaError as e:  # "spike_l.x=..." -> "agent.spike_l.x=..."
        msg = str(e)
        for pre in ("snn.", "calibration."):  # Spike-V's keys (conf/snn, conf/calibration) -> agent.spike_v.*
            if where and msg.startswith(pre):
                msg = msg[len(pre) :]
        raise SpikevlaError(f"{where}.{msg}" if where and not msg.startswith("agent.") else msg) from None


def settings(
    spiking: bool | str = False, modules: Sequence[str] = MODULES, timesteps: int = 16, spike_l: Mapping | None = None,
    spike_v: Mapping | None = None, quant: str | None = None, calibration: Mapping | None = None,
    base_spike_l: Mapping | None = None, spike_l_key: str = "agent.spike_l",
) -> SpikeSettings:  # fmt: skip
    """Validate the agent's conversion keys; bad values are one-line errors naming the ``agent.*`` key.

    ``base_spike_l``: the ``spike_l`` group of ``spikevla convert`` (under ``agent.spike_l``'s overrides);
    ``spike_l_key``: how errors name the Spike-L settings (``spike_l`` there).
    """
    on = spiking in (True, "true", "on", 1)
    mods = [str(m) for m in (modules or [])]
    bad = [m for m in mods if m not in MODULES]
    if bad:
        raise SpikevlaError(
            f"agent.modules={mods}: unknown module {bad[0]}; expected a subset of vision, llm"
        )
    if on and not mods:
        raise SpikevlaError("agent.modules=[]: name at least one of vision, llm to spike")
    if quant is not None and str(quant) not in QUANT_METHODS:
        raise SpikevlaError(f"agent.quant={quant}: expected one of {', '.join(QUANT_METHODS)} (or null)")
    if quant is not None and on:
        raise SpikevlaError(
            f"agent.quant={quant}: cannot be combined with agent.spiking=true (Spike-L quantises its own "
            "weights: agent.spike_l.weight_bits); the INT4 baselines run with agent.spiking=false"
        )
    if isinstance(timesteps, bool) or not isinstance(timesteps, int) or timesteps < 1:
        raise SpikevlaError(f"agent.timesteps={timesteps}: must be a positive integer")
    over = dict(spike_l or {})
    if "timesteps" in over and int(over["timesteps"]) != timesteps:
        raise SpikevlaError(
            f"agent.spike_l.timesteps={over['timesteps']}: set agent.timesteps (T of Spike-V and Spike-L)"
        )
    merged = {**dict(base_spike_l or {}), **over, "timesteps": timesteps}
    mw = merged.get("merge_window", SpikeLConfig.merge_window)
    if on and "llm" in mods and isinstance(mw, int) and mw > 0 and timesteps % mw:
        raise SpikevlaError(
            f"agent.timesteps={timesteps}: not divisible by {spike_l_key}.merge_window={mw} (T' = T / L)"
        )
    sl = _prefixed(
        lambda: SpikeLConfig.from_mapping(merged), spike_l_key.rsplit(".", 1)[0] if "." in spike_l_key else ""
    )
    sv_keys = dict(spike_v or {})
    known = set(ConversionConfig.__dataclass_fields__) - {"timesteps"}
    unknown = sorted(set(sv_keys) - known)
    if unknown:
        raise SpikevlaError(
            f"agent.spike_v.{unknown[0]}={sv_keys[unknown[0]]}: unknown key; known: {', '.join(sorted(known))}"
        )
    sv = _prefixed(lambda: ConversionConfig(**sv_keys, timesteps=timesteps).validate(), "agent.spike_v")
    cal = dict(calibration or {})
    for k in ("episodes", "samples_per_episode", "image_px", "batch_size"):
        v = cal.get(k, 1)
        if isinstance(v, bool) or not isinstance(v, int) or v < 1:
            raise SpikevlaError(f"agent.calibration.{k}={v}: must be a positive integer")
    return SpikeSettings(on, tuple(mods), timesteps, sl, sv, None if quant is None else str(quant), cal)


# ---- the spiking tower ----------------------------------------------------------------------------------------
class SpikingTower(nn.Module):
    """A Spike-V :class:`~spikevla_cli.snn.model.SpikingModel` called like the SigLIP tower (decoded after T
    steps), counting per image: SOPs, the first layer's dense MACs (paper: E_MAC * FLOPs_1) and the ANN MACs."""

    def __init__(self, snn: nn.Module, timesteps: int) -> None:
        super().__init__()
        self.snn, self.timesteps = snn, int(timesteps)
        self.config = snn.model.config
        self.reset_counts()

    def reset_counts(self) -> None:
        self.counts = {"images": 0, "sops": 0.0, "first_macs": 0.0, "dense_macs": 0.0, "all_sops": 0.0}

    def forward(self, pixel_values: torch.Tensor, output_hidden_states: bool = False, **_: object) -> object:
        self.snn.reset_stats()
        sim = self.snn.simulate(pixel_values=pixel_values, output_hidden_states=output_hidden_states,
                                timesteps=self.timesteps, record=True)  # fmt: skip
        stats, n = self.snn.layer_stats(self.timesteps), pixel_values.shape[0]
        c = self.counts
        c["images"] += n
        if stats:
            c["first_macs"] += n * stats[0].dense_macs
            c["sops"] += n * sum(s.sops for s in stats[1:])
            c["dense_macs"] += n * sum(s.dense_macs for s in stats)
            c["all_sops"] += n * sum(s.sops for s in stats)
        return sim.decoded(self.timesteps)


# ---- conversion, saving, the cache ------------------------------------------------------------------------------
@torch.no_grad()
def convert_vla(vla: NavilaVLA, s: SpikeSettings, samples: list[dict]) -> NavilaVLA:
    """Convert ``vla`` in place (tower first, so the LLM calibrates on the spiking tower's tokens); returns it."""
    from spikevla_cli.snn.converter import convert
    from spikevla_cli.snn.spike_l import convert_llm
    from spikevla_cli.snn.spike_l.quant import quantize_int4
    from spikevla_cli.vla.frames import preprocess

    if not samples:
        raise SpikevlaError("agent.calibration.episodes: zero calibration samples")
    mods = s.spiking_modules()
    if "vision" in mods:
        frames = torch.cat([x["frames"] for x in samples])
        px = preprocess(frames.to(vla.device), vla.meta.image_size)
        bs = int(s.calibration.get("batch_size", 8))
        batches = [{"pixel_values": b} for b in px.split(bs)]
        vla.vision = SpikingTower(convert(vla.vision, batches, s.spike_v, progress=False), s.timesteps)
    if "llm" in mods or s.quant:
        calib = llm_batches(vla, samples)
        if "llm" in mods:
            vla.llm = convert_llm(vla.llm, calib, s.spike_l, inplace=True)
        else:
            vla.llm = quantize_int4(vla.llm, s.quant, calib, damp=s.spike_l.damp, inplace=True)
    vla.quant = s.quant
    return vla


def save_converted(vla: NavilaVLA, s: SpikeSettings, source: str | Path, out: str | Path) -> Path:
    """Directory ``out``: ``vla/`` (the source checkpoint, copied), ``tower/`` (Spike-V, snn/io.py format),
    ``llm/`` (Spike-L, ``save_spike_l``) for the converted modules, and ``spikevla_vla.json``; atomic."""
    from spikevla_cli.snn import io as snn_io

    if s.quant:
        raise SpikevlaError(f"agent.quant={s.quant}: the INT4 baselines are rebuilt at start-up, not saved")
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", dir=out.parent))
    try:
        shutil.copytree(source, tmp / "vla")
        if isinstance(vla.vision, SpikingTower):
            snn_io.save(vla.vision.snn, tmp / "tower")
        if hasattr(vla.llm, "spike_l_config"):
            snn_io.save_spike_l(vla.llm, tmp / "llm")
        meta = {"format": FORMAT, "source": str(source), **s.key()}
        (tmp / META).write_text(json.dumps(meta, indent=1))
        os.chmod(tmp, 0o755)
        if out.exists():
            shutil.rmtree(out)
        os.replace(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return out


def load_converted(
    path: str | Path, device: str | torch.device = "cpu", expect: SpikeSettings | None = None
) -> NavilaVLA:
    """A VLA saved by :func:`save_converted` (the spiking modules rebuilt from the allow-listed classes).

    ``expect``: the run's settings; they must be the ones the directory was converted with (calibration data
    aside), because the run's params are what the report labels its row by (``agent.spiking=false`` on a
    converted directory would put a SpikeVLA in the ANN row)."""
    from spikevla_cli.snn import io as snn_io
    from spikevla_cli.vla.model import NavilaVLA

    path = Path(path)
    try:
        meta = json.loads((path / META).read_text())
    except (OSError, ValueError) as e:
        raise SpikevlaError(f"agent.checkpoint={path}: no readable {META} ({type(e).__name__})") from None
    if expect is not None:
        _check_settings(path, meta, expect)
    vla = NavilaVLA.from_pretrained(path / "vla", device=device)
    if "vision" in meta.get("modules", []):
        vla.vision = SpikingTower(snn_io.load(path / "tower", device=device), int(meta["timesteps"]))
    if "llm" in meta.get("modules", []):
        vla.llm = snn_io.load_spike_l(path / "llm", vla.llm)
    return vla.eval()


def _check_settings(path: Path, meta: dict, s: SpikeSettings) -> None:
    want = s.key()
    if list(meta.get("modules", [])) != want["modules"] or not want["modules"]:
        mods = ",".join(meta.get("modules", []))
        raise SpikevlaError(
            f"agent.checkpoint={path}: converted by spikevla convert target=vla with modules [{mods}], "
            f"T={meta.get('timesteps')}; run it with agent.spiking=true 'agent.modules=[{mods}]' "
            f"agent.timesteps={meta.get('timesteps')} (the run's params label its report row)"
        )
    for key in ("timesteps", "quant", "spike_l", "spike_v"):
        have, need = meta.get(key), want[key]
        if isinstance(need, dict):
            diff = [k for k in need if k in (have or {}) and have[k] != need[k]]
            if diff:
                raise SpikevlaError(
                    f"agent.checkpoint={path}: converted with {key}.{diff[0]}={have[diff[0]]}, "
                    f"but this run sets agent.{key}.{diff[0]}={need[diff[0]]}"
                )
        elif have != need:
            raise SpikevlaError(
                f"agent.checkpoint={path}: converted with {key}={have}, this run sets agent.{key}={need}"
            )


def cache_key(checkpoint: Path, s: SpikeSettings) -> str:
    """Hash of the checkpoint's files (path, size, mtime) and every conversion setting."""
    files = sorted(
        (str(p.relative_to(checkpoint)), p.stat().st_size, p.stat().st_mtime_ns)
        for p in checkpoint.rglob("*")
        if p.is_file()
    )
    blob = json.dumps(
        {"v": FORMAT, "root": str(checkpoint.resolve()), "files": files, **s.key()}, sort_keys=True
    )
    return hashlib.sha256(blob.encode()).hexdigest()[:16]


def prepare(
    checkpoint: Path, s: SpikeSettings, device: str | torch.device, cache_dir: str | None = None,
    eval_split: str | None = None,
) -> NavilaVLA:  # fmt: skip
    """The VLA to evaluate: the ANN, its INT4 baseline, or SpikeVLA (loaded from the cache when present)."""
    from spikevla_cli.vla.model import NavilaVLA

    if s.spiking and cache_dir:
        hit = Path(cache_dir).expanduser() / cache_key(checkpoint, s)
        if (hit / META).is_file():
            return load_converted(hit, device)
    vla = NavilaVLA.from_pretrained(checkpoint, device=device)
    if not s.active:
        return vla
    vla = convert_vla(vla, s, calibration_samples(vla, s.calibration, eval_split))
    if s.spiking and cache_dir:
        save_converted(vla, s, checkpoint, hit)
    return vla
