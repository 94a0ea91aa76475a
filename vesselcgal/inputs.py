"""The three input meshes of the method (paper §II-A), checked and analysed once.

S: the outer shell, open at the mouth. I: known inner patches (optional),
normals into the cavity. E: the exterior used for the displacement (S without
solid parts), defaulting to S.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh

from .errors import BadInputError
from .topology import boundary_loops, cap_faces_mesh, capped, match_loops
from .volume import to_manifold


@dataclass(frozen=True)
class VesselInputs:
    """Inputs in millimetres with +z up, plus what every engine derives from them.

    Attributes
    ----------
    shell, inner, exterior : trimesh.Trimesh
        S, I (or None) and E.
    shell_loops : list of (n,) int arrays
        Boundary loops of S: the openings (mouths).
    exterior_opening : list of bool
        For each boundary loop of E, whether it is an opening of S (stays open)
        or a hole left by a removed solid part (closed and treated as wall).
    """

    shell: trimesh.Trimesh
    inner: trimesh.Trimesh | None
    exterior: trimesh.Trimesh
    shell_loops: tuple
    exterior_loops: tuple
    exterior_opening: tuple
    #: How holes are closed: "fan" (reference engine) or "cgal" (PMP hole filling).
    cap_method: str = "fan"

    @property
    def shell_hull(self) -> trimesh.Trimesh:
        """S with its openings closed: the solid the vessel occupies when full."""
        return capped(self.shell, list(self.shell_loops), self.cap_method)[0]

    @property
    def exterior_hull(self) -> trimesh.Trimesh:
        """E with every hole closed: bounds B_inner."""
        return capped(self.exterior, list(self.exterior_loops), self.cap_method)[0]

    @property
    def opening_caps(self) -> trimesh.Trimesh:
        """The caps of S's openings (the mouth disks)."""
        return cap_faces_mesh(self.shell, list(self.shell_loops), self.cap_method)

    @property
    def distance_surface(self) -> trimesh.Trimesh:
        """E plus the caps of its non-opening holes: the surface D_E measures to."""
        holes = [l for l, is_open in zip(self.exterior_loops, self.exterior_opening) if not is_open]
        return capped(self.exterior, holes, self.cap_method)[0]

    @property
    def opening_min_height(self) -> float:
        """Lowest z of S's openings: the brim-full fill plane."""
        return float(min(self.shell.vertices[l][:, 2].min() for l in self.shell_loops))


def prepare_inputs(shell: trimesh.Trimesh, inner: trimesh.Trimesh | None, exterior: trimesh.Trimesh | None) -> VesselInputs:
    """Check S, I, E and find their openings.

    Raises
    ------
    BadInputError
        S without an opening, S whose capped hull is not a closed 2-manifold,
        E not lying on S, I with no faces.
    """
    shell_loops = boundary_loops(shell)
    if not shell_loops:
        raise BadInputError(
            "shell S has no opening (it is closed): give the outer shell open at the mouth, "
            "or measure a closed scan with `vesselcgal capacity`"
        )
    hull = capped(shell, shell_loops)[0]
    to_manifold(hull, what="shell S with its openings capped")
    if hull.volume <= 0:
        raise BadInputError("shell S is inside out (its normals point inwards); flip its faces")
    if exterior is None:
        exterior = shell
    ext_loops = boundary_loops(exterior)
    tol = 1e-6 * float(np.linalg.norm(shell.extents))
    if exterior is not shell:
        from scipy.spatial import cKDTree

        d, _ = cKDTree(shell.vertices).query(exterior.vertices)
        if np.max(d) > 1e-3 * float(np.linalg.norm(shell.extents)):
            raise BadInputError(
                f"exterior E does not lie on shell S (a vertex of E is {np.max(d):.3g} mm from S's vertices); "
                "E must be S with solid parts removed"
            )
    opening = match_loops(ext_loops, exterior.vertices, shell_loops, shell.vertices, max(tol, 1e-6))
    if not any(opening):
        raise BadInputError("exterior E keeps none of S's openings: E must stay open at the mouth")
    to_manifold(capped(exterior, ext_loops)[0], what="exterior E with its holes capped")
    if inner is not None and len(inner.faces) == 0:
        inner = None
    return VesselInputs(shell, inner, exterior, tuple(shell_loops), tuple(ext_loops), tuple(opening))
