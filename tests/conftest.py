import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).parent))
SCANS = ROOT / "data" / "scans"

from vesselcgal.memory import keep_freed_memory  # noqa: E402

keep_freed_memory()  # the command line's memory policy, for the in-process tests too


@pytest.fixture(scope="session")
def scans_dir() -> Path:
    if not SCANS.is_dir():
        pytest.fail(f"real scans not found at {SCANS} (data/scans/ of the repository)")
    return SCANS
