"""The real open scans (stray pieces, holes, open base, pinched boundaries) never crash anything."""

import pytest

import vesselcgal
from vesselcgal.cli import main
from vesselcgal.errors import BadInputError

OPEN_SCANS = ["seaVase_open_scan.ply", "blackVase_open_scan.ply", "plasticVase_open_scan.ply"]


@pytest.mark.parametrize("name", OPEN_SCANS)
def test_check_reports_an_open_scan_as_invalid(name, scans_dir, capsys):
    assert main(["check", str(scans_dir / name)]) == 3
    out = capsys.readouterr().out
    assert "closed                   False" in out and "valid                    False" in out


@pytest.mark.parametrize("name", OPEN_SCANS)
def test_raw_open_scan_as_shell_is_a_clean_error(name, scans_dir):
    with pytest.raises(BadInputError) as exc:
        vesselcgal.reconstruct(scans_dir / name, target_volume_cm3=500.0, resolution=40, engine="voxel")
    assert "shell S" in str(exc.value)


def _largest_piece_bounds(scan):
    """The bounds of a raw scan's largest connected piece (the vessel, without stray fragments)."""
    import numpy as np
    import trimesh

    labels = trimesh.graph.connected_component_labels(scan.face_adjacency, node_count=len(scan.faces))
    keep = np.argmax(np.bincount(labels))
    return scan.vertices[np.unique(scan.faces[labels == keep])].min(axis=0), \
        scan.vertices[np.unique(scan.faces[labels == keep])].max(axis=0)


def _convex_hull_volume_below(points, height_mm: float) -> float:
    """Volume (mm³) of the part of the points' convex hull below z = height: the hull's vertices below
    and the points where its edges cross the plane span that part."""
    import numpy as np
    from scipy.spatial import ConvexHull

    hull = ConvexHull(points)
    p = points[hull.vertices]
    edges = np.unique(np.sort(np.concatenate([hull.simplices[:, [0, 1]], hull.simplices[:, [1, 2]],
                                              hull.simplices[:, [2, 0]]]), axis=1), axis=0)
    a, b = points[edges[:, 0]], points[edges[:, 1]]
    crossing = (a[:, 2] - height_mm) * (b[:, 2] - height_mm) < 0
    t = (height_mm - a[crossing, 2]) / (b[crossing, 2] - a[crossing, 2])
    cut = a[crossing] + t[:, None] * (b[crossing] - a[crossing])
    return float(ConvexHull(np.concatenate([p[p[:, 2] <= height_mm], cut])).volume)


@pytest.mark.parametrize("name", OPEN_SCANS)
def test_open_scan_is_split_at_its_rim(name, scans_dir):
    """The bundled open scans run over the rim and down the inside (plasticVase to 165-194 mm of its
    121-409 mm): S is the whole outside up to the rim, its one opening the mouth at the rim, level and
    facing up, where the liquid's surface would be; I is the scanned inside below it. The mouth is not
    the lower edge of the scanned inner wall (plasticVase's was, at 165-194 mm, facing -z)."""
    import numpy as np
    import trimesh

    from vesselcgal.prepare import prepare_open_scan
    from vesselcgal.sanity import opening_direction
    from vesselcgal.topology import boundary_loops

    scan = trimesh.load(scans_dir / name, process=False)
    split = prepare_open_scan(scan)
    lo, hi = _largest_piece_bounds(scan)
    height = hi[2] - lo[2]
    # S keeps the whole outside: the scan's extent on every axis (within 0.5 % of the height: a curled
    # edge at an open base that its hole's fill would cross is dropped, plasticVase's by 0.56 mm).
    assert np.allclose(split.shell.bounds, [lo, hi], atol=0.005 * height), (split.shell.bounds, lo, hi)
    loops = boundary_loops(split.shell)
    assert len(loops) == 1
    mouth = split.shell.vertices[loops[0]]
    # At the rim: within 5 % of the height below the scan's top, level within 3 %, facing up.
    assert hi[2] - mouth[:, 2].max() <= 0.05 * height, (mouth[:, 2].max(), hi[2])
    assert np.ptp(mouth[:, 2]) <= 0.03 * height, np.ptp(mouth[:, 2])
    direction = opening_direction(split.shell.vertices, loops[0], split.shell.vertices.mean(axis=0))
    assert direction[2] > np.cos(np.radians(20)), direction
    # I is the inside below the mouth, reaching well down.
    assert split.inner is not None
    assert split.inner.bounds[1, 2] <= mouth[:, 2].max() + 1e-9
    assert split.inner.bounds[0, 2] < mouth[:, 2].min() - 0.1 * height
    if name.startswith("plasticVase"):  # as measured: S 121.4-409.0 mm (the scan 120.9-409.0), the mouth at
        # 405.1-406.9, I down to 165.0
        assert abs(split.shell.bounds[0, 2] - 120.9) < 1.0 and abs(split.shell.bounds[1, 2] - 409.0) < 0.5
        assert mouth[:, 2].min() > 400.0
        assert abs(split.inner.bounds[0, 2] - 165.0) < 2.0


