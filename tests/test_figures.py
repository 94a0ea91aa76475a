"""Coloured meshes and PNG figures of a reconstruction."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

import vesselcgal
from shapes import cylinder_cup
from vesselcgal.data import build_vessel
from vesselcgal.errors import BadInputError
from vesselcgal.figures import (
    INNER,
    ORIGIN_COLORS,
    RECONSTRUCTED,
    SHELL,
    color_by_origin,
    face_origin,
    plot_convergence,
    write_coloured_mesh,
    write_figures,
)


@pytest.fixture(scope="module")
def cup():
    return cylinder_cup(max_edge=8)


@pytest.fixture(scope="module")
def reconstruction():
    v = build_vessel("mug_handle")
    res = vesselcgal.reconstruct(v.shell, v.inner, v.exterior, target_volume_cm3=v.info["material_volume_cm3"],
                                 resolution=48, engine="voxel")
    return v, res


def test_origin_of_the_truth_faces(cup):
    """The complete cup: S's faces are yellow, I's blue, the rest of the cavity red."""
    truth = cup["truth"]
    labels = face_origin(truth, cup["shell"], cup["inner"])
    cav = cup["cavity_faces"]
    band = cav & (truth.triangles_center[:, 2] > cup["height"] - 15.0)
    assert np.array_equal(labels == SHELL, ~cav)
    assert np.all(labels[band] == INNER)
    # Beyond I only slivers hugging its border (every vertex and the centroid within 0.25 mm).
    extra = (labels == INNER) & ~band
    assert extra.sum() < 0.5 * band.sum()
    assert np.all(truth.triangles_center[extra, 2] > cup["height"] - 15.0 - 8.0)
    assert np.count_nonzero(labels == RECONSTRUCTED) > 0.5 * np.count_nonzero(cav & ~band)
    # Without I, nothing is blue.
    assert not np.any(face_origin(truth, cup["shell"], None) == INNER)


def test_colour_by_origin_and_export(cup, tmp_path):
    coloured = color_by_origin(cup["truth"], cup["shell"], cup["inner"])
    labels = coloured.metadata["origin"]
    assert np.array_equal(np.asarray(coloured.visual.face_colors), ORIGIN_COLORS[labels])
    assert len(coloured.faces) == len(cup["truth"].faces)
    ply = write_coloured_mesh(coloured, tmp_path / "c.ply")
    back = trimesh.load(ply, process=False)
    assert np.array_equal(np.asarray(back.visual.face_colors)[:, :3], ORIGIN_COLORS[labels][:, :3])
    glb = write_coloured_mesh(coloured, tmp_path / "c.glb")
    back = trimesh.load(glb, force="mesh")
    cols = np.unique(np.asarray(back.visual.vertex_colors)[:, :3], axis=0)
    assert len(cols) == 3  # unshared vertices: no blended colours


def _png_pixels(path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.image as mpimg

    return (mpimg.imread(path)[..., :3] * 255).round().astype(int)


def test_write_figures(reconstruction, tmp_path):
    v, res = reconstruction
    out = write_figures(res.mesh, res.report, v.shell, v.inner, tmp_path / "figs", coloured_mesh="vessel.glb")
    assert set(out) == {"cross_section", "thickness_profile", "convergence", "filling_curve", "coloured_mesh"}
    for key in ("cross_section", "thickness_profile", "convergence", "filling_curve"):
        data = out[key].read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20_000
        px = _png_pixels(out[key])
        assert len(np.unique(px.reshape(-1, 3), axis=0)) > 50  # not blank
    # The cross-section shows all three origins in their colours.
    px = _png_pixels(out["cross_section"]).reshape(-1, 3)
    for rgb in ORIGIN_COLORS[:, :3]:
        assert np.count_nonzero(np.all(np.abs(px - rgb) <= 8, axis=1)) > 100
    labels = face_origin(res.mesh, v.shell, v.inner)
    assert np.all(np.bincount(labels, minlength=3) > 0)


def test_convergence_needs_iterations(tmp_path):
    with pytest.raises(BadInputError):
        plot_convergence({"iterations": []}, tmp_path / "c.png")
