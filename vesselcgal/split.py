"""One scan in: its faces as the method's inputs S, I and E (the paper's by-hand preprocessing, automated).

The paper splits each scan by hand into the outer shell S, the scanned inner
parts I and the exterior E (S without its solid parts) and names automating it
as future work (§IV, "Preprocessing"). The steps, each recorded in
:attr:`ScanSplit.decisions`:

1. **Pieces**: the largest connected piece is the vessel; a smaller piece
   inside the vessel's closed envelope (a scanned floor patch) is inside, any
   other is a stray fragment and dropped. Pinched boundary vertices (two holes
   touching) lose their triangles until every boundary is a simple loop.
2. **Inside and outside**: a path along the surface from the vessel's lowest
   point reaches the outer wall climbing no higher than each point, the inner
   wall only over the rim (:func:`pass_heights`): the deepest
   depression below the rim is the inside I (normals into the cavity, as the
   outside's normals point out), the rest is the outside. A closed scan whose
   inside is one depression down to its floor is *complete*: its capacity can
   be measured directly.
3. **Openings and holes**: S's boundary along I is the mouth (one loop per
   opening); with nothing scanned inside, the highest large loop. Every other
   loop of S (an open base, scan gaps) is closed by CGAL hole filling, once the
   triangles sticking out into it are off (:func:`_without_ears`); a piece
   whose edge lies on such a fill was cut off the outside by the hole (a ring
   foot's recess) and is dropped, not taken for a scanned floor.
4. **Solid parts** (:func:`solid_parts`), on the closed envelope of S as a voxel
   solid: a handle is a tunnel of it (its genus from the Euler characteristic),
   the thin part that an opening (erosion then dilation by a ball) of the
   smallest radius that leaves no tunnel removes and whose removal takes a
   tunnel away; a foot or stem is the bottom part of the envelope below a
   height where its horizontal section jumps outwards (the body overhangs it)
   much faster than it grows below. E is S without them.

Each face keeps its index in the scan throughout, so that the labelled scan
(:func:`labelled_ply_bytes`: the face property ``part``) says what became of
it; a labelled scan corrected by hand is split as labelled (:func:`split_from_parts`).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import trimesh
from scipy import ndimage
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import breadth_first_order, minimum_spanning_tree
from scipy.spatial import ConvexHull, QhullError, cKDTree

from . import _native
from .capacity import up_axis_rotation
from .checks import crossing_faces
from .errors import BadInputError
from .grid import Grid
from .io import binary_ply_double, load_mesh, merged_vertices, mesh_units, nondegenerate_faces, units_scale
from .options import normalised_up
from .sanity import MAX_MOUTH_TILT_REFUSED_DEG, nearest_axis, opening_direction, tilt_deg
from .stages.inside import parity_inside
from .surface import exact_distance
from .topology import boundary_edges, boundary_loops, capped, edge_topology, loop_length, mesh_part, mesh_topology
from .volume import face_areas

__all__ = ["PART_NAMES", "PART_COLOURS", "OUTSIDE", "INSIDE", "HANDLE", "FOOT", "DROPPED", "ScanSplit",
           "split_scan", "split_from_parts", "solid_parts"]

#: Part codes of the labelled scan's faces (the PLY face property ``part``).
OUTSIDE, INSIDE, HANDLE, FOOT, DROPPED = range(5)
PART_NAMES = ("outside", "inside", "handle", "foot", "dropped")
#: One colour per part (RGBA): the outside yellow and I blue as in the reconstruction's figures.
PART_COLOURS = np.array([[230, 190, 40, 255], [40, 110, 230, 255], [40, 170, 70, 255], [150, 60, 190, 255],
                         [150, 150, 150, 255]], dtype=np.uint8)

#: Cells along the longest side of the voxel solid that finds the solid parts (about 1 mm on a mug).
SOLID_RESOLUTION = 128
#: Tunnels that an opening of this many cells removes are pinholes of a thin plate, not handles.
MIN_HANDLE_CELLS = 2.0
#: A handle holds at least this share of the closed envelope's volume.
MIN_HANDLE_SHARE = 0.001
#: A piece smaller than this share of the vessel's area is noise wherever it lies (dropped).
MIN_PIECE_SHARE = 0.002
#: A second piece at least this share of the largest one's area, not inside it: a second vessel.
SECOND_VESSEL_SHARE = 0.3
#: A foot's top: the section grows by this factor within two layers ...
FOOT_JUMP = 1.5
#: ... this many times faster than anywhere within FOOT_STEP_MM below (where the foot is).
FOOT_SPIKE = 2.5
FOOT_STEP_MM = 3.0
#: A foot holds at most this share of the closed envelope's volume (a ledge halfway up is no foot).
FOOT_MAX_SHARE = 0.3
#: A rim is flat when at least this share of the inside's outline lies on it at the brim-full level.
FLAT_RIM_SHARE = 0.5
#: Fewest faces a scan needs to have a mouth one can find.
MIN_FACES = 200


@dataclass(frozen=True, eq=False)
class ScanSplit:
    """A scan's faces split into S, I and E, with every decision.

    Attributes
    ----------
    scan : trimesh.Trimesh
        The scan as cleaned (merged vertices, pinched boundaries opened, the
        outside's normals pointing out and I's into the cavity): the faces
        ``parts`` labels.
    parts : (F,) uint8
        One of :data:`PART_NAMES` per face of ``scan``.
    shell, inner, exterior : trimesh.Trimesh
        S (outside, handles, foot; every hole but the mouth closed), I (None
        when nothing inside was scanned) and E (S without the solid parts).
    complete : bool
        Closed scan whose inside reaches its floor: its capacity can be
        measured directly (``vesselcgal capacity``).
    decisions : dict
        JSON-ready: the mouth loops and their heights, holes filled and their
        areas, pieces dropped, faces per part, solid parts and why, seconds per step.
    """

    scan: trimesh.Trimesh
    parts: np.ndarray
    shell: trimesh.Trimesh
    inner: trimesh.Trimesh | None
    exterior: trimesh.Trimesh
    complete: bool
    decisions: dict = field(repr=False)


class _Clock:
    """Seconds per step, in the order the steps ran."""

    def __init__(self) -> None:
        self.seconds: dict[str, float] = {}
        self._t = time.perf_counter()

    def step(self, name: str) -> None:
        now = time.perf_counter()
        self.seconds[name] = round(self.seconds.get(name, 0.0) + now - self._t, 4)
        self._t = now


def _face_components(faces: np.ndarray, n_vertices: int) -> tuple[int, np.ndarray]:
    return edge_topology(faces, n_vertices).face_components


def _areas(mesh: trimesh.Trimesh) -> np.ndarray:
    return face_areas(mesh.vertices, mesh.faces)


def _opened_pinches(mesh: trimesh.Trimesh, keep: np.ndarray, notes: list[str]) -> np.ndarray:
    """``keep`` without the faces around pinched boundary vertices, until every boundary is simple."""

    f = np.asarray(mesh.faces)
    for _ in range(20):
        part, used = mesh_part(mesh, keep)
        pinched = _pinched_vertices(part)
        if len(pinched) == 0:
            return keep
        global_ids = np.nonzero(used)[0][pinched]
        drop = keep & np.isin(f, global_ids).any(axis=1)
        keep = keep & ~drop
        notes.append(f"dropped {int(drop.sum())} triangles around {len(pinched)} pinched boundary vertices")
    raise BadInputError("the scan's boundary stays pinched (holes touching at a vertex) after repeated repair")


def _oriented_outwards(mesh: trimesh.Trimesh, notes: list[str]) -> trimesh.Trimesh:
    """One connected piece consistently wound, its (capped) solid of positive volume: normals out."""

    if not mesh_topology(mesh).winding_consistent:
        before = np.asarray(mesh.faces).copy()
        trimesh.repair.fix_winding(mesh)
        changed = int(np.any(np.asarray(mesh.faces) != before, axis=1).sum())
        notes.append(f"re-wound {changed} faces to one consistent orientation")
    loops = boundary_loops(mesh)
    hull = capped(mesh, loops, "fan")[0] if loops else mesh
    volume = float(_native.signed_volume(np.asarray(hull.vertices, dtype=np.float64),
                                         np.asarray(hull.faces, dtype=np.int64)))
    if volume < 0:
        mesh = trimesh.Trimesh(np.asarray(mesh.vertices), np.asarray(mesh.faces)[:, ::-1].copy(), process=False)
        notes.append("the scan's normals pointed into the material: flipped")
    return mesh


def _depression(mesh: trimesh.Trimesh) -> tuple[np.ndarray, float, float] | None:
    """The inside: faces in the deepest depression of the pass heights, the rim's level and the depth below it.

    A face is in it when its corners lie below their pass and not above the
    brim-full level (a face across the fill line of an uneven rim is outside);
    along a flat rim also the row of faces that touch it. Puddles (a handle's crook, a
    groove) hold less water (area times depth) than the cavity; a depression
    shallower than a twentieth of the scan's height is no cavity.
    """

    v = np.asarray(mesh.vertices, dtype=np.float64)
    f = np.asarray(mesh.faces, dtype=np.int64)
    z = v[:, 2]
    climb = pass_heights(v, f, int(np.argmin(z)))
    depth = climb - z
    tol = 1e-6 * float(np.ptp(v, axis=0).max())
    wet_vertex = depth > tol
    # Every corner below its pass: a face touching the rim's lowest level stays outside. (Any corner would
    # give I the row along a flat rim too, as the generated vessels' truth does, but on seaVase's uneven rim
    # I then touched the rim at its lowest point and the voxel engine's inner surface crossed S there.)
    wet = wet_vertex[f].all(axis=1)
    if not wet.any():
        return None
    n, labels = _face_components(f[wet], len(v))
    held = np.bincount(labels, weights=_areas(mesh)[wet] * depth[f[wet]].max(axis=1), minlength=n)
    best = int(np.argmax(held))
    inside = np.zeros(len(f), dtype=bool)
    inside[np.nonzero(wet)[0][labels == best]] = True
    corners = np.unique(f[inside])
    corners = corners[wet_vertex[corners]]
    deepest = float(depth[corners].max())
    if deepest < 0.05 * float(np.ptp(z)):
        return None
    # The brim-full level: a face reaching above it (across the fill line of an uneven rim) is outside.
    spill = float(climb[corners].max())
    inside &= z[f].max(axis=1) <= spill + tol
    # A flat rim, its whole inner edge at the brim-full level (a turned or generated vessel): the row of
    # faces from that edge down to the inner wall is the inner wall's, as it would be a hair lower.
    in_vertex = np.zeros(len(v), dtype=bool)
    in_vertex[f[inside].ravel()] = True
    out_vertex = np.zeros(len(v), dtype=bool)
    out_vertex[f[~inside].ravel()] = True
    row = ~inside & in_vertex[f].any(axis=1) & wet_vertex[f].any(axis=1) & (z[f].max(axis=1) <= spill + tol)
    on_rim = np.unique(f[row][~wet_vertex[f[row]]])
    if len(on_rim) >= FLAT_RIM_SHARE * np.count_nonzero(in_vertex & out_vertex):
        inside |= row
    return inside, spill, deepest


def _one_outside(mesh: trimesh.Trimesh, inside: np.ndarray, notes: list[str]) -> np.ndarray:
    """``inside`` grown until the outside is one piece with simple boundary loops (S must be)."""

    f = np.asarray(mesh.faces)
    moved = 0
    for _ in range(50):
        outside, used = mesh_part(mesh, ~inside)
        n, lab = mesh_topology(outside).face_components
        out_faces = np.nonzero(~inside)[0]
        if n > 1:
            # Islands of the outside within the cavity (a bump on the inner wall as high as the rim) are inside.
            keep = int(np.argmax(np.bincount(lab, weights=_areas(outside), minlength=n)))
            inside[out_faces[lab != keep]] = True
            moved += int((lab != keep).sum())
            continue
        pinched = _pinched_vertices(outside)
        if len(pinched) == 0:
            break
        touch = np.isin(f, np.nonzero(used)[0][pinched]).any(axis=1) & ~inside
        inside |= touch
        moved += int(touch.sum())
    else:
        raise BadInputError("the outside of the scan stays pinched along the rim after repeated repair")
    if moved:
        notes.append(f"moved {moved} faces along the rim from the outside to I so that S is one piece with "
                     "simple boundaries")
    return inside


def _loop_record(vertices: np.ndarray, loop: np.ndarray) -> dict:
    z = vertices[loop][:, 2]
    return {"vertices": int(len(loop)), "length_mm": round(loop_length(vertices, loop), 3),
            "z_min_mm": round(float(z.min()), 3), "z_max_mm": round(float(z.max()), 3),
            "z_mean_mm": round(float(z.mean()), 3)}


def _fill_records(shell: trimesh.Trimesh, n_scan_faces: int) -> list[dict]:
    """The holes filled: the added faces of ``shell`` (after its scan faces) as connected patches."""

    added = np.asarray(shell.faces)[n_scan_faces:]
    if len(added) == 0:
        return []
    patch = trimesh.Trimesh(np.asarray(shell.vertices), added, process=False)
    n, lab = mesh_topology(patch).face_components
    area = np.bincount(lab, weights=_areas(patch), minlength=n)
    zc = np.asarray(patch.triangles_center)[:, 2]
    out = [{"faces": int((lab == i).sum()), "area_mm2": round(float(area[i]), 3),
            "z_mean_mm": round(float(zc[lab == i].mean()), 3)} for i in range(n)]
    return sorted(out, key=lambda r: -r["area_mm2"])


def _pinched_vertices(mesh: trimesh.Trimesh) -> np.ndarray:

    edges = boundary_edges(mesh.faces)
    counts = np.bincount(edges[:, 0], minlength=len(mesh.vertices))
    return np.nonzero(counts > 1)[0]


def pass_heights(vertices: np.ndarray, faces: np.ndarray, source: int) -> np.ndarray:
    """For each vertex, the lowest height a path along the surface from ``source`` must climb to reach it.

    Water poured on a vertex whose pass height is above its own height stays
    there: seen from the vessel's lowest point, those vertices lie in a
    depression, and the deepest depression of a scan is its cavity. The path
    that climbs least runs along the minimum spanning tree of the edges
    weighted by their higher end.

    Parameters
    ----------
    vertices : (V, 3) float
    faces : (F, 3) int
        One connected surface.
    source : int
        The vertex the paths start from.

    Returns
    -------
    (V,) float
        At least each vertex's own z; +inf for a vertex ``source`` does not reach.
    """

    z = np.asarray(vertices, dtype=np.float64)[:, 2]
    f = np.asarray(faces, dtype=np.int64)
    n = len(z)
    # The undirected edges, sorted by (lower, higher) vertex: the native edge sort's unique keys.
    edges = np.stack(np.divmod(edge_topology(f, n).unique_keys, n), axis=1)
    # Weights must be positive: csgraph reads a zero as no edge.
    weight = np.maximum(z[edges[:, 0]], z[edges[:, 1]]) - z.min() + 1.0
    tree = minimum_spanning_tree(coo_matrix((weight, (edges[:, 0], edges[:, 1])), shape=(n, n)).tocsr())
    order, parent = breadth_first_order(tree, int(source), directed=False, return_predecessors=True)
    # The highest point of each vertex's path to the source along the tree, by pointer jumping: each
    # round doubles the stretch of path whose highest point ``top`` holds (log2 of the tree's depth rounds).
    reached = np.zeros(n, dtype=bool)
    reached[order] = True
    up = np.where(reached & (parent >= 0), parent, source).astype(np.int64)
    up[source] = source
    top = z.copy()
    while True:
        top = np.maximum(top, top[up])
        nxt = up[up]
        if np.array_equal(nxt, up):
            break
        up = nxt
    top = np.maximum(top, z[source])
    top[~reached] = np.inf
    return top


#: Most rounds of dropping the faces that the hole fills cross (a curled or frayed edge).
MAX_FILL_ROUNDS = 6


@dataclass(frozen=True)
class FilledShell:
    """S made from an open scan's outside: its holes closed, the mouths kept (:func:`closed_but_mouths`)."""

    mesh: trimesh.Trimesh  # the outside's faces that stay, in their order: shell's first faces
    shell: trimesh.Trimesh  # S
    index: np.ndarray  # each of mesh's faces, as the caller's index numbered the outside's
    holes_closed: int
    dropped: int  # faces dropped because a fill crossed them, with what they cut off
    rounds: int
    removed_points: np.ndarray  # the vertices of the dropped faces
    mouths: list  # mesh's loops that are mouths


