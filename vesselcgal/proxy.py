"""Field proxies: dense surfaces simplified within a tolerance far below a grid cell.

A scanner-density surface (a million triangles or more, each a fraction of a
cell) costs the fields its full density in every AABB tree and every query,
and the grid cannot see the difference. The fields (D_E, B_inner, the mouth)
therefore measure to a proxy of each capped surface: the same surface
simplified so that no point of it moves by ``tolerance`` or more (natively: its
flat vertices removed within a strict bound, see :func:`simplified_groups`;
manifold3d checks the result). Its vertices are a subset of the original ones (the closed proxies' long edges
are then split at their midpoints, see :data:`PROXY_MAX_EDGE_CELLS`). The output keeps S exact:
the cavity is subtracted from the exact capped shell.

A surface is proxied only when it has more than :data:`PROXY_MIN_FACES`
faces (I: :data:`INNER_PROXY_MIN_FACES`) and the proxy has at most half as many; lighter inputs are measured
exactly, as before. A real scan's noise is far above that tolerance, so it
hardly simplifies (:func:`flat_edge_fraction` tells so before the simplification is
tried): a rough surface's proxy is instead the surface smoothed, each vertex moved
by at most a budget of :data:`ROUGH_BUDGETS_CELLS`, then simplified within it
(:func:`rough_proxy`). Every proxy states its bound
(:attr:`Proxy.bound_mm`): no point of it is farther from the surface, and no point of
the surface farther from it, so every distance the fields measure is within the
bound of the exact one.
"""

from __future__ import annotations

from dataclasses import dataclass

import manifold3d
import numpy as np
import trimesh

from ._native_loader import default_threads, load_native
from .errors import BadInputError
from .topology import boundary_loops, capped, edge_topology

#: Surfaces with fewer faces are measured exactly: a proxy would not pay for its simplification.
PROXY_MIN_FACES = 60_000
#: The same for I, whose extrusions the constraint fields measure at every iteration over the whole
#: region they cover: at 15.9 k faces its proxy (6.7 k) took 0.4 s off a 6 s reconstruction. Light
#: inputs' I (4 k faces at most in the catalogue) stay exact.
INNER_PROXY_MIN_FACES = 10_000
#: The proxy's tolerance in grid cells, far below what the grid resolves.
PROXY_TOLERANCE_CELLS = 0.005
#: A proxy is used only if it has at most this fraction of the faces.
PROXY_MAX_FRACTION = 0.5
#: The share of the tolerance the simplification uses. Its bound is strict (manifold3d's
#: simplification, used before, has an approximate one: on a 1.6 M-face hull an original vertex lay
#: 2.1 tolerances off its proxy), and a larger budget leaves more faces, not fewer: the 1.6 M-face
#: hull kept 28.5 k, 26.2 k, 26.3 k and 50.1 k faces at 0.1, 0.25, 0.35 and 1.
FLAT_REMOVAL_SHARE = 0.25
#: The closed proxies' edges are split to at most this many grid cells for the inside tests:
#: simplification leaves flat regions (a cylinder's wall, a flat floor) in a few long slivers,
#: whose boxes made CGAL's inside test (a ray cast) of a split cylinder_cup's hull slow: inside_mask
#: 2.4-2.8 s against 0.9-1.0 s split, the same k. D_E's open surface keeps its long edges (its
#: distance queries were slower split).
PROXY_MAX_EDGE_CELLS = 10.0
#: A rough surface (the strict proxy does not pay): each vertex moves by at most so many cells in its
#: smoothing (:func:`smoothed_within`), and the smoothed surface is simplified within as many (its
#: strict bound ROUGH_FLAT_REMOVAL_SHARE of that), the first budget that pays. The budget follows the
#: scan's noise: a vertex held closer than its noise keeps it (a 1.9 M-face mug with ±0.05 mm, 0.12
#: cell at r = 300: 164 k proxy faces at 0.25 cell, 671 k at 0.125; ±0.1 mm on a cup split to 409 k
#: faces, 0.29 cell, did not pay at 0.25).
ROUGH_BUDGETS_CELLS = (0.25, 0.5)
#: The share of a rough proxy's budget its simplification uses. A smoothed rough surface, unlike a
#: flat one, loses more faces with more budget: the 1.64 M-face noisy mug's hull (±0.05 mm, r = 300)
#: kept 152 k, 109 k and 88 k faces at 0.25, 0.5 and 0.75 (I's 254 k: 18.6 k, 13.5 k and 10.8 k); its
#: reconstruction took 17.2, 15.3-15.9 and 15.8 s, for a bound of 0.31, 0.38 and 0.44 cell (capacity
#: 406.1150, 406.1149 and 406.1150 ml).
ROUGH_FLAT_REMOVAL_SHARE = 0.5
#: Laplacian steps of the rough proxy's smoothing (each: every free vertex halfway to its neighbours' mean).
ROUGH_SMOOTHING_STEPS = 30
#: A surface is simplified only if at least this fraction of its edges is flat within the tolerance
#: (see :func:`flat_edge_fraction`). To lose half its faces, a surface must lose about half its
#: vertices, and a vertex off its neighbours' plane by the tolerance stays; the bar is set lower
#: than that, so only a surface that cannot pay is skipped.
PROXY_MIN_FLAT_EDGES = 0.25


