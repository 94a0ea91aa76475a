"""Filling capacity of a vessel, computed exactly with manifold3d booleans.

The input is the closed *material* solid of a vessel (millimetres, up axis +z):
a cup, a mug with a handle, a jar.  Its cavity is open to the outside through
the mouth.  Liquid poured in fills the cavity up to a horizontal fill plane.

The liquid below a plane ``z = h`` is obtained without voxels:

1. the air around the vessel is computed once as ``box - vessel`` (a box that
   encloses the mesh with a margin; sealed internal voids of the material are
   dropped, they can never be filled);
2. that air is cut at ``z = h`` and split into connected components;
3. the components that touch the margin of the box are the outside air; the
   others are enclosed pockets whose top lies on the fill plane - the liquid.

The brim-full fill plane (:func:`spill_height`) is where the liquid starts to
spill: above it the pocket merges with the outside air and the enclosed volume
collapses.  It is found by a coarse scan followed by a bisection on "the pocket
that held liquid still exists", and is finally snapped to the height of a mesh
vertex (on a triangle mesh the pocket can only merge with the outside at a
vertex height), so a flat rim gives its exact height.

All volumes are in mm^3 internally; public results are in ml (= cm^3 = mm^3 /
1000).
"""

from __future__ import annotations

import csv
import io
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Sequence, Union

import manifold3d
import numpy as np
import trimesh

from ._native_loader import load_native
from .errors import BadInputError, InvalidOutputError
from .io import atomic_write_bytes
from .memo import cached_value
from .options import normalised_up
from .stages.connect import component_volumes
from .topology import label_members, mesh_topology
from .volume import mesh_manifold, signed_volume

__all__ = [
    "CapacityResult",
    "PreparedVessel",
    "prepare_vessel",
    "liquid_below",
    "spill_height",
    "floor_height",
    "capacity_at",
    "filling_curve",
    "measure_capacity",
    "up_axis_rotation",
    "to_z_up",
]

_MM3_PER_ML = 1000.0
#: Relative precision of the spill-height bisection (fraction of the mesh height).
DEFAULT_REL_TOL = 1e-4
#: Samples of the first (coarse) and of the fallback (fine) scan for a pocket.
_COARSE_SAMPLES = 16
_FINE_SAMPLES = 128
#: How many vertex heights just below the bisection bracket top are tried for snapping.
_SNAP_CANDIDATES = 3

_UP_ROTATIONS = {
    "+z": ((1, 0, 0), (0, 1, 0), (0, 0, 1)),
    "-z": ((1, 0, 0), (0, -1, 0), (0, 0, -1)),  # 180 deg about x
    "+x": ((0, 0, -1), (0, 1, 0), (1, 0, 0)),  # -90 deg about y
    "-x": ((0, 0, 1), (0, 1, 0), (-1, 0, 0)),  # +90 deg about y
    "+y": ((1, 0, 0), (0, 0, -1), (0, 1, 0)),  # +90 deg about x
    "-y": ((1, 0, 0), (0, 0, 1), (0, -1, 0)),  # -90 deg about x
}


# --------------------------------------------------------------------------- #
# Prepared vessel: the expensive, height-independent part, computed once.
# --------------------------------------------------------------------------- #
@dataclass(frozen=True, eq=False)
class PreparedVessel:
    """A vessel ready for repeated liquid queries.

    Build it with :func:`prepare_vessel`; every public function of this module
    accepts it in place of a mesh, which avoids converting the mesh and
    computing the surrounding air again.

    Attributes
    ----------
    solid : manifold3d.Manifold
        The material of the vessel.
    air : manifold3d.Manifold
        ``box - solid`` without sealed internal voids (the air that liquid or
        outside air can occupy).
    bounds : numpy.ndarray
        (2, 3) axis-aligned bounds of the solid, mm.
    margin : float
        Margin between the solid's bounds and the enclosing box, mm.
    vertex_z : numpy.ndarray
        Sorted unique vertex heights of the solid (candidate spill heights).
    z_eps : float
        A plane closer than this to a vertex height is moved this far below
        the lowest such vertex before cutting (see :func:`_pockets`), mm.
    """

    solid: manifold3d.Manifold
    air: manifold3d.Manifold
    bounds: np.ndarray
    margin: float
    vertex_z: np.ndarray
    z_eps: float
    #: The checked triangle mesh of ``solid`` when one was given (its surface guides the spill search).
    mesh: trimesh.Trimesh | None = field(default=None, repr=False)

    @property
    def z_min(self) -> float:
        """Lowest z of the vessel, mm."""
        return float(self.bounds[0, 2])

    @property
    def z_max(self) -> float:
        """Highest z of the vessel, mm."""
        return float(self.bounds[1, 2])

    @property
    def height(self) -> float:
        """Extent of the vessel along z, mm."""
        return self.z_max - self.z_min

    @property
    def tiny_volume(self) -> float:
        """Volume below which a pocket is treated as numerical noise, mm^3."""
        ext = self.bounds[1] - self.bounds[0]
        return 1e-9 * float(np.prod(np.maximum(ext, 1e-9)))


MeshLike = Union[trimesh.Trimesh, manifold3d.Manifold, PreparedVessel]


def _bbox(m: manifold3d.Manifold) -> np.ndarray:
    return np.asarray(m.bounding_box(), dtype=np.float64).reshape(2, 3)


def _check_trimesh(mesh: trimesh.Trimesh, what: str) -> trimesh.Trimesh:
    """Return a watertight, outward-oriented version of ``mesh`` or raise."""
    if len(mesh.faces) == 0 or len(mesh.vertices) == 0:
        raise BadInputError(f"{what} is empty (no faces)")
    if not np.all(np.isfinite(mesh.vertices)):
        raise BadInputError(f"{what} has non-finite vertex coordinates")
    # The edge topology (one sort, kept on the mesh) rather than trimesh's properties.
    if not mesh_topology(mesh).closed:
        merged = mesh.copy()
        merged.merge_vertices()
        if mesh_topology(merged).closed:
            mesh = merged
        else:
            counts = mesh_topology(merged).counts
            n_open = int(np.count_nonzero(counts == 1))
            n_nonman = int(np.count_nonzero(counts > 2))
            raise BadInputError(
                f"{what} is not watertight ({n_open} boundary edges, {n_nonman} "
                "non-manifold edges): capacity needs the closed material solid; "
                "close the holes first"
            )
    # The checks may have converted this mesh already. manifold3d pairs every half-edge with
    # one running the other way, so a Manifold made of these faces proves their winding
    # consistent (a 2 M-face output's winding test took 0.25 s); its volume has the same sign,
    # without the (F, 3, 3) triangles of a second divergence sum.
    converted = cached_value(mesh, "manifold")
    if converted is None and not mesh_topology(mesh).winding_consistent:
        raise BadInputError(f"{what} has inconsistent face winding (some faces are flipped)")
    if (converted.volume() if converted is not None else signed_volume(mesh)) < 0:  # inside-out: fix it
        mesh = mesh.copy()
        mesh.invert()
    return mesh


