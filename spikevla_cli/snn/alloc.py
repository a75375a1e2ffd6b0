"""Keep freed CPU memory in the process (glibc malloc), so large activations are not page-faulted in anew.

The spiking model allocates (T+1)-slot activations of tens of MB per layer. With glibc's defaults, blocks above
the mmap threshold are returned to the OS on free and every new one is zero-filled page by page on first touch;
in a VM each of those page faults is expensive (measured here: the SNN forward 1.4x slower, the ANN 1.3x).
Raising the mmap/trim thresholds lets malloc reuse the freed blocks. Process-wide; a no-op off glibc.
"""

from __future__ import annotations

import ctypes
import ctypes.util

_M_TRIM_THRESHOLD, _M_MMAP_THRESHOLD = -1, -3
_MMAP_MAX = 32 * 2**20  # glibc's upper limit for M_MMAP_THRESHOLD on 64-bit (HEAP_MAX_SIZE / 2)
_done = False


def keep_freed_memory(trim_bytes: int = 2**30) -> bool:
    """Set glibc's M_MMAP_THRESHOLD to 32 MiB and M_TRIM_THRESHOLD to ``trim_bytes``; True if applied."""
    global _done
    if _done:
        return True
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        ok = (
            libc.mallopt(_M_MMAP_THRESHOLD, _MMAP_MAX) == 1
            and libc.mallopt(_M_TRIM_THRESHOLD, trim_bytes) == 1
        )
    except (OSError, AttributeError):
        return False
    _done = ok
    return ok
