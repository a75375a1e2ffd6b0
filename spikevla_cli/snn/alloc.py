"""Keep freed CPU memory in the process and back large tensors with huge pages, so that the spiking model's
large activations are not page-faulted in anew on every forward.

The spiking model allocates (T+1)-slot activations of tens of MB per layer. With glibc's defaults, blocks above
the mmap threshold are returned to the OS on free and every new one is zero-filled page by page on first touch;
in a VM each of those page faults is expensive (measured here: the SNN forward 1.4x slower, the ANN 1.3x).
Three process-wide settings, all no-ops off glibc/Linux:
- M_MMAP_THRESHOLD = 32 MiB (glibc's ceiling) and M_TRIM_THRESHOLD: freed blocks below 32 MiB are reused.
- ``mmap=False`` (M_MMAP_MAX = 0): blocks above 32 MiB come from the heap too, so they are reused as well. At 224 px
  the attention maps of a batch of 8 over T+1 = 9 slots are 34 MB and the MLP's activations 44 MB: just above
  the ceiling, so each of them was mapped, faulted in 4 KiB at a time and unmapped on every forward.
- ``huge_pages=True``: PyTorch's own switch ``THP_MEM_ALLOC_ENABLE=1``: c10's CPU allocator requests blocks of
  >= 2 MiB with 2 MiB alignment and madvises them MADV_HUGEPAGE, so a block that is faulted in costs one fault
  per 2 MiB instead of 512 (where the kernel allows madvise'd transparent huge pages). The aligned requests are
  also what lets glibc hand a freed block back reliably: with c10's usual 64-byte alignment a request of the
  freed block's size mostly did not fit it and the heap grew instead, faulting the new pages in (measured on
  a 40 MB block; tests/snn/test_alloc.py checks that the defaults never fault page by page). c10 reads the
  variable once, at the process's first tensor, so this must run before any tensor is made (``spikevla
  convert`` sets it in cli.py, before torch loads). A value the user set is left as it is.
docs/convert.md "Performance" has the measurements behind each setting.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os

_M_TRIM_THRESHOLD, _M_MMAP_MAX, _M_MMAP_THRESHOLD = -1, -4, -3
_MMAP_CEILING = 32 * 2**20  # glibc's upper limit for M_MMAP_THRESHOLD on 64-bit (HEAP_MAX_SIZE / 2)
_done: set[str] = set()


def request_huge_pages() -> None:
    """c10's huge-page switch (above), unless the user set it; takes effect only before the first tensor.
    Imports nothing heavy, so ``cli.py`` calls it before torch loads."""
    os.environ.setdefault("THP_MEM_ALLOC_ENABLE", "1")


def keep_freed_memory(trim_bytes: int = 2**30, mmap: bool = False, huge_pages: bool = True) -> bool:
    """Apply the settings above (once per process); True if glibc accepted its part."""
    if huge_pages:
        request_huge_pages()
    key = f"{trim_bytes}/{mmap}"
    if key in _done:
        return True
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        ok = (
            libc.mallopt(_M_MMAP_THRESHOLD, _MMAP_CEILING) == 1
            and libc.mallopt(_M_TRIM_THRESHOLD, trim_bytes) == 1
            and (mmap or libc.mallopt(_M_MMAP_MAX, 0) == 1)
        )
    except (OSError, AttributeError):
        return False
    if ok:
        _done.add(key)
    return ok
