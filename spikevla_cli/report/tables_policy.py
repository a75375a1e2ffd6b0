"""Spike-V and Spike-A tables: tab:ann2sn (convert), tab:table4 (eval go2), tab:table6 and the T/P/actor/critic
ablations (train-policy sweeps).

Ablation rows come from one ``spikevla train-policy -m`` sweep per table: the latest sweep parent whose children
differ in the table's parameter (or runs tagged ``spikevla.table=<table>``), one row per value. Tracking errors,
energy and memory of a training run are its own metrics when it logged them (``lin_vel_error`` or
``eval/lin_vel_error``, ...), else those of the latest ``spikevla eval go2`` run of a checkpoint inside its output
dir (``checkpoint=<its output dir>/checkpoints/last.pt``).
"""

from __future__ import annotations

import os
from dataclasses import replace

from spikevla_cli.report.model import Col, Reason, Row, Table, empty, fill, paper_rows
from spikevla_cli.report.runs import Run, RunStore

TRAIN, EVAL_GO2, CONVERT = "train-policy", "eval go2", "convert"
R = "Resource Efficiency"


def _m(key: str, header: str, tex: str, metrics: tuple[str, ...], scale: float = 1.0, group: str = "") -> Col:
    return Col(key, header, tex, metrics, scale, 2, group)


LIN = _m("lin_vel_error", "Lin. vel. err ↓", r"Linear Vel. $\downarrow$", ("lin_vel_error", "eval/lin_vel_error"),
         group="Tracking Error")  # fmt: skip
ANG = _m("ang_vel_error", "Ang. vel. err ↓", r"Angular Vel. $\downarrow$", ("ang_vel_error", "eval/ang_vel_error"),
         group="Tracking Error")  # fmt: skip
MEM = _m("mem_mb", "Mem(MB) ↓", r"Mem(MB) $\downarrow$", ("mem_mb", "eval/mem_mb"), group=R)
ENG = _m("energy_uj", "Eng(µJ) ↓", r"Eng(\textmu J) $\downarrow$", ("energy_uj", "eval/energy_uj"), group=R)
ACE = _m("ace", "ACEs(1e6) ↓", r"ACEs($10^{6}$) $\downarrow$", ("ace", "eval/ace"), 1e-6, group=R)
CONFIG = [
    Col("timesteps", "T", "Time Step", group="Configuration"),
    Col("pop_dim", "P", "Pop. Dim", group="Configuration"),
    Col("actor_dims", "Actor", "Actor Dim.", group="Configuration"),
    Col("critic_dims", "Critic", "Critic Dim.", group="Configuration"),
]
ABLATIONS = {  # table key -> (swept param, title)
    "action_ablation_T": ("policy.timesteps", "tab:action_ablation_T: Spike-A time step T"),
    "action_ablation_P": ("policy.pop_dim", "tab:action_ablation_P: population size P"),
    "action_ablation_A": ("policy.actor_dims", "tab:action_ablation_A: actor network dimensions"),
    "action_ablation_C": ("policy.critic_dims", "tab:action_ablation_C: critic network dimensions"),
    "table6": ("policy.kernel", "tab:table6: population encoder kernels"),
}
PRESETS = {"action_ablation_T": "T", "action_ablation_P": "P", "action_ablation_A": "actor",
           "action_ablation_C": "critic", "table6": "kernels"}  # table key -> conf/experiment/paper_spike_a_<preset>  # fmt: skip


def ann2sn(store: RunStore) -> Table:
    """MSE / IFR / AFR / energy per T of the latest convert run (preferring one tagged ``table=ann2sn``)."""
    cols = [
        Col("mse", "MSE", "MSE", ("mse",), digits=4),
        Col("ifr", "IFR", "IFR", ("ifr",), digits=4),
        Col("afr", "AFR", "AFR", ("afr",), digits=4),
        Col("energy_j", "Energy (J)", "Energy (J)", ("energy_j",), digits=4),
    ]
    prows, source = paper_rows("ann2sn")
    table = Table("ann2sn", "tab:ann2sn", "tab:ann2sn: Spike-V final-layer features vs the ANN, per T",
                  "T", cols, paper_rows=prows, paper_source=source)  # fmt: skip
    runs = [r for r in store.select(CONVERT) if r.metric("mse") is not None]
    runs.sort(key=lambda r: r.tags.get("spikevla.table") != "ann2sn")  # stable: tagged first, then newest
    if not runs:
        table.rows = [Row(r.label, empty(cols, "no convert run: `spikevla convert`")) for r in prows]
        return table
    run = runs[0]
    hist = {c.key: dict(store.history(run, c.metrics[0])) for c in cols}
    for t in sorted(hist["mse"]):
        table.rows.append(
            Row(str(t), {c.key: hist[c.key].get(t, Reason("not logged")) for c in cols}, run.run_id)
        )
    table.notes.append(
        f"Ours: model `{run.param('model.name', default='?')}` on data `{run.param('data.name', default='?')}`, "
        f"percentile {run.param('snn.percentile', default='?')}, ANN energy {run.metric('ann_energy_j') or 0:.4g} "
        f"J/image (run {run.run_id[:8]})."
    )
    return table


def eval_of(store: RunStore, train: Run) -> Run:
    """``train`` with the metrics of the latest eval go2 run of one of its checkpoints merged under its own."""
    out_dir = train.tags.get("spikevla.output_dir")
    if out_dir:
        for ev in store.select(EVAL_GO2):
            ckpt = os.path.abspath(ev.param("checkpoint", default=""))
            if ckpt.startswith(os.path.abspath(out_dir) + os.sep):
                return replace(train, metrics={**ev.metrics, **train.metrics})
    return train


