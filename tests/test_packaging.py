"""The package installs like a package: an sdist that builds, a wheel that carries the compiled core.

One end-to-end test (a full native compile, ~3 min): the sdist is built from the checkout, a wheel is
built from the unpacked sdist (so the sdist provably holds everything the build needs), the wheel is
installed into a fresh virtual environment outside the checkout, and that environment imports the
compiled core from the wheel and runs ``vesselcgal demo``.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tarfile
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _run(cmd: list[str], cwd: Path, env: dict | None = None, timeout: float = 1200) -> str:
    proc = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
    assert proc.returncode == 0, f"{' '.join(map(str, cmd))} failed ({proc.returncode}):\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}"
    return proc.stdout


def _clean_env() -> dict:
    """The environment without this venv's activation, so nothing of the checkout leaks in."""
    env = {k: v for k, v in os.environ.items() if k not in ("VIRTUAL_ENV", "PYTHONPATH", "PYTHONHOME")}
    env["PIP_DISABLE_PIP_VERSION_CHECK"] = "1"
    return env


@pytest.mark.slow
def test_sdist_builds_a_wheel_that_runs_outside_the_checkout(tmp_path):
    from scikit_build_core.build import build_sdist

    # 1. sdist from the checkout (the PEP 517 hook pip would call).
    sdist_dir = tmp_path / "sdist"
    cwd = Path.cwd()
    os.chdir(ROOT)
    try:
        name = build_sdist(str(sdist_dir))
    finally:
        os.chdir(cwd)
    with tarfile.open(sdist_dir / name) as tar:
        members = tar.getnames()
        top = members[0].split("/")[0]
        for needed in ("CMakeLists.txt", "pyproject.toml", "native/bindings.cpp", "vesselcgal/__init__.py"):
            assert f"{top}/{needed}" in members, f"sdist lacks {needed}"
        assert not any("/.venv/" in m or "/build/" in m for m in members), "sdist carries build or venv files"
        tar.extractall(tmp_path / "src", filter="data")

    # 2. wheel from the unpacked sdist (build requirements from this environment: no download).
    wheel_dir = tmp_path / "wheels"
    _run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "--no-build-isolation",
          "-w", str(wheel_dir), str(tmp_path / "src" / top)], cwd=tmp_path)
    (wheel,) = wheel_dir.glob("vesselcgal-*.whl")
    with zipfile.ZipFile(wheel) as zf:
        assert any(n.startswith("vesselcgal/_native") and n.endswith(".so") for n in zf.namelist()), \
            "the wheel lacks the compiled core"

    # 3. a fresh venv outside the checkout, made from the interpreter this venv was made from.
    venv = tmp_path / "venv"
    base = getattr(sys, "_base_executable", sys.executable)
    _run([base, "-m", "venv", str(venv)], cwd=tmp_path, env=_clean_env())
    vpy = venv / "bin" / "python"
    _run([str(vpy), "-m", "pip", "install", "-q", str(wheel)], cwd=tmp_path, env=_clean_env())

    # 4. the compiled core comes from the wheel, and the demo runs.
    work = tmp_path / "elsewhere"
    work.mkdir()
    out = _run([str(vpy), "-c", "import vesselcgal, vesselcgal._native as n; print(n.__file__); print(vesselcgal.__file__)"],
               cwd=work, env=_clean_env())
    native_file, package_file = out.split()
    assert native_file.startswith(str(venv)) and package_file.startswith(str(venv)), out
    _run([str(venv / "bin" / "vesselcgal"), "demo", "--resolution", "60", "--out-dir", "demo"], cwd=work, env=_clean_env())
    report = json.loads((work / "demo" / "report.json").read_text())
    assert report["valid"] and report["converged"]
    assert (work / "demo" / "reconstruction.ply").stat().st_size > 0