def simplified_groups(mesh: trimesh.Trimesh, groups: np.ndarray, tolerance: float,
                      share: float = FLAT_REMOVAL_SHARE, flips_between_stages: bool = True):
    """A closed mesh simplified within ``share`` of ``tolerance``, each face with its group.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        Closed, oriented 2-manifold.
    groups : (F,) int
        A small label per face (e.g. surface / hole cap / opening cap). Faces of
        different groups are never merged: each proxy face lies on faces of its
        own group.
    tolerance : float
        No point of the surface moves by this much or more (mesh units).
    share : float
        The part of ``tolerance`` the simplification spends (its strict bound is ``share * tolerance``).
    flips_between_stages : bool
        Edge flips after each stage of the native removal, or after its last only (see
        :func:`closed_surface_proxy`).

    Returns
    -------
    (trimesh.Trimesh, (P,) int) or None
        The proxy and its faces' groups; None when manifold3d rejects the mesh.
    """

    # The vertices whose fans lie flat within a share of the tolerance are removed natively (the
    # 1.6 M-face hull in 0.9 s on two cores, to 19.9 k faces; manifold3d's simplification took 2.1 s,
    # to 24 k, with long slivers whose trees answered distance queries 10 % slower, and placed the
    # proxy up to twice its tolerance off). manifold3d checks the result is a closed 2-manifold.
    verts, faces, proxy_groups, _, _, _ = load_native().remove_flat_vertices(
        np.ascontiguousarray(mesh.vertices, dtype=np.float64), np.ascontiguousarray(mesh.faces, dtype=np.int64),
        np.ascontiguousarray(groups, dtype=np.int64), float(share) * float(tolerance),
        flips_between_stages=bool(flips_between_stages))
    solid = manifold3d.Manifold(manifold3d.Mesh64(vert_properties=verts, tri_verts=faces.astype(np.uint64)))
    if solid.status() != manifold3d.Error.NoError:
        return None
    return trimesh.Trimesh(verts, faces, process=False), proxy_groups


@dataclass(frozen=True)
class Proxy:
    """A surface the fields measure in place of a dense one."""

    mesh: trimesh.Trimesh
    #: Each face's group (closed proxies; None for an open one).
    groups: np.ndarray | None
    #: No point of the proxy is farther than this from the surface, nor any point of the surface from
    #: the proxy (mm): every distance measured to it is within this of the exact one.
    bound_mm: float
    #: Largest vertex move of the smoothing before the simplification (mm; 0 for a smooth surface).
    smoothed_mm: float = 0.0


def closed_surface_proxy(mesh: trimesh.Trimesh, groups: np.ndarray, spacing: float) -> Proxy | None:
    """The proxy of a closed surface on a grid of ``spacing`` where it pays, else None (measure it exactly).

    :func:`simplified_groups` within :data:`PROXY_TOLERANCE_CELLS`; for a rough
    surface, where that does not pay, :func:`rough_proxy`. None for a surface of
    at most :data:`PROXY_MIN_FACES` faces, one manifold3d rejects, or one whose
    proxy keeps more than :data:`PROXY_MAX_FRACTION` of its faces.
    """
    if not worth_a_proxy(mesh):
        return None
    # A rough hull's edge flips run after the last stage of its simplification only: between the stages
    # (serial) they took 0.43 of the 1.2 s the noisy mug's hull took, and left 91.1 k faces against 90.2 k.
    return _strict_else_rough(mesh, groups, spacing, mesh, None, flips_between_stages=False)


