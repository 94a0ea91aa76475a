"""I_out's sweep reaches the offset wall wherever I's normals are not square to the wall (Eq. 3)."""

import numpy as np
import trimesh

from vesselcgal.stages.constraints import MAX_SWEEP_FACTOR, sweep_walls
from vesselcgal.surface import Surface


def test_first_hits_measures_along_the_ray():
    """A ray against a plane: its distance to the hit (1/cos of the plane's distance), max_t past it or away."""
    plane = Surface(trimesh.Trimesh([[-50, -50, 0], [50, -50, 0], [50, 50, 0], [-50, 50, 0]], [[0, 1, 2], [0, 2, 3]],
                                    process=False), closed=False)
    origins = np.array([[0.0, 0.0, 4.0]] * 3)
    tilt = np.radians(50.0)
    directions = np.array([[0, 0, -1.0], [np.sin(tilt), 0, -np.cos(tilt)], [0, 0, 1.0]])
    t = plane.first_hits(origins, directions, 20.0)
    assert np.allclose(t, [4.0, 4.0 / np.cos(tilt), 20.0])
    assert np.allclose(plane.first_hits(origins[:1], directions[:1], 3.0), [3.0])


def test_sweep_walls_lie_between_the_thickness_and_its_cap():
    walls = np.array([0.0, 4.0, 4.0, 4.0])
    along = np.array([1.0, 3.0, 6.0, 100.0])  # a hit nearer than E's nearest point cannot be: rounding
    assert np.allclose(sweep_walls(walls, along), [0.0, 4.0, 6.0, MAX_SWEEP_FACTOR * 4.0])


def test_a_coarse_inner_patch_keeps_the_thick_rim(scans_dir):
    """blackVase's rim is up to 19 mm thick where its scanned inside curls towards the mouth, so I's
    normals there run 35 degrees and more off the way to E. I_out, swept against them by the thickness
    less k, stopped short of the offset wall; with I as coarse as a rough scan's proxy (44 k faces for
    its 207 k, within 0.23 mm of it) a ring of void opened inside the rim: V(6 mm) 2286 cm³ against
    2371 with the dense I (the voxel reference: 2345 either way; its I_out falls short too). Swept to
    where it meets E, both give the same wall (r = 300, the default), and so does the voxel reference."""
    from vesselcgal.engines import make_engine
    from vesselcgal.pipeline import load_inputs
    from vesselcgal.prepare import prepare_open_scan
    from vesselcgal.proxy import _with_raised_fans, boundary_loops, capped, rough_proxy, sub_mesh
    import vesselcgal.inputs as inputs_module

    split = prepare_open_scan(trimesh.load(scans_dir / "blackVase_open_scan.ply", process=False))
    shell, inner = split.shell.subdivide().subdivide(), split.inner.subdivide().subdivide()
    spacing = float(shell.extents.max()) / 300
    # The coarse I: I smoothed within a quarter cell and simplified, as a rough scan's field proxy is.
    loops = boundary_loops(inner)
    closed, owner = capped(inner, loops, "fan")
    closed = _with_raised_fans(closed, inner, loops)
    groups = np.r_[np.zeros(len(inner.faces), dtype=np.int64), np.full(len(owner), 2, dtype=np.int64)]
    made = rough_proxy(closed, groups, spacing)
    coarse = sub_mesh(made.mesh, made.groups == 0)
    coarse.remove_unreferenced_vertices()
    assert len(coarse.faces) < 0.3 * len(inner.faces)

    volumes = []
    measured_exactly = inputs_module.open_surface_proxy
    try:
        inputs_module.open_surface_proxy = lambda mesh, spacing: None  # each I as given
        for patch in (inner, coarse):
            vessel_inputs, _ = load_inputs(shell, patch, None)
            volumes.append(make_engine("cgal", vessel_inputs, 300).build(6.0).volume_mm3 / 1000.0)
    finally:
        inputs_module.open_surface_proxy = measured_exactly
    dense, coarse_v = volumes
    assert abs(coarse_v - dense) <= 0.003 * dense, volumes
    # The dense I's wall moves by little (2371.1 cm³ before the change; the voxel reference now 2368.0).
    assert abs(dense - 2371.1) <= 0.01 * 2371.1, volumes
