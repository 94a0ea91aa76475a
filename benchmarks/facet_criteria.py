"""Mesh_3 facet criteria on a real cavity field of the CGAL engine.

Builds the engine for a generated vessel, takes its exact cavity field at a
wall offset k, and meshes it with several (size, distance, angle) criteria:
seconds, faces, minimum angle and the cavity volume against the finest row.

    python -m benchmarks.facet_criteria [--vessel beaker_thick_floor] [--resolution 300] [--k 3.86]
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import trimesh

#: (size, distance) in cells, angle in degrees; the first row is the reference.
CRITERIA = [(1.5, 0.05, 25.0), (3, 0.1, 25.0), (3, 0.2, 25.0), (4, 0.1, 25.0), (4, 0.2, 25.0), (6, 0.1, 25.0)]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--vessel", default="beaker_thick_floor")
    parser.add_argument("--resolution", type=int, default=300)
    parser.add_argument("--k", type=float, default=3.86, help="wall offset, mm")
    args = parser.parse_args()

    from vesselcgal.blocks import BLOCK
    from vesselcgal.data import build_vessel
    from vesselcgal.engines import make_engine
    from vesselcgal.pipeline import load_inputs
    from vesselcgal.stages.isosurface import block_field
    from vesselcgal._native_loader import load_native as native

    v = build_vessel(args.vessel)
    inputs, _ = load_inputs(v.shell, v.inner, v.exterior)
    engine = make_engine("cgal", inputs, args.resolution)
    blocks, g, constant = engine.field(args.k, exact=True)
    lat, h = engine.lattice, engine.h
    corners = lat.corners(np.union1d(blocks, np.flatnonzero(constant > 0)))
    lo = engine.grid.node_points(corners.min(axis=0) - 1)
    hi = engine.grid.node_points(corners.max(axis=0) + BLOCK + 1)
    centre, radius = 0.5 * (lo + hi), 0.5 * float(np.linalg.norm(hi - lo)) + h
    print("| size / distance (cells) | angle | s | faces | min angle | volume vs first row |")
    print("|---|---|---|---|---|---|")
    ref = None
    for size, dist, angle in CRITERIA:
        t = time.perf_counter()
        vv, ff = native().isosurface_blocks(
            *block_field(lat, blocks, g, constant), np.asarray(engine.grid.origin), h, centre, radius,
            size * h, dist * h, angle, 1e-6,
        )
        seconds = time.perf_counter() - t
        mesh = trimesh.Trimesh(vv, ff, process=False)
        ref = mesh.volume if ref is None else ref
        print(f"| {size:g} / {dist:g} | {angle:g} | {seconds:.2f} | {len(ff)} | "
              f"{np.degrees(mesh.face_angles.min()):.1f} | {(mesh.volume - ref) / ref:+.1e} |")


if __name__ == "__main__":
    main()
