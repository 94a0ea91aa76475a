"""User-level preparation of scans: turning a complete scan into the method's inputs.

A complete (closed) scan of a vessel, e.g. from CT or a scan of a broken-open
pot, becomes a test case for the reconstruction by cutting its interior away
except a band below the rim: what an optical scanner sees of a narrow vessel.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh

from . import capacity
from .errors import BadInputError
from .io import load_mesh
from .split import split_scan
from .surface import exact_distance
from .topology import boundary_edges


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


def prepare_open_scan(scan: trimesh.Trimesh, *, min_mouth_fraction: float = 0.2) -> OpenScanSplit:
    """Turn a raw optical scan of a vessel into S (open only at the mouth) and I.

    :func:`vesselcgal.split.split_scan` without the search for solid parts
    (E is then S): the largest piece is the vessel (a piece inside it is I,
    the others stray), pinched boundaries opened, the inner wall below the
    rim's lowest point I and the rest S, S's boundary along I its mouth (with
    nothing scanned inside, the highest large loop: at least
    ``min_mouth_fraction`` of the longest loop's length), every other loop of
    S closed by CGAL hole filling.

    Raises
    ------
    BadInputError
        When the scan is closed (see :func:`cut_interior`) or holds no vessel.
    """
    mesh = load_mesh(scan, what="scan")
    if len(boundary_edges(np.asarray(_largest_component(mesh).faces))) == 0:
        raise BadInputError("scan is closed: use cut_interior for complete scans")
    split = split_scan(mesh, keep_solid_parts=True, min_mouth_fraction=min_mouth_fraction)
    return OpenScanSplit(split.shell, split.inner, tuple(split.decisions["notes"]))