def table4(store: RunStore) -> Table:
    """Closed-loop tracking of each evaluated checkpoint, beside the standing-still reference."""
    cols = [LIN, ANG, MEM, ENG, ACE]
    prows, source = paper_rows("table4")
    table = Table("table4", "tab:table4", "tab:table4: closed-loop performance of the low-level policy",
                  "Method", cols, paper_rows=prows, paper_source=source)  # fmt: skip
    seen: dict[tuple, Run] = {}
    for r in store.select(EVAL_GO2):
        seen.setdefault((r.param("checkpoint"), r.param("eval.commands")), r)
    names = {"spike_a": "Spike-A", "ann": "ANN"}
    for (ckpt, commands), r in sorted(seen.items(), key=lambda kv: str(kv[0])):
        policy = names.get(r.tags.get("spikevla.policy", ""), r.tags.get("spikevla.policy", "?"))
        label = f"{policy} ({os.path.basename(str(ckpt))}, {commands})"
        table.rows.append(Row(label, fill(r, cols), r.run_id))
    if seen:
        ref = next(iter(store.select(EVAL_GO2)))
        cells = {LIN.key: ref.metric("standing_lin_vel_error"), ANG.key: ref.metric("standing_ang_vel_error")}
        cells = {k: (Reason("not logged") if v is None else v) for k, v in cells.items()}
        cells.update(empty([MEM, ENG, ACE], "n/a (no model)"))
        table.rows.append(Row(f"standing still (reference, {ref.param('eval.commands')})", cells, ref.run_id))
    else:
        why = "no eval go2 run: `spikevla eval go2 experiment=paper_table4`"
        table.rows = [Row(label, empty(cols, why)) for label in ("ANN", "Spike-A")]
    return table


def _sortable(value: str) -> tuple:
    try:
        return (0, float(value), value)
    except ValueError:
        return (1, 0.0, value)


def ablation_runs(store: RunStore, key: str) -> tuple[str, list[Run]]:
    """(swept param, the rows' runs: the latest per value) of ablation table ``key``."""
    param = ABLATIONS[key][0]
    tagged = [r for r in store.select(TRAIN) if r.tags.get("spikevla.table") == key]
    groups = [tagged] if tagged else []
    parents = sorted((r for r in store.runs if r.tags.get("spikevla.sweep") == "parent"),
                     key=lambda r: r.start_time, reverse=True)  # fmt: skip
    for p in parents:
        kids = [c for c in store.children(p.run_id) if c.stage == TRAIN]
        if len({c.param(param) for c in kids}) > 1:
            groups.append(kids)
    if not groups:
        return param, []
    latest: dict[str, Run] = {}
    for r in sorted(groups[0], key=lambda r: r.start_time, reverse=True):
        latest.setdefault(r.param(param, default="?"), r)
    return param, [latest[v] for v in sorted(latest, key=_sortable)]


def ablation(store: RunStore, key: str) -> Table:
    """tab:action_ablation_* / tab:table6 layout from the sweep over the table's parameter."""
    param, title = ABLATIONS[key]
    kernels = key == "table6"
    if kernels:
        cols = [Col("reward", "Rewards", "Rewards", ("train/final_mean_reward",)),
                Col("mel", "MEL ↑", r"MEL $\uparrow$", ("train/final_mean_episode_length",)), MEM, ENG, ACE]  # fmt: skip
    else:
        cols = [*CONFIG, LIN, ANG, MEM, ENG, ACE]
    prows, source = paper_rows(key)
    table = Table(key, f"tab:{key}", title, "Kernel" if kernels else "Model", cols,
                  paper_rows=prows, paper_source=source)  # fmt: skip
    _, runs = ablation_runs(store, key)
    if kernels:
        ann = [r for r in store.select(TRAIN, policy__name="ann")]
        runs = ann[:1] + [r for r in runs if r.param("policy.name") != "ann"]
    preset = f"spikevla train-policy -m experiment=paper_spike_a_{PRESETS[key]}"
    if not runs:
        why = f"no train-policy sweep over {param} (`{preset}`)"
        table.rows = [Row(r.label, {**empty(cols, why), **_config(r.cells)}) for r in prows]
        return table
    for r in runs:
        merged = eval_of(store, r)
        unevaluated = merged is r and r.metric(*LIN.metrics) is None
        cells = fill(merged, cols, "needs eval go2 of its checkpoint" if unevaluated else "not logged")
        cells.update(_config({k.split(".")[-1]: r.param(k) for k in (
            "policy.timesteps", "policy.pop_dim", "policy.actor_dims", "policy.critic_dims")}))  # fmt: skip
        short = {
            "policy.timesteps": "T",
            "policy.pop_dim": "P",
            "policy.actor_dims": "A",
            "policy.critic_dims": "C",
        }
        if r.param("policy.name") == "ann":
            label = "ANN"
        else:
            label = r.param("policy.kernel", default="?") if kernels else f"{short[param]}={r.param(param)}"
        table.rows.append(Row(label, cells, r.run_id))
    return table


def _config(values: dict) -> dict:
    return {
        k: str(values[k])
        for k in ("timesteps", "pop_dim", "actor_dims", "critic_dims")
        if values.get(k) is not None
    }


def build(store: RunStore) -> list[Table]:
    return [ann2sn(store), table4(store), *(ablation(store, k) for k in ABLATIONS)]
