"""The CGAL engine against the voxel reference and the ground truth (r = 150)."""

import pytest

from vesselcgal.validate import validate_generated

from vesselcgal.data import catalogue_names

#: Engine agreement, validity and S kept exactly: every generated vessel.
VESSELS = catalogue_names()
#: Against the ground truth: the vessels where the paper's uniform offset can
#: reach it (the thick-floor beaker, the lobed vase and the tumbler without I
#: are off by 5-10 % at a quarter height: see the README's validation notes).
GROUND_TRUTH = ["cylinder_cup", "bowl", "mug_handle", "goblet_stem", "oval_jar", "amphora_two_handles"]
_ROWS: dict = {}


def _row(name):
    if name not in _ROWS:
        _ROWS[name] = validate_generated(name, resolution=150)
    return _ROWS[name]


@pytest.fixture(params=VESSELS)
def row(request):
    return _row(request.param)


@pytest.fixture(params=GROUND_TRUTH)
def truth_row(request):
    return _row(request.param)


def test_both_engines_converge_to_valid_meshes(row):
    for engine in ("cgal", "voxel"):
        r = row[engine]
        assert r["converged"] and r["valid"], engine
        assert abs(r["relative_error"]) <= 1e-4
        assert r["checks"]["closed"] and r["checks"]["manifold"]
        assert r["checks"]["components"] == 1 and r["checks"]["self_intersecting_faces"] == 0


def test_engines_agree(row):
    assert row["k_difference_cells"] < 1.0
    assert row["curve_difference_max"] < 0.01


def test_cgal_keeps_shell_exactly_and_passes_through_inner_patches(row):
    c = row["cgal"]
    assert c["shell_vertex_offset_mm"] == 0.0
    if c["inner_vertex_distance_cells"] is not None:
        # Where the true wall is thicker than k, I's border is a step between the
        # I_out-held wall and the offset one, which trilinear interpolation rounds:
        # measured up to 0.50 cell there (beaker, goblet, oval, lobed; the footed bowl, its 5-6.5 mm wall
        # against k = 6.1 mm, 0.63), <= 0.13 elsewhere.
        limit = 0.25 if row["uniform_wall"] else 0.65
        assert c["inner_vertex_distance_cells"] <= limit


def test_against_ground_truth(truth_row):
    row = truth_row
    c = row["cgal"]
    limit = 0.015 if row["uniform_wall"] else 0.05
    assert c["curve_error_max"] <= limit
    assert c["inner_distance_mean_mm"] < 0.5
    assert c["full_builds"] <= 3
