"""Measure the isosurface triangulation choice of the CGAL engine.

A torus (R = 30 mm, r = 10 mm) sampled on grids like the engine's (its
signed distance, r cells along the longest side) is triangulated by CGAL
Mesh_3 at several facet criteria and by marching cubes; the table gives
seconds, triangles, the minimum and 5th-percentile triangle angle, and the
volume error against the analytic torus volume 2 π² R r².

    python -m benchmarks.isosurface_choice [--resolutions 100,150,300]
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np
import trimesh

from vesselcgal._native_loader import load_native

R_MAJOR, R_MINOR = 30.0, 10.0


def torus_field(resolution: int) -> tuple[np.ndarray, np.ndarray, float]:
    half = np.array([R_MAJOR + R_MINOR, R_MAJOR + R_MINOR, R_MINOR]) + 3.0
    h = 2 * half.max() / resolution
    axes = [np.arange(-half[a], half[a] + h, h) for a in range(3)]
    X, Y, Z = np.meshgrid(*axes, indexing="ij")
    q = np.sqrt(X**2 + Y**2) - R_MAJOR
    field = R_MINOR - np.sqrt(q**2 + Z**2)  # positive inside
    return field, np.array([a[0] for a in axes]), h


def angles_deg(mesh: trimesh.Trimesh) -> np.ndarray:
    return np.degrees(mesh.face_angles.ravel())


def measure(name: str, fn) -> dict:
    t = time.perf_counter()
    mesh = fn()
    seconds = time.perf_counter() - t
    true_volume = 2 * np.pi**2 * R_MAJOR * R_MINOR**2
    a = angles_deg(mesh)
    return {
        "method": name,
        "seconds": round(seconds, 3),
        "triangles": int(len(mesh.faces)),
        "min_angle_deg": round(float(a.min()), 2),
        "p5_angle_deg": round(float(np.percentile(a, 5)), 2),
        "volume_error": float((mesh.volume - true_volume) / true_volume),
        "watertight": bool(mesh.is_watertight),
    }


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--resolutions", default="100,150,300")
    parser.add_argument("--out", default="benchmarks/results/isosurface_choice.json")
    args = parser.parse_args()
    native = load_native()
    from skimage.measure import marching_cubes

    rows = []
    for r in (int(x) for x in args.resolutions.split(",")):
        field, origin, h = torus_field(r)

        def mc():
            v, f, _, _ = marching_cubes(field, 0.0, spacing=(h, h, h))
            mesh = trimesh.Trimesh(v + origin, f)
            if mesh.volume < 0:  # skimage orients by the gradient; the engine flips it the same way
                mesh.invert()
            return mesh

        rows.append({"resolution": r, **measure("marching cubes (skimage)", mc)})
        for size, dist in ((1.0, 0.1), (1.0, 0.25), (2.0, 0.25)):

            def mesh3(size=size, dist=dist):
                v, f = native.isosurface(np.ascontiguousarray(field), origin, h, size * h, dist * h, 25.0, 1e-6)
                return trimesh.Trimesh(v, f)

            rows.append({"resolution": r, **measure(f"Mesh_3 size {size}h dist {dist}h", mesh3)})
    print("| r | method | s | triangles | min angle | 5% angle | volume error | closed |")
    print("|---|---|---|---|---|---|---|---|")
    for row in rows:
        print(
            f"| {row['resolution']} | {row['method']} | {row['seconds']} | {row['triangles']} | {row['min_angle_deg']} | "
            f"{row['p5_angle_deg']} | {100 * row['volume_error']:+.3f}% | {row['watertight']} |"
        )
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(rows, indent=2))


if __name__ == "__main__":
    main()
