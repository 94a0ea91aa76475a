"""Behaviour freeze: the bytes written for every generated vessel at r = 150, both engines.

``tests/data/output_hashes_r150.json`` holds them (first taken before the stage refactor,
issue #15), with the numeric platform that wrote them. On that platform a change of any
output byte fails here; on another, the mesh's volume and bounds must agree to the accuracy the speed-ups are held to
(see ``output_hashes.py``). ``python tests/output_hashes.py`` prints the same comparison
by hand. All 18 reconstructions take about 3 minutes.
"""

import pytest

from output_hashes import ENGINES, load_stored, output_record, platform_signature, summary_differences
from vesselcgal.data import catalogue_names

STORED = load_stored()


def test_every_vessel_and_engine_has_a_stored_hash():
    assert sorted(STORED["outputs"]) == sorted(f"{n}/{e}" for n in catalogue_names() for e in ENGINES)


def test_a_changed_mesh_fails_the_summary_comparison():
    old = STORED["outputs"]["mug_handle/cgal"]
    assert summary_differences(dict(old), old) == []
    moved = dict(old, bounds=[[x + 0.02 for x in row] for row in old["bounds"]])
    assert summary_differences(moved, old) == ["bounds differ by 0.02 mm"]
    assert summary_differences(dict(old, volume_mm3=old["volume_mm3"] * (1 + 1e-5)), old)
    assert not summary_differences(dict(old, volume_mm3=old["volume_mm3"] * (1 + 1e-8)), old)


@pytest.mark.slow
@pytest.mark.parametrize("engine", ENGINES)
@pytest.mark.parametrize("name", catalogue_names())
def test_output_bytes_unchanged(name, engine):
    stored = STORED["outputs"][f"{name}/{engine}"]
    found = output_record(name, engine)
    if STORED["platform"] == platform_signature():
        assert found["sha256"] == stored["sha256"]
    else:  # another CPU's numpy may round a last bit differently: the same mesh, to tolerance
        assert summary_differences(found, stored) == []
