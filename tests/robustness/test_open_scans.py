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


@pytest.fixture(scope="module")
def prepared(scans_dir):
    """Each open scan prepared (prepare_open_scan) with the material volumes of a 2, 6 and 10 mm wall.

    The targets are the CGAL engine's cell-fraction volume V(k) at r = 150 for k = 2, 6, 10 mm: where
    the scan shows the inside (I), the wall is the scan's own, elsewhere it is k.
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
        out[name] = split, {wall: engine.surrogate(wall) / 1000.0 for wall in (2.0, 6.0, 10.0)}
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
    # blackVase at r = 300 (~3 min) is left to the benchmark; the other two cover r = 300 here.
    + [(name, "cgal", 300, (6.0,)) for name in OPEN_SCANS if name != "blackVase_open_scan.ply"]
    + [("seaVase_open_scan.ply", "voxel", 300, (6.0,))]
)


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
        assert rep["converged"] and abs(rep["relative_error"]) <= 1e-4, (wall, rep["iterations"])
        assert rep["valid"], (wall, rep["checks"])
        again = mesh_checks(res.mesh)
        assert again["valid"] and again["self_intersecting_faces"] == 0 and again["components"] == 1
        # The engines agree with the surrogate that chose the target: k within a cell of the wall.
        assert abs(rep["k_mm"] - wall) <= 1.5 * rep["grid"]["spacing_mm"]
        assert rep["capacity_ml"] > 0