@pytest.fixture(scope="module")
def prepared(scans_dir):
    """Each open scan prepared (prepare_open_scan) with the material volumes of a 2, 6 and 10 mm wall.

    The targets are the volumes of the CGAL engine's full builds at r = 150 for k = 2, 6, 10 mm: where
    the scan shows the inside (I), the wall is the scan's own, elsewhere it is k. (Not its cell-fraction
    surrogate: on blackVase, whose scanned inside reaches 150 mm down, the surrogate is 12 % below the
    build at k = 2 mm, and the solver's full builds correct it.)
    """
    import trimesh

    from vesselcgal.engines import make_engine
    from vesselcgal.pipeline import load_inputs
    from vesselcgal.prepare import prepare_open_scan

    out = {}
    for name in OPEN_SCANS:
        split = prepare_open_scan(trimesh.load(scans_dir / name, process=False))
        inputs, _ = load_inputs(split.shell, split.inner, None)
        engine = make_engine("cgal", inputs, 150)
        out[name] = split, {wall: engine.build(wall).volume_mm3 / 1000.0 for wall in (2.0, 6.0, 10.0)}
    return out


# (scan, engine, resolution, walls): every engine at r = 150 and 300, every scan with both engines at
# r = 150 over its 2-10 mm range. The voxel reference at r = 300 takes ~2 min per vase, so it runs on one.
# plasticVase's cavity closes off from its mouth past k = 7.3 mm (its visible inner wall meets the offset
# wall), where V(k) jumps by ~400 cm³: its range ends at 6 mm (tests/test_solver.py covers the jump).
WALL_RANGE = {"seaVase_open_scan.ply": (2.0, 10.0), "blackVase_open_scan.ply": (2.0, 10.0),
              "plasticVase_open_scan.ply": (2.0, 6.0)}
OPEN_CASES = (
    [(name, "cgal", 150, WALL_RANGE[name]) for name in OPEN_SCANS]
    + [(name, "voxel", 150, (6.0,)) for name in OPEN_SCANS]
    # At r = 300 only seaVase with the cgal engine (13 s): blackVase (~3 min), plasticVase (81 s, its
    # 12 k-face scanned inside) and the voxel reference (25 s) would take the suite over its budget.
    + [("seaVase_open_scan.ply", "cgal", 300, (6.0,))]
)


#: Reports of the runs above, by (scan, engine, resolution, wall): the noisy runs below compare with them.
_RUNS: dict = {}


@pytest.mark.slow
@pytest.mark.parametrize("name,engine,resolution,walls", OPEN_CASES,
                         ids=[f"{n.split('_')[0]}-{e}-r{r}" for n, e, r, _ in OPEN_CASES])
def test_prepared_open_scan_gives_a_valid_vessel(name, engine, resolution, walls, prepared, tmp_path):
    """After the documented preparation (prepare_open_scan) an open scan reconstructs into a valid
    vessel: closed, 2-manifold, one piece, no crossing faces (the scan's own are repaired)."""
    from vesselcgal.checks import mesh_checks
    from vesselcgal.topology import boundary_loops

    split, targets = prepared[name]
    assert len(boundary_loops(split.shell)) == 1  # open at the mouth only
    for wall in walls:
        res = vesselcgal.reconstruct(split.shell, split.inner, target_volume_cm3=targets[wall],
                                     resolution=resolution, engine=engine)
        rep = res.report
        _RUNS[(name, engine, resolution, wall)] = rep
        assert rep["converged"] and abs(rep["relative_error"]) <= 1e-4, (wall, rep["iterations"])
        assert rep["valid"], (wall, rep["checks"])
        again = mesh_checks(res.mesh)
        assert again["valid"] and again["self_intersecting_faces"] == 0 and again["components"] == 1
        # The engines agree with the build that chose the target: k within a cell and a half of the wall.
        assert abs(rep["k_mm"] - wall) <= 1.5 * rep["grid"]["spacing_mm"]
        assert rep["capacity_ml"] > 0


#: Each open scan with each noise of issue 30, but plasticVase (12 s a run) with the roughest only; its
#: others run in the benchmark's noise matrix (python -m benchmarks.run --noise-matrix).
NOISY_OPEN = [(name, noise) for name in OPEN_SCANS for noise in (0.02, 0.05, 0.1)
              if not name.startswith("plasticVase") or noise == 0.1]


@pytest.mark.slow
@pytest.mark.parametrize("name,noise_mm", NOISY_OPEN)
def test_open_scan_through_scanner_noise(name, noise_mm, prepared):
    """An open scan prepared, then S and I rough by ±0.02, 0.05 or 0.1 mm, at its 2 mm wall's target:
    valid, and its brim capacity and filling curve those of the noise-free run (0.5 %, 0.5 points)."""
    from test_noise import assert_like_noise_free
    from vesselcgal.data import scan_noise

    split, targets = prepared[name]
    key = (name, "cgal", 150, 2.0)
    if key not in _RUNS:  # run alone: the noise-free run first
        _RUNS[key] = vesselcgal.reconstruct(split.shell, split.inner, target_volume_cm3=targets[2.0],
                                            resolution=150).report
    noisy = vesselcgal.reconstruct(scan_noise(split.shell, noise_mm), scan_noise(split.inner, noise_mm),
                                   target_volume_cm3=targets[2.0], resolution=150)
    assert_like_noise_free(noisy.report, _RUNS[key])