def closed_but_mouths(mesh: trimesh.Trimesh, loops: list[np.ndarray], mouth_ids: list[int],
                      index: np.ndarray | None = None) -> FilledShell:
    """``mesh`` with every loop but the mouths closed by CGAL hole filling.

    A scan's edge that curls back (an open base scanned a little round its
    bottom edge) gets a fill that cuts through the faces next to it; the
    reconstruction's repair of those crossings removes the surface around
    them, by tens of millimetres at a wide base (plasticVase: 42 mm). Instead
    the scan's faces that a fill crosses are dropped (never at the mouth),
    with the pieces they cut off, and the holes filled again, until no fill
    crosses the scan (at most :data:`MAX_FILL_ROUNDS` times): the curl goes,
    the wall above it stays. ``index`` (default: 0, 1, ...) numbers the
    faces; the result says which stay.
    """

    index = np.arange(len(mesh.faces)) if index is None else np.asarray(index)
    at_mouth = np.zeros(len(mesh.vertices), dtype=bool)
    for i in mouth_ids:
        at_mouth[loops[i]] = True
    dropped, rounds, closed, removed = 0, 0, 0, []
    while True:
        others = [l for l in loops if at_mouth[l].mean() < 0.5]
        if not others:
            shell = mesh
            break
        shell, _ = capped(mesh, others, "cgal")
        closed = len(others)
        n = len(mesh.faces)
        try:
            crossing = crossing_faces(shell.vertices, shell.faces, tested=np.arange(len(shell.faces)) >= n)
        except ValueError:
            crossing = np.zeros(0, dtype=np.int64)  # left to the reconstruction's test and repair
        if not (crossing >= n).any() or rounds == MAX_FILL_ROUNDS:
            break
        # The faces a fill crosses are the curled edge: they go, and what they cut off with them.
        drop = np.zeros(n, dtype=bool)
        drop[crossing[crossing < n]] = True
        drop &= ~at_mouth[mesh.faces].any(axis=1)
        for _ in range(20):  # the new edge as simple loops, as in prepare_open_scan
            if not drop.any():
                break
            removed.append(np.asarray(mesh.vertices)[np.unique(mesh.faces[drop])])
            mesh, used = mesh_part(mesh, ~drop)
            index, at_mouth = index[~drop], at_mouth[used]
            dropped += int(drop.sum())
            _, labels = mesh_topology(mesh).face_components  # scipy's labels, natively: no face adjacency
            drop = labels != np.argmax(np.bincount(labels))
            if not drop.any():
                drop = np.isin(mesh.faces, _pinched_vertices(mesh)).any(axis=1)
        rounds += 1
        loops = boundary_loops(mesh)
    points = np.concatenate(removed) if removed else np.zeros((0, 3))
    mouths = [l for l in loops if at_mouth[l].mean() >= 0.5]
    return FilledShell(mesh, shell, index, closed, dropped, rounds, points, mouths)


