"""Mistakes users make with --up and --units are named, with the option that would fit."""

import numpy as np
import pytest

import vesselcgal
from vesselcgal.capacity import up_axis_rotation
from vesselcgal.data import build_vessel
from vesselcgal.errors import BadInputError, InfeasibleTargetError
from vesselcgal.sanity import nearest_axis, size_warning, units_hint, up_axis_warning


@pytest.fixture(scope="module")
def mug():
    return build_vessel("mug_handle")


def test_tilted_mouth_names_the_axis_it_faces():
    # Internal frame after --up -y: the input's +z went to a horizontal axis.
    rotation = up_axis_rotation("-y")
    mouth_internal = rotation @ np.array([0.0, 0.0, 1.0])
    warning = up_axis_warning(mouth_internal, rotation, "-y")
    assert warning and "faces +z" in warning and "--up +z" in warning
    assert up_axis_warning(np.array([0.0, 0.3, 0.95]) / np.linalg.norm([0.0, 0.3, 0.95]), np.eye(3), "+z") is None
    assert nearest_axis(np.array([0.1, -0.9, 0.2])) == "-y"


def test_implausible_sizes_suggest_units():
    assert size_warning(120.0, "mm") is None
    w = size_warning(120_000.0, "m")  # a 120 mm mug read as metres
    assert w and "--units mm" in w
    w = size_warning(12.0, "mm")  # a 12 cm mug written in centimetres, read as millimetres
    assert w and "did you mean --units cm" in w
    w = size_warning(0.12, "mm")  # written in metres
    assert w and "did you mean --units m" in w
    assert "--units mm" in units_hint(120_000.0, "m", 180.0, 6e11)  # a 600 cm³ mug read as metres
    assert "check the target" in units_hint(120.0, "mm", 180_000.0, 600.0)  # target in mm³ given as cm³


@pytest.mark.slow
def test_wrong_up_axis_is_reported(mug):
    # A mug lying on its side holds no meaningful capacity: refused before any work, naming the axis...
    with pytest.raises(BadInputError, match=r"Give --up \+z .*--trust-up"):
        vesselcgal.reconstruct(mug.shell, mug.inner, mug.exterior, target_volume_cm3=mug.info["material_volume_cm3"],
                               resolution=40, epsilon=1e-3, up="-y")
    # ... unless the user insists; then it is a warning in the report.
    res = vesselcgal.reconstruct(mug.shell, mug.inner, mug.exterior, target_volume_cm3=mug.info["material_volume_cm3"],
                                 resolution=40, epsilon=1e-3, up="-y", trust_up=True)
    warnings = res.report["warnings"]
    assert any("did you mean --up +z" in w for w in warnings), warnings
    right = vesselcgal.reconstruct(mug.shell, mug.inner, mug.exterior, target_volume_cm3=mug.info["material_volume_cm3"],
                                   resolution=40, epsilon=1e-3)
    assert right.report["warnings"] == []


def test_wrong_units_name_the_units_that_fit(mug):
    with pytest.raises(InfeasibleTargetError, match="--units mm"):
        vesselcgal.reconstruct(mug.shell, mug.inner, mug.exterior, target_volume_cm3=mug.info["material_volume_cm3"],
                               resolution=40, epsilon=1e-3, units="m")
