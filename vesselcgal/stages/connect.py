"""Joining the reconstructed cavity to the outer shell (paper §II-F).

Both engines build the cavity as a closed solid that reaches through the mouth
cap (:mod:`vesselcgal.stages.mouth`); the vessel is the capped shell minus that
solid, reduced to its largest component. The voxel engine subtracts by
manifold3d's exact boolean (:func:`subtract_cavity`); the CGAL engine by CGAL
corefinement (:func:`corefine`), which keeps S's triangles as they are: every
full build's V(k) is the volume of that mesh's largest part, and the build that
is output is that same mesh (manifold3d then only checks it and measures it).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np
import trimesh

from .._native_loader import load_native

from ..memo import cached_on, cached_value
from ..topology import mesh_topology
from ..topology import cap_crossings, mesh_part as topology_mesh_part
from ..volume import from_manifold, mesh_manifold, to_manifold


@dataclass(frozen=True)
class Connected:
    """Outcome of connecting: the vessel and what the repair dropped.

    Either ``solid`` (made by manifold3d) or ``exact_mesh`` (made by CGAL,
    kept as built: manifold3d may collapse short edges) holds the vessel.
    """

    volume_mm3: float
    dropped_components: int
    dropped_volume_mm3: float
    exact_mesh: trimesh.Trimesh | None = None
    solid: object = None  # manifold3d.Manifold

    @property
    def manifold(self):
        """The vessel as a ``manifold3d.Manifold`` (an exact mesh is converted once, on first use)."""
        if self.solid is not None:
            return self.solid
        return mesh_manifold(self.exact_mesh, what="CGAL corefinement result")

    def mesh(self, keep: bool = True) -> trimesh.Trimesh:
        """The vessel's mesh; ``keep=False``: the exact mesh itself, for a caller that drops this (no copy)."""
        if self.exact_mesh is None:
            return from_manifold(self.solid)
        # With its cache: the exact mesh's edge topology (and Manifold, once made) serve the output's checks.
        return self.exact_mesh.copy(include_cache=True) if keep else self.exact_mesh


def largest_part(vessel) -> Connected:
    """The largest solid component of a manifold, with what was dropped counted.

    Slivers and enclosed voids that a cavity can leave (e.g. a hollow inside a
    handle) are dropped, so the result is one component.
    """
    parts = vessel.decompose()
    if len(parts) <= 1:
        return Connected(float(vessel.volume()), 0, 0.0, solid=vessel)
    volumes = [float(p.volume()) for p in parts]
    best = max(range(len(parts)), key=lambda i: volumes[i])
    dropped = sum(abs(v) for i, v in enumerate(volumes) if i != best)
    return Connected(volumes[best], len(parts) - 1, dropped, solid=parts[best])


def component_volumes(vertices: np.ndarray, faces: np.ndarray, labels: np.ndarray, count: int) -> np.ndarray:
    """Signed volume of each labelled closed face set, by the divergence theorem (native, one pass).

    Parameters
    ----------
    vertices : (V, 3) float
    faces : (F, 3) int
    labels : (F,) int
        Component of each face, in ``[0, count)``.
    count : int

    Returns
    -------
    (count,) float
        Each component's volume (positive for outward-oriented faces). The
        tetrahedra reach to the vertices' mean, which cancels for a closed
        component and keeps the products small far from the origin; each
        label's sum runs in face order, compensated, so the result is
        deterministic (numpy's version spent ~0.9 s per build on fresh
        temporaries for the 1.9 M-face mug_handle@3).
    """
    return load_native().component_volumes(np.ascontiguousarray(vertices, dtype=np.float64),
                                      np.ascontiguousarray(faces, dtype=np.int64),
                                      np.ascontiguousarray(labels, dtype=np.int32), int(count))


def largest_mesh_part(mesh: trimesh.Trimesh) -> Connected:
    """The largest face-connected part of a closed mesh, kept exactly as it is, and its volume.

    The volume is the divergence-theorem sum over the part's faces (see
    :func:`component_volumes`); no manifold3d conversion (that is made for
    the output only, through :attr:`Connected.manifold`).
    """
    n, labels = mesh_topology(mesh).face_components
    volumes = component_volumes(mesh.vertices, mesh.faces, labels, n)
    if n <= 1:
        return Connected(float(volumes.sum()), 0, 0.0, mesh)
    sizes = np.abs(volumes)
    best = int(np.argmax(sizes))
    return Connected(float(volumes[best]), n - 1, float(sizes.sum() - sizes[best]), mesh_part(mesh, labels == best))


def mesh_part(mesh: trimesh.Trimesh, keep: np.ndarray) -> trimesh.Trimesh:
    """:func:`vesselcgal.topology.mesh_part`, with S's provenance (see :func:`shell_provenance`):
    the checks then skip S's triangles without a search by coordinates (0.3 s at 0.8 M faces).
    """
    part, used = topology_mesh_part(mesh, keep)
    provenance = shell_provenance(mesh)
    if provenance is not None:
        shell, vertex_is_shells, face_is_shells = provenance
        cached_on(part, "shell_provenance", lambda: (shell, vertex_is_shells[used], face_is_shells[keep]))
    return part


def subtract_cavity(shell_hull, cavity: trimesh.Trimesh) -> Connected:
    """Capped shell minus cavity solid (manifold3d), reduced to its largest component."""
    return largest_part(shell_hull - to_manifold(cavity, what="cavity isosurface"))


