import numpy as np
import pytest

from vesselcgal.errors import BadInputError
from vesselcgal.inputs import prepare_inputs
from vesselcgal.topology import boundary_loops, capped
from shapes import cylinder_cup


@pytest.fixture(scope="module")
def cup():
    return cylinder_cup(max_edge=8)


def test_shell_has_one_mouth_loop_and_caps_watertight(cup):
    loops = boundary_loops(cup["shell"])
    assert len(loops) == 1
    z = cup["shell"].vertices[loops[0]][:, 2]
    assert np.allclose(z, 100.0)
    hull, owner = capped(cup["shell"], loops)
    assert hull.is_watertight and hull.is_winding_consistent
    assert hull.volume == pytest.approx(np.pi * 40**2 * 100 * 0.9996, rel=1e-3)


def test_prepare_inputs_matches_openings(cup):
    inp = prepare_inputs(cup["shell"], cup["inner"], None)
    assert inp.exterior_opening == (True,)
    assert inp.opening_min_height == pytest.approx(100.0)


def test_closed_shell_is_refused(cup):
    with pytest.raises(BadInputError, match="no opening"):
        prepare_inputs(cup["truth"], None, None)


def test_inside_out_shell_is_refused(cup):
    flipped = cup["shell"].copy()
    flipped.invert()
    with pytest.raises(BadInputError, match="inside out"):
        prepare_inputs(flipped, None, None)


def test_exterior_off_the_shell_is_refused(cup):
    moved = cup["shell"].copy()
    moved.apply_translation([5.0, 0, 0])
    with pytest.raises(BadInputError, match="does not lie on shell"):
        prepare_inputs(cup["shell"], None, moved)


def test_flipped_inner_patch_is_turned_into_the_cavity(cup):
    good = prepare_inputs(cup["shell"], cup["inner"], None)
    assert good.cleaning == ()
    flipped = cup["inner"].copy()
    flipped.invert()
    fixed = prepare_inputs(cup["shell"], flipped, None)
    assert any("flipped 1 of 1 inner patches" in c for c in fixed.cleaning)
    assert np.allclose(fixed.inner.face_normals, good.inner.face_normals)


def test_inner_outside_the_shell_is_refused(cup):
    far = cup["inner"].copy()
    far.apply_translation([500.0, 0, 0])
    with pytest.raises(BadInputError, match="not inside the shell"):
        prepare_inputs(cup["shell"], far, None)
