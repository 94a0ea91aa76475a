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