def corefine(hull_vertices: np.ndarray, hull_faces: np.ndarray, shell_solid: Callable[[], object],
             cavity: trimesh.Trimesh, hull_tested: np.ndarray | None = None,
             shell: trimesh.Trimesh | None = None, hull_clean: bool = False) -> tuple[Connected, str]:
    """Capped shell minus cavity by CGAL corefinement; the result and the method used.

    Corefinement's precondition is that neither operand self-intersects. Scans
    can violate it: then (a :class:`NativeInputError`, a ``ValueError``)
    manifold3d's boolean, robust to that, is used, and the method says so.
    ``shell_solid()`` returns the capped shell as a ``manifold3d.Manifold``; it
    is called for that fallback only (converting a dense hull takes a second).
    ``hull_tested`` (bool per hull face): only pairs with a marked face are
    tested in the hull (S's own triangles, when S was tested, need no new test).
    ``shell``: S, when the hull's first vertices and faces are S's: the result
    then records which of its vertices and triangles are S's (see :func:`shell_provenance`).
    ``hull_clean``: an earlier corefinement took this hull, so it is not tested again (the
    test scans every face of a dense hull, 0.1 s at 2 M faces, at every build).
    """
    try:
        v, f, v_src, f_src = load_native().difference(hull_vertices, hull_faces, cavity.vertices, cavity.faces, hull_tested,
                                                 sources=True, a_clean=hull_clean)
    except ValueError:
        return subtract_cavity(shell_solid(), cavity), "manifold3d-boolean"
    mesh = trimesh.Trimesh(v, f, process=False)
    if shell is not None and len(f_src):
        # The local corefinement copied these from the hull, whose S part comes first.
        n_v, n_f = len(shell.vertices), len(shell.faces)
        cached_on(mesh, "shell_provenance", lambda: (shell, (v_src >= 0) & (v_src < n_v), (f_src >= 0) & (f_src < n_f)))
    return largest_mesh_part(mesh), "cgal-corefinement"


def caps_clean_near_shell(hull_vertices: np.ndarray, hull_faces: np.ndarray, n_shell_faces: int) -> bool:
    """Whether the capped hull's caps (its faces from ``n_shell_faces`` on) cross no hull face, S's
    own faces known not to cross one another.

    The test :func:`corefine`'s precondition asks for (``hull_tested``), made as the caps are made
    (:func:`vesselcgal.topology.cap_crossings`): on the caps and the S faces whose boxes meet the
    caps' bounding box only (on a dense S a few per cent of it). False when a pair crosses or the
    faces are not a polygon mesh: the corefinement then tests the whole hull as before.
    """

    f = np.asarray(hull_faces, dtype=np.int64)
    if len(f) == n_shell_faces:
        return True
    crossing = cap_crossings(np.asarray(hull_vertices, dtype=np.float64), f[:n_shell_faces], f[n_shell_faces:], limit=1)
    return crossing is not None and len(crossing) == 0


def shell_provenance(mesh: trimesh.Trimesh) -> tuple | None:
    """``(shell, vertex_is_shell's, face_is_shell's)`` recorded by :func:`corefine`, or None.

    The bool arrays mark the vertices that are S's vertices and the faces that
    are S's triangles, copied as they are (a subset of what a search by
    coordinates finds: a patch face left whole by the corefinement is not
    marked). None when the mesh changed since, or whole meshes were corefined.
    """
    return cached_value(mesh, "shell_provenance")


class CorefinedVessel:
    """A build of the CGAL engine: the vessel made by :func:`corefine`, its V(k) from that mesh.

    The mesh is made with the build, so the build that is output needs no
    second corefinement. :meth:`release` drops it from a build the solver will
    no longer output (a dense vessel is ~100 MB); ``mesh()`` would then make
    it again from the cavity.

    Parameters
    ----------
    cavity : trimesh.Trimesh
    connected : Connected
        ``corefine(cavity)``.
    method : str
        How it was made: "cgal-corefinement" or "manifold3d-boolean".
    corefine : callable
        Cavity -> (:class:`Connected`, method) (see :func:`corefine`).
    on_mesh : callable, optional
        Called with the method when ``mesh()`` is taken (the engine reports the output's).
    """

    def __init__(self, cavity: trimesh.Trimesh, connected: Connected, method: str, corefine,
                 on_mesh: Callable[[str], None] | None = None):
        self._cavity, self._corefine, self._on_mesh = cavity, corefine, on_mesh
        self._connected: Connected | None = connected
        self.connect_method = method
        self.volume_mm3 = connected.volume_mm3
        self.dropped_components = connected.dropped_components
        self.dropped_volume_mm3 = connected.dropped_volume_mm3

    def _result(self) -> Connected:
        if self._connected is None:
            self._connected, self.connect_method = self._corefine(self._cavity)
        return self._connected

    @property
    def manifold(self):
        return self._result().manifold

    def mesh(self, keep: bool = True) -> trimesh.Trimesh:
        """The vessel's mesh; ``keep=False`` hands it over (no copy: 0.12 s at 2 M faces) and forgets it."""
        result = self._result()
        if self._on_mesh is not None:
            self._on_mesh(self.connect_method)
        if not keep:
            self._connected = None
        return result.mesh(keep)

    def release(self) -> None:
        """Drop the mesh (kept: the cavity, the volume and what was dropped)."""
        self._connected = None
