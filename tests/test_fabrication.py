"""What a 3D-print shop gets: the output as float32 STL stays valid, and a slicer's own tool agrees.

admesh (Debian's package, installed by ./run) reads STL like slicers do: it matches facet edges
exactly, then reports what it had to fix. A print-ready file needs none of it.
"""

import re
import shutil
import subprocess

import numpy as np
import pytest
import trimesh

from vesselcgal.checks import mesh_checks
from vesselcgal.cli import main
from vesselcgal.data import build_vessel, write_vessel
from vesselcgal.prepare import cut_interior

ADMESH_ZERO = ("Degenerate facets", "Edges fixed", "Facets removed", "Facets added", "Facets reversed", "Backwards edges")


def admesh_stats(path) -> dict[str, float]:
    exe = shutil.which("admesh")
    assert exe, "admesh is not installed (./run installs the Debian package)"
    out = subprocess.run([exe, str(path)], capture_output=True, text=True, check=True, timeout=120).stdout
    stats = {}
    for line in out.splitlines():  # "Number of parts       :     1        Volume   :  33221.95"
        for name, value in re.findall(r"([A-Za-z][A-Za-z ]*?)\s*:\s*([-\d.]+)", line):
            stats[name.strip()] = float(value)
    return stats


def assert_print_ready(stl_path) -> None:
    stl = trimesh.load(stl_path, process=False)
    stl.merge_vertices(digits_vertex=None)  # weld only bit-identical float32 corners, as a slicer does
    checks = mesh_checks(stl)
    assert checks["closed"] and checks["manifold"] and checks["components"] == 1, checks
    assert checks["self_intersecting_faces"] == 0 and checks["volume_mm3"] > 0, checks
    stats = admesh_stats(stl_path)
    for key in ADMESH_ZERO:
        assert stats[key] == 0, (key, stats)
    assert stats["Number of parts"] == 1
    assert stats["Total disconnected facets"] == 0


def reconstructed_stl(vessel, paths, resolution: int, out):
    """``vesselcgal reconstruct`` of a catalogue vessel's S, I, E files (``paths``) to the STL ``out`` (exit 0)."""
    code = main(["reconstruct", "--shell", str(paths["S"]), "--inner", str(paths["I"]), "--exterior", str(paths["E"]),
                 "--target-volume", str(vessel.info["material_volume_cm3"]), "--resolution", str(resolution),
                 "--out", str(out), "--quiet"])
    assert code == 0
    return out


@pytest.mark.slow
def test_generated_vessel_as_float32_stl_is_print_ready(tmp_path):
    vessel = build_vessel("mug_handle")
    paths = write_vessel(vessel, tmp_path / "in")
    assert_print_ready(reconstructed_stl(vessel, paths, 80, tmp_path / "mug.stl"))


@pytest.mark.slow
def test_self_crossing_real_scan_as_float32_stl_is_print_ready(scans_dir, tmp_path):
    """coffeemug's scan crosses itself at three faces: repaired, the print file is clean."""
    mesh = trimesh.load(scans_dir / "coffeemug_closed_scan.ply", process=False)
    mesh.merge_vertices()
    split = cut_interior(mesh, band_mm=10.0)
    split.shell.export(tmp_path / "S.ply")
    split.inner.export(tmp_path / "I.ply")
    out = tmp_path / "coffeemug.stl"
    code = main(["reconstruct", "--shell", str(tmp_path / "S.ply"), "--inner", str(tmp_path / "I.ply"),
                 "--target-volume", f"{mesh.volume / 1000.0:.6f}", "--resolution", "120", "--out", str(out), "--quiet"])
    assert code == 0
    assert_print_ready(out)
    assert np.isfinite(admesh_stats(out)["Volume"])


@pytest.mark.slow
def test_a_noisy_scan_with_its_exterior_as_float32_stl_is_print_ready(tmp_path):
    """mug_handle split once with ±0.05 mm of scanner-like noise, E given (S crosses itself and is repaired,
    E takes the repair): the print file admesh reads needs nothing fixed either."""
    from vesselcgal.data import scan_noise

    vessel = build_vessel("mug_handle")
    paths = {}
    for name, part in (("S", vessel.shell), ("I", vessel.inner), ("E", vessel.exterior)):
        paths[name] = tmp_path / f"{name}.ply"
        scan_noise(part.subdivide(), 0.05).export(paths[name])
    assert_print_ready(reconstructed_stl(vessel, paths, 150, tmp_path / "noisy_mug.stl"))
