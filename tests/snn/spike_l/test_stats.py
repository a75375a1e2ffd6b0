"""Operation accounting of Spike-L and its ANN: exact MAC counts, steps per channel, energy, memory."""

from spikevla_cli.energy import dense_macs
from spikevla_cli.snn.spike_l import SpikeLConfig, ann_layer_stats, convert_llm, energy, memory_mb, recording
from tests.snn.spike_l.conftest import batches


def test_ann_accounting_matches_flop_counter(llama):
    x = batches(1)[0]
    stats = {s.name: s.dense_macs for s in ann_layer_stats(llama, x)}
    flop_counted = dense_macs(llama, input_ids=x["input_ids"]) / x["input_ids"].shape[0]
    assert stats["block_linears"] + stats["attention_products"] + stats["lm_head"] == flop_counted


def test_spiking_units_cover_every_ann_linear_mac_and_steps_per_channel_are_exact(llama):
    cfg = SpikeLConfig(timesteps=16, merge_window=4, salient_fraction=0.25, allocation="shared")
    snn = convert_llm(llama, batches(), cfg)
    x = batches(1, seed=5)[0]
    with recording(snn) as rec:
        snn(**x)
    stats = rec.layer_stats()
    ann = {s.name: s.dense_macs for s in ann_layer_stats(llama, x)}
    assert sum(s.dense_macs for s in stats if s.kind == "spike_linear") == ann["block_linears"]
    dense = {s.name: s.dense_macs for s in stats if s.kind == "dense"}
    assert dense["attention_products"] == ann["attention_products"] and dense["lm_head"] == ann["lm_head"]
    # k = round(0.25 C) channels get T' = 4 merged steps, the rest one: (C - k + 4 k) / C per block
    units = [u for _, u in rec.units[:4]]
    num = sum(u.stats["tokens"] * (u.in_features + 3 * round(0.25 * u.in_features)) for u in units)
    den = sum(u.stats["tokens"] * u.in_features for u in units)
    block0 = rec.block_stats()[0]
    assert abs(block0["mean_steps"] - num / den) < 1e-12
    assert 0 < block0["firing_rate"] <= 1 and 0 < block0["fine_spike_rate"] < 1


def test_spiking_energy_is_below_the_ann_and_mostly_additions(llama):
    snn = convert_llm(llama, batches(), SpikeLConfig())
    x = batches(1, seed=5)[0]
    with recording(snn) as rec:
        snn(**x)
    e_snn = energy(rec.layer_stats())
    e_ann = energy(ann_layer_stats(llama, x))
    assert e_snn["energy_j"] < e_ann["energy_j"]
    assert e_ann["addition_fraction"] == 0.0 and 0.5 < e_snn["addition_fraction"] < 1.0
    # per-sequence counts do not depend on how many sequences were recorded
    with recording(snn) as rec2:
        snn(**x)
        snn(**x)
    assert abs(energy(rec2.layer_stats())["energy_j"] - e_snn["energy_j"]) < 1e-15


def test_memory_counts_weight_bits(llama):
    fp = convert_llm(llama, batches(1), SpikeLConfig(weight_bits=None))
    w4 = convert_llm(llama, batches(1), SpikeLConfig(weight_bits=4))
    block_weights = sum(p.numel() for b in llama.model.layers for n, p in b.named_parameters() if "proj" in n)
    saved = block_weights * (32 - 4) / 8 / 2**20
    rows = sum(p.shape[0] for b in llama.model.layers for n, p in b.named_parameters() if "proj" in n)
    scales = rows * 32 / 8 / 2**20  # widths 64, 128 <= group 128: one 16-bit scale + min per row
    assert abs((memory_mb(fp) - memory_mb(w4)) - (saved - scales)) < 1e-6
    assert memory_mb(fp) > memory_mb(llama) - 1e-9  # + the salient masks (1 bit per channel and modality)
