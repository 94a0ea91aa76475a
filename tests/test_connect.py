"""Connecting the cavity to the shell (stages/connect.py): V(k) of every CGAL build from its corefined mesh.

Each full build of the CGAL engine corefines the capped shell with the cavity
once; its V(k) is that mesh's largest part's divergence-theorem volume, and the
build that is output is the same mesh. manifold3d converts the hull only when
CGAL's corefinement refuses (a self-intersecting operand).
"""

import types

import numpy as np
import pytest
import trimesh

from vesselcgal.data import build_vessel
from vesselcgal.stages import connect
from vesselcgal.stages.connect import component_volumes, largest_mesh_part, subtract_cavity
from vesselcgal.volume import to_manifold
from shapes import split_faces


def _engine(levels: int, resolution: int = 80):
    from vesselcgal.engines import make_engine
    from vesselcgal.pipeline import check_inputs

    v = build_vessel("mug_handle")
    s, i, e = (split_faces(m, levels) for m in (v.shell, v.inner, v.exterior))
    c = check_inputs(s, i, e, target_volume_cm3=v.info["material_volume_cm3"], resolution=resolution)
    return c.hull, make_engine("cgal", c.inputs, resolution, c.hull)


@pytest.mark.parametrize("levels", [0, 2])  # whole meshes corefined; the dense hull's local corefinement
def test_build_volume_is_manifold3ds_volume_of_the_same_mesh(levels):
    hull, eng = _engine(levels)
    build = eng.build(4.5)
    assert build.connect_method == "cgal-corefinement"
    # No manifold3d solid of the hull was needed (over a second for a 2 M-face scan).
    assert "shell" not in hull._solid
    mesh = build.mesh()
    assert eng.connect_method() == "cgal-corefinement"
    assert build.volume_mm3 == pytest.approx(float(to_manifold(mesh).volume()), rel=1e-9)
    assert build.volume_mm3 == pytest.approx(float(build.manifold.volume()), rel=1e-9)
    # The same solid as manifold3d's own boolean (a different triangulation: agreement to rounding).
    approx = subtract_cavity(hull.shell_solid, build._cavity)
    assert build.volume_mm3 == pytest.approx(approx.volume_mm3, rel=1e-9)
    assert build.dropped_components == approx.dropped_components


def test_a_released_build_makes_its_mesh_again():
    _, eng = _engine(0, resolution=60)
    build = eng.build(4.5)
    first = build.mesh()
    build.release()
    again = build.mesh()
    # The same triangles (CGAL's order can differ within a process: its boxes' ids are their addresses).
    assert len(first.faces) == len(again.faces)
    assert np.array_equal(np.sort(first.vertices[first.faces].reshape(-1, 9), axis=0),
                          np.sort(again.vertices[again.faces].reshape(-1, 9), axis=0))
    assert float(to_manifold(again).volume()) == pytest.approx(build.volume_mm3, rel=1e-9)


def test_manifold3d_boolean_when_the_native_difference_refuses(monkeypatch):
    """A self-intersecting operand (the native difference raises NativeInputError): manifold3d's boolean, robust to it."""
    from vesselcgal.errors import NativeInputError

    hull, eng = _engine(0, resolution=60)
    real = connect.load_native()

    def refusing_difference(*args, **kwargs):
        raise NativeInputError("first operand of the difference self-intersects")

    monkeypatch.setattr(connect, "load_native", lambda: types.SimpleNamespace(difference=refusing_difference))
    build = eng.build(4.5)
    assert build.connect_method == "manifold3d-boolean"
    assert "shell" in hull._solid  # made for the fallback, on first use
    expected = subtract_cavity(hull.shell_solid, build._cavity)
    assert build.volume_mm3 == expected.volume_mm3
    mesh = build.mesh()
    assert eng.connect_method() == "manifold3d-boolean"
    assert float(to_manifold(mesh).volume()) == pytest.approx(build.volume_mm3, rel=1e-9)
    monkeypatch.setattr(connect, "load_native", lambda: real)
    exact = eng.build(4.5 + 1e-3)
    assert exact.connect_method == "cgal-corefinement"
    assert exact.volume_mm3 == pytest.approx(expected.volume_mm3, rel=1e-3)


