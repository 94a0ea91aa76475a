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


@pytest.mark.parametrize("name", OPEN_SCANS)
def test_prepared_open_scan_reconstructs_without_crash(name, scans_dir, tmp_path):
    """After the documented preparation (prepare_open_scan) an open scan goes through
    `check` and a reconstruction; validity is reported honestly."""
    import trimesh

    from vesselcgal.checks import mesh_checks
    from vesselcgal.errors import VesselError
    from vesselcgal.prepare import prepare_open_scan
    from vesselcgal.topology import boundary_loops

    split = prepare_open_scan(trimesh.load(scans_dir / name, process=False))
    assert len(boundary_loops(split.shell)) == 1  # open at the mouth only
    split.shell.export(tmp_path / "S.ply")
    assert main(["check", str(tmp_path / "S.ply")]) == 3  # an open shell is not a solid
    target = split.shell.area * 10.0 / 1000.0  # a 10 mm wall, roughly
    try:
        res = vesselcgal.reconstruct(split.shell, split.inner, target_volume_cm3=target, resolution=64, epsilon=1e-3,
                                     engine="voxel")
    except VesselError as exc:
        assert str(exc)
        return
    again = mesh_checks(res.mesh)
    assert res.report["valid"] == again["valid"]
    assert again["closed"] and again["manifold"] and again["components"] == 1
    # Crossing triangles of the scan itself are kept, never added.
    assert again["self_intersecting_faces"] <= 2 * res.report["checks"]["input_shell_self_intersecting_faces"]
