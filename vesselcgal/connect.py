"""Joining the reconstructed cavity to the outer shell (paper §II-F).

The voxel engine builds the cavity as a closed solid that reaches through the
mouth cap; the vessel is then the capped shell minus that solid, computed by
manifold3d's exact booleans, so the result is one closed 2-manifold and the
shell's triangles away from the mouth are kept as they are.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh

from .volume import from_manifold, to_manifold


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
        return self.exact_mesh.copy() if self.exact_mesh is not None else from_manifold(self.manifold)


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
    labels = trimesh.graph.connected_component_labels(mesh.face_adjacency, node_count=len(mesh.faces))
    n = int(labels.max()) + 1
    dropped, dropped_volume = 0, 0.0
    if n > 1:
        parts = [mesh.submesh([np.nonzero(labels == i)[0]], append=True) for i in range(n)]
        volumes = [abs(p.volume) for p in parts]
        best = int(np.argmax(volumes))
        dropped, dropped_volume = n - 1, float(sum(volumes) - volumes[best])
        mesh = parts[best]
    m = to_manifold(mesh, what=what)
    return Connected(m, float(m.volume()), dropped, dropped_volume, mesh)


def subtract_cavity(shell_hull, cavity: trimesh.Trimesh) -> Connected:
    """Capped shell minus cavity solid (manifold3d), reduced to its largest component."""
    return largest_part(shell_hull - to_manifold(cavity, what="cavity isosurface"))
