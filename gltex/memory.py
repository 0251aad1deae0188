"""Process memory: give freed photo-sized buffers back to the operating system.

glibc's malloc serves a large block (a decoded photo, a depth buffer, a texture page:
megabytes each) with its own ``mmap`` at first, but each such free raises its "mmap
threshold" (up to 32 MiB on 64-bit), after which blocks of that size come from the heap
and stay in the process's resident set when freed. gltex frees many such blocks between
stages (each photo's buffers after visibility, the decoded photos once they are on the
GPU), so a run's peak resident set would hold every stage's buffers at once.
``return_freed_memory`` fixes the threshold at 1 MiB (every block above it is mapped and
unmapped on its own) and trims the heap above 8 MiB of free space: on Sceaux ``mesh.ply``
that lowers the resident set after resampling from 916 MB to 760 MB, at the cost of a
page fault per fresh page of such blocks. A no-op where the C library is not glibc.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import sys

_M_TRIM_THRESHOLD = -1
_M_MMAP_THRESHOLD = -3
MMAP_THRESHOLD_BYTES = 1 << 20
TRIM_THRESHOLD_BYTES = 8 << 20
_done = False


def return_freed_memory() -> bool:
    """Set glibc's mmap and trim thresholds (module docstring) once per process; True
    when they were set (Linux with glibc), False elsewhere."""
    global _done
    if _done:
        return True
    if not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        mallopt = libc.mallopt
    except (OSError, AttributeError):  # musl and others have no mallopt
        return False
    mallopt.argtypes, mallopt.restype = [ctypes.c_int, ctypes.c_int], ctypes.c_int
    ok = (mallopt(_M_MMAP_THRESHOLD, MMAP_THRESHOLD_BYTES) == 1
          and mallopt(_M_TRIM_THRESHOLD, TRIM_THRESHOLD_BYTES) == 1)
    _done = ok
    return ok