def prepare_vessel(mesh: MeshLike, *, what: str = "vessel mesh") -> PreparedVessel:
    """Validate a vessel and precompute the air around it.

    Parameters
    ----------
    mesh : trimesh.Trimesh or manifold3d.Manifold or PreparedVessel
        Closed material solid of the vessel, mm, up axis +z.  A prepared
        vessel is returned unchanged.
    what : str
        Name of the input, used in error messages.

    Returns
    -------
    PreparedVessel

    Raises
    ------
    BadInputError
        When the mesh is empty, not watertight, inconsistently wound, rejected
        by manifold3d, flat along z, or not a mesh at all.
    """
    if isinstance(mesh, PreparedVessel):
        return mesh
    one_surface = False
    if isinstance(mesh, trimesh.Trimesh):
        mesh = _check_trimesh(mesh, what)
        # Kept on the mesh by the output's checks (its component count).
        one_surface = mesh_topology(mesh).face_components[0] == 1
        try:
            solid = mesh_manifold(mesh, what=what)  # the checks may have converted this mesh already
        except InvalidOutputError as exc:
            raise BadInputError(str(exc)) from exc
    elif isinstance(mesh, manifold3d.Manifold):
        status = mesh.status()
        if status != manifold3d.Error.NoError:
            raise BadInputError(f"{what} is not a valid manifold (manifold3d: {status.name})")
        solid = mesh
    else:
        raise BadInputError(
            f"{what} must be a trimesh.Trimesh or manifold3d.Manifold, got {type(mesh).__name__}"
        )
    if solid.is_empty() or solid.volume() <= 0:
        raise BadInputError(f"{what} encloses no volume")
    bounds = _bbox(solid)
    ext = bounds[1] - bounds[0]
    if ext[2] <= 0 or not np.all(np.isfinite(ext)):
        raise BadInputError(f"{what} has no extent along z; it cannot hold liquid")
    margin = max(0.05 * float(ext.max()), 1.0)
    lo, hi = bounds[0] - margin, bounds[1] + margin
    box = manifold3d.Manifold.cube(tuple(hi - lo)).translate(tuple(lo))
    air = box - solid
    # decompose() splits by surface connectivity: the box shell (positive volume),
    # the vessel's outer shells (negative) and sealed voids (positive, away from
    # the margin).  Voids can never be filled: merge them into the material.
    if one_surface:
        # A void would be a surface of its own: a vessel of one connected surface has none, and
        # the decomposition (a second pass over the dense air) is not needed. The air is
        # evaluated on the first cut, if ever (see _air_below).
        voids = []
    else:
        voids = [
            p
            for p in air.decompose()
            if p.volume() > 0 and not _touches_margin(_bbox(p), bounds, margin, top=True)
        ]
    if voids:
        solid = solid + manifold3d.Manifold.compose(voids)
        air = box - solid
    if isinstance(mesh, trimesh.Trimesh) and not voids and solid.num_vert() == len(mesh.vertices):
        # The solid's vertices are the mesh's, as given: no copy of the dense solid's mesh.
        vz = np.unique(np.asarray(mesh.vertices[:, 2], dtype=np.float64))
    else:
        vz = np.unique(np.asarray(solid.to_mesh64().vert_properties[:, 2], dtype=np.float64))
    z_eps = max(1e-9 * float(ext.max()), 100.0 * float(solid.get_tolerance()))
    return PreparedVessel(solid=solid, air=air, bounds=bounds, margin=margin, vertex_z=vz, z_eps=z_eps,
                          mesh=mesh if isinstance(mesh, trimesh.Trimesh) and not voids else None)


def _touches_margin(bb: np.ndarray, bounds: np.ndarray, margin: float, *, top: bool = False) -> bool:
    """Whether a component's bbox reaches into the margin around the vessel (outside air)."""
    eps = 0.5 * margin
    if np.any(bb[0, :2] < bounds[0, :2] - eps) or np.any(bb[1, :2] > bounds[1, :2] + eps):
        return True
    if bb[0, 2] < bounds[0, 2] - eps:
        return True
    return bool(top and bb[1, 2] > bounds[1, 2] + eps)


def _cut_height(vessel: PreparedVessel, height: float) -> float:
    """Where :func:`_pockets` cuts for ``height``: ``z_eps`` below the lowest vertex height within ``z_eps`` of it."""
    vz, eps = vessel.vertex_z, vessel.z_eps
    i0, i1 = np.searchsorted(vz, [height - eps, height + eps], side="left")
    if i1 > i0:
        height = float(vz[i0]) - eps
    return height


#: manifold3d's ``decompose()`` copies the whole cut once per piece: 618 pieces of a rough rim's
#: 514 k-triangle cut took 22 s, and the two of a 1.9 M-triangle cut 0.5 s, most of it for the
#: outside air, which is dropped anyway. Cuts are split by their own triangles instead; True splits
#: them by ``decompose()`` (the tests compare the two).
_BY_DECOMPOSE = False