def _strict_else_rough(closed: trimesh.Trimesh, groups: np.ndarray, spacing: float, surface: trimesh.Trimesh,
                       kept_group: int | None, flips_between_stages: bool = True) -> Proxy | None:
    """``closed`` simplified within :data:`PROXY_TOLERANCE_CELLS` where ``surface`` (the surface it closes)
    has flat edges enough and its faces (of ``kept_group``, or all) pay against ``surface``'s; else
    :func:`rough_proxy`."""
    tolerance = PROXY_TOLERANCE_CELLS * spacing
    if flat_edge_fraction(surface, tolerance) >= PROXY_MIN_FLAT_EDGES:
        made = simplified_groups(closed, groups, tolerance)
        if made is not None:
            kept = len(made[0].faces) if kept_group is None else int(np.count_nonzero(made[1] == kept_group))
            if _pays(kept, len(surface.faces)):
                return Proxy(made[0], made[1], FLAT_REMOVAL_SHARE * tolerance)
    return rough_proxy(closed, groups, spacing, flips_between_stages)


def rough_proxy(mesh: trimesh.Trimesh, groups: np.ndarray, spacing: float,
                flips_between_stages: bool = True) -> Proxy | None:
    """The proxy of a rough closed surface: smoothed within a budget of :data:`ROUGH_BUDGETS_CELLS`, then
    simplified within it, the first budget that pays; None where none does.

    Its bound is the smoothing's largest move plus the simplification's strict
    bound: the smoothing keeps the faces, so each point of a face moves by at most
    its corners' largest move (:func:`simplified_groups` for the other).
    A budget whose smoothed surface has too few flat edges to pay is not simplified
    (:func:`flat_edge_fraction`, as for the strict proxy). ``flips_between_stages``: see
    :func:`simplified_groups`.
    """
    for cells in ROUGH_BUDGETS_CELLS:
        budget = cells * spacing
        smoothed, moved = smoothed_within(mesh, groups, budget)
        if flat_edge_fraction(smoothed, budget) < PROXY_MIN_FLAT_EDGES:
            continue
        made = simplified_groups(smoothed, groups, budget, ROUGH_FLAT_REMOVAL_SHARE, flips_between_stages)
        if made is not None and _pays(len(made[0].faces), len(mesh.faces)):
            return Proxy(made[0], made[1], moved + ROUGH_FLAT_REMOVAL_SHARE * budget, moved)
    return None


def smoothed_within(mesh: trimesh.Trimesh, groups: np.ndarray, bound: float,
                    steps: int = ROUGH_SMOOTHING_STEPS) -> tuple[trimesh.Trimesh, float]:
    """``(mesh smoothed, largest vertex move)``: ``steps`` Laplacian steps, each vertex held within ``bound``
    of where it was.

    Each step moves every free vertex halfway to the mean of its neighbours, then
    back onto the ball of radius ``bound`` around its place. A vertex on a line
    (a boundary, or where two groups meet) smooths along the line alone, to the
    mean of its two neighbours on it: a scan's rim is as rough as its faces, and
    a rim left rough kept the cavity field wrinkled at the mouth (Mesh_3 left
    non-manifold edges there, and a build's projection crossed itself). Vertices
    where lines meet, or three groups, stay. Scanner noise averages out over a
    few rings while the shape, at the scale of millimetres, does not move.
    """
    v0 = np.asarray(mesh.vertices, dtype=np.float64)
    f = np.asarray(mesh.faces, dtype=np.int64)
    n = len(v0)
    in_groups = np.zeros(n, dtype=np.int64)
    for g in np.unique(groups):
        touched = np.zeros(n, dtype=bool)
        touched[f[groups == g].ravel()] = True
        in_groups += touched
    topology = edge_topology(f, n)
    boundary = topology.boundary_edges
    fixed = in_groups != 1
    fixed[boundary.ravel()] = True
    line = _line_neighbours(topology, boundary, np.asarray(groups), n)
    # Natively (the Jacobi steps on two cores: a 1.9 M-face hull in 0.2 s, 1.1 s in numpy).
    x, moved = load_native().smoothed_within(v0, f, fixed, line, float(bound), int(steps), default_threads())
    return trimesh.Trimesh(x, f, process=False), float(moved)


def _line_neighbours(topology, boundary: np.ndarray, groups: np.ndarray, n: int) -> np.ndarray:
    """(n, 2) int: each vertex's two neighbours along the boundary (``boundary``: its edges) and group lines
    it lies on, -1 for a vertex on no line or where lines meet (more or fewer than two line edges)."""
    h1, h2 = topology.pairs()
    faces = topology.n_faces
    seam = h1[groups[h1 % faces] != groups[h2 % faces]]
    a, b = np.concatenate([boundary, np.stack(topology.halfedge_vertices(seam), axis=1)]).T.astype(np.int64)
    ends, other = np.concatenate([a, b]), np.concatenate([b, a])
    keep = np.bincount(ends, minlength=n)[ends] == 2
    ends, other = ends[keep], other[keep]
    order = np.argsort(ends, kind="stable")
    ends, other = ends[order], other[order]
    line = np.full((n, 2), -1, dtype=np.int64)
    line[ends[0::2], 0] = other[0::2]
    line[ends[1::2], 1] = other[1::2]
    return line