def fill_notes(filled: FilledShell, notes: list[str]) -> None:
    """What :func:`closed_but_mouths` did, in words, appended to ``notes``."""
    if filled.dropped:
        shift = float(exact_distance(np.asarray(filled.shell.vertices, dtype=np.float64),
                                     np.asarray(filled.shell.faces, dtype=np.int64), filled.removed_points).max())
        notes.append(f"dropped {filled.dropped} faces that the fill of a hole crossed, and what they cut off (a "
                     f"curled edge, e.g. an open base scanned round its bottom edge; {filled.rounds} rounds; the "
                     f"dropped points lay up to {shift:.3g} mm from the filled shell)")
    if filled.holes_closed:
        notes.append(f"closed {filled.holes_closed} holes (open base, scan gaps) by CGAL hole filling")


# --------------------------------------------------------------------------- solid parts
def _euler_characteristic(x: np.ndarray) -> int:
    """χ of the union of the closed unit cubes of the True voxels (vertices − edges + squares − cubes)."""

    p = np.pad(x, 1)
    cubes = int(p.sum())
    squares = int((p[1:] | p[:-1]).sum() + (p[:, 1:] | p[:, :-1]).sum() + (p[:, :, 1:] | p[:, :, :-1]).sum())
    ex = p[:, 1:, 1:] | p[:, :-1, 1:] | p[:, 1:, :-1] | p[:, :-1, :-1]
    ey = p[1:, :, 1:] | p[:-1, :, 1:] | p[1:, :, :-1] | p[:-1, :, :-1]
    ez = p[1:, 1:, :] | p[:-1, 1:, :] | p[1:, :-1, :] | p[:-1, :-1, :]
    edges = int(ex.sum() + ey.sum() + ez.sum())
    xy = p[1:, 1:] | p[:-1, 1:] | p[1:, :-1] | p[:-1, :-1]
    vertices = int((xy[:, :, 1:] | xy[:, :, :-1]).sum())
    return vertices - edges + squares - cubes


_FULL = np.ones((3, 3, 3), dtype=bool)


def genus(solid: np.ndarray, *, fill: bool = False) -> int:
    """Tunnels of a voxel solid (26-connected): components − χ; ``fill``: close its enclosed voids first
    (without, it must have none: a part of a solid without voids has none where it opens to the outside)."""

    filled = ndimage.binary_fill_holes(solid) if fill else solid
    components = int(ndimage.label(filled, structure=_FULL)[1])
    return components - _euler_characteristic(filled)


def _opened(depth_inside: np.ndarray, radius: float) -> np.ndarray:
    """The solid opened by a ball of ``radius`` cells: the union of the balls that fit inside it."""

    core = depth_inside > radius
    if not core.any():
        return core
    return ndimage.distance_transform_edt(~core) <= radius


@dataclass(frozen=True)
class SolidParts:
    """Voxel regions of the solid parts of a closed envelope, on ``grid``."""

    grid: Grid
    handles: list  # list of (nx, ny, nz) bool, one per handle
    foot: np.ndarray | None  # (nx, ny, nz) bool
    why: list  # one JSON-ready record per part found