def _cut_pieces(cut: manifold3d.Manifold, vessel: PreparedVessel) -> list[manifold3d.Manifold]:
    """``cut.decompose()``, less the pieces :func:`_pockets` drops anyway.

    The pieces are labelled by a union-find over the cut's triangles, measured
    (signed volume, bounding box) on its arrays, and only those :func:`_pockets`
    can keep are made into manifolds, each from its own triangles: every
    negative shell, and the positive ones neither tiny nor touching the box
    margin (the outside air).
    """

    if _BY_DECOMPOSE:
        return cut.decompose()
    mesh = cut.to_mesh64()
    v = np.asarray(mesh.vert_properties[:, :3], dtype=np.float64)
    f = np.asarray(mesh.tri_verts, dtype=np.int64)
    if len(f) == 0:
        return []
    # A manifold's pieces are its vertex-connected ones (manifold3d splits pinched vertices):
    # a union-find over each triangle's corners, no edge sort.
    n, vertex_labels = load_native().component_labels(len(v), np.r_[f[:, 0], f[:, 1]], np.r_[f[:, 1], f[:, 2]])
    labels = vertex_labels[f[:, 0]]
    volumes = component_volumes(v, f, labels, n)
    # Bounds per piece over its vertices (every vertex of a manifold is used by its triangles).
    lo = np.full((3, n), np.inf)
    hi = np.full((3, n), -np.inf)
    for axis in range(3):
        np.minimum.at(lo[axis], vertex_labels, v[:, axis])
        np.maximum.at(hi[axis], vertex_labels, v[:, axis])
    wanted = [i for i in range(n) if volumes[i] < 0 or (volumes[i] > vessel.tiny_volume and not _touches_margin(
        np.stack([lo[:, i], hi[:, i]]), vessel.bounds, vessel.margin))]
    members = label_members(labels, n)
    pieces = []
    for i in wanted:
        used, tris = np.unique(f[members[i]], return_inverse=True)
        piece = manifold3d.Manifold(manifold3d.Mesh64(vert_properties=np.ascontiguousarray(v[used]),
                                                      tri_verts=np.ascontiguousarray(tris.reshape(-1, 3), dtype=np.uint64)))
        if piece.status() != manifold3d.Error.NoError:
            return cut.decompose()  # a piece manifold3d would not take alone: its own split
        pieces.append(piece)
    return pieces


#: A solid of at least this many triangles is cut by booleans (see :func:`_air_below`).
BOOLEAN_CUTS_FROM_TRIANGLES = 100_000


def _air_below(vessel: PreparedVessel, height: float) -> manifold3d.Manifold:
    """The air around the vessel below ``z = height``.

    A dense vessel's air is cut by one boolean, the box below the plane less the
    solid: on 1.9 M triangles that costs what a cut of the evaluated air costs (about
    as much as evaluating the air), and the air is never evaluated, so a vessel
    measured at its spill hint costs one such step instead of two. A light vessel's
    air is evaluated once and trimmed, cheaper there per cut, and a spill search cuts
    many times. The choice depends on the solid alone, so every way to a height
    (hint or search) gives the same bits.
    """
    if vessel.solid.num_tri() < BOOLEAN_CUTS_FROM_TRIANGLES:
        return vessel.air.trim_by_plane((0.0, 0.0, -1.0), -float(height))
    lo, hi = vessel.bounds[0] - vessel.margin, vessel.bounds[1] + vessel.margin
    hi[2] = min(float(height), hi[2])
    return manifold3d.Manifold.cube(tuple(hi - lo)).translate(tuple(lo)) - vessel.solid


def _pockets(vessel: PreparedVessel, height: float) -> list[manifold3d.Manifold]:
    """Enclosed liquid pockets below ``z = height``, one manifold per pocket.

    ``decompose()`` splits by surface connectivity, so the cut air comes back as
    positive shells (the outside air touching the box margin, and the pockets)
    and negative shells (bodies of the vessel lying wholly below the plane:
    loose pieces, or the whole vessel when the plane is above it).  A negative
    shell inside a pocket's bounding box is a body immersed in that liquid and
    is kept with it; the others sit in the outside air and are dropped.

    A plane through a vertex height (a flat rim, a notch bottom) is degenerate:
    the zero-thickness air layer over a coplanar face may or may not join the
    pocket to the outside.  Such a plane is moved ``z_eps`` below the vertex
    (a volume error of ~1e-9 relative).
    """
    height = _cut_height(vessel, height)
    if height <= vessel.z_min:
        return []
    cut = _air_below(vessel, height)
    tiny = vessel.tiny_volume
    ztol = 1e-6 * max(vessel.height, 1.0)
    pockets: list[tuple[manifold3d.Manifold, np.ndarray]] = []
    islands: list[tuple[manifold3d.Manifold, np.ndarray]] = []
    for comp in _cut_pieces(cut, vessel):
        v = comp.volume()
        bb = _bbox(comp)
        if v < 0:
            islands.append((comp, bb))
        elif v <= tiny:
            continue  # numerical sliver
        elif _touches_margin(bb, vessel.bounds, vessel.margin):
            continue  # outside air
        elif bb[1, 2] < height - ztol:
            continue  # cannot happen once voids are filled; kept for safety
        else:
            pockets.append((comp, bb))
    if not islands:
        return [p for p, _ in pockets]
    members: list[list[manifold3d.Manifold]] = [[p] for p, _ in pockets]
    for isl, ibb in islands:
        inside = [
            i
            for i, (_, pbb) in enumerate(pockets)
            if np.all(ibb[0] >= pbb[0] - ztol) and np.all(ibb[1] <= pbb[1] + ztol)
        ]
        if inside:  # the smallest enclosing pocket
            best = min(inside, key=lambda i: float(np.prod(pockets[i][1][1] - pockets[i][1][0])))
            members[best].append(isl)
    # compose() would drop a negative shell: subtract the immersed bodies instead
    # (each is strictly inside its pocket, so the boolean is non-degenerate).
    out = [m[0] - manifold3d.Manifold.compose([_flipped(b) for b in m[1:]]) if len(m) > 1 else m[0]
           for m in members]
    return [p for p in out if p.volume() > tiny]


def _composed(pockets: list[manifold3d.Manifold]) -> manifold3d.Manifold:
    """The pockets as one manifold (``Manifold.compose``), built at once from their meshes where they are many.

    A ragged rim holds a drop in each dent below the fill plane: the noisy 1.9 M-face mug's 613 pockets
    took ``compose`` 0.45 s, their concatenated meshes (disjoint, so one manifold) 0.05 s.
    """
    if len(pockets) <= 1:
        return manifold3d.Manifold.compose(pockets)
    vertices, triangles, offset = [], [], 0
    for pocket in pockets:
        mesh = pocket.to_mesh64()
        vertices.append(np.asarray(mesh.vert_properties[:, :3], dtype=np.float64))
        triangles.append(np.asarray(mesh.tri_verts, dtype=np.int64) + offset)
        offset += len(vertices[-1])
    return manifold3d.Manifold(manifold3d.Mesh64(vert_properties=np.ascontiguousarray(np.concatenate(vertices)),
                                                 tri_verts=np.ascontiguousarray(np.concatenate(triangles), dtype=np.uint64)))


