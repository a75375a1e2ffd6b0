"""``spikevla convert``: convert the vision tower to Spike-V, measure feature error, firing rates, energy vs T.

``target=vla``: SpikeVLA from a fine-tuned VLA (``agent.checkpoint``): Spike-V on its tower, Spike-L on its LLM
(``agent.modules``, ``agent.timesteps``, ``spike_l.*`` / ``agent.spike_l.*``), calibrated on train episodes,
compared with the ANN on held-out train prompts and saved as artifact ``spike_vla`` and into ``agent.cache_dir``,
where ``spikevla eval ... agent.spiking=true`` of the same checkpoint and settings finds it (:func:`run_vla`).

Life cycle: build the tower and the disjoint calibration/evaluation images -> calibrate thresholds and convert
(snn/converter.py) -> run the ANN and ONE causal spiking run at T_max = max(snn.timesteps) per evaluation batch
(decoded outputs and per-step SOPs for every T <= T_max come out of it) -> log per-T metrics (step=T), the
one-off ANN/memory metrics and the artifacts (layer_stats.csv, ann2snn_table.md, mse_energy_vs_T.png, model).
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from pathlib import Path

import torch
from omegaconf import DictConfig, OmegaConf
from torch import nn
from tqdm.auto import tqdm

from spikevla_cli.energy import CostPreset, LayerStat, ann_energy, dense_macs, load_preset, memory_mb
from spikevla_cli.errors import SpikevlaError
from spikevla_cli.models import images
from spikevla_cli.models.vision import build_vision_model, final_features, image_size_of, model_inputs
from spikevla_cli.runtime import resolve_device
from spikevla_cli.snn import io as snn_io
from spikevla_cli.snn import report
from spikevla_cli.snn.alloc import keep_freed_memory
from spikevla_cli.snn.converter import ConversionConfig, convert
from spikevla_cli.snn.model import SpikingModel
from spikevla_cli.tracking import TrackedRun


def timesteps_of(cfg: DictConfig) -> list[int]:
    """``snn.timesteps`` as a sorted list of distinct positive ints (SpikevlaError otherwise)."""
    raw = cfg.snn.timesteps
    values = list(raw) if OmegaConf.is_list(raw) or isinstance(raw, (list, tuple)) else [raw]
    try:
        steps = sorted({int(v) for v in values})
    except (TypeError, ValueError):
        raise SpikevlaError(f"snn.timesteps={raw}: expected a list of positive integers") from None
    if not steps or steps[0] <= 0:
        raise SpikevlaError(f"snn.timesteps={raw}: every T must be a positive integer")
    return steps


def conversion_config(cfg: DictConfig, steps: list[int]) -> ConversionConfig:
    """ConversionConfig from the ``snn`` and ``calibration`` groups (validated: bad values name their key)."""
    s, c = cfg.snn, cfg.calibration
    if int(c.num_images) <= 0:
        raise SpikevlaError(f"calibration.num_images={c.num_images}: need at least one image")
    return ConversionConfig(
        timesteps=max(steps),
        num_levels=int(s.num_levels),
        threshold_scale=float(s.threshold_scale),
        percentile=float(s.percentile),
        granularity=str(c.granularity),
        max_samples=int(c.max_samples),
        product_mode=str(s.product_mode),
        quantizer=str(s.quantizer),
        allow_unconverted=[str(a) for a in s.allow_unconverted],
    ).validate()


def load_images(cfg: DictConfig, size: int) -> tuple[torch.Tensor, torch.Tensor]:
    """(calibration, evaluation) images, (N, 3, S, S), from the ``data`` group."""
    d, n_cal, seed = cfg.data, int(cfg.calibration.num_images), int(cfg.seed)
    if d.name == "embedded":
        cal = images.embedded_split(
            d.calibration_photos, n_cal, size, d.crop_scale, seed, "calibration.num_images"
        )
        ev = images.embedded_split(d.eval_photos, int(d.num_eval_images), size, d.crop_scale, seed + 1,
                                   "data.num_eval_images")  # fmt: skip
        return cal, ev
    if not d.get("root"):
        raise SpikevlaError(f"data.root={d.get('root')}: set data.root=/path/to/images for data={d.name}")
    return images.folder_split(d.root, n_cal, int(d.num_eval_images), size, seed)


class _DeviceBatches(Sequence):
    """Model-input dicts kept on the CPU, moved to ``device`` one batch at a time (ImageNet-size sets)."""

    def __init__(self, batches: list[dict], device: torch.device) -> None:
        self.batches, self.device = batches, device

    def __len__(self) -> int:
        return len(self.batches)

    def __getitem__(self, i: int | slice) -> _DeviceBatches | dict[str, torch.Tensor]:
        if isinstance(i, slice):
            return _DeviceBatches(self.batches[i], self.device)
        return {k: v.to(self.device) for k, v in self.batches[i].items()}


TARGETS = ("tower", "vla")


def run_vla(cfg: DictConfig, tracker: TrackedRun) -> dict[str, float]:
    """``target=vla``: convert, compare with the ANN on ``holdout_episodes`` train episodes after the calibration
    ones (never on the calibration prompts themselves), save, reload."""
    import copy

    from spikevla_cli.vla.evaluate.compare import compare, first_logits
    from spikevla_cli.vla.model import NavilaVLA
    from spikevla_cli.vla.spiking import convert as sp
    from spikevla_cli.vln.benchmark import resolve_path

    a = cfg.agent
    plain = OmegaConf.to_container(a, resolve=True)
    s = sp.settings(True, plain["modules"], plain["timesteps"], plain.get("spike_l"), plain.get("spike_v"),
                    plain.get("quant"), plain.get("calibration"),
                    base_spike_l=OmegaConf.to_container(cfg.spike_l, resolve=True), spike_l_key="spike_l")  # fmt: skip
    path = resolve_path(str(a.checkpoint))
    if not path.is_dir():
        raise SpikevlaError(f"agent.checkpoint={a.checkpoint}: no such directory")
    torch.set_num_threads(int(a.get("torch_threads") or torch.get_num_threads()))
    ann = NavilaVLA.from_pretrained(path, device=resolve_device(cfg.device))
    holdout = int(cfg.holdout_episodes)
    samples = sp.calibration_samples(ann, s.calibration, str(a.split), extra=holdout)
    n_cal = int(s.calibration.get("episodes", 8))  # calibration_samples' own default
    cal, held = [x for x in samples if x["episode"] < n_cal], [x for x in samples if x["episode"] >= n_cal]
    if not held:  # the comparison would run on the calibration prompts and flatter the SpikeVLA
        raise SpikevlaError(
            f"holdout_episodes={holdout}: the calibration split has no episodes left after the "
            f"agent.calibration.episodes={n_cal} calibration ones (lower agent.calibration.episodes)"
        )
    t0 = time.perf_counter()
    vla = sp.convert_vla(copy.deepcopy(ann), s, cal)
    metrics = {"calibration_s": time.perf_counter() - t0, "calibration_prompts": float(len(cal))}
    out = sp.save_converted(vla, s, path, Path(tracker.output_dir) / "spike_vla")
    # evals of this checkpoint with these settings (agent.spiking=true) load it from agent.cache_dir
    if a.get("cache_dir"):
        cached = sp.save_converted(vla, s, path, Path(str(a.cache_dir)).expanduser() / sp.cache_key(path, s))
        print(f"SpikeVLA cached for spikevla eval ... agent.spiking=true: {cached}")
    again = sp.load_converted(out, ann.device)
    probe = held[0]
    metrics["reload_max_abs_diff"] = float(
        (first_logits(vla, probe) - first_logits(again, probe)).abs().max()
    )
    metrics.update(
        compare(ann, vla, held, float(a.e_mac_pj), float(a.e_ac_pj), a.get("mac_bits"), a.get("ac_bits"))
    )
    tracker.log_metrics(metrics)
    tracker.log_artifact(out, "spike_vla")
    print(f"SpikeVLA ({'+'.join(s.modules)}, T={s.timesteps}) saved to {out}: " + ", ".join(
        f"{k}={v:.4g}" for k, v in metrics.items()))  # fmt: skip
    return metrics


def run(cfg: DictConfig, tracker: TrackedRun) -> dict[str, float]:
    """Convert, evaluate every T in ``snn.timesteps``, log metrics and artifacts; returns headline metrics."""
    target = str(cfg.get("target", "tower"))
    if target not in TARGETS:
        raise SpikevlaError(f"target={target}: expected one of {', '.join(TARGETS)}")
    if target == "vla":
        return run_vla(cfg, tracker)
    steps = timesteps_of(cfg)
    conv_cfg = conversion_config(cfg, steps)
    keep_freed_memory()  # CPU: reuse freed activation blocks instead of page-faulting new ones
    device = resolve_device(cfg.device)
    preset = load_preset(cfg.energy)
    progress = bool(cfg.get("progress", True))

    ann = build_vision_model(cfg.model, seed=int(cfg.seed)).to(device)
    cal, ev = load_images(cfg, image_size_of(ann))

    def batches(x: torch.Tensor, size: int) -> _DeviceBatches:
        return _DeviceBatches([model_inputs(ann, b) for b in x.split(size)], device)

    cal_batches, ev_batches = (
        batches(cal, int(cfg.calibration.batch_size)),
        batches(ev, int(cfg.data.batch_size)),
    )
    t0 = time.perf_counter()
    snn = convert(ann, cal_batches, conv_cfg, progress=progress, seed=int(cfg.seed))
    calib_s = time.perf_counter() - t0
    if device.type == "cuda":
        torch.cuda.reset_peak_memory_stats(device)

    err = report.FeatureError()
    snn.reset_stats()
    t_max = max(steps)
    for batch in tqdm(ev_batches, desc=f"T sweep (one causal run to T={t_max})", disable=not progress):
        with torch.no_grad():
            a = final_features(ann(**batch)).float()
        sim = snn.simulate(**batch, timesteps=t_max, record=True)
        err.count(a)
        for t in steps:
            err.add(t, final_features(sim.decoded(t)).float(), a)
    stats_by_t = {t: snn.layer_stats(t) for t in range(1, t_max + 1)}
    rows = report.rows_by_t(steps, stats_by_t, err, preset)
    for r in rows:
        tracker.log_metrics({k: v for k, v in r.items() if k != "T"}, step=int(r["T"]))

    one = {k: v[:1] for k, v in ev_batches[0].items()}
    ann_macs = dense_macs(ann, **one)
    ann_est = ann_energy(ann_macs, preset)
    state_mb = snn.state_numel(one) * 4 / 2**20  # fp32 neuron/unit state of one image
    once = {
        "ann_energy_j": ann_est.energy_j,
        "ann_ace": ann_est.ace,
        "mem_mb": memory_mb(snn.model) + state_mb,
        "ann_mem_mb": memory_mb(ann),
        "calibration_s": calib_s,
        "ann_macs": float(ann_macs),
        "snn_dense_macs": float(sum(s.dense_macs for s in stats_by_t[t_max])),
    }
    if device.type == "cuda":
        once["peak_cuda_mem_mb"] = torch.cuda.max_memory_allocated(device) / 2**20
    tracker.log_metrics(once)
    _write_artifacts(cfg, tracker, snn, ann, rows, steps, stats_by_t, preset, once)
    last = rows[-1]
    return {
        "mse": last["mse"],
        "energy_j": last["energy_j"],
        **{k: once[k] for k in ("ann_energy_j", "mem_mb")},
    }


def _write_artifacts(
    cfg: DictConfig,
    tracker: TrackedRun,
    snn: SpikingModel,
    ann: nn.Module,
    rows: list[dict[str, float]],
    steps: Sequence[int],
    stats_by_t: dict[int, list[LayerStat]],
    preset: CostPreset,
    once: dict[str, float],
) -> None:
    out = Path(tracker.output_dir)
    out.mkdir(parents=True, exist_ok=True)
    report.write_layer_csv(out / "layer_stats.csv", steps, stats_by_t, preset)
    table = report.ann2snn_table(rows)
    header = (
        f"Spike-V conversion of `{cfg.model.name}` on data=`{cfg.data.name}` (percentile {cfg.snn.percentile}, "
        f"{cfg.calibration.granularity}); ANN energy {once['ann_energy_j']:.4g} J/image.\n\n"
    )
    (out / "ann2snn_table.md").write_text(header + table)
    fig = report.plot_mse_energy(rows, once["ann_energy_j"])
    fig.savefig(out / "mse_energy_vs_T.png", dpi=120)
    import matplotlib.pyplot as plt

    plt.close(fig)
    for name in ("layer_stats.csv", "ann2snn_table.md", "mse_energy_vs_T.png"):
        tracker.log_artifact(out / name)
    if cfg.get("save_model", True):
        tracker.log_artifact(snn_io.save(snn, out / "snn_model", ann=ann), "snn_model")
    print(header + table, end="")
