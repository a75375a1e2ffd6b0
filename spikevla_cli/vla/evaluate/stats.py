"""Paired comparison of two evaluations on the same episodes (the shuffled-instruction ablation).

Success is binary per episode, so the paired test is McNemar's exact test: of the discordant episodes
(``b`` = success only with the own instruction, ``c`` = only with the shuffled one), ``b ~ Binomial(b + c, 1/2)``
under H0; the two-sided p-value comes from ``scipy.stats.binomtest``. When few episodes succeed, SR cannot
show whether the instruction changes behaviour; :func:`paired_metric_test` compares a continuous per-episode
metric (nDTW, NE) with the Wilcoxon signed-rank test on the same episode pairs.
"""

from __future__ import annotations

import json
from pathlib import Path

from spikevla_cli.errors import SpikevlaError


def read_success(path: str | Path, key: str = "success") -> dict[str, float]:
    """``episode_id -> success`` (or another per-episode metric ``key``) from an evaluator ``episodes.jsonl``."""
    out = {}
    try:
        for line in Path(path).read_text().splitlines():
            if line.strip():
                rec = json.loads(line)
                out[str(rec["episode_id"])] = float(rec[key])
    except (OSError, json.JSONDecodeError, KeyError) as e:
        raise SpikevlaError(f"{path}: not an episodes.jsonl of spikevla eval ({e})") from None
    return out


def paired_sr_test(a: dict[str, float], b: dict[str, float]) -> dict[str, float]:
    """SRs of ``a`` and ``b`` on their common episodes and McNemar's exact two-sided p-value."""
    from scipy.stats import binomtest

    common = sorted(set(a) & set(b))
    if not common:
        raise SpikevlaError("paired test: the two evaluations share no episode")
    only_a = sum(1 for e in common if a[e] > 0.5 and b[e] <= 0.5)
    only_b = sum(1 for e in common if b[e] > 0.5 and a[e] <= 0.5)
    n = only_a + only_b
    p = binomtest(only_a, n, 0.5).pvalue if n else 1.0
    return {"episodes": float(len(common)), "sr_a": sum(a[e] > 0.5 for e in common) / len(common),
            "sr_b": sum(b[e] > 0.5 for e in common) / len(common), "only_a": float(only_a),
            "only_b": float(only_b), "p_value": float(p)}  # fmt: skip


def paired_metric_test(a: dict[str, float], b: dict[str, float]) -> dict[str, float]:
    """Means of a continuous metric on the common episodes and the Wilcoxon signed-rank two-sided p-value.

    Pairs where either value is not finite (NE of an agent that ended off the navigable graph) are dropped:
    ``episodes`` counts the pairs used.
    """
    import math

    from scipy.stats import wilcoxon

    common = sorted(e for e in set(a) & set(b) if math.isfinite(a[e]) and math.isfinite(b[e]))
    if not common:
        raise SpikevlaError("paired test: the two evaluations share no episode")
    d = [a[e] - b[e] for e in common]
    p = float(wilcoxon(d).pvalue) if any(abs(x) > 0 for x in d) else 1.0
    return {"episodes": float(len(common)), "mean_a": sum(a[e] for e in common) / len(common),
            "mean_b": sum(b[e] for e in common) / len(common), "p_value": p}  # fmt: skip