def _flipped(m: manifold3d.Manifold) -> manifold3d.Manifold:
    """The solid bounded by a negative (inside-out) shell."""
    mesh = m.to_mesh64()
    # copies: manifold3d's own buffers are read-only and nanobind rejects them
    verts = np.array(mesh.vert_properties[:, :3], dtype=np.float64, order="C")
    tris = np.array(np.asarray(mesh.tri_verts)[:, ::-1], dtype=np.uint64, order="C")
    return manifold3d.Manifold(manifold3d.Mesh64(vert_properties=verts, tri_verts=tris))


def _check_height(height: float, name: str = "height") -> float:
    try:
        h = float(height)
    except (TypeError, ValueError) as exc:
        raise BadInputError(f"{name} must be a number, got {height!r}") from exc
    if not math.isfinite(h):
        raise BadInputError(f"{name} must be finite, got {h}")
    return h


# --------------------------------------------------------------------------- #
# Public queries
# --------------------------------------------------------------------------- #
def liquid_below(mesh_or_manifold: MeshLike, height_mm: float) -> manifold3d.Manifold:
    """Liquid region held by the vessel below the plane ``z = height_mm``.

    Parameters
    ----------
    mesh_or_manifold : trimesh.Trimesh or manifold3d.Manifold or PreparedVessel
        Closed material solid of the vessel, mm, up axis +z.
    height_mm : float
        Height of the horizontal fill plane, mm.

    Returns
    -------
    manifold3d.Manifold
        Union of all enclosed pockets (possibly several components); their top
        faces lie on the fill plane.  Empty when the plane is below the vessel,
        above its spill level (the liquid would run out) or above the vessel.

    Raises
    ------
    BadInputError
        When the mesh is invalid or the height is not a finite number.
    """
    vessel = prepare_vessel(mesh_or_manifold)
    h = _check_height(height_mm, "height_mm")
    return _composed(_pockets(vessel, h))


def _still_held(vessel: PreparedVessel, pockets: list[manifold3d.Manifold], ref: manifold3d.Manifold) -> bool:
    """Whether one of ``pockets`` is the pocket ``ref`` not spilled yet: as large, covering it in x, y."""
    ref_v, ref_bb = ref.volume(), _bbox(ref)
    tiny = vessel.tiny_volume
    xy_tol = 1e-6 * max(float(np.max(vessel.bounds[1] - vessel.bounds[0])), 1.0)
    for p in pockets:
        v = p.volume()
        if v <= tiny or v < ref_v * (1.0 - 1e-9) - tiny:
            continue
        bb = _bbox(p)
        if np.all(bb[0, :2] <= ref_bb[0, :2] + xy_tol) and np.all(bb[1, :2] >= ref_bb[1, :2] - xy_tol):
            return True
    return False


def _search_spill(
    vessel: PreparedVessel, rel_tol: float, start: tuple[float, list[manifold3d.Manifold]] | None = None,
    guess: tuple | None = None,
) -> tuple[float, list[manifold3d.Manifold]] | None:
    """Spill height and the pockets held at it.

    ``start``: a height known to hold its largest pocket also just above it,
    with its pockets: the search then bisects from there to the top.
    ``guess``: ``(guess, at_least)`` with ``start``, a guess of "still holds"
    (:func:`_surface_guess`) to bisect on and a height that must hold: the
    bisection's result when a cut confirms it holds and it is at least
    ``at_least`` (which then holds too), else None.
    """
    z0, H = vessel.z_min, vessel.height
    cache: dict[float, list[manifold3d.Manifold]] = {}

    def pockets(h: float) -> list[manifold3d.Manifold]:
        if h not in cache:
            cache[h] = _pockets(vessel, h)
        return cache[h]

    def total(h: float) -> float:
        return sum(p.volume() for p in pockets(h))

    # 1. scan for the level holding the most liquid: the last sample below the
    #    spill level of the main cavity (its volume grows until it spills).
    best_h, best_v, step = None, 0.0, H
    if start is not None:
        best_h, cache[start[0]] = start[0], start[1]
        step = max(vessel.z_max - best_h, 1e-9 * H)
    for n in (() if start is not None else (_COARSE_SAMPLES, _FINE_SAMPLES)):
        step = H / n
        for k in range(1, n + 1):
            h = z0 + H * k / n
            v = total(h)
            if v > best_v:
                best_h, best_v = h, v
        if best_h is not None:
            break
    if best_h is None:
        raise BadInputError(
            "the vessel mesh has no cavity that can hold liquid (no enclosed pocket "
            f"deeper than {H / _FINE_SAMPLES:.3g} mm at any height): is it a closed "
            "solid such as a ball or a flat plate, or is the up axis wrong?"
        )

    # 2. bisection on "the pocket held at `lo` still exists (has not spilled)".
    ref = max(pockets(best_h), key=lambda p: p.volume())

    def holds(h: float) -> bool:
        return _still_held(vessel, pockets(h), ref)

    if guess is not None:
        # The same search on the guess, then one cut to check it: holds() is monotone above best_h
        # (a pocket merged with the outside air stays merged), so the guesses are all right when
        # they are right at the highest height guessed held (the result, cut here: its pockets are
        # the answer) and at the lowest guessed not held. A guess of "not held" is always right
        # (see _surface_guess), so the search by cuts would have found the same height.
        lo = _bisect_spill(vessel, rel_tol, best_h, step, guess[0])
        if lo >= guess[1] and holds(lo):
            return lo, pockets(lo)
        return None
    lo = _bisect_spill(vessel, rel_tol, best_h, step, holds)
    return lo, pockets(lo)