def solid_parts(hull: trimesh.Trimesh, *, floor_limit_mm: float, solid_below_mm: float | None = None,
                resolution: int = SOLID_RESOLUTION) -> SolidParts:
    """Handles and a foot of a closed envelope (S with every opening closed), as voxel regions.

    Parameters
    ----------
    hull : trimesh.Trimesh
        Closed mesh, mm, +z up.
    floor_limit_mm : float
        A foot's top lies below this height (the lowest point of the scanned
        inside, or the middle of the vessel with nothing scanned inside).
    solid_below_mm : float, optional
        The foot is everything below this height (the automatic search is off).
    resolution : int
        Cells along the longest side.

    Returns
    -------
    SolidParts
    """

    v = np.asarray(hull.vertices, dtype=np.float64)
    grid = Grid.around(v.min(axis=0), v.max(axis=0), resolution, pad_cells=2)
    solid = parity_inside(v, np.asarray(hull.faces, dtype=np.int64), grid)
    # A closing by one cell first: a plate a few cells thin can miss a node here and there, and each such
    # pinhole would count as a tunnel (the grid is padded: the closing cannot reach its border).
    solid = ndimage.binary_fill_holes(ndimage.binary_closing(solid, structure=_FULL))
    why: list[dict] = []
    h = grid.spacing
    handles: list[np.ndarray] = []
    tunnels = genus(solid)  # filled above
    if tunnels > 0:
        depth = ndimage.distance_transform_edt(solid)
        radius = _untunnelling_radius(depth)
        if radius is None:
            why.append({"kind": "tunnels", "count": tunnels, "why": "tunnels of the closed envelope that no opening "
                        "up to half its thickest part removes: no handle taken (a scan gap?)"})
        elif radius <= MIN_HANDLE_CELLS:
            why.append({"kind": "tunnels", "count": tunnels, "why": f"tunnels of the closed envelope that an opening "
                        f"of {radius * h:.1f} mm removes: pinholes in a plate a few cells thin, no handle"})
        else:
            handles, found_why = _handles(solid, depth, radius + 0.5, tunnels, h)
            why += found_why
    foot = None
    rest = solid.copy()
    for region in handles:
        rest &= ~region
    z_nodes = grid.origin[2] + h * np.arange(grid.shape[2])
    if solid_below_mm is not None:
        top = int(np.searchsorted(z_nodes, solid_below_mm))
        why.append({"kind": "foot", "why": f"--solid-below {solid_below_mm:g} mm"})
    else:
        section = rest.sum(axis=(0, 1)).astype(np.float64)
        top = _foot_top(section, z_nodes, h, floor_limit_mm)
        if top is not None and section[:top].sum() > FOOT_MAX_SHARE * section.sum():
            top = None
        if top is not None:
            why.append({"kind": "foot", "top_mm": round(float(z_nodes[top] - 0.5 * h), 3),
                        "why": f"the section grows ≥ {FOOT_JUMP}× within two layers ({2 * h:.2f} mm) at this height, "
                               f"≥ {FOOT_SPIKE}× faster than within {FOOT_STEP_MM:g} mm below, below the scanned inside: the body "
                               "overhangs a foot or stem"})
    if top is not None and top > 0:
        foot = np.zeros_like(solid)
        foot[:, :, :top] = rest[:, :, :top]
        if not foot.any():
            foot = None
        else:
            why[-1]["volume_cm3"] = round(float(foot.sum()) * h ** 3 / 1000.0, 3)
    return SolidParts(grid, handles, foot, why)


def _untunnelling_radius(depth: np.ndarray) -> float | None:
    """The smallest radius (cells, to half a cell) of an opening that leaves the solid no tunnel
    (None: none up to half its thickest part). Bisection: the tunnels go as the radius grows."""

    lo, hi = 0.5, max(1.0, 0.5 * float(depth.max()))
    if genus(_opened(depth, hi)) > 0:
        return None
    while hi - lo > 0.5:
        mid = 0.5 * (lo + hi)
        if genus(_opened(depth, mid)) > 0:
            lo = mid
        else:
            hi = mid
    return hi


def _handles(solid: np.ndarray, depth: np.ndarray, radius: float, tunnels: int, h: float) -> tuple[list, list]:
    """The handles: what the opening of ``radius`` removes, far from what stays, whose removal takes a tunnel away.

    Each piece of the removed part that reaches farther than 0.6 radius from
    the opened body (a corner's sliver does not: at most 0.41 radius off a
    right angle) is grown back within the removed part to where it meets the
    body; it is a handle when the solid without it has fewer tunnels.
    """

    body = _opened(depth, radius)
    thin = solid & ~body
    far = ndimage.distance_transform_edt(~body) > max(0.6 * radius, 1.5)
    cores, n_cores = ndimage.label(thin & far, structure=_FULL)
    grow = int(math.ceil(0.6 * radius)) + 2
    sizes = ndimage.sum_labels(np.ones_like(cores), cores, index=np.arange(1, n_cores + 1))
    boxes = ndimage.find_objects(cores)
    handles: list[np.ndarray] = []
    why: list[dict] = []
    removed = np.zeros_like(solid)
    left = tunnels
    # Largest cores first; a core whose removal takes no further tunnel away but that lies
    # against a handle found is a piece of that handle (its middle can come close to the body).
    for c in (np.argsort(-sizes, kind="stable") + 1).tolist():
        if sizes[c - 1] < max(27, 0.02 * sizes.max()):
            break  # specks of rough scan surface, no handle
        box = tuple(slice(max(b.start - grow - 1, 0), b.stop + grow + 1) for b in boxes[c - 1])
        region = np.zeros_like(solid)
        region[box] = ndimage.binary_dilation(cores[box] == c, structure=_FULL, iterations=grow, mask=thin[box])
        now = genus(solid & ~(removed | region))
        if now < left and region.sum() >= MIN_HANDLE_SHARE * solid.sum():
            handles.append(region)
            why.append({"kind": "handle", "why": f"a tunnel of the closed envelope (genus {left} → {now} without "
                        f"it), thinner than {2 * radius * h:.1f} mm (the smallest opening that leaves no tunnel)"})
            removed |= region
            left = now
            continue
        near = ndimage.binary_dilation(region, structure=_FULL, iterations=2)
        for i, found in enumerate(handles):
            if (near & found).any():
                handles[i] = found | region
                removed |= region
                break
    for record, region in zip(why, handles):
        record["volume_cm3"] = round(float(region.sum()) * h ** 3 / 1000.0, 3)
    return handles, why


def _foot_top(area: np.ndarray, z_nodes: np.ndarray, h: float, limit_mm: float) -> int | None:
    """The first node layer above a foot (None: no foot), from the solid's section area per layer.

    Where a foot or stem meets the body, the section grows by half or more
    within two layers, much faster than anywhere just below it: a round
    bottom or a tapering foot ring grows smoothly (or slows), a stem not at
    all. The highest such layer below ``limit_mm`` with at least
    :data:`FOOT_STEP_MM` of foot under it is the foot's top.
    """

    m = max(3, int(round(FOOT_STEP_MM / h)))
    filled = np.nonzero(area > 0)[0]
    if len(filled) == 0:
        return None
    first = int(filled[0])
    grow = np.zeros_like(area)
    grow[:-2] = area[2:] - area[:-2]  # growth over two layers
    best = None
    for k in range(first + m, len(area) - 2):
        if z_nodes[k] >= limit_mm:
            break
        if area[k] <= 0 or grow[k] < (FOOT_JUMP - 1.0) * area[k]:
            continue
        below = float(max(grow[max(k - m, first + 1):k - 1].max(initial=0.0), 0.0))  # not the cut bottom layer
        if grow[k] < FOOT_SPIKE * below:
            continue
        # The jump's own layer: the first above k past the middle of the jump.
        best = k + 1 + int(np.argmax(area[k + 1:k + 3] >= area[k] + 0.5 * grow[k]))
    return best


def _faces_in(region: np.ndarray, grid: Grid, points: np.ndarray) -> np.ndarray:
    idx = np.rint((points - np.asarray(grid.origin)) / grid.spacing).astype(np.int64)
    idx = np.clip(idx, 0, np.asarray(grid.shape) - 1)
    return region[idx[:, 0], idx[:, 1], idx[:, 2]]


# --------------------------------------------------------------------------- the split
def _pieces(mesh: trimesh.Trimesh) -> tuple[int, np.ndarray, np.ndarray]:
    n, labels = mesh_topology(mesh).face_components
    area = np.bincount(labels, weights=_areas(mesh), minlength=n)
    return n, labels, area