def open_surface_proxy(mesh: trimesh.Trimesh, spacing: float) -> Proxy | None:
    """The proxy of an open surface (I, above :data:`INNER_PROXY_MIN_FACES` faces) on a grid of ``spacing``:
    its boundary loops capped by fans, simplified (a rough surface smoothed first, as in
    :func:`closed_surface_proxy`), the caps dropped.

    The caps only make the surface closed for the simplification; they are a group of
    their own, so the proxy's faces lie on the surface and its boundary on the
    surface's boundary. Its orientation is the surface's. None, as for
    :func:`closed_surface_proxy`, where it would not pay, and when the capped
    surface is not a closed 2-manifold (then it is measured exactly).
    """

    if len(mesh.faces) <= INNER_PROXY_MIN_FACES:
        return None
    try:
        loops = boundary_loops(mesh)
    except BadInputError:
        return None
    closed, owner = capped(mesh, loops, "fan")
    closed = _with_raised_fans(closed, mesh, loops)
    groups = np.r_[np.zeros(len(mesh.faces), dtype=np.int64), np.full(len(owner), 2, dtype=np.int64)]
    # A rough I is smoothed first; the fans' loops, where the groups meet, stay. Its edge flips run after
    # every stage of the simplification: its triangles' shapes steer I_out's sweep along their normals
    # (blackVase ×16 with ±0.02 mm at r = 300: k 6.05 mm with them, 6.32 without, 6.08 noise-free).
    made = _strict_else_rough(closed, groups, spacing, mesh, 0)
    if made is None:
        return None
    part = sub_mesh(made.mesh, made.groups == 0)
    part.remove_unreferenced_vertices()  # the extrusion takes its vertices as they are
    if not _pays(len(part.faces), len(mesh.faces)):
        return None
    return Proxy(part, None, made.bound_mm, made.smoothed_mm)


#: How far each fan's centre is raised off its loop (see :func:`_with_raised_fans`), in the loop's RMS radius.
FAN_RAISE_RADII = 0.5


def _with_raised_fans(closed: trimesh.Trimesh, mesh: trimesh.Trimesh, loops: list) -> trimesh.Trimesh:
    """``closed`` (``mesh`` with one fan per loop, centres last) with each fan's centre raised off the loop.

    A flat patch's loop is planar and its fan lies on the patch itself, face
    against face, the surface folded back at every loop vertex: no loop vertex
    can then go (manifold3d's simplification, used before, kept nearly every
    triangle of such a patch: a split cavity floor 57 k of its 64 k faces).
    Raised along the loop's normal by :data:`FAN_RAISE_RADII`
    of its radius, away from the faces next to the loop, the fan is a cone that
    meets the patch at the loop only, and the loop's vertices may slide along it
    where it runs straight. The caps are dropped from the proxy, so
    where they lie does not matter otherwise. A loop without a normal (no area)
    keeps its centre.
    """
    v = np.array(closed.vertices, dtype=np.float64)
    n = len(mesh.vertices)
    mv = np.asarray(mesh.vertices, dtype=np.float64)
    # The faces at any loop, found once: each loop then reads its own among these few (a ragged I
    # has hundreds of loops, and a pass over all faces per loop would grow as their product).
    on_any = np.zeros(len(mv), dtype=bool)
    for loop in loops:
        on_any[loop] = True
    faces = np.asarray(mesh.faces, dtype=np.int64)
    faces = faces[on_any[faces].any(axis=1)]
    for i, loop in enumerate(loops):
        loop = np.asarray(loop, dtype=np.int64)
        centre = v[n + i]
        p = mv[loop] - centre
        normal = np.cross(p, np.roll(p, -1, axis=0)).sum(axis=0)
        length = float(np.linalg.norm(normal))
        radius = float(np.sqrt((p * p).sum(axis=1).mean()))
        if not length > 1e-12 * max(radius, 1e-300) ** 2:
            continue
        normal /= length
        # The faces at the loop: raise the centre to the side they do not lie on.
        near = np.unique(faces[np.isin(faces, loop).any(axis=1)])
        near = near[~np.isin(near, loop)]
        side = float(((mv[near] - centre) @ normal).mean()) if len(near) else 0.0
        v[n + i] = centre + (-1.0 if side > 0 else 1.0) * FAN_RAISE_RADII * radius * normal
    return trimesh.Trimesh(v, closed.faces, process=False)