def _bisect_spill(vessel: PreparedVessel, rel_tol: float, best_h: float, step: float, holds) -> float:
    """The highest height found to hold by bisection from ``best_h`` (which holds), snapped to a vertex height."""
    H = vessel.height
    top = vessel.z_max + max(1e-3 * H, 10 * rel_tol * H)  # all air connected: never holds
    lo, hi = best_h, best_h + step  # the next scan sample normally no longer holds
    while hi <= vessel.z_max - 1e-9 * H and holds(hi):  # unless other pockets spilled there
        lo, hi = hi, hi + step
    if hi > vessel.z_max - 1e-9 * H:
        hi = top
    tol = rel_tol * H
    for _ in range(200):
        if hi - lo <= tol:
            break
        mid = 0.5 * (lo + hi)
        if holds(mid):
            lo = mid
        else:
            hi = mid

    # 3. snap to a vertex height: the pocket can only merge with the outside at
    #    a vertex height, so the highest vertex z in (lo, hi) that still holds
    #    is the exact spill level.
    vz = vessel.vertex_z
    cand = vz[(vz > lo) & (vz < hi)][::-1][:_SNAP_CANDIDATES]
    for c in cand:
        c = float(c)
        if holds(c):
            lo = c
            break
    return lo


def _surface_guess(vessel: PreparedVessel, ref: manifold3d.Manifold, start: float):
    """A guess of "``ref`` still holds at h" for h above ``start``, from the vessel's surface alone, or None.

    Below the plane the liquid's wall (the surface about its floor) and the
    outside (about the vessel's lowest vertex) are separate pieces of the
    surface; they join once the plane passes the lowest point of the rim,
    where the liquid spills. Two faces sharing an edge join below the plane
    where the edge reaches below it. "Not held" is always right: the air
    along one connected piece of a closed embedded surface is one region (the
    piece's air side, a thin layer over it below the plane), so the floor's
    air is then the outside's, the air about the lowest vertex. "Held" may be
    wrong (air can join across pieces of surface that do not meet): a cut
    confirms it. One labelling of the faces joined below
    ``start``, then per height a small one of the edges above it. None without
    the mesh, or where the floor's face is not found or already joined to the
    outside at ``start`` (then the guess would be wrong; the search cuts).
    """
    below = _SurfaceBelow.of(vessel, start)
    if below is None:
        return None
    floor = np.asarray(ref.to_mesh64().vert_properties[:, :3], dtype=np.float64)
    floor = floor[np.argmin(floor[:, 2])]
    v = below.vertices
    near = np.flatnonzero(v[:, 2] == floor[2])  # the floor's vertex is one of the mesh's, as it is
    near = near[np.all(v[near] == floor, axis=1)]
    if len(near) == 0:
        return None
    return below.guess(int(near[0]))


class _SurfaceBelow:
    """The vessel's faces labelled by the pieces of surface they join below a plane (see :func:`_surface_guess`)."""

    @classmethod
    def of(cls, vessel: PreparedVessel, start: float) -> "_SurfaceBelow | None":
        """The labelling below ``start``'s cut; None without the mesh."""
        return None if vessel.mesh is None else cls(vessel, start)

    def __init__(self, vessel: PreparedVessel, start: float):
        mesh = vessel.mesh
        self.vessel = vessel
        v = self.vertices = np.asarray(mesh.vertices, dtype=np.float64)
        faces = self.faces = np.asarray(mesh.faces, dtype=np.int64)
        topo = mesh_topology(mesh)
        n = topo.n_faces
        h1, h2 = topo.pairs()
        a, b = topo.halfedge_vertices(h1)
        reach = np.minimum(v[a, 2], v[b, 2])  # the edge reaches below a plane above its lower end
        f1, f2 = h1 % n, h2 % n
        self.native = load_native()
        self.c0 = _cut_height(vessel, start)
        joined = reach < self.c0
        self.count, self.labels = self.native.component_labels(n, f1[joined], f2[joined])
        self.outside = int(self.labels[np.flatnonzero(np.any(faces == int(np.argmin(v[:, 2])), axis=1))[0]])
        rest = ~joined
        self.r_reach = reach[rest]
        self.r1, self.r2 = self.labels[f1[rest]].astype(np.int64), self.labels[f2[rest]].astype(np.int64)

    def one_cavity_floor(self) -> int | None:
        """The lowest vertex of the one piece of surface below the plane besides the outside's, or None.

        The air on one piece's side is one region (see :func:`_surface_guess`),
        so with one such piece the pockets below the plane are one, about it
        (an immersed body, an enclosed void, a second cavity: more pieces).
        A piece whose pocket cannot exceed the vessel's tiny volume, which
        :func:`_pockets` drops, does not count: the pocket lies within the
        piece's box in x, y and between its lowest point and the plane (a
        ragged rim's dents below the plane, a few faces each, hold such pockets).
        """
        v, faces = self.vertices, self.faces
        zf = v[faces, 2]
        mine = (zf.min(axis=1) < self.c0) & (self.labels != self.outside)
        labels, corners = self.labels[mine], faces[mine]
        if len(labels) == 0:
            return None
        order = np.argsort(labels, kind="stable")
        labels, corners = labels[order], corners[order]
        starts = np.flatnonzero(np.r_[True, labels[1:] != labels[:-1]])
        p = v[corners]  # (faces, 3 corners, xyz)
        lo = np.minimum.reduceat(p.min(axis=1), starts, axis=0)
        hi = np.maximum.reduceat(p.max(axis=1), starts, axis=0)
        bound = np.prod(hi[:, :2] - lo[:, :2], axis=1) * (self.c0 - lo[:, 2])
        held = np.flatnonzero(bound > self.vessel.tiny_volume)
        if len(held) != 1:
            return None
        ends = np.r_[starts[1:], len(labels)]
        piece = corners[starts[held[0]]:ends[held[0]]].ravel()
        return int(piece[np.argmin(v[piece, 2])])

    def guess(self, floor: int):
        """The guess of "the pocket about vertex ``floor`` still holds at h"; None if it is the outside's already."""
        s0 = int(self.labels[np.flatnonzero(np.any(self.faces == floor, axis=1))[0]])
        s1 = self.outside
        if s0 == s1:
            return None
        vessel, native, c0, count = self.vessel, self.native, self.c0, int(self.count)
        r_reach, r1, r2 = self.r_reach, self.r1, self.r2

        def guess(h: float) -> bool:
            c = _cut_height(vessel, h)
            if c <= c0:
                return True
            on = r_reach < c
            _, lab = native.component_labels(count, r1[on], r2[on])
            return bool(lab[s0] != lab[s1])

        return guess


