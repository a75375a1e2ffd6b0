"""SR of two evaluations on the same episodes and McNemar's exact paired p-value (the instruction ablation),
plus Wilcoxon signed-rank p-values of the per-episode nDTW and NE (behaviour changes without successes).

python scripts/vla_paired_test.py outputs/eval_vla/episodes.jsonl outputs/eval_vla_shuffled/episodes.jsonl
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from spikevla_cli.errors import SpikevlaError  # noqa: E402
from spikevla_cli.vla.evaluate.stats import paired_metric_test, paired_sr_test, read_success  # noqa: E402

if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    try:
        a, b = sys.argv[1], sys.argv[2]
        out = paired_sr_test(read_success(a), read_success(b))
        for key in ("ndtw", "ne"):
            m = paired_metric_test(read_success(a, key), read_success(b, key))
            out.update({f"{key}_a": m["mean_a"], f"{key}_b": m["mean_b"], f"{key}_p_value": m["p_value"]})
        print(json.dumps(out))
    except SpikevlaError as e:
        sys.exit(f"vla_paired_test: error: {e}")
