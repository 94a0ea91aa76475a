"""The command line's memory policy: a freed large block stays in the process for reuse."""

import subprocess
import sys
import textwrap

import pytest

from vesselcgal.memory import keep_freed_memory


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="glibc's mallopt")
@pytest.mark.parametrize("policy", [False, True])
def test_freed_block_stays_resident_for_reuse(policy):
    # A fresh interpreter: the policy is process-wide and the test session has it in force.
    code = textwrap.dedent(f"""
        import os, numpy as np
        from vesselcgal.memory import keep_freed_memory
        def rss():
            with open("/proc/self/statm") as f:
                return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")
        if {policy}:
            assert keep_freed_memory()
        before = rss()
        a = np.ones(2**24); del a          # 128 MB, far above glibc's mmap threshold
        kept = rss() - before
        b = np.ones(2**24)                 # served from the kept block: the peak does not grow
        print(kept, rss() - before)
    """)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    kept, peak = (int(x) for x in out.split())
    block = 2**27
    if policy:
        assert kept > 0.9 * block, kept  # freed, yet still ours: the next array faults nothing in
    else:
        assert kept < 0.1 * block, kept  # glibc's default: unmapped on free, faulted in afresh next time
    assert peak < 1.2 * block, peak


def test_keep_freed_memory_is_idempotent():
    assert keep_freed_memory() == keep_freed_memory()
