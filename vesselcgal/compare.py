"""Comparing two closed vessels (paper Fig. 9): volumes, capacities, filling curves, surface distances.

Typical use: a reconstruction against the complete scan it was made from, or
two reconstructions (engines, resolutions, densities) against each other.  Both
meshes are closed material solids in the same frame.

Surface distances are symmetric: points are sampled on each surface (area
weighted, with a fixed seed, so the numbers are reproducible) and their exact
distances to the other surface are computed with the CGAL AABB tree
(:func:`vesselcgal.surface.exact_distance`, threaded).  The vertices of
each mesh are added to its samples for the maximum (the Hausdorff distance is
usually reached at a corner), not to the mean and percentile, which stay area
weighted.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np
import trimesh

from . import capacity as cap
from .density import closed_volume_cm3
from .errors import BadInputError
from .io import load_mesh, units_scale
from .sanity import (
    closed_mesh_warnings,
    closed_opening_direction,
    longest_side_mm,
    nearest_axis,
    scale_mismatch_warning,
    up_axis_hint,
)
from .surface import exact_distance
from .volume import signed_volume

__all__ = [
    "SurfaceDistances",
    "Comparison",
    "surface_samples",
    "surface_distances",
    "compare_vessels",
]

#: Default number of area-weighted samples per surface.
DEFAULT_SAMPLES = 20000
#: Heights of the common grid on which the filling curves are compared.
_CURVE_GRID = 512


@dataclass(frozen=True)
class SurfaceDistances:
    """Statistics of the distances from sample points of one surface to another, mm.

    Attributes
    ----------
    mean_mm, p95_mm : float
        Mean and 95th percentile over the area-weighted samples.
    max_mm : float
        Maximum over the samples and the vertices.
    n_points : int
        Number of area-weighted samples.
    """

    mean_mm: float
    p95_mm: float
    max_mm: float
    n_points: int

    def to_dict(self) -> dict:
        """JSON-ready ``{mean_mm, p95_mm, max_mm, n_points}``."""
        return {"mean_mm": float(self.mean_mm), "p95_mm": float(self.p95_mm), "max_mm": float(self.max_mm),
                "n_points": int(self.n_points)}


@dataclass(frozen=True, eq=False)
class Comparison:
    """The comparison of vessels A and B.

    Attributes
    ----------
    name_a, name_b : str
    material_volume_a_cm3, material_volume_b_cm3 : float
        Volumes of the closed meshes, cm³.
    capacity_a, capacity_b : vesselcgal.capacity.CapacityResult
        Brim-full capacities, levels and filling curves.
    curve_max_abs_diff_ml : float
        Largest ``|V_B(z) − V_A(z)|`` over the fill heights z (absolute heights;
        above its fill plane a vessel holds its brim-full capacity), ml.
    curve_max_diff_height_mm : float
        The height where it is reached, mm.
    levels : tuple of dict
        Per fraction f of each vessel's own inner height: ``fraction,
        height_a_mm, ml_a, height_b_mm, ml_b, diff_ml`` (B − A), and
        ``ml_b_at_height_a`` (B filled to A's height).
    a_to_b, b_to_a, symmetric : SurfaceDistances
        Distances from A's samples to B, from B's to A, and both pooled
        (the symmetric maximum is the Hausdorff distance).
    warnings : tuple of str
        Doubts about the units and the frames (a mesh of no vessel's size, a
        mouth facing away from ``up``, A and B of very different sizes or
        facing different ways): their differences are then no measurement.
    """

    name_a: str
    name_b: str
    material_volume_a_cm3: float
    material_volume_b_cm3: float
    capacity_a: Any
    capacity_b: Any
    curve_max_abs_diff_ml: float
    curve_max_diff_height_mm: float
    levels: tuple
    a_to_b: SurfaceDistances
    b_to_a: SurfaceDistances
    symmetric: SurfaceDistances
    warnings: tuple = ()

    def to_dict(self) -> dict:
        """JSON-ready summary (the filling curves are included)."""
        ca, cb = self.capacity_a, self.capacity_b
        return {
            "a": {"name": self.name_a, "material_volume_cm3": float(self.material_volume_a_cm3), **ca.to_dict()},
            "b": {"name": self.name_b, "material_volume_cm3": float(self.material_volume_b_cm3), **cb.to_dict()},
            "material_volume_diff_cm3": float(self.material_volume_b_cm3 - self.material_volume_a_cm3),
            "capacity_diff_ml": float(cb.capacity_ml - ca.capacity_ml),
            "capacity_rel_diff": float((cb.capacity_ml - ca.capacity_ml) / ca.capacity_ml),
            "fill_plane_diff_mm": float(cb.fill_plane_height_mm - ca.fill_plane_height_mm),
            "floor_diff_mm": float(cb.floor_height_mm - ca.floor_height_mm),
            "filling_curve": {
                "max_abs_diff_ml": float(self.curve_max_abs_diff_ml),
                "at_height_mm": float(self.curve_max_diff_height_mm),
                "levels": [dict(r) for r in self.levels],
            },
            "surface_distance": {
                "a_to_b": self.a_to_b.to_dict(),
                "b_to_a": self.b_to_a.to_dict(),
                "symmetric": self.symmetric.to_dict(),
            },
            "warnings": list(self.warnings),
        }


def surface_samples(mesh: trimesh.Trimesh, count: int = DEFAULT_SAMPLES, seed: int = 0) -> np.ndarray:
    """Area-weighted sample points on a mesh surface, reproducible.

    Parameters
    ----------
    mesh : trimesh.Trimesh
    count : int
        Number of points, at least 1.
    seed : int
        Seed of the random generator (the same seed gives the same points).

    Returns
    -------
    numpy.ndarray
        (count, 3) points on the surface.

    Raises
    ------
    BadInputError
        When ``count`` < 1 or the mesh has no area.
    """
    if isinstance(count, bool) or not isinstance(count, (int, np.integer)) or count < 1:
        raise BadInputError(f"the number of samples must be a positive integer, got {count!r}")
    if not mesh.area > 0:
        raise BadInputError("cannot sample a mesh without area")
    pts, _ = trimesh.sample.sample_surface(mesh, int(count), seed=int(seed))
    return np.ascontiguousarray(pts, dtype=np.float64)


def _stats(d_samples: np.ndarray, d_extra: np.ndarray) -> SurfaceDistances:
    mx = float(max(d_samples.max(initial=0.0), d_extra.max(initial=0.0)))
    return SurfaceDistances(float(d_samples.mean()), float(np.percentile(d_samples, 95)), mx, int(len(d_samples)))


def surface_distances(
    a: trimesh.Trimesh, b: trimesh.Trimesh, *, count: int = DEFAULT_SAMPLES, seed: int = 0
) -> tuple[SurfaceDistances, SurfaceDistances, SurfaceDistances]:
    """Symmetric surface distances between two meshes (same frame and units).

    Parameters
    ----------
    a, b : trimesh.Trimesh
    count : int
        Area-weighted samples per surface.
    seed : int
        Seed of the sampling.

    Returns
    -------
    (SurfaceDistances, SurfaceDistances, SurfaceDistances)
        A → B, B → A, and both pooled.
    """

    def dist(src: trimesh.Trimesh, dst: trimesh.Trimesh, s: int) -> tuple[np.ndarray, np.ndarray]:
        pts = surface_samples(src, count, s)
        v = np.ascontiguousarray(dst.vertices, dtype=np.float64)
        f = np.ascontiguousarray(dst.faces, dtype=np.int64)
        d = exact_distance(v, f, np.vstack([pts, np.asarray(src.vertices, dtype=np.float64)]))
        return d[: len(pts)], d[len(pts):]

    ab, ab_v = dist(a, b, seed)
    ba, ba_v = dist(b, a, seed + 1)
    return _stats(ab, ab_v), _stats(ba, ba_v), _stats(np.concatenate([ab, ba]), np.concatenate([ab_v, ba_v]))


def _curve_at(res: Any, z: np.ndarray) -> np.ndarray:
    """Liquid held (ml) when filled to heights z: 0 below the floor, brim-full above the fill plane."""
    return np.interp(z, res.curve_heights_mm, res.curve_ml, left=0.0, right=float(res.capacity_ml))


def compare_vessels(
    a: Any,
    b: Any,
    *,
    units: str = "mm",
    up: str = "+z",
    levels: Sequence[float] = (0.25, 0.5, 0.75, 0.9),
    n_samples: int = DEFAULT_SAMPLES,
    seed: int = 0,
    n_curve: int = 64,
    names: tuple[str, str] | None = None,
) -> Comparison:
    """Compare two closed vessels: material volumes, capacities, filling curves and surfaces.

    Parameters
    ----------
    a, b : path or trimesh.Trimesh
        Closed material solids in the same frame (A is the reference).
    units : {"mm", "cm", "m", "in"}
        Units of both meshes (results are in mm, cm³ and ml).
    up : str
        Up axis of both meshes, e.g. "+z" or "-y".
    levels : sequence of float
        Fractions of the inner height at which the fillings are compared.
    n_samples : int
        Area-weighted surface samples per mesh.
    seed : int
        Seed of the surface sampling.
    n_curve : int
        Points of each filling curve.
    names : (str, str), optional
        Names reported for A and B (default: the paths, or "A" and "B").

    Returns
    -------
    Comparison

    Raises
    ------
    BadInputError
        An unreadable or open mesh, one that holds no liquid, or bad parameters.
    """

    scale = units_scale(units)
    rotation = cap.up_axis_rotation(up)
    if names is None:
        names = tuple(  # type: ignore[assignment]
            default if isinstance(src, trimesh.Trimesh) else str(src) for src, default in ((a, "A"), (b, "B"))
        )
    meshes, volumes, caps = [], [], []
    for src, name in zip((a, b), names):
        m = load_mesh(src, what=f"vessel {name}" if isinstance(src, trimesh.Trimesh) else "vessel")
        m.vertices = (np.asarray(m.vertices) * scale) @ rotation.T
        volumes.append(closed_volume_cm3(m, units="mm", what=f"vessel {name}"))
        if signed_volume(m) < 0:
            m.invert()
        try:
            caps.append(cap.measure_capacity(cap.prepare_vessel(m, what=f"vessel {name}"), levels=levels, n_curve=n_curve))
        except BadInputError as exc:  # holds nothing standing so: say which way its mouth faces, when not up
            raise BadInputError(f"{exc}{up_axis_hint(m, rotation, up)}") from None
        meshes.append(m)
    ca, cb = caps
    lo = min(ca.floor_height_mm, cb.floor_height_mm)
    hi = max(ca.fill_plane_height_mm, cb.fill_plane_height_mm)
    z = np.union1d(np.linspace(lo, hi, _CURVE_GRID), np.concatenate([ca.curve_heights_mm, cb.curve_heights_mm]))
    diff = _curve_at(cb, z) - _curve_at(ca, z)
    i = int(np.argmax(np.abs(diff)))
    rows = []
    for (f, ha, va), (_, hb, vb) in zip(ca.levels, cb.levels):
        rows.append({
            "fraction": float(f),
            "height_a_mm": float(ha),
            "ml_a": float(va),
            "height_b_mm": float(hb),
            "ml_b": float(vb),
            "diff_ml": float(vb - va),
            "ml_b_at_height_a": float(_curve_at(cb, np.array([ha]))[0]),
        })
    ab, ba, sym = surface_distances(meshes[0], meshes[1], count=n_samples, seed=seed)
    warnings = _frame_warnings(meshes, names, caps, rotation, scale, up, units)
    return Comparison(
        name_a=names[0],
        name_b=names[1],
        material_volume_a_cm3=volumes[0],
        material_volume_b_cm3=volumes[1],
        capacity_a=ca,
        capacity_b=cb,
        curve_max_abs_diff_ml=float(abs(diff[i])),
        curve_max_diff_height_mm=float(z[i]),
        levels=tuple(rows),
        a_to_b=ab,
        b_to_a=ba,
        symmetric=sym,
        warnings=tuple(warnings),
    )


def _frame_warnings(meshes, names, caps, rotation: np.ndarray, scale: float, up: str, units: str) -> list[str]:
    """The doubts of :func:`vesselcgal.sanity.closed_mesh_warnings` for each mesh, and between the two."""

    out = []
    for m, name, c in zip(meshes, names, caps):
        as_given = m.copy()
        as_given.vertices = np.asarray(m.vertices) @ rotation  # back to the input's frame (in mm)
        out += [f"{name}: {w}" for w in closed_mesh_warnings(
            m, rotation, up, units, capacity_ml=c.capacity_ml,
            capacity_with_up=lambda axis, g=as_given: cap.measure_capacity(cap.to_z_up(g, axis), n_curve=50).capacity_ml)]
    w = scale_mismatch_warning(longest_side_mm(meshes[0]), longest_side_mm(meshes[1]))
    if w:
        out.append(w)
    da, db = (closed_opening_direction(m) for m in meshes)
    if np.any(da) and np.any(db) and float(np.dot(da, db)) < np.cos(np.radians(45.0)):
        fa, fb = (nearest_axis(rotation.T @ d) for d in (da, db))
        out.append(f"A's mouth faces {fa} and B's {fb} in the input's coordinates, "
                   f"{np.degrees(np.arccos(np.clip(np.dot(da, db), -1, 1))):.0f}° apart: are they in the same frame?")
    return out
