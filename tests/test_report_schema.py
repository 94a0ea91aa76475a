"""Every kind of report validates against the JSON Schema shipped in the package (vesselcgal/schemas/).

The schema's top level allows no field it does not describe, so a report that gains a field fails here
until the schema (and with it the documentation's report page) says what the field is.
"""

from __future__ import annotations

import json
import subprocess
import sys

import jsonschema
import pytest

import vesselcgal
from vesselcgal.batch import load_manifest, run_batch
from vesselcgal.data import build_vessel, write_vessel
from vesselcgal.report import SCHEMA_PATH

pytestmark = pytest.mark.slow
FAST = {"resolution": 40, "epsilon": 1e-3}


@pytest.fixture(scope="module")
def validator():
    schema = json.loads(SCHEMA_PATH.read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


@pytest.fixture(scope="module")
def cup(tmp_path_factory):
    vessel = build_vessel("cylinder_cup")
    return vessel, write_vessel(vessel, tmp_path_factory.mktemp("schema_cup"))


def _valid(validator, report: dict) -> None:
    problems = [f"{'/'.join(map(str, e.path))}: {e.message}" for e in validator.iter_errors(report)]
    assert not problems, problems


@pytest.mark.parametrize("engine", ["cgal", "voxel"])
def test_python_reports_of_both_engines(validator, cup, engine):
    vessel, _ = cup
    rep = vesselcgal.reconstruct(vessel.shell, vessel.inner, vessel.exterior, engine=engine,
                                 target_volume_cm3=vessel.info["material_volume_cm3"], **FAST).report
    _valid(validator, rep)


def test_fitted_model_and_not_converged_reports(validator, cup):
    vessel, _ = cup
    fitted = vesselcgal.reconstruct(vessel.shell, vessel.inner, vessel.exterior, base_thickness_mm=4.0,
                                    target_volume_cm3=vessel.info["material_volume_cm3"], **FAST).report
    assert fitted["thickness_model"]["model"] == "fitted"
    _valid(validator, fitted)
    stopped = vesselcgal.reconstruct(vessel.shell, vessel.inner, vessel.exterior, engine="voxel", max_iterations=1,
                                     epsilon=1e-7, resolution=40,
                                     target_volume_cm3=vessel.info["material_volume_cm3"]).report
    assert not stopped["converged"]
    _valid(validator, stopped)


def test_command_line_report_with_every_extra(validator, cup, tmp_path):
    vessel, paths = cup
    out = tmp_path / "v.ply"
    res = subprocess.run([sys.executable, "-m", "vesselcgal", "reconstruct", "--shell", str(paths["S"]), "--inner",
                          str(paths["I"]), "--exterior", str(paths["E"]), "--weight",
                          str(vessel.info["material_volume_cm3"] * 2), "--density", "2", "--resolution", "40",
                          "--out", str(out), "--figures", str(tmp_path / "fig"), "--coloured", str(tmp_path / "c.glb"),
                          "--porosity", "0.05", "--quiet"], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    rep = json.loads((tmp_path / "v.ply.json").read_text())
    assert {"figures", "porosity", "mesh_file", "filling_curve_csv"} <= set(rep)
    _valid(validator, rep)


def test_split_scan_and_batch_reports(validator, cup, tmp_path):
    import trimesh

    vessel, paths = cup
    scan = trimesh.util.concatenate([vessel.shell, vessel.inner])
    rep = vesselcgal.reconstruct(scan=scan, target_volume_cm3=vessel.info["material_volume_cm3"], **FAST).report
    assert "split" in rep
    _valid(validator, rep)
    manifest = tmp_path / "m.csv"
    manifest.write_text(f"id,shell,inner,exterior,target_volume\ncup,{paths['S']},{paths['I']},{paths['E']},"
                        f"{vessel.info['material_volume_cm3']}\n")
    run_batch(load_manifest(manifest), tmp_path / "out", workers=1, progress=False, **FAST)
    _valid(validator, json.loads((tmp_path / "out" / "cup" / "report.json").read_text()))


def test_the_schema_refuses_an_undescribed_field(validator, cup):
    vessel, _ = cup
    rep = vesselcgal.reconstruct(vessel.shell, vessel.inner, vessel.exterior,
                                 target_volume_cm3=vessel.info["material_volume_cm3"], **FAST).report
    rep["colour"] = "red"
    assert not validator.is_valid(rep)