def _one_cavity_spill(vessel: PreparedVessel, h0: float, h1: float) -> tuple[float, list[manifold3d.Manifold]] | None:
    """:func:`_spill_at` from vertex height ``h0`` (``h1`` the next) with one cut, where one cavity holds at h0.

    The one piece of surface about the cavity below h0 (see
    :meth:`_SurfaceBelow.one_cavity_floor`) bounds the one pocket there,
    which :func:`_spill_at` would cut to find; its floor is the piece's lowest
    vertex. The search on the guess from that floor is the one
    :func:`_spill_at` makes, and its result is cut once: the pocket about the
    floor still there is the pocket of h0 not spilled (a pocket only grows
    with the plane), as :func:`_still_held` would have found. None where the
    surface does not tell (the caller cuts at h0).
    """
    below = _SurfaceBelow.of(vessel, h0)
    if below is None:
        return None
    floor = below.one_cavity_floor()
    guess = None if floor is None else below.guess(floor)
    if guess is None:
        return None
    mid = 0.5 * (h0 + h1)
    lo = h0
    if guess(mid):
        lo = _bisect_spill(vessel, DEFAULT_REL_TOL, h0, max(vessel.z_max - h0, 1e-9 * vessel.height), guess)
        if lo < mid:
            return None
    pockets = _pockets(vessel, lo)
    p = below.vertices[floor]
    for pocket in pockets:
        bb = _bbox(pocket)
        if bb[0, 2] == p[2] and np.all(bb[0, :2] <= p[:2]) and np.all(p[:2] <= bb[1, :2]):
            return (lo, pockets) if pocket.volume() > vessel.tiny_volume else None
    return None


def spill_height(
    mesh: MeshLike,
    fill_height_mm: float | None = None,
    *,
    rel_tol: float = DEFAULT_REL_TOL,
) -> float:
    """Brim-full fill plane: the height at which liquid starts to spill.

    This is the lowest point of the mouth (with several openings, the lowest
    one), found by bisection on z to ``rel_tol`` times the mesh height and
    then snapped to a vertex height where possible (exact for flat rims).

    Parameters
    ----------
    mesh : trimesh.Trimesh or manifold3d.Manifold or PreparedVessel
        Closed material solid of the vessel, mm, up axis +z.
    fill_height_mm : float, optional
        A known fill height; it is validated (it must hold liquid) and returned,
        skipping the search.
    rel_tol : float
        Bisection tolerance as a fraction of the mesh height.

    Returns
    -------
    float
        Fill-plane height, mm.

    Raises
    ------
    BadInputError
        When the mesh is invalid, has no cavity that can hold liquid, or the
        given fill height holds no liquid.

    Notes
    -----
    For a vessel with several separate cavities, the spill height of the cavity
    holding the most liquid is returned.
    """
    vessel = prepare_vessel(mesh)
    if fill_height_mm is not None:
        h, _ = _given_fill(vessel, fill_height_mm)
        return h
    if not (0 < rel_tol < 0.1):
        raise BadInputError(f"rel_tol must be in (0, 0.1), got {rel_tol}")
    return _search_spill(vessel, rel_tol)[0]


def _given_fill(vessel: PreparedVessel, fill_height_mm: float) -> tuple[float, list[manifold3d.Manifold]]:
    h = _check_height(fill_height_mm, "fill_height_mm")
    if not (vessel.z_min < h <= vessel.z_max):
        raise BadInputError(
            f"fill height {h:g} mm is outside the vessel's z range "
            f"({vessel.z_min:g}, {vessel.z_max:g}] mm"
        )
    pk = _pockets(vessel, h)
    if not pk:
        raise BadInputError(
            f"no liquid is held below the fill plane z = {h:g} mm: it is below the "
            "cavity floor or above the spill level"
        )
    return h, pk


def _spill_at(vessel: PreparedVessel, hint: float) -> tuple[float, list[manifold3d.Manifold]] | None:
    """The spill level if it is the highest vertex height at or below ``hint``, else None.

    Liquid can only break out at a vertex height, and between two vertex
    heights the cut topology does not change: if the largest pocket held at
    vertex height h0 has no pocket at least as large (covering it) just above,
    between h0 and the next vertex height, then h0 is where it spills. When
    it still holds above, the search continues from h0 (``_search_spill``).
    """
    vz, eps = vessel.vertex_z, vessel.z_eps
    i = int(np.searchsorted(vz, hint + eps, side="right")) - 1
    if i < 0:
        return None
    h0 = float(vz[i])
    if i + 1 < len(vz):
        found = _one_cavity_spill(vessel, h0, float(vz[i + 1]))
        if found is not None:
            return found
    held = _pockets(vessel, h0)
    if held and i + 1 == len(vz):
        return h0, held  # the top of the vessel: above it all air is one
    if not held:
        return None
    h1 = float(vz[i + 1])
    ref = max(held, key=lambda p: p.volume())
    if ref.volume() <= vessel.tiny_volume:
        return None
    mid = 0.5 * (h0 + h1)
    guess = _surface_guess(vessel, ref, h0)
    if guess is not None and guess(mid):
        # Guessed to hold above h0: bisect from h0 on the guess; the cut that confirms its
        # result (at least mid) also shows that it holds at mid.
        found = _search_spill(vessel, DEFAULT_REL_TOL, start=(h0, held), guess=(guess, mid))
        if found is not None:
            return found
    if _still_held(vessel, _pockets(vessel, mid), ref):
        # Still holds above: the spill level is higher; bisect from h0 up.
        return _search_spill(vessel, DEFAULT_REL_TOL, start=(h0, held))
    return h0, held


def _fill(vessel: PreparedVessel, fill_height_mm: float | None,
          spill_hint_mm: float | None = None) -> tuple[float, manifold3d.Manifold]:
    found = _spill_at(vessel, spill_hint_mm) if fill_height_mm is None and spill_hint_mm is not None else None
    if found is not None:
        h, pk = found
    elif fill_height_mm is None:
        h, pk = _search_spill(vessel, DEFAULT_REL_TOL)
    else:
        h, pk = _given_fill(vessel, fill_height_mm)
    return h, _composed(pk)