def test_component_volumes_of_two_spheres():
    a = trimesh.creation.icosphere(3, 10.0)
    b = trimesh.creation.icosphere(3, 4.0)
    b.apply_translation([1000.0, 0.0, 0.0])  # far from the origin: no cancellation either
    both = trimesh.util.concatenate([a, b])
    labels = np.r_[np.zeros(len(a.faces), int), np.ones(len(b.faces), int)]
    got = component_volumes(both.vertices, both.faces, labels, 2)
    assert got == pytest.approx([a.volume, b.volume], rel=1e-12)


def test_largest_mesh_part_drops_the_smaller_parts_and_counts_them():
    a = trimesh.creation.icosphere(3, 10.0)
    b = trimesh.creation.icosphere(2, 3.0)
    b.apply_translation([30.0, 0.0, 0.0])
    part = largest_mesh_part(trimesh.util.concatenate([b, a]))
    assert part.dropped_components == 1
    assert part.dropped_volume_mm3 == pytest.approx(b.volume, rel=1e-12)
    assert part.volume_mm3 == pytest.approx(a.volume, rel=1e-12)
    assert len(part.mesh().faces) == len(a.faces)
    assert part.volume_mm3 == pytest.approx(float(part.manifold.volume()), rel=1e-12)


def test_solver_keeps_the_mesh_of_the_build_it_can_still_output():
    """solve_for_target lets every build but the current best drop its mesh; the one it returns keeps it."""
    from vesselcgal.solver import solve_for_target

    class Build:
        def __init__(self, k):
            self.volume_mm3 = 1000.0 * (10.0 * k + 0.3 * np.sin(7.0 * k))  # the surrogate's bias varies with k
            self.released = False

        def release(self):
            self.released = True

    class Engine:
        grid = types.SimpleNamespace(spacing=0.5)
        k_max = 20.0

        def surrogate(self, k):
            return 1000.0 * 10.0 * k

        def build(self, k):
            return Build(k)

    solve, builds, _ = solve_for_target(Engine(), 42.0, epsilon=1e-6, k_start=3.0)
    assert len(builds) >= 2
    assert not builds[solve.k_mm].released
    assert all(b.released for k, b in builds.items() if k != solve.k_mm)


@pytest.mark.parametrize("depth", [0.0, 1.8])
def test_caps_tested_near_the_shell_agree_with_the_whole_hull(depth):
    """A sphere opened at its top and fanned shut: the fan's centre at the hole (clean) or pushed
    through the far side (crossing). The local test finds what the whole masked test finds."""
    import trimesh

    from vesselcgal._native_loader import load_native
    from vesselcgal.stages.connect import caps_clean_near_shell
    from vesselcgal.topology import boundary_loops

    s = trimesh.creation.icosphere(4, 10.0)
    keep = s.triangles_center[:, 2] < 8.0
    shell = trimesh.Trimesh(s.vertices, s.faces[keep], process=False)
    shell.remove_unreferenced_vertices()
    (loop,) = boundary_loops(shell)
    centre = shell.vertices[loop].mean(axis=0) - [0.0, 0.0, depth * 10.0]
    v = np.vstack([shell.vertices, centre])
    c = len(v) - 1
    fan = np.array([[loop[(i + 1) % len(loop)], loop[i], c] for i in range(len(loop))])
    f = np.vstack([shell.faces, fan]).astype(np.int64)
    tested = np.arange(len(f)) >= len(shell.faces)
    whole = len(load_native().self_intersections(v, f, 1, 0, tested)) == 0
    assert whole == (depth == 0.0)
    assert caps_clean_near_shell(v, f, len(shell.faces)) == whole
