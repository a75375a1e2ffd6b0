"""SR of two evaluations on the same episodes and McNemar's exact paired p-value (the instruction ablation),
plus Wilcoxon signed-rank p-values of the per-episode nDTW and NE (behaviour changes without successes), and of
``oracle_agreement`` where both files have it.

python scripts/vla_paired_test.py outputs/eval_vla/episodes.jsonl outputs/eval_vla_shuffled/episodes.jsonl
python scripts/vla_paired_test.py --table "ANN=<ann>/episodes.jsonl" "SpikeVLA T=16=<run>/episodes.jsonl" ...

Two files: one JSON line. ``--table``: the first file is the reference (the ANN); one markdown row per file
(``label=path``) with its means, energy per episode and its ratio to the reference's (per episode and per step:
the mean over episodes of row J/step / reference J/step), ACE, firing rates, the episodes whose whole action
sequence equals the reference's, and the paired tests against the reference (docs/spike_l.md's tab:vlt table).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from spikevla_cli.errors import SpikevlaError  # noqa: E402
from spikevla_cli.vla.evaluate.stats import paired_metric_test, paired_sr_test  # noqa: E402

COLUMNS = "| row | NE | OS | SR | SPL | nDTW | Mem (MB) | Energy (J/ep) | × ANN | J/step × ANN | ACE (1e9/ep) | " \
          "FR vision | FR language | same actions | SR p vs ANN | NE p | nDTW p |"  # fmt: skip


def paired(a: str, b: str) -> dict[str, float]:
    ra, rb = _records(a), _records(b)  # each file read once, for every test
    out = paired_sr_test(*({e: float(r["success"]) for e, r in x.items()} for x in (ra, rb)))
    keys = ["ndtw", "ne"]
    # oracle_agreement: only in evaluations written since it was logged (older ones: scripts/vln_agreement.py)
    if all("oracle_agreement" in r for r in (*ra.values(), *rb.values())):
        keys.append("oracle_agreement")
    for key in keys:
        m = paired_metric_test(*({e: float(r[key]) for e, r in x.items()} for x in (ra, rb)))
        out.update({f"{key}_a": m["mean_a"], f"{key}_b": m["mean_b"], f"{key}_p_value": m["p_value"]})
    return out


def _records(path: str) -> dict[str, dict]:
    try:
        return {str(r["episode_id"]): r for r in map(json.loads, Path(path).read_text().splitlines()) if r}
    except (OSError, json.JSONDecodeError, KeyError) as e:
        raise SpikevlaError(f"{path}: not an episodes.jsonl of spikevla eval ({e})") from None


def table_row(label: str, path: str, ref: str) -> str:
    """One markdown row of ``path`` against the reference evaluation ``ref`` on their common episodes."""
    rows, base = _records(path), _records(ref)
    ids = sorted(set(rows) & set(base))
    mean = lambda k, d=rows: sum(float(d[i][k]) for i in ids) / len(ids)  # noqa: E731
    fr = lambda k: f"{mean(k):.3f}" if k in rows[ids[0]] else "-"  # noqa: E731
    per_step = sum(
        (rows[i]["energy_j"] / rows[i]["steps"]) / (base[i]["energy_j"] / base[i]["steps"]) for i in ids
    )
    same = sum(rows[i]["actions"] == base[i]["actions"] for i in ids)
    t = paired(path, ref)
    cells = [label, f"{mean('ne'):.2f}", f"{mean('oracle_success'):.3f}", f"{mean('success'):.3f}",
             f"{mean('spl'):.3f}", f"{mean('ndtw'):.3f}", f"{mean('mem_mb'):.2f}", f"{mean('energy_j'):.4f}",
             f"{mean('energy_j') / mean('energy_j', base):.2f}", f"{per_step / len(ids):.2f}",
             f"{mean('ace') / 1e9:.0f}", fr("firing_rate/vision"), fr("firing_rate/language"), str(same),
             f"{t['p_value']:.2g} ({t['only_a']:.0f} vs {t['only_b']:.0f})", f"{t['ne_p_value']:.2g}",
             f"{t['ndtw_p_value']:.2g}"]  # fmt: skip
    return "| " + " | ".join(cells) + " |"


if __name__ == "__main__":
    args = sys.argv[1:]
    try:
        if args[:1] == ["--table"] and len(args) >= 2:
            pairs = [a.rsplit("=", 1) if "=" in a else [Path(a).parent.name, a] for a in args[1:]]
            print(COLUMNS + "\n|---|" + "---:|" * (COLUMNS.count("|") - 2))
            for label, path in pairs:
                print(table_row(label, path, pairs[0][1]))
        elif len(args) == 2:
            print(json.dumps(paired(args[0], args[1])))
        else:
            sys.exit(__doc__)
    except SpikevlaError as e:
        sys.exit(f"vla_paired_test: error: {e}")
