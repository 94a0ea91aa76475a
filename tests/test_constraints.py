"""I_out's sweep reaches the offset wall wherever I's normals are not square to the wall (Eq. 3)."""

import numpy as np
import trimesh

from vesselcgal.stages.constraints import MAX_SWEEP_FACTOR, sweep_walls
from vesselcgal.surface import Surface

_PLANE = trimesh.Trimesh([[-50, -50, 0], [50, -50, 0], [50, 50, 0], [-50, 50, 0]], [[0, 1, 2], [0, 2, 3]], process=False)
_TILT = np.radians(50.0)
#: From 4 mm above the plane: straight down, tilted by 50 degrees, away from it, in its own plane's
#: height but parallel to it (no hit).
_ORIGINS = np.array([[0.0, 0.0, 4.0]] * 3)
_DIRECTIONS = np.array([[0, 0, -1.0], [np.sin(_TILT), 0, -np.cos(_TILT)], [0, 0, 1.0]])


def test_first_hits_measures_along_the_ray():
    """A ray against a plane: its distance to the hit (1/cos of the plane's distance), max_t past it or away."""
    plane = Surface(_PLANE, closed=False)
    assert np.allclose(plane.first_hits(_ORIGINS, _DIRECTIONS, 20.0), [4.0, 4.0 / np.cos(_TILT), 20.0])
    assert np.allclose(plane.first_hits(_ORIGINS[:1], _DIRECTIONS[:1], 3.0), [3.0])
    # A ray in the plane itself meets it along a segment from its origin; a zero direction meets nothing.
    assert np.allclose(plane.first_hits(np.array([[0.0, 0, 0], [0, 0, 4]]), np.array([[1.0, 0, 0], [0, 0, 0]]), 9.0),
                       [0.0, 9.0])


def test_the_voxel_reference_traces_the_same_distances():
    """Sphere tracing the voxel field of the plane stops within a cell of the hit, never past it by more than
    the field's own error (its samples lie on the plane, a hair farther than the plane itself)."""
    from vesselcgal.engines.voxel import _traced
    from vesselcgal.grid import Grid
    from vesselcgal.stages.distance import voxel_distance

    grid = Grid.around(np.array([-20.0, -20.0, -4.0]), np.array([20.0, 20.0, 12.0]), 80, 2)
    field = voxel_distance(_PLANE.vertices, _PLANE.faces, grid)
    t = _traced(field, grid, _ORIGINS, _DIRECTIONS, np.array([20.0, 20.0, 20.0]))
    exact = np.array([4.0, 4.0 / np.cos(_TILT), 20.0])
    assert np.all(t <= exact + 0.01 * grid.spacing) and np.all(t >= exact - grid.spacing / np.cos(_TILT)), (t, exact)
    assert np.allclose(_traced(field, grid, _ORIGINS[:1], _DIRECTIONS[:1], np.array([0.0])), [0.0])


def test_sweep_walls_lie_between_the_thickness_and_its_cap():
    """The distance along the sweep, never below the wall's thickness (rounding) nor above its cap."""
    walls = np.array([0.0, 4.0, 4.0, 4.0])
    along = np.array([1.0, 3.0, 6.0, 100.0])
    assert np.allclose(sweep_walls(walls, along), [0.0, 4.0, 6.0, MAX_SWEEP_FACTOR * 4.0])


def test_a_coarse_inner_patch_keeps_the_thick_rim(scans_dir, monkeypatch):
    """blackVase's rim is up to 19 mm thick where its scanned inside curls towards the mouth, so I's
    normals there run 35 degrees and more off the way to E. I_out, swept against them by the thickness
    less k, stopped short of the offset wall; with I as coarse as a rough scan's proxy (44 k faces for
    its 207 k, within 0.23 mm of it) a ring of void opened inside the rim: V(6 mm) 2286 cm³ against
    2371 with the dense I. Swept to where it meets E, both give the same wall (r = 300, the default)."""
    import vesselcgal.inputs as inputs_module
    from vesselcgal.engines import make_engine
    from vesselcgal.pipeline import load_inputs
    from vesselcgal.prepare import prepare_open_scan
    from vesselcgal.proxy import _with_raised_fans, boundary_loops, capped, rough_proxy, sub_mesh

    split = prepare_open_scan(trimesh.load(scans_dir / "blackVase_open_scan.ply", process=False))
    shell, inner = split.shell.subdivide().subdivide(), split.inner.subdivide().subdivide()
    spacing = float(shell.extents.max()) / 300
    # The coarse I: I smoothed within a quarter cell and simplified, as open_surface_proxy makes a rough
    # scan's (its strict proxy, which this smooth I would get, is the exact surface's vertices).
    loops = boundary_loops(inner)
    closed, owner = capped(inner, loops, "fan")
    closed = _with_raised_fans(closed, inner, loops)
    groups = np.r_[np.zeros(len(inner.faces), dtype=np.int64), np.full(len(owner), 2, dtype=np.int64)]
    made = rough_proxy(closed, groups, spacing)
    coarse = sub_mesh(made.mesh, made.groups == 0)
    coarse.remove_unreferenced_vertices()
    assert len(coarse.faces) < 0.3 * len(inner.faces)

    monkeypatch.setattr(inputs_module, "open_surface_proxy", lambda mesh, spacing: None)  # each I as given
    volumes = []
    for patch in (inner, coarse):
        vessel_inputs, _ = load_inputs(shell, patch, None)
        volumes.append(make_engine("cgal", vessel_inputs, 300).build(6.0).volume_mm3 / 1000.0)
    dense, coarse_v = volumes
    assert abs(coarse_v - dense) <= 0.003 * dense, volumes
    # The dense I's wall moves by little (2371.1 cm³ before the change; the voxel reference now 2368.0).
    assert abs(dense - 2371.1) <= 0.01 * 2371.1, volumes
