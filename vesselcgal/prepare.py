"""User-level preparation of scans: turning a complete scan into the method's inputs.

A complete (closed) scan of a vessel, e.g. from CT or a scan of a broken-open
pot, becomes a test case for the reconstruction by cutting its interior away
except a band below the rim: what an optical scanner sees of a narrow vessel.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh

from .errors import BadInputError


@dataclass(frozen=True)
class ScanSplit:
    """S, I and the removed true cavity surface of a closed scan."""

    shell: trimesh.Trimesh
    inner: trimesh.Trimesh | None
    cavity_surface: trimesh.Trimesh
    fill_height_mm: float


def _largest_component(mesh: trimesh.Trimesh) -> trimesh.Trimesh:
    labels = trimesh.graph.connected_component_labels(mesh.face_adjacency, node_count=len(mesh.faces))
    if labels.max() == 0:
        return mesh
    keep = np.argmax(np.bincount(labels))
    out = mesh.submesh([np.nonzero(labels == keep)[0]], append=True)
    out.remove_unreferenced_vertices()
    return out


def cut_interior(closed: trimesh.Trimesh, *, band_mm: float = 15.0) -> ScanSplit:
    """Split a closed vessel mesh into shell S and a known inner band I.

    The cavity faces are those lying on the liquid that the vessel holds when
    brim-full (exact, via the capacity booleans). S keeps everything else (the
    outside, handles, rim); I keeps the cavity faces within ``band_mm`` below
    the fill plane, normals into the cavity.

    Raises
    ------
    BadInputError
        When the mesh is not closed or holds no liquid.
    """
    from . import capacity
    from .surface import exact_distance

    if band_mm < 0:
        raise BadInputError(f"band_mm must be >= 0, got {band_mm}")
    mesh = closed.copy()
    mesh.merge_vertices()
    if not mesh.is_watertight:
        raise BadInputError("cut_interior needs a closed (watertight) scan")
    fill = capacity.spill_height(mesh)
    liquid = capacity.liquid_below(mesh, fill)
    liquid_mesh = liquid.to_mesh()
    lv = np.array(liquid_mesh.vert_properties[:, :3], dtype=np.float64)
    lf = np.array(liquid_mesh.tri_verts, dtype=np.int64)
    if len(lf) == 0:
        raise BadInputError("the scan holds no liquid: no cavity to cut away")
    # Faces touching the liquid body: sample their corners and centroid.
    tol = 1e-4 * float(np.linalg.norm(mesh.extents))
    tri = mesh.triangles
    probes = np.concatenate([tri.mean(axis=1), tri.reshape(-1, 3)])
    d = exact_distance(lv, lf, probes)
    n = len(tri)
    on_liquid = (d[:n] <= tol) & np.all(d[n:].reshape(n, 3) <= tol, axis=1)
    on_liquid &= tri[:, :, 2].max(axis=1) <= fill + tol
    shell = _largest_component(mesh.submesh([np.nonzero(~on_liquid)[0]], append=True))
    cavity = mesh.submesh([np.nonzero(on_liquid)[0]], append=True)
    inner = None
    if band_mm > 0:
        band = on_liquid & (tri[:, :, 2].min(axis=1) >= fill - band_mm)
        if band.any():
            inner = mesh.submesh([np.nonzero(band)[0]], append=True)
    return ScanSplit(shell, inner, cavity, float(fill))


@dataclass(frozen=True)
class OpenScanSplit:
    """S and I prepared from an optical scan that is open at the mouth and elsewhere."""

    shell: trimesh.Trimesh
    inner: trimesh.Trimesh | None
    notes: tuple


def _pinched_vertices(mesh: trimesh.Trimesh) -> np.ndarray:
    from .topology import boundary_edges

    edges = boundary_edges(mesh.faces)
    counts = np.bincount(edges[:, 0], minlength=len(mesh.vertices))
    return np.nonzero(counts > 1)[0]


def prepare_open_scan(scan: trimesh.Trimesh, *, min_mouth_fraction: float = 0.2) -> OpenScanSplit:
    """Turn a raw optical scan of a vessel into S (open only at the mouth) and I.

    The steps a user would take by hand, made explicit:

    1. keep the largest connected piece (drop stray scan fragments);
    2. drop the triangles around pinched boundary vertices (two holes touching
       at a vertex) until every boundary is a simple loop;
    3. the mouth is the highest boundary loop among the large ones (at least
       ``min_mouth_fraction`` of the longest loop's length): for a scan whose
       interior was captured only near the rim, that is where the captured
       interior ends; every other loop (small holes, an open base) is closed
       by CGAL hole filling and becomes wall;
    4. I is the captured interior: the faces connected to the mouth whose
       normal ray hits the vessel again (they face the cavity), not the outside.

    Raises
    ------
    BadInputError
        When no usable shell remains.
    """
    from .io import drop_stray_pieces
    from .topology import boundary_loops, capped, loop_length
    from .volume import to_manifold

    notes: list[str] = []
    mesh = scan.copy()
    mesh.merge_vertices()
    labels = trimesh.graph.connected_component_labels(mesh.face_adjacency, node_count=len(mesh.faces))
    if labels.max() > 0:
        mesh = _largest_component(mesh)
        notes.append(f"kept the largest of {labels.max() + 1} pieces")
    for _ in range(20):
        pinched = _pinched_vertices(mesh)
        if len(pinched) == 0:
            break
        drop = np.isin(mesh.faces, pinched).any(axis=1)
        mesh = mesh.submesh([np.nonzero(~drop)[0]], append=True)
        mesh = _largest_component(mesh)
        notes.append(f"dropped {int(drop.sum())} triangles around {len(pinched)} pinched boundary vertices")
    else:
        raise BadInputError("scan boundary stays pinched after repeated repair")
    loops = boundary_loops(mesh)
    if not loops:
        raise BadInputError("scan is closed: use cut_interior for complete scans")
    lengths = np.array([loop_length(mesh.vertices, l) for l in loops])
    large = np.nonzero(lengths >= min_mouth_fraction * lengths.max())[0]
    mouth = int(large[np.argmax([mesh.vertices[loops[i]][:, 2].mean() for i in large])])
    others = [l for i, l in enumerate(loops) if i != mouth]
    shell = capped(mesh, others, "cgal")[0] if others else mesh
    if others:
        notes.append(f"closed {len(others)} holes (open base, scan gaps) by CGAL hole filling")
    shell = drop_stray_pieces(shell, what="prepared shell", cleaning=notes)
    hull = capped(shell, boundary_loops(shell), "cgal")[0]
    solid = to_manifold(hull, what="prepared shell with its mouth capped")
    # Faces that look at the vessel again along their normal face the cavity.
    n_orig = len(mesh.faces)
    centres = shell.triangles_center[:n_orig]
    normals = shell.face_normals[:n_orig]
    reach = float(np.linalg.norm(shell.extents))
    start = centres + 1e-4 * reach * normals
    sees_vessel = np.array(
        [len(solid.ray_cast(tuple(s), tuple(s + reach * n))) > 0 for s, n in zip(start, normals)], dtype=bool
    )
    inner = None
    if sees_vessel.any():
        candidate = np.nonzero(sees_vessel)[0]
        sub = shell.submesh([candidate], append=False, only_watertight=False)[0]
        lab = trimesh.graph.connected_component_labels(sub.face_adjacency, node_count=len(sub.faces))
        mouth_pts = mesh.vertices[loops[mouth]]
        from scipy.spatial import cKDTree

        near_mouth = cKDTree(mouth_pts).query(sub.vertices)[0] < 1e-9
        touching = np.unique(lab[near_mouth[sub.faces].any(axis=1)])
        if len(touching):
            keep = np.isin(lab, touching)
            inner = sub.submesh([np.nonzero(keep)[0]], append=True)
            notes.append(f"inner patches I: {int(keep.sum())} faces facing the cavity, connected to the mouth")
    return OpenScanSplit(shell, inner, tuple(notes))