def floor_height(mesh: MeshLike, fill_height: float | None = None) -> float:
    """Lowest z of the liquid when filled to ``fill_height``.

    Parameters
    ----------
    mesh : trimesh.Trimesh or manifold3d.Manifold or PreparedVessel
        Closed material solid of the vessel, mm, up axis +z.
    fill_height : float, optional
        Fill-plane height, mm; the spill height when omitted.

    Returns
    -------
    float
        Height of the cavity floor, mm.

    Raises
    ------
    BadInputError
        When the mesh is invalid or no liquid is held at that fill height.
    """
    vessel = prepare_vessel(mesh)
    _, liquid = _fill(vessel, fill_height)
    return float(_bbox(liquid)[0, 2])


def capacity_at(mesh: MeshLike, height: float) -> float:
    """Volume of liquid held below the plane ``z = height``, in ml.

    Parameters
    ----------
    mesh : trimesh.Trimesh or manifold3d.Manifold or PreparedVessel
        Closed material solid of the vessel, mm, up axis +z.
    height : float
        Fill-plane height, mm.

    Returns
    -------
    float
        Liquid volume in ml (mm^3 / 1000).  0 when the plane is at or below the
        vessel's bottom or the cavity floor; 0 between the spill level and the
        top of the vessel (the liquid runs out: see :func:`spill_height`).

    Raises
    ------
    BadInputError
        When the mesh is invalid, or the height is not finite or above the top
        of the vessel.
    """
    vessel = prepare_vessel(mesh)
    h = _check_height(height)
    if h > vessel.z_max:
        raise BadInputError(
            f"height {h:g} mm is above the top of the vessel ({vessel.z_max:g} mm); "
            "use spill_height() for the brim-full level"
        )
    return sum(p.volume() for p in _pockets(vessel, h)) / _MM3_PER_ML


def _volumes_below(liquid: manifold3d.Manifold, heights: np.ndarray, top: float) -> np.ndarray:
    """Volumes (mm^3) of ``liquid`` below each height; ``liquid`` fills up to ``top``.

    Exact and without booleans: by the divergence theorem with F = (0, 0, z - t),
    which vanishes on the cut plane z = t, the volume below t is the sum over
    the closed surface's triangles of the integral of (z - t) n_z dA over each
    triangle's part below t. That part is a corner triangle or the triangle
    minus one, so each term has a closed form in the vertex heights.
    """
    heights = np.asarray(heights, dtype=np.float64)
    mesh = liquid.to_mesh64()
    v = np.asarray(mesh.vert_properties[:, :3], dtype=np.float64)
    tri = v[np.asarray(mesh.tri_verts, dtype=np.int64)]
    # Signed projected area A n_z of each triangle, and its vertex heights sorted.
    e1, e2 = tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]
    area_z = 0.5 * (e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])
    z0, z1, z2 = np.sort(tri[:, :, 2], axis=1).T
    zc = (z0 + z1 + z2) / 3.0
    floor = float(z0.min()) if len(z0) else 0.0
    out = np.empty(len(heights))
    with np.errstate(divide="ignore", invalid="ignore"):
        for i, t in enumerate(heights):
            t = float(t)
            if t <= floor:
                out[i] = 0.0
                continue
            if t >= top:
                t = float(top)
            # Fraction of the triangle's area below t and that part's mean height.
            low = (t - z0) ** 2 / ((z1 - z0) * (z2 - z0))  # corner at z0 (z0 < t <= z1)
            high = (z2 - t) ** 2 / ((z2 - z1) * (z2 - z0))  # corner at z2 cut off (z1 < t < z2)
            term = np.where(
                t >= z2,
                zc - t,
                np.where(t > z1, (zc - t) - high * ((z2 + 2.0 * t) / 3.0 - t),
                         np.where(t > z0, low * ((z0 + 2.0 * t) / 3.0 - t), 0.0)),
            )
            out[i] = float(np.dot(area_z, term))
    return out


def _curve(liquid: manifold3d.Manifold, top: float, n: int) -> tuple[np.ndarray, np.ndarray]:
    floor = float(_bbox(liquid)[0, 2])
    heights = np.linspace(floor, top, n)
    vols = np.maximum.accumulate(_volumes_below(liquid, heights, top)) / _MM3_PER_ML
    return heights, vols