def split_scan(scan, *, mouth_mm: float | None = None, keep_solid_parts: bool = False,
               solid_below_mm: float | None = None, what: str = "scan",
               frame_rotation: np.ndarray | None = None, min_mouth_fraction: float = 0.2) -> ScanSplit:
    """Split one scanned mesh of a vessel (mm, +z up) into S, I and E.

    Parameters
    ----------
    scan : path or trimesh.Trimesh
        The vessel as scanned: open at the mouth (one or several openings),
        maybe open at the base, with holes, stray pieces, pinched boundaries
        and inconsistent normals; or closed.
    mouth_mm : float, optional
        The mouth's height: the inside is the cavity's faces below it (the
        rest is the outside). Default: the rim's lowest point.
    keep_solid_parts : bool
        E is S (no handle or foot is looked for).
    solid_below_mm : float, optional
        Everything of S below this height is a foot or stem (not in E).
    frame_rotation : (3, 3) float, optional
        The rotation that turned the scan's own coordinates to these (+z up), to name its axes in messages.
    min_mouth_fraction : float
        With nothing scanned inside, the mouth is the highest loop at least this share of the longest long.

    Returns
    -------
    ScanSplit

    Raises
    ------
    BadInputError
        No vessel in the scan (no opening and no cavity), several vessels, or
        a mesh too sparse to find a mouth in.
    """

    clock = _Clock()
    notes: list[str] = []
    mesh = load_mesh(scan, what=what, cleaning=notes)
    if len(mesh.faces) < MIN_FACES:
        raise BadInputError(f"{what}: {len(mesh.faces)} triangles are too few to find a vessel's mouth in "
                            f"(at least {MIN_FACES})")
    n_pieces, labels, area = _pieces(mesh)
    main = int(np.argmax(area))
    keep = labels == main
    keep = _opened_pinches(mesh, keep, notes)
    vessel, _ = mesh_part(mesh, keep)
    # The largest piece may have lost faces at pinches: its biggest remaining part is the vessel.
    n_v, lab_v = mesh_topology(vessel).face_components
    if n_v > 1:
        big = int(np.argmax(np.bincount(lab_v, weights=_areas(vessel), minlength=n_v)))
        vessel, _ = mesh_part(vessel, lab_v == big)
    vessel = _oriented_outwards(vessel, notes)
    # The other pieces on their own (the scan as read is not kept: a dense scan's copies add up).
    n_faces = len(mesh.faces)
    others, _ = mesh_part(mesh, labels != main)
    other_labels = labels[labels != main]
    del mesh, keep
    clock.step("pieces and orientation")

    found = _depression(vessel)
    if mouth_mm is not None and found is not None:
        inside = found[0] & (np.asarray(vessel.triangles_center)[:, 2] < mouth_mm)
        found = (inside, float(mouth_mm), found[2]) if inside.any() else None
    loops = boundary_loops(vessel)
    if found is None and not loops:
        raise BadInputError(f"{what}: no vessel in it: the mesh is closed and holds no cavity (no opening and "
                            "nothing below a rim)")
    v = np.asarray(vessel.vertices, dtype=np.float64)
    if found is not None:
        inside = _one_outside(vessel, found[0].copy(), notes)
        outside, in_out = mesh_part(vessel, ~inside)
        s_loops = boundary_loops(outside)
        inner_vertex = np.zeros(len(v), dtype=bool)
        inner_vertex[np.asarray(vessel.faces)[inside].ravel()] = True
        along = [float(inner_vertex[np.nonzero(in_out)[0][l]].mean()) for l in s_loops]
        mouth_ids = [i for i, a in enumerate(along) if a >= 0.5]
        if not mouth_ids:
            raise BadInputError(f"{what}: its outside and inside meet at no loop: cannot tell its mouth")
    else:
        inside = np.zeros(len(vessel.faces), dtype=bool)
        outside, in_out = vessel, np.ones(len(v), dtype=bool)
        s_loops = loops
        lengths = np.array([loop_length(v, l) for l in s_loops])
        large = np.nonzero(lengths >= min_mouth_fraction * lengths.max())[0]
        mouth_ids = [int(large[np.argmax([v[s_loops[i]][:, 2].mean() for i in large])])]
    ov = np.asarray(outside.vertices)
    mouth_records = [_loop_record(ov, s_loops[i]) for i in mouth_ids]
    _check_mouth(ov, s_loops[max(mouth_ids, key=lambda i: len(s_loops[i]))], what, frame_rotation,
                 scanned_inside=found is not None)
    clock.step("inside and outside")

    # Every loop of S but the mouths is closed: first without its ears (see _without_ears).
    outside, s_loops, mouth_ids, out_index = _without_ears(outside, s_loops, mouth_ids, np.nonzero(~inside)[0], notes)
    filled = closed_but_mouths(outside, s_loops, mouth_ids, out_index)
    fill_notes(filled, notes)
    shell, out_index, n_scan = filled.shell, filled.index, len(filled.mesh.faces)
    del outside, filled
    holes = _fill_records(shell, n_scan)
    clock.step("holes")

    # Pieces besides the vessel: inside its envelope (a scanned floor patch) they are I, else stray.
    envelope = capped(shell, boundary_loops(shell), "fan")[0]
    _check_encloses(envelope, what)
    inner_pieces, dropped = [], []
    total_area = float(area.sum())
    for p in range(n_pieces):
        if p == main:
            continue
        rec = {"faces": int(np.count_nonzero(other_labels == p)), "area_mm2": round(float(area[p]), 3)}
        if area[p] >= MIN_PIECE_SHARE * total_area:
            piece, _ = mesh_part(others, other_labels == p)
            pts = np.asarray(piece.vertices)[:: max(1, len(piece.vertices) // 200)]
            share_in = float(np.mean(_native.points_inside(np.asarray(envelope.vertices, dtype=np.float64),
                                                           np.asarray(envelope.faces, dtype=np.int64), pts)))
            if share_in >= 0.5 and not _cut_off_by_a_fill(piece, shell, n_fill_from=n_scan):
                inner_pieces.append((p, piece))
                continue
            if share_in >= 0.5:
                rec["why"] = "inside the envelope, but its edge lies on the fill of a hole: a part of the outside " \
                             "that the hole cut off (e.g. the recess under a ring foot whose bottom is missing)"
            if area[p] >= SECOND_VESSEL_SHARE * area[main]:
                raise BadInputError(f"{what}: holds several vessels (a second piece of {area[p]:.0f} mm² beside the "
                                    f"largest of {area[main]:.0f} mm², outside it): split the file into one per vessel")
        dropped.append(rec)
    clock.step("pieces inside")

    # The labelled scan: the vessel's faces (outside as kept, inside), the inner pieces oriented, the dropped.
    vf = np.asarray(vessel.faces)
    parts_v = np.full(len(vf), DROPPED, dtype=np.uint8)
    parts_v[out_index] = OUTSIDE
    parts_v[inside] = INSIDE
    inner_meshes = []
    if inside.any():
        inner_meshes.append(mesh_part(vessel, inside)[0])
    for _, piece in inner_pieces:
        inner_meshes.append(_facing_away_from(piece, shell))

    # Solid parts on S's closed envelope: handles and a foot are S's faces whose material is theirs.
    solid_why: list[dict] = []
    handle_faces = np.zeros(len(shell.faces), dtype=bool)
    foot_faces = np.zeros(len(shell.faces), dtype=bool)
    if not keep_solid_parts:
        zi = [float(np.asarray(m.vertices)[:, 2].min()) for m in inner_meshes]
        limit = min(zi) if zi else float(v[:, 2].min() + 0.5 * np.ptp(v[:, 2]))
        found_parts = solid_parts(envelope, floor_limit_mm=limit, solid_below_mm=solid_below_mm)
        del envelope
        centres, normals = _centres_and_normals(shell)
        probe = centres - 0.5 * found_parts.grid.spacing * normals
        del normals
        for region in found_parts.handles:
            handle_faces |= _faces_in(region, found_parts.grid, probe)
        if found_parts.foot is not None:
            foot_faces = _faces_in(found_parts.foot, found_parts.grid, probe) & ~handle_faces
        del probe, found_parts.handles[:]
        solid_why = found_parts.why
        handle_faces, foot_faces, ring = _tidied(shell, handle_faces, foot_faces, centres[:, 2])
        del centres
        for record in solid_why:
            if record["kind"] == "foot" and ring:
                record["kept_in_E"] = True
                record["why"] += ("; a ring around a recess, kept in E (without it the recess's ceiling, the "
                                  "vessel's underside, would be apart from E)")
    else:
        del envelope
    clock.step("solid parts")

    in_e = ~(handle_faces | foot_faces)
    exterior = mesh_part(shell, in_e)[0]
    n_e, lab_e = mesh_topology(exterior).face_components
    if n_e > 1:
        exterior = mesh_part(exterior, lab_e == int(np.argmax(np.bincount(lab_e, weights=_areas(exterior)))))[0]
    parts_v[out_index[handle_faces[:n_scan]]] = HANDLE
    parts_v[out_index[foot_faces[:n_scan]]] = FOOT
    # The labelled scan: the vessel's faces, then the pieces kept as I, then the dropped pieces.
    extra_v, extra_f, extra_p = [], [], []
    offset = len(vessel.vertices)
    for _, m in zip(inner_pieces, inner_meshes[1 if inside.any() else 0:]):
        extra_v.append(np.asarray(m.vertices))
        extra_f.append(np.asarray(m.faces) + offset)
        extra_p.append(np.full(len(m.faces), INSIDE, dtype=np.uint8))
        offset += len(m.vertices)
    stray = ~np.isin(other_labels, [piece_label for piece_label, _ in inner_pieces])
    if stray.any():
        sm = mesh_part(others, stray)[0]
        extra_v.append(np.asarray(sm.vertices))
        extra_f.append(np.asarray(sm.faces) + offset)
        extra_p.append(np.full(len(sm.faces), DROPPED, dtype=np.uint8))
    labelled = trimesh.Trimesh(np.concatenate([v] + extra_v) if extra_v else v,
                               np.concatenate([vf] + extra_f) if extra_f else vf, process=False)
    parts = np.concatenate([parts_v] + extra_p)
    inner = trimesh.util.concatenate(inner_meshes) if inner_meshes else None
    complete = bool(not boundary_loops(vessel) and inside.any())
    counts = {name: int((parts == code).sum()) for code, name in enumerate(PART_NAMES)}
    decisions = {
        "faces": n_faces,
        "faces_per_part": counts,
        "mouths": mouth_records,
        "holes_filled": holes,
        "pieces_dropped": dropped,
        "pieces_inside": [{"faces": int(len(m.faces)), "area_mm2": round(float(_areas(m).sum()), 3)}
                          for m in inner_meshes[1 if inside.any() else 0:]],
        "solid_parts": solid_why if not keep_solid_parts else [{"kind": "none", "why": "--keep-solid-parts"}],
        "handles": sum(1 for w in solid_why if w["kind"] == "handle"),
        "foot": any(w["kind"] == "foot" for w in solid_why),
        "foot_in_E": any(w["kind"] == "foot" and w.get("kept_in_E") for w in solid_why),
        "complete": complete,
        "inside_depth_mm": round(float(found[2]), 3) if found is not None else 0.0,
        "areas_mm2": _part_areas(shell, inner, exterior),
        "notes": notes,
        "seconds": clock.seconds,
    }
    if complete:
        notes.append("the scan is complete (closed, its inside reaches the floor): its capacity can be measured "
                     "directly (vesselcgal capacity)")
    return ScanSplit(labelled, parts, shell, inner, exterior, complete, decisions)


#: The mouth of a vessel with nothing scanned inside lies on its convex hull, within this share of its height.
MOUTH_HULL_SHARE = 0.05
#: A vessel's closed envelope holds at least this share of its bounding box.
MIN_ENCLOSED_SHARE = 0.01


def _check_mouth(vertices: np.ndarray, loop: np.ndarray, what: str, rotation: np.ndarray | None, *,
                 scanned_inside: bool) -> None:
    """Refuse a mouth that faces more than 75° away from up (the scan lies or stands upside down), and
    with nothing scanned inside, a "highest loop" that is no opening at the vessel's top but the edge of
    something inside it (an upside-down scan whose inside runs from the rim)."""

    direction = opening_direction(vertices, loop, vertices.mean(axis=0))
    rot = np.eye(3) if rotation is None else np.asarray(rotation)
    if np.any(direction) and tilt_deg(direction) > MAX_MOUTH_TILT_REFUSED_DEG:
        raise BadInputError(f"{what}: its mouth faces {nearest_axis(rot.T @ direction)} in the scan's coordinates, "
                            f"{tilt_deg(direction):.0f}° away from up: the vessel lies or stands upside down; "
                            "give its up axis (--up)")
    if scanned_inside:
        return
    pts = vertices[:: max(1, len(vertices) // 20000)]
    try:
        planes = ConvexHull(pts).equations
    except QhullError:  # flat: no hull (and no vessel, which the enclosed volume's check says)
        return
    depth = -(vertices[loop] @ planes[:, :3].T + planes[:, 3]).max(axis=1)
    height = float(np.ptp(vertices[:, 2]))
    if float(np.median(depth)) > MOUTH_HULL_SHARE * height:
        raise BadInputError(f"{what}: its highest opening lies {float(np.median(depth)):.0f} mm inside the vessel, not at "
                            "its top: no mouth (is the scan upside down? give its up axis, --up; or --mouth Z)")


def _check_encloses(envelope: trimesh.Trimesh, what: str) -> None:
    """Refuse a scan whose closed envelope holds (almost) nothing: a sheet or a plate, no vessel."""

    v = np.asarray(envelope.vertices, dtype=np.float64)
    volume = abs(float(_native.signed_volume(v, np.asarray(envelope.faces, dtype=np.int64))))
    box = float(np.prod(np.maximum(np.ptp(v, axis=0), 1e-9)))
    if volume < MIN_ENCLOSED_SHARE * box:
        raise BadInputError(f"{what}: no vessel in it: closed at its openings it encloses {volume / 1000.0:.3g} cm³, "
                            f"{100.0 * volume / box:.2g} % of its bounding box (a sheet or a plate?)")


#: Most rounds of taking the ears off a hole's edge.
MAX_EAR_ROUNDS = 12


def _without_ears(outside: trimesh.Trimesh, loops: list, mouth_ids: list, index: np.ndarray,
                  notes: list[str]) -> tuple:
    """S without the triangles that stick out into a hole (two of their edges on its edge), round by round.

    A ragged hole edge (an open base, the edge left by dropped pinches) is full
    of such ears; the chord across an ear is a mesh edge already, so CGAL's cap
    of the hole would repeat it and is refused for a fan from the centroid,
    which spans a ragged, non-planar edge badly (a cone: 6.5 k instead of 3.9 k
    mm² on a lobed vase's cut-off base). The mouths keep every triangle.

    Returns
    -------
    outside, loops, mouth_ids, index
        The new S, its loops, which are mouths, and each face's index in the scan.
    """

    n_v = len(outside.vertices)
    f = np.asarray(outside.faces)
    mouth_vertex = np.zeros(n_v, dtype=bool)
    hole_vertex = np.zeros(n_v, dtype=bool)
    for i, loop in enumerate(loops):
        (mouth_vertex if i in mouth_ids else hole_vertex)[loop] = True
    if not hole_vertex.any():
        return outside, loops, mouth_ids, index
    # Only the faces within MAX_EAR_ROUNDS rings of a hole can become ears; with one ring more their edges
    # are counted right (a dense scan's other faces are not looked at again).
    near = hole_vertex.copy()
    band = np.zeros(len(f), dtype=bool)
    for ring in range(MAX_EAR_ROUNDS + 1):
        touching = near[f].any(axis=1)
        if ring == MAX_EAR_ROUNDS - 1:
            band = touching.copy()
        near[f[touching].ravel()] = True
    work = np.flatnonzero(touching)
    eligible = band[work] & ~mouth_vertex[f[work]].any(axis=1)
    gone = np.zeros(len(work), dtype=bool)
    local = f[work]
    for _ in range(MAX_EAR_ROUNDS):
        alive = np.flatnonzero(~gone)
        tri = local[alive]
        edges = np.sort(np.stack([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]], axis=1), axis=2).reshape(-1, 2)
        _, inverse, counts = np.unique(edges[:, 0] * n_v + edges[:, 1], return_inverse=True, return_counts=True)
        on_edge = (counts[inverse.ravel()] == 1).reshape(-1, 3)
        ears = (on_edge.sum(axis=1) >= 2) & eligible[alive]
        if not ears.any():
            break
        gone[alive[ears]] = True
    dropped = int(gone.sum())
    if not dropped:
        return outside, loops, mouth_ids, index
    keep = np.ones(len(f), dtype=bool)
    keep[work[gone]] = False
    outside, used = mesh_part(outside, keep)
    index = index[keep]
    mouth_vertex = mouth_vertex[used]
    notes.append(f"took {dropped} triangles off the ragged edges of holes (two of their edges on the hole's) "
                 "before filling them")
    loops = boundary_loops(outside)
    mouth_ids = [i for i, l in enumerate(loops) if mouth_vertex[l].mean() >= 0.5]
    return outside, loops, mouth_ids, index


def _cut_off_by_a_fill(piece: trimesh.Trimesh, shell: trimesh.Trimesh, n_fill_from: int) -> bool:
    """Whether most of a piece's boundary lies on the fill of one of S's holes (``shell``'s faces from
    ``n_fill_from``): then the hole cut it off from the outside (a ring foot's recess when the ring's
    bottom is missing), and it is no scanned part of the cavity, which lies a wall away from any fill."""

    fill = np.asarray(shell.faces)[n_fill_from:]
    edge = np.unique(mesh_topology(piece).boundary_edges)
    if len(fill) == 0 or len(edge) == 0:
        return False
    pv = np.asarray(piece.vertices)
    e = np.asarray(piece.edges_unique_length)
    tol = max(0.25, 0.5 * float(np.median(e)))
    used = np.unique(fill)
    index = np.full(len(shell.vertices), -1, dtype=np.int64)
    index[used] = np.arange(len(used))
    d = exact_distance(np.asarray(shell.vertices)[used], index[fill], pv[edge])
    return float(np.mean(d <= tol)) >= 0.5


def _facing_away_from(piece: trimesh.Trimesh, shell: trimesh.Trimesh) -> trimesh.Trimesh:
    """A piece inside the vessel wound so that its normals face away from the nearest outside (into the cavity)."""

    piece = piece.copy()
    if not mesh_topology(piece).winding_consistent:
        trimesh.repair.fix_winding(piece)
    centres = np.asarray(piece.triangles_center)
    _, nearest = cKDTree(np.asarray(shell.vertices)).query(centres)
    away = centres - np.asarray(shell.vertices)[nearest]
    if float(np.sum(np.einsum("ij,ij->i", away, np.asarray(piece.face_normals)) * _areas(piece))) < 0:
        piece = trimesh.Trimesh(np.asarray(piece.vertices), np.asarray(piece.faces)[:, ::-1].copy(), process=False)
    return piece


def _part_areas(shell: trimesh.Trimesh, inner: trimesh.Trimesh | None, exterior: trimesh.Trimesh) -> dict:
    return {name: round(float(_areas(m).sum()), 3) if m is not None else 0.0
            for name, m in (("S", shell), ("I", inner), ("E", exterior))}


def _centres_and_normals(mesh: trimesh.Trimesh) -> tuple[np.ndarray, np.ndarray]:
    """Each face's centroid and unit normal, without trimesh's cached (F, 3, 3) triangles."""
    v = np.asarray(mesh.vertices, dtype=np.float64)
    f = np.asarray(mesh.faces, dtype=np.int64)
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    normals = np.cross(b - a, c - a)
    normals /= np.maximum(np.linalg.norm(normals, axis=1), 1e-300)[:, None]
    a += b
    a += c
    a /= 3.0
    return a, normals


#: A piece of E apart from the rest once a foot is off, at least this share of E's area: the foot is a ring
#: around a recess whose ceiling (the vessel's underside) is that piece. Such a foot stays in E.
RING_CEILING_SHARE = 0.02


def _tidied(shell: trimesh.Trimesh, handle: np.ndarray, foot: np.ndarray,
            heights: np.ndarray) -> tuple[np.ndarray, np.ndarray, bool]:
    """Solid-part labels without specks: small islands of one label inside another take their neighbours'.

    Returns the handle and foot masks and whether a foot found was a ring around a recess (then it is
    not taken: E without it would fall apart into the body and the recess's ceiling, which is the
    vessel's underside and belongs to E; the engines need E in one piece).
    """

    def islands(mask: np.ndarray) -> tuple[int, np.ndarray]:
        part, _ = mesh_part(shell, mask)
        return mesh_topology(part).face_components

    areas = _areas(shell)
    for mask in (handle, foot):
        if not mask.any():
            continue
        n, lab = islands(mask)
        if n > 1:
            sizes = np.bincount(lab, minlength=n)
            tiny = sizes[lab] < 0.05 * sizes.max()
            idx = np.nonzero(mask)[0]
            mask[idx[tiny]] = False
    ring = False
    if foot.any():
        rest = ~(handle | foot)
        n, lab = islands(rest)
        if n > 1:
            area = np.sort(np.bincount(lab, weights=areas[rest], minlength=n))
            if area[-2] >= RING_CEILING_SHARE * area[-1]:
                ring = True
                foot[:] = False
    rest = ~(handle | foot)
    n, lab = islands(rest)
    if n > 1:
        sizes = np.bincount(lab, minlength=n)
        idx = np.nonzero(rest)[0]
        lost = idx[lab != int(np.argmax(sizes))]
        # An island of the exterior inside a solid part belongs to it (below the foot's top: the foot's).
        if foot.any():
            top = float(heights[foot].max())
            low = heights[lost] <= top
            foot[lost[low | ~handle.any()]] = True
            handle[lost[~low & handle.any()]] = True
        else:
            handle[lost] = True
    return handle, foot, ring


def split_from_parts(scan, parts: np.ndarray, *, what: str = "labelled scan") -> ScanSplit:
    """S, I and E from a scan whose faces are labelled already (a labelled PLY corrected by hand).

    Parameters
    ----------
    scan : trimesh.Trimesh
        The labelled scan's faces.
    parts : (F,) int
        One of :data:`PART_NAMES` per face.
    """

    parts = np.asarray(parts).astype(np.int64)
    if len(parts) != len(scan.faces) or parts.min() < 0 or parts.max() >= len(PART_NAMES):
        raise BadInputError(f"{what}: its face property 'part' must hold one of 0..{len(PART_NAMES) - 1} "
                            f"({', '.join(PART_NAMES)}) per face")
    # An editor may have unshared the vertices (one copy per face colour): weld them, face for face.
    verts, faces = np.asarray(scan.vertices, dtype=np.float64), np.asarray(scan.faces, dtype=np.int64)
    keep_v, inverse = merged_vertices(verts, faces, digits=9)
    verts, faces = verts[keep_v], inverse[faces]
    good = nondegenerate_faces(verts, faces, height=1e-12)
    mesh = trimesh.Trimesh(verts, faces[good], process=False)
    parts = parts[good]
    clock = _Clock()
    notes: list[str] = []
    s_mask = np.isin(parts, (OUTSIDE, HANDLE, FOOT))
    if not s_mask.any():
        raise BadInputError(f"{what}: no face is labelled outside, handle or foot: S would be empty")
    outside, _ = mesh_part(mesh, s_mask)
    loops = boundary_loops(outside)
    if not loops:
        raise BadInputError(f"{what}: the outside is closed: S needs its mouth open")
    i_mask = parts == INSIDE
    inner = mesh_part(mesh, i_mask)[0] if i_mask.any() else None
    ov = np.asarray(outside.vertices)
    if inner is not None:
        near = np.isin(np.round(ov, 9).view([("", ov.dtype)] * 3).ravel(),
                       np.round(np.asarray(inner.vertices), 9).view([("", ov.dtype)] * 3).ravel())
        along = [float(near[l].mean()) for l in loops]
        mouth_ids = [i for i, a in enumerate(along) if a >= 0.5] or [int(np.argmax(along))]
    else:
        mouth_ids = [int(np.argmax([ov[l][:, 2].mean() for l in loops]))]
    filled = closed_but_mouths(outside, loops, mouth_ids)
    fill_notes(filled, notes)
    shell, kept, n_scan = filled.shell, filled.index, len(filled.mesh.faces)
    solid = np.isin(parts[s_mask], (HANDLE, FOOT))
    in_e = np.ones(len(shell.faces), dtype=bool)
    in_e[:n_scan] = ~solid[kept]
    exterior = mesh_part(shell, in_e)[0]
    clock.step("from labels")
    counts = {name: int((parts == code).sum()) for code, name in enumerate(PART_NAMES)}
    decisions = {"faces": int(len(mesh.faces)), "faces_per_part": counts, "from_labels": True,
                 "mouths": [_loop_record(ov, loops[i]) for i in mouth_ids],
                 "holes_filled": _fill_records(shell, n_scan), "pieces_dropped": [],
                 "solid_parts": [{"kind": "labelled", "why": "the scan's face property 'part'"}],
                 "handles": None, "foot": bool(counts["foot"]), "complete": False,
                 "areas_mm2": _part_areas(shell, inner, exterior),
                 "notes": notes, "seconds": clock.seconds}
    return ScanSplit(mesh, parts.astype(np.uint8), shell, inner, exterior, False, decisions)


# --------------------------------------------------------------------------- the labelled scan, as a file
def labelled_ply_bytes(mesh: trimesh.Trimesh, parts: np.ndarray, units: str | None = None) -> bytes:
    """Binary PLY of the scan with the face properties ``part`` (uchar) and ``red``/``green``/``blue``.

    Any editor that keeps face colours keeps the labels: a face repainted in
    one of :data:`PART_COLOURS` counts as that part when ``part`` is gone
    (:func:`read_labelled`).
    """

    parts = np.asarray(parts, dtype=np.uint8)
    rgb = PART_COLOURS[parts, :3]
    return binary_ply_double(mesh, units, comment="split: part " + " ".join(f"{i}={n}" for i, n in
                                                                           enumerate(PART_NAMES)),
                             face_uchar={"part": parts, "red": rgb[:, 0], "green": rgb[:, 1], "blue": rgb[:, 2]})


def _ply_face_has(path, names: tuple) -> bool:
    """Whether a PLY's face element declares one of the properties ``names`` (its header only is read)."""
    try:
        with open(path, "rb") as fh:
            head = fh.read(65536)
    except OSError:
        return False
    if not head.startswith(b"ply"):
        return False
    in_face = False
    for line in head.split(b"end_header")[0].splitlines():
        words = line.split()
        if words[:1] == [b"element"]:
            in_face = words[1:2] == [b"face"]
        elif in_face and words[:1] == [b"property"] and words[-1] in names:
            return True
    return False


def read_labelled(path) -> tuple[trimesh.Trimesh, np.ndarray | None]:
    """A scan file and its face labels, if it has them: the PLY face property ``part``, or face colours
    that are all :data:`PART_COLOURS` (a labelled PLY whose editor dropped ``part``). ``None``: no labels.

    Raises
    ------
    BadInputError
        Unreadable file, or ``part`` values outside :data:`PART_NAMES`.
    """

    path = Path(path)
    if path.suffix.lower() != ".ply" or not _ply_face_has(path, (b"part", b"red")):
        return load_mesh(path, what="scan"), None
    try:
        raw = trimesh.load(path, force="mesh", process=False)
    except Exception as exc:  # trimesh raises many types for corrupt files
        raise BadInputError(f"scan ({path}): cannot read mesh: {exc}") from exc
    mesh = load_mesh(raw, what=f"scan ({path})")  # its checks and messages (empty, NaN) on the mesh read once
    elements = raw.metadata.get("_ply_raw", {}) if isinstance(raw.metadata, dict) else {}
    face_data = elements.get("face", {}).get("data") if isinstance(elements, dict) else None
    labels = None
    if face_data is not None and getattr(face_data, "dtype", None) is not None and face_data.dtype.names \
            and "part" in face_data.dtype.names:
        labels = np.asarray(face_data["part"]).astype(np.int64).ravel()
    elif raw.visual.kind == "face":
        rgb = np.asarray(raw.visual.face_colors)[:, :3].astype(np.int64)
        key = (rgb[:, 0] << 16) | (rgb[:, 1] << 8) | rgb[:, 2]
        palette = PART_COLOURS[:, :3].astype(np.int64)
        codes = (palette[:, 0] << 16) | (palette[:, 1] << 8) | palette[:, 2]
        match = key[:, None] == codes[None, :]
        if match.any(axis=1).all():
            labels = np.argmax(match, axis=1)
    if labels is None:
        return mesh, None
    if len(labels) != len(raw.faces):
        raise BadInputError(f"scan ({path}): {len(labels)} part labels for {len(raw.faces)} faces")
    if labels.min() < 0 or labels.max() >= len(PART_NAMES):
        raise BadInputError(f"scan ({path}): face property 'part' must be 0..{len(PART_NAMES) - 1} "
                            f"({', '.join(PART_NAMES)}); found {int(labels.max())}")
    # The labels belong to the file's faces: keep them as read (no merging that could drop a face).
    mesh = trimesh.Trimesh(np.asarray(raw.vertices, dtype=np.float64), np.asarray(raw.faces, dtype=np.int64),
                           process=False)
    return mesh, labels


# --------------------------------------------------------------------------- the scan's own frame
@dataclass(frozen=True)
class ScanFrame:
    """The scan's units and up axis: the split works in millimetres with +z up, its files keep the scan's frame."""

    units: str = "mm"
    up: str = "+z"

    @property
    def _scale_rotation(self) -> tuple[float, np.ndarray]:
        return units_scale(self.units), up_axis_rotation(self.up)

    def to_internal(self, mesh: trimesh.Trimesh) -> trimesh.Trimesh:
        """The mesh in millimetres, +z up."""
        scale, rot = self._scale_rotation
        return trimesh.Trimesh((np.asarray(mesh.vertices, dtype=np.float64) * scale) @ rot.T,
                               np.asarray(mesh.faces), process=False)

    def to_input(self, mesh: trimesh.Trimesh | None) -> trimesh.Trimesh | None:
        """A mesh of the split back in the scan's units and orientation."""
        if mesh is None:
            return None
        scale, rot = self._scale_rotation
        return trimesh.Trimesh((np.asarray(mesh.vertices, dtype=np.float64) @ rot) / scale,
                               np.asarray(mesh.faces), process=False)


def split_file(scan, *, units: str | None = None, up: str = "+z", mouth_mm: float | None = None,
               keep_solid_parts: bool = False, solid_below_mm: float | None = None) -> tuple[ScanSplit, ScanFrame]:
    """Read and split a scan (a path or a mesh) in its own frame; a labelled PLY's ``part`` is taken as given.

    Parameters
    ----------
    scan : path or trimesh.Trimesh
    units : str, optional
        The scan's units (default: those a vesselcgal PLY records, else mm).
    up : str
        Its up axis.
    mouth_mm, keep_solid_parts, solid_below_mm
        See :func:`split_scan`; heights in mm along the up axis.

    Returns
    -------
    split : ScanSplit
        In millimetres, +z up.
    frame : ScanFrame
        To write its meshes in the scan's frame (:meth:`ScanFrame.to_input`).
    """

    frame = ScanFrame(mesh_units(scan, units)[0] if not isinstance(scan, trimesh.Trimesh) else (units or "mm"),
                      normalised_up(up))
    if isinstance(scan, trimesh.Trimesh):
        mesh, labels = load_mesh(scan, what="scan"), None
    else:
        mesh, labels = read_labelled(scan)
    mesh = frame.to_internal(mesh)
    if labels is not None:
        return split_from_parts(mesh, labels), frame
    return split_scan(mesh, mouth_mm=mouth_mm, keep_solid_parts=keep_solid_parts, solid_below_mm=solid_below_mm,
                      frame_rotation=up_axis_rotation(frame.up)), frame
