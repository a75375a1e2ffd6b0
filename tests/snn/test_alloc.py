"""keep_freed_memory: a freed 40 MB activation is reused instead of page-faulted in anew (glibc/Linux only).

Each case runs in a fresh interpreter: the malloc settings are process-wide and c10 reads
THP_MEM_ALLOC_ENABLE once.
"""

import os
import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="glibc malloc settings")

# Allocate, touch and free a 40 MB tensor (above glibc's 32 MiB mmap ceiling) three times; print the minor
# page faults of the last round.
_PROBE = """
import resource, sys, torch
from spikevla_cli.snn.alloc import keep_freed_memory
assert keep_freed_memory(mmap={mmap}, huge_pages={huge})
for _ in range(3):
    before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
    x = torch.empty(10 * 2**20).fill_(1.0)
    faults = resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before
    del x
print(faults)
"""
PAGES_4K = 40 * 2**20 // 4096  # 10,240 faults for a block faulted in 4 KiB at a time


def _faults(mmap: bool, huge: bool) -> int:
    env = {k: v for k, v in os.environ.items() if k != "THP_MEM_ALLOC_ENABLE"}
    out = subprocess.run(
        [sys.executable, "-c", _PROBE.format(mmap=mmap, huge=huge)],
        capture_output=True, text=True, check=True, env=env, cwd=Path(__file__).resolve().parents[2],
    )  # fmt: skip
    return int(out.stdout.split()[-1])


def _thp_madvise_allowed() -> bool:
    p = Path("/sys/kernel/mm/transparent_hugepage/enabled")
    return p.exists() and "[never]" not in p.read_text()


def test_large_freed_blocks_are_reused_without_page_faults():
    # the defaults: the freed heap block is reused (0 faults), or, where the heap's layout makes glibc map it
    # after all, it faults in 2 MiB at a time (~530; seen in one CI run): never page by page
    assert _faults(mmap=False, huge=True) < PAGES_4K // 10
    assert _faults(mmap=True, huge=False) > PAGES_4K * 0.9  # mapped anew and faulted in page by page
    # Heap only without the 2 MiB requests is not asserted: whether a 64-byte-aligned request of the freed
    # block's size fits it depends on what else sits on the heap (here it mostly did not: 10,240 faults).


@pytest.mark.skipif(not _thp_madvise_allowed(), reason="transparent huge pages disabled in this kernel")
def test_huge_pages_fault_mapped_blocks_in_2mib_at_a_time():
    # 2 MiB faults inside the block, 4 KiB ones at its unaligned ends: ~530 here instead of 10,240
    assert _faults(mmap=True, huge=True) < PAGES_4K // 10


def test_a_user_setting_of_the_huge_page_switch_is_kept(monkeypatch):
    from spikevla_cli.snn import alloc

    monkeypatch.setenv("THP_MEM_ALLOC_ENABLE", "0")
    alloc.keep_freed_memory()
    assert os.environ["THP_MEM_ALLOC_ENABLE"] == "0"
    monkeypatch.delenv("THP_MEM_ALLOC_ENABLE")
    alloc.keep_freed_memory()
    assert os.environ["THP_MEM_ALLOC_ENABLE"] == "1"
