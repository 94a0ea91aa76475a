"""Joining the reconstructed cavity to the outer shell (paper §II-F).

The voxel engine builds the cavity as a closed solid that reaches through the
mouth cap; the vessel is then the capped shell minus that solid, computed by
manifold3d's exact booleans, so the result is one closed 2-manifold and the
shell's triangles away from the mouth are kept as they are.
"""

from __future__ import annotations

from dataclasses import dataclass

import trimesh

from .volume import from_manifold, to_manifold


@dataclass(frozen=True)
class Connected:
    """Outcome of connecting: the vessel and what the repair dropped."""

    manifold: object  # manifold3d.Manifold
    volume_mm3: float
    dropped_components: int
    dropped_volume_mm3: float

    def mesh(self) -> trimesh.Trimesh:
        return from_manifold(self.manifold)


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


def subtract_cavity(shell_hull, cavity: trimesh.Trimesh) -> Connected:
    """Capped shell minus cavity solid (manifold3d), reduced to its largest component."""
    return largest_part(shell_hull - to_manifold(cavity, what="cavity isosurface"))
