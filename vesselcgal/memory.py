"""Process memory policy: keep freed heap memory for reuse instead of handing it back.

glibc serves every allocation above 32 MB (most of a dense scan's arrays, CGAL's
trees and corefinement buffers) by a fresh ``mmap`` and returns it to the
kernel on ``free``; the next such array page-faults all of its memory in again.
On virtual machines a page fault that the host must back costs several
microseconds (about 7 µs on the benchmark's machine, where a 1.9 M-face vessel
took 3 M faults, 23 s of its 62), so the command line keeps freed memory in
the process heap: one fault per page of the peak instead of one per page
allocated. The peak resident memory stays the same.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import sys

# <malloc.h>
_M_TRIM_THRESHOLD = -1
_M_MMAP_MAX = -4
_INT_MAX = 2**31 - 1

_kept = False


def keep_freed_memory() -> bool:
    """Make glibc keep freed memory for reuse (no ``mmap`` per large block, no trimming of the heap).

    Process-wide and permanent; called by the ``vesselcgal`` command, the batch
    workers and the benchmark. A library user may call it too.

    Returns
    -------
    bool
        True if the policy is in force (glibc), False where ``mallopt`` is unavailable.
    """
    global _kept
    if _kept:
        return True
    if not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        mallopt = libc.mallopt
    except (OSError, AttributeError):
        return False
    mallopt.argtypes, mallopt.restype = (ctypes.c_int, ctypes.c_int), ctypes.c_int
    # Both return 1 on success. Without mmap every block comes from the arenas' heaps, where
    # a freed block is reused by the next allocation without faulting its pages in again.
    _kept = bool(mallopt(_M_MMAP_MAX, 0)) and bool(mallopt(_M_TRIM_THRESHOLD, _INT_MAX))
    return _kept
