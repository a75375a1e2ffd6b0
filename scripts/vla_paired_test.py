"""SR of two evaluations on the same episodes and McNemar's exact paired p-value (the instruction ablation).

python scripts/vla_paired_test.py outputs/eval_vla/episodes.jsonl outputs/eval_vla_shuffled/episodes.jsonl
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from spikevla_cli.errors import SpikevlaError  # noqa: E402
from spikevla_cli.vla.stats import paired_sr_test, read_success  # noqa: E402

if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    try:
        print(json.dumps(paired_sr_test(read_success(sys.argv[1]), read_success(sys.argv[2]))))
    except SpikevlaError as e:
        sys.exit(f"vla_paired_test: error: {e}")