def filling_curve(
    mesh: MeshLike, n: int = 64, fill_height: float | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Liquid volume against fill height, from the cavity floor to the fill plane.

    Parameters
    ----------
    mesh : trimesh.Trimesh or manifold3d.Manifold or PreparedVessel
        Closed material solid of the vessel, mm, up axis +z.
    n : int
        Number of heights (evenly spaced, both ends included), at least 2.
    fill_height : float, optional
        Fill-plane height, mm; the spill height when omitted.

    Returns
    -------
    heights_mm : numpy.ndarray
        (n,) increasing heights, mm; the first is the floor, the last the fill plane.
    ml : numpy.ndarray
        (n,) monotone non-decreasing liquid volumes, ml; 0 at the floor.

    Raises
    ------
    BadInputError
        When the mesh is invalid, ``n`` < 2, or no liquid is held at the fill height.
    """
    n = _check_n(n, "n")
    vessel = prepare_vessel(mesh)
    top, liquid = _fill(vessel, fill_height)
    return _curve(liquid, top, n)


def _check_n(n: int, name: str) -> int:
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 2:
        raise BadInputError(f"{name} must be an integer >= 2, got {n!r}")
    return int(n)


# --------------------------------------------------------------------------- #
# Result
# --------------------------------------------------------------------------- #
@dataclass(frozen=True, eq=False)
class CapacityResult:
    """Capacity of a vessel and its filling curve.

    Attributes
    ----------
    capacity_ml : float
        Liquid held at the fill plane, ml.
    fill_plane_height_mm : float
        Height of the fill plane (brim-full: the spill height), mm.
    floor_height_mm : float
        Lowest z of the liquid, mm.
    inner_height_mm : float
        ``fill_plane_height_mm - floor_height_mm``.
    levels : tuple of (float, float, float)
        ``(fraction, height_mm, ml)`` for each requested fraction of the inner height.
    curve_heights_mm, curve_ml : numpy.ndarray
        Filling curve: liquid volume (ml) against height (mm), read-only.
    """

    capacity_ml: float
    fill_plane_height_mm: float
    floor_height_mm: float
    inner_height_mm: float
    levels: tuple[tuple[float, float, float], ...]
    curve_heights_mm: np.ndarray = field(repr=False)
    curve_ml: np.ndarray = field(repr=False)

    def to_dict(self) -> dict:
        """JSON-ready summary.

        Returns
        -------
        dict
            ``{capacity_ml, fill_plane_height_mm, floor_height_mm,
            inner_height_mm, levels: [{fraction, height_mm, ml}],
            filling_curve: [[height_mm, ml], ...]}``, plain Python floats.
        """
        return {
            "capacity_ml": float(self.capacity_ml),
            "fill_plane_height_mm": float(self.fill_plane_height_mm),
            "floor_height_mm": float(self.floor_height_mm),
            "inner_height_mm": float(self.inner_height_mm),
            "levels": [
                {"fraction": float(f), "height_mm": float(h), "ml": float(v)} for f, h, v in self.levels
            ],
            "filling_curve": [
                [float(h), float(v)] for h, v in zip(self.curve_heights_mm, self.curve_ml)
            ],
        }

    def write_curve_csv(self, path: str | Path, *, overwrite: bool = True) -> Path:
        """Write the filling curve as CSV with columns ``height_mm,volume_ml``.

        Parameters
        ----------
        path : str or pathlib.Path
            Output file, written atomically.
        overwrite : bool
            Replace an existing file (else :class:`vesselcgal.errors.OutputExistsError`).

        Returns
        -------
        pathlib.Path
            The path written.
        """

        path = Path(path)
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(["height_mm", "volume_ml"])
        for h, v in zip(self.curve_heights_mm, self.curve_ml):
            w.writerow([f"{float(h):.6f}", f"{float(v):.6f}"])
        atomic_write_bytes(path, buf.getvalue().encode(), overwrite=overwrite)
        return path


def measure_capacity(
    mesh: MeshLike,
    *,
    fill_height_mm: float | None = None,
    levels: Sequence[float] = (0.25, 0.5, 0.75, 1.0),
    n_curve: int = 64,
    spill_hint_mm: float | None = None,
) -> CapacityResult:
    """Capacity, fill levels and filling curve of a vessel.

    Parameters
    ----------
    mesh : trimesh.Trimesh or manifold3d.Manifold or PreparedVessel
        Closed material solid of the vessel, mm, up axis +z (see :func:`to_z_up`).
    fill_height_mm : float, optional
        Known fill-plane height, mm; the spill height (brim-full) when omitted.
    levels : sequence of float
        Fractions in [0, 1] of the inner height (floor to fill plane) at which
        the volume is reported.
    n_curve : int
        Number of points of the filling curve, at least 2.
    spill_hint_mm : float, optional
        A height to try first for the spill level (e.g. the lowest point of
        the shell's mouth): the spill level is then found from it on the
        vessel's surface and confirmed by one cut (one cavity) or two, where
        the surface tells; otherwise the full search runs (a cut per height
        tried). Ignored with ``fill_height_mm``.

    Returns
    -------
    CapacityResult

    Raises
    ------
    BadInputError
        When the mesh is invalid (not watertight, ...), has no cavity that can
        hold liquid, the fill height holds no liquid, a level fraction is
        outside [0, 1], or ``n_curve`` < 2.
    """
    n_curve = _check_n(n_curve, "n_curve")
    try:
        fracs = [float(f) for f in levels]
    except (TypeError, ValueError) as exc:
        raise BadInputError(f"levels must be a sequence of numbers, got {levels!r}") from exc
    bad = [f for f in fracs if not (0.0 <= f <= 1.0)]
    if bad:
        raise BadInputError(f"level fractions must be in [0, 1], got {bad}")

    vessel = prepare_vessel(mesh)
    top, liquid = _fill(vessel, fill_height_mm, spill_hint_mm)
    total = liquid.volume()
    floor = float(_bbox(liquid)[0, 2])
    inner = top - floor
    heights, ml = _curve(liquid, top, n_curve)
    lvl_h = np.array([floor + f * inner for f in fracs])
    lvl_v = _volumes_below(liquid, lvl_h, top) / _MM3_PER_ML
    heights.setflags(write=False)
    ml.setflags(write=False)
    return CapacityResult(
        capacity_ml=total / _MM3_PER_ML,
        fill_plane_height_mm=float(top),
        floor_height_mm=floor,
        inner_height_mm=float(inner),
        levels=tuple((f, float(h), float(v)) for f, h, v in zip(fracs, lvl_h, lvl_v)),
        curve_heights_mm=heights,
        curve_ml=ml,
    )


# --------------------------------------------------------------------------- #
# Orientation helpers
# --------------------------------------------------------------------------- #
def up_axis_rotation(up: str) -> np.ndarray:
    """Proper rotation that sends the given axis to +z.

    Parameters
    ----------
    up : str
        One of ``'+z', '-z', '+x', '-x', '+y', '-y'`` (case-insensitive; a
        missing sign means ``+``).

    Returns
    -------
    numpy.ndarray
        (3, 3) rotation matrix R with det(R) = +1 and R @ axis = (0, 0, 1).

    Raises
    ------
    BadInputError
        When ``up`` is not one of the allowed values.
    """
    key = normalised_up(up)
    return np.array(_UP_ROTATIONS[key], dtype=np.float64)


def to_z_up(mesh: trimesh.Trimesh, up: str) -> trimesh.Trimesh:
    """Rotated copy of ``mesh`` whose ``up`` axis becomes +z.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        Mesh in any orientation.
    up : str
        The mesh's current up axis, one of ``'+z', '-z', '+x', '-x', '+y', '-y'``.

    Returns
    -------
    trimesh.Trimesh
        Rotated copy (the input is not modified); orientation of faces is kept.

    Raises
    ------
    BadInputError
        When ``up`` is invalid or ``mesh`` is not a trimesh.
    """
    rot = up_axis_rotation(up)
    if not isinstance(mesh, trimesh.Trimesh):
        raise BadInputError(f"mesh must be a trimesh.Trimesh, got {type(mesh).__name__}")
    out = mesh.copy()
    tf = np.eye(4)
    tf[:3, :3] = rot
    out.apply_transform(tf)
    return out