def flat_edge_fraction(mesh: trimesh.Trimesh, tolerance: float, *, sample: int = 32) -> float:
    """Fraction of the interior edges whose two faces are flat within ``tolerance`` (a sample of them).

    An edge is flat when the far vertex of either face lies within ``tolerance``
    of the other face's plane. A simplification within ``tolerance`` can only
    remove vertices where the surface is flat at that scale (in a plane or
    along a straight crease): a subdivided or smooth surface has nearly every
    edge flat, a scan whose noise exceeds the tolerance few. The sample is the
    edges whose lower vertex index is a multiple of ``sample``: both faces of
    such an edge are found by sorting only their half-edges.
    """
    f = np.asarray(mesh.faces, dtype=np.int64)
    if len(f) == 0:
        return 0.0
    n = len(f)
    # The sampled half-edges h = e * F + f (edge e of face f), column by column: no (3F, 2) edge array.
    h = np.concatenate([np.flatnonzero(np.minimum(f[:, e], f[:, (e + 1) % 3]) % sample == 0) + e * n for e in range(3)])
    e, g = np.divmod(h, n)
    a, b = f[g, e], f[g, (e + 1) % 3]
    k = np.minimum(a, b) * (int(f.max()) + 1) + np.maximum(a, b)
    order = np.argsort(k, kind="stable")
    h, k = h[order], k[order]
    # An edge of exactly two faces: equal keys at i, i + 1 and different ones around them.
    same = k[1:] == k[:-1]
    single = same & np.r_[True, ~same[:-1]] & np.r_[~same[1:], True]
    i = np.flatnonzero(single)
    if len(i) == 0:
        return 0.0
    v = np.asarray(mesh.vertices, dtype=np.float64)
    flat = f.ravel()

    def far_offset(h_this: np.ndarray, h_other: np.ndarray) -> np.ndarray:
        # Half-edge e * F + f: its face's corners e, e + 1 run along the edge, e + 2 is the far one.
        e, g = np.divmod(h_this, n)
        a, b, c = (v[flat[3 * g + (e + j) % 3]] for j in range(3))
        normal = np.cross(b - a, c - a)
        length = np.linalg.norm(normal, axis=1)
        eo, go = np.divmod(h_other, n)
        d = v[flat[3 * go + (eo + 2) % 3]]
        with np.errstate(divide="ignore", invalid="ignore"):
            off = np.abs(np.einsum("ij,ij->i", normal, d - a)) / length
        return np.where(length > 0, off, np.inf)

    h1, h2 = h[i], h[i + 1]
    flat_edges = np.maximum(far_offset(h1, h2), far_offset(h2, h1)) < tolerance
    return float(np.count_nonzero(flat_edges)) / len(flat_edges)


def without_long_edges(mesh: trimesh.Trimesh, max_edge: float) -> trimesh.Trimesh:
    """``mesh`` with its faces split until no edge is longer than ``max_edge`` (the same surface, closed as it was).

    trimesh's ``subdivide_to_size``: new vertices at edge midpoints, each face
    split in its own plane, so the surface does not move (beyond the midpoints'
    rounding).
    """
    faces = np.asarray(mesh.faces)
    v = np.asarray(mesh.vertices)
    longest = max(float(np.linalg.norm(v[faces[:, j]] - v[faces[:, (j + 1) % 3]], axis=1).max()) for j in range(3)) if len(faces) else 0.0
    if longest <= max_edge:
        return mesh
    vertices, faces = trimesh.remesh.subdivide_to_size(v, faces, max_edge)
    return trimesh.Trimesh(vertices, faces, process=False)


def _pays(proxy_faces: int, exact_faces: int) -> bool:
    """Whether a proxy is simple enough to replace the surface (a rough scan hardly simplifies)."""
    return proxy_faces <= PROXY_MAX_FRACTION * exact_faces


def worth_a_proxy(mesh: trimesh.Trimesh) -> bool:
    """Whether ``mesh`` is dense enough for its proxy to pay (see :data:`PROXY_MIN_FACES`)."""
    return len(mesh.faces) > PROXY_MIN_FACES


def sub_mesh(mesh: trimesh.Trimesh, keep: np.ndarray) -> trimesh.Trimesh:
    """The faces ``keep`` (bool mask) of ``mesh``, its vertex array shared (unreferenced ones stay)."""
    return trimesh.Trimesh(mesh.vertices, np.asarray(mesh.faces)[keep], process=False)
