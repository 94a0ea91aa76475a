"""Joining the reconstructed cavity to the outer shell (paper §II-F).

Both engines build the cavity as a closed solid that reaches through the mouth
cap (:mod:`vesselcgal.stages.mouth`); the vessel is the capped shell minus that
solid, reduced to its largest component. manifold3d's exact booleans give the
volume (and the voxel engine's mesh); the CGAL engine makes the mesh it outputs
by CGAL corefinement (:func:`corefine`), which keeps S's triangles as they are.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh

from ..surface import native
from ..topology import cached_on, mesh_topology
from ..volume import from_manifold, mesh_manifold, to_manifold


@dataclass(frozen=True)
class Connected:
    """Outcome of connecting: the vessel and what the repair dropped."""

    manifold: object  # manifold3d.Manifold
    volume_mm3: float
    dropped_components: int
    dropped_volume_mm3: float
    #: The exact mesh, when it must be kept as built (manifold3d may collapse short edges).
    exact_mesh: trimesh.Trimesh | None = None

    def mesh(self) -> trimesh.Trimesh:
        # With its cache: the exact mesh's Manifold and edge topology serve the output's checks.
        return self.exact_mesh.copy(include_cache=True) if self.exact_mesh is not None else from_manifold(self.manifold)


def largest_part(vessel) -> Connected:
    """The largest solid component of a manifold, with what was dropped counted.

    Slivers and enclosed voids that a cavity can leave (e.g. a hollow inside a
    handle) are dropped, so the result is one component.
    """
    parts = vessel.decompose()
    if len(parts) <= 1:
        return Connected(vessel, float(vessel.volume()), 0, 0.0)
    volumes = [float(p.volume()) for p in parts]
    best = max(range(len(parts)), key=lambda i: volumes[i])
    dropped = sum(abs(v) for i, v in enumerate(volumes) if i != best)
    return Connected(parts[best], volumes[best], len(parts) - 1, dropped)


def largest_mesh_part(mesh: trimesh.Trimesh, *, what: str) -> Connected:
    """The largest face-connected part of a closed mesh, kept exactly as it is."""
    n, labels = mesh_topology(mesh).face_components
    dropped, dropped_volume = 0, 0.0
    if n > 1:
        parts = [mesh.submesh([np.nonzero(labels == i)[0]], append=True) for i in range(n)]
        volumes = [abs(p.volume) for p in parts]
        best = int(np.argmax(volumes))
        dropped, dropped_volume = n - 1, float(sum(volumes) - volumes[best])
        mesh = parts[best]
    m = mesh_manifold(mesh, what=what)
    return Connected(m, float(m.volume()), dropped, dropped_volume, mesh)


def subtract_cavity(shell_hull, cavity: trimesh.Trimesh) -> Connected:
    """Capped shell minus cavity solid (manifold3d), reduced to its largest component."""
    return largest_part(shell_hull - to_manifold(cavity, what="cavity isosurface"))


def corefine(hull_vertices: np.ndarray, hull_faces: np.ndarray, shell_solid, cavity: trimesh.Trimesh,
             hull_tested: np.ndarray | None = None, shell: trimesh.Trimesh | None = None) -> tuple[Connected, str]:
    """Capped shell minus cavity by CGAL corefinement; the result and the method used.

    Corefinement's precondition is that neither operand self-intersects. Scans
    can violate it: then (a :class:`NativeInputError`, a ``ValueError``)
    manifold3d's boolean, robust to that, is used, and the method says so.
    ``hull_tested`` (bool per hull face): only pairs with a marked face are
    tested in the hull (S's own triangles, when S was tested, need no new test).
    ``shell``: S, when the hull's first vertices and faces are S's: the result
    then records which of its vertices and triangles are S's (see :func:`shell_provenance`).
    """
    try:
        v, f, v_src, f_src = native().difference(hull_vertices, hull_faces, cavity.vertices, cavity.faces, hull_tested,
                                                 sources=True)
    except ValueError:
        return subtract_cavity(shell_solid, cavity), "manifold3d-boolean"
    mesh = trimesh.Trimesh(v, f, process=False)
    if shell is not None and len(f_src):
        # The local corefinement copied these from the hull, whose S part comes first.
        n_v, n_f = len(shell.vertices), len(shell.faces)
        cached_on(mesh, "shell_provenance", lambda: (shell, (v_src >= 0) & (v_src < n_v), (f_src >= 0) & (f_src < n_f)))
    return largest_mesh_part(mesh, what="CGAL corefinement result"), "cgal-corefinement"


def shell_provenance(mesh: trimesh.Trimesh) -> tuple | None:
    """``(shell, vertex_is_shell's, face_is_shell's)`` recorded by :func:`corefine`, or None.

    The bool arrays mark the vertices that are S's vertices and the faces that
    are S's triangles, copied as they are (a subset of what a search by
    coordinates finds: a patch face left whole by the corefinement is not
    marked). None when the mesh changed since, or whole meshes were corefined.
    """
    return mesh._cache["vesselcgal_shell_provenance"]


class CorefinedVessel:
    """A build of the CGAL engine: volume and manifold from manifold3d, mesh from CGAL when asked.

    ``mesh()`` runs the CGAL corefinement once, so only the build that is
    output pays for it; the volume of the two booleans agrees to rounding.

    Parameters
    ----------
    cavity : trimesh.Trimesh
    approx : Connected
        The manifold3d difference.
    corefine : callable
        Cavity -> the exact :class:`Connected` (see :func:`corefine`).
    """

    def __init__(self, cavity: trimesh.Trimesh, approx: Connected, corefine):
        self._cavity, self._approx, self._corefine = cavity, approx, corefine
        self._exact: Connected | None = None

    @property
    def manifold(self):
        return self._approx.manifold

    @property
    def volume_mm3(self) -> float:
        return self._approx.volume_mm3

    @property
    def dropped_components(self) -> int:
        return (self._exact or self._approx).dropped_components

    @property
    def dropped_volume_mm3(self) -> float:
        return (self._exact or self._approx).dropped_volume_mm3

    def mesh(self) -> trimesh.Trimesh:
        if self._exact is None:
            self._exact = self._corefine(self._cavity)
        return self._exact.mesh()
