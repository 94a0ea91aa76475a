"""Plausibility of what the user said about the inputs: the up axis and the units.

Two mistakes run without an error and give a wrong answer or a baffling one: an
``--up`` that lays the vessel on its side (the capacity is then that of a pot
lying down), and ``--units`` off by 10, 1000 or 25.4 (the target is then far off
the reachable range). These functions only look and say; nothing is changed.
"""

from __future__ import annotations

import numpy as np

from .errors import BadInputError
from .io import UNITS_TO_MM
from .surface import exact_distance
from .topology import boundary_loops

#: The mouth may tilt this far from the up axis (a jug's spout, an askos) before it is questioned.
MAX_MOUTH_TILT_DEG = 45.0
#: Beyond this the vessel lies on its side or is upside down: reconstruct stops unless told to trust --up.
#: (A mouth at 90°, the usual mistake of a y-up file read as z-up, holds no meaningful capacity either:
#: the brim-full level of a mug on its side is a few ml.)
MAX_MOUTH_TILT_REFUSED_DEG = 75.0
#: Longest side of a plausible vessel, in millimetres (a thimble to a storage jar).
PLAUSIBLE_SIZE_MM = (15.0, 2500.0)
TYPICAL_SIZE_MM = 150.0
#: Plausible material volume as a fraction of the volume the shell encloses.
PLAUSIBLE_MATERIAL_FRACTION = (0.01, 0.95)

_AXES = {"+x": (1, 0, 0), "-x": (-1, 0, 0), "+y": (0, 1, 0), "-y": (0, -1, 0), "+z": (0, 0, 1), "-z": (0, 0, -1)}


def opening_direction(vertices: np.ndarray, loop: np.ndarray, hull_centroid: np.ndarray) -> np.ndarray:
    """Unit vector in which an opening faces: the normal of its loop, pointing out of the vessel.

    Parameters
    ----------
    vertices : (V, 3) float
    loop : (n,) int
        The opening's boundary loop.
    hull_centroid : (3,) float
        A point inside the vessel, to tell outward from inward.
    """
    p = np.asarray(vertices, dtype=np.float64)[loop]
    c = p.mean(axis=0)
    area = 0.5 * np.cross(p - c, np.roll(p, -1, axis=0) - c).sum(axis=0)
    norm = np.linalg.norm(area)
    if norm == 0:
        return np.zeros(3)
    n = area / norm
    return n if np.dot(n, c - hull_centroid) >= 0 else -n


def nearest_axis(direction: np.ndarray) -> str:
    """The signed coordinate axis ('+z', '-y', ...) closest to a direction."""
    return max(_AXES, key=lambda a: float(np.dot(_AXES[a], direction)))


def up_axis_warning(direction_internal: np.ndarray, rotation: np.ndarray, up: str) -> str | None:
    """A warning when the main opening faces more than 45° away from the up axis.

    Parameters
    ----------
    direction_internal : (3,) float
        Where the main opening faces, in the internal frame (+z up).
    rotation : (3, 3) float
        The rotation that brought the inputs' ``up`` axis to +z.
    up : str
        The ``--up`` the user gave, for the message.
    """
    if not np.any(direction_internal):
        return None
    tilt = float(np.degrees(np.arccos(np.clip(direction_internal[2], -1.0, 1.0))))
    if tilt <= MAX_MOUTH_TILT_DEG:
        return None
    faces = nearest_axis(rotation.T @ direction_internal)  # back in the input's own frame
    return (f"the main opening faces {faces} in the input's coordinates, {tilt:.0f}° away from the up axis "
            f"{up}; did you mean --up {faces}? (the capacity assumes the vessel stands with {up} up)")


def _fitting_units(size_mm: float, units: str) -> list[str]:
    """Other --units under which the mesh would have a plausible size."""
    raw = size_mm / UNITS_TO_MM[units]  # the size in the file's own numbers
    lo, hi = PLAUSIBLE_SIZE_MM
    fits = [u for u, f in UNITS_TO_MM.items() if u != units and lo <= raw * f <= hi]
    # Likeliest first: the size nearest a typical vessel's.
    return sorted(fits, key=lambda u: abs(np.log(raw * UNITS_TO_MM[u] / TYPICAL_SIZE_MM)))


def size_warning(size_mm: float, units: str, what: str = "the shell") -> str | None:
    """A warning when the longest side of ``what`` is implausible for a vessel in these units."""
    lo, hi = PLAUSIBLE_SIZE_MM
    if lo <= size_mm <= hi:
        return None
    fits = _fitting_units(size_mm, units)
    hint = f"; did you mean --units {' or --units '.join(fits)}?" if fits else ""
    return f"{what} is {size_mm:.4g} mm along its longest side with --units {units}, unlike any vessel{hint}"


def units_hint(size_mm: float, units: str, target_cm3: float, hull_cm3: float) -> str:
    """A sentence for an infeasible target: which --units (or target) would make it plausible.

    The material of a vessel is a fraction of the volume its shell encloses; a target off by
    10³ (cm vs mm), 10⁹ (m vs mm) or 25.4³ (in vs mm) from that is a units mistake.
    """
    lo, hi = PLAUSIBLE_MATERIAL_FRACTION
    # Other units are suspected only for a mesh whose size fits no vessel in these.
    plausible_size = PLAUSIBLE_SIZE_MM[0] <= size_mm <= PLAUSIBLE_SIZE_MM[1]
    candidates = [] if plausible_size else _fitting_units(size_mm, units)
    fits = [u for u in candidates if lo <= target_cm3 / (hull_cm3 * (UNITS_TO_MM[u] / UNITS_TO_MM[units]) ** 3) <= hi]
    if fits:
        return f" The mesh would fit the target with --units {' or --units '.join(fits)}."
    fraction = target_cm3 / hull_cm3 if hull_cm3 > 0 else float("inf")
    if fraction < lo or fraction > hi:
        return (f" The target is {fraction:.3g} of the volume the shell encloses ({hull_cm3:.4g} cm³), unlike a "
                f"vessel's material ({lo:.0%}–{hi:.0%}): check the target (weight in g, density in g/cm³, volume "
                f"in cm³) and --units {units}.")
    return ""


#: A repair of crossing faces that moves the surface by more than this many grid cells is a warning.
REPAIR_WARNING_CELLS = 3.0
#: Capacity plus material may exceed the volume S encloses by this fraction (the liquid above a mouth
#: loop cut below the rim) before the mouth is questioned.
ENCLOSED_VOLUME_SLACK = 0.05


def repair_warnings(repairs, spacing_mm: float) -> list[str]:
    """Warnings for the repairs of crossing faces that moved the surface by more than a few grid cells.

    Parameters
    ----------
    repairs : iterable of (str, int, float, tuple)
        Each repair's mesh name, crossing faces, largest displacement in mm and
        regions (``VesselInputs.repairs``).
    spacing_mm : float
        The grid's cell size: a shift below a few cells is within what the build resolves anyway.
    """
    out = []
    for what, crossing, shift, _ in repairs:
        if shift > REPAIR_WARNING_CELLS * spacing_mm:
            out.append(f"{what}: repairing its {crossing} crossing faces moved the surface by up to {shift:.3g} mm "
                       f"({shift / spacing_mm:.0f} cells of {spacing_mm:.3g} mm): the vessel there is the repair's, "
                       "not the scan's; look at the scan there (vesselcgal check --open) or repair it first")
    return out


def enclosed_volume_warning(capacity_ml: float | None, material_cm3: float, enclosed_cm3: float) -> str | None:
    """A warning when the capacity and the material exceed the volume the capped shell encloses.

    Both lie inside S capped at its openings, the volume the feasibility check
    compares the target with; more than that (beyond the liquid between a mouth
    loop below the rim and the spill plane) means S's opening is not its mouth.
    """
    if capacity_ml is None or enclosed_cm3 <= 0:
        return None
    if capacity_ml + material_cm3 <= (1.0 + ENCLOSED_VOLUME_SLACK) * enclosed_cm3:
        return None
    return (f"the vessel holds {capacity_ml:.4g} ml with {material_cm3:.4g} cm³ of material, more than the "
            f"{enclosed_cm3:.4g} cm³ the shell encloses with its openings capped: S's opening is probably not "
            "the mouth at the rim (for a raw scan see vesselcgal split)")


def longest_side_mm(mesh) -> float:
    """The longest side of a mesh's axis-aligned bounding box."""
    return float(np.ptp(np.asarray(mesh.vertices, dtype=np.float64), axis=0).max())


def main_opening_direction(inputs) -> np.ndarray:
    """Where S's largest opening faces, in the internal frame (zeros without an opening)."""
    v = np.asarray(inputs.shell.vertices, dtype=np.float64)
    loops = list(inputs.shell_loops)
    if not loops:
        return np.zeros(3)
    sizes = [float(np.ptp(v[loop], axis=0).max()) for loop in loops]
    return opening_direction(v, loops[int(np.argmax(sizes))], v.mean(axis=0))


def tilt_deg(direction_internal: np.ndarray) -> float:
    """Angle between a direction (internal frame) and the up axis +z, in degrees."""
    return float(np.degrees(np.arccos(np.clip(direction_internal[2], -1.0, 1.0))))


def check_up_axis(inputs, rotation: np.ndarray, up: str, *, trust_up: bool = False) -> None:
    """Refuse an up axis that turns the mouth more than 75° away from up, unless ``trust_up``.

    The vessel then lies on its side or stands upside down: no fill plane the
    capacity could find is meaningful, so this stops before any work.

    Raises
    ------
    BadInputError
        Naming the axis the mouth does face.
    """
    direction = main_opening_direction(inputs)
    if trust_up or not np.any(direction):
        return
    tilt = tilt_deg(direction)
    if tilt > MAX_MOUTH_TILT_REFUSED_DEG:
        faces = nearest_axis(rotation.T @ direction)

        raise BadInputError(
            f"the main opening faces {faces} in the input's coordinates, {tilt:.0f}° away from the up axis {up}: "
            f"standing so, the vessel would hold no meaningful capacity. Give --up {faces} (or pass --trust-up "
            "to go on with {up})".replace("{up}", up))


def input_warnings(inputs, rotation: np.ndarray, up: str, units: str) -> list[str]:
    """Warnings about the up axis and the units of loaded inputs (``VesselInputs``, internal frame)."""
    out = []
    main = main_opening_direction(inputs)
    if np.any(main):
        warning = up_axis_warning(main, rotation, up)
        if warning:
            out.append(warning)
    warning = size_warning(longest_side_mm(inputs.shell), units)
    if warning:
        out.append(warning)
    return out


# --------------------------------------------------------------------------- #
# Closed meshes (a reconstruction, a complete scan, a CT mesh): the same two doubts
# --------------------------------------------------------------------------- #
#: A point of the convex hull this far from the mesh (a fraction of its longest side) spans air.
AIR_DEPTH_FRACTION = 0.02


def closed_opening_direction(mesh) -> np.ndarray:
    """Where a closed vessel's mouth faces (internal frame), from its convex hull; zeros if unknown.

    The hull spans the mouth like a lid: the hull faces that lie away from the
    mesh span air, and the mouth is the deepest and widest of them (a handle's
    gap or a foot's recess is shallow and narrow beside it). The direction is
    the sum of their outward normals weighted by area and by the depth of air
    below them (the distance of each face's centroid from the mesh).
    """

    v = np.asarray(mesh.vertices, dtype=np.float64)
    if len(v) < 4 or len(mesh.faces) == 0:
        return np.zeros(3)
    try:
        hull = mesh.convex_hull
    except Exception:  # flat or degenerate: no hull to read
        return np.zeros(3)
    hv, hf = np.asarray(hull.vertices, dtype=np.float64), np.asarray(hull.faces, dtype=np.int64)
    tri = hv[hf]
    centroids = tri.mean(axis=1)
    cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    area2 = np.linalg.norm(cross, axis=1)
    ok = area2 > 0
    normals = np.zeros_like(cross)
    normals[ok] = cross[ok] / area2[ok, None]
    # Outward: away from the hull's centre.
    flip = np.einsum("ij,ij->i", normals, centroids - hv.mean(axis=0)) < 0
    normals[flip] *= -1
    depth = exact_distance(v, np.asarray(mesh.faces, dtype=np.int64), centroids)
    air = depth > AIR_DEPTH_FRACTION * float(np.ptp(v, axis=0).max())
    if not np.any(air):
        return np.zeros(3)
    direction = (normals[air] * (0.5 * area2[air] * depth[air] ** 2)[:, None]).sum(axis=0)
    norm = float(np.linalg.norm(direction))
    return direction / norm if norm > 0 else np.zeros(3)


def closed_mesh_warnings(mesh_internal, rotation: np.ndarray, up: str, units: str, *,
                         capacity_ml: float | None = None, capacity_with_up=None) -> list[str]:
    """Warnings about ``--units`` and ``--up`` for a closed vessel mesh (in mm, internal frame: +z up).

    Parameters
    ----------
    mesh_internal : trimesh.Trimesh
        The mesh in millimetres with the given ``up`` turned to +z.
    rotation : (3, 3) float
        The rotation that turned the input's ``up`` to +z.
    up, units : str
        What the user gave, for the messages.
    capacity_ml : float or callable, optional
        The capacity measured with ``up`` (or a callable measuring it, called
        only when the mouth seems tilted); with ``capacity_with_up`` (a callable
        ``axis -> ml``), a tilted mouth is reported only when standing the vessel
        on the axis it faces holds clearly more (so a vessel whose hull misleads,
        a goblet on its stem, is not questioned for nothing).

    Returns
    -------
    list of str
    """
    out = []
    warning = size_warning(longest_side_mm(mesh_internal), units, what="the vessel")
    if warning:
        out.append(warning)
    direction = closed_opening_direction(mesh_internal)
    if np.any(direction) and tilt_deg(direction) > MAX_MOUTH_TILT_DEG:
        faces = nearest_axis(rotation.T @ direction)
        other_ml = None
        if callable(capacity_ml):  # measured only when the doubt arises
            try:
                capacity_ml = float(capacity_ml())
            except Exception:  # holds nothing standing so
                capacity_ml = 0.0
        if capacity_with_up is not None:
            try:
                other_ml = float(capacity_with_up(faces))
            except Exception:  # the other axis holds nothing measurable either: keep the doubt
                other_ml = None
        if capacity_ml is None or other_ml is None or other_ml > 1.5 * max(capacity_ml, 0.0):
            held = (f" (standing on {faces} it holds {other_ml:.4g} ml, with {up} {capacity_ml:.4g} ml)"
                    if other_ml is not None and capacity_ml is not None else "")
            out.append(f"the vessel's mouth faces {faces} in the input's coordinates, "
                       f"{tilt_deg(direction):.0f}° away from the up axis {up}; did you mean --up {faces}?{held}")
    return out


def up_axis_hint(mesh_internal, rotation: np.ndarray, up: str) -> str:
    """`` (its mouth faces -y ...: did you mean --up -y?)`` for a closed mesh whose mouth faces away from up, else ''."""
    direction = closed_opening_direction(mesh_internal)
    if not np.any(direction) or tilt_deg(direction) <= MAX_MOUTH_TILT_DEG:
        return ""
    faces = nearest_axis(rotation.T @ direction)
    return (f" Its mouth faces {faces} in the input's coordinates, {tilt_deg(direction):.0f}° away from the up "
            f"axis {up}: did you mean --up {faces}?")


def open_shell_warnings(shell_internal, rotation: np.ndarray, up: str, units: str) -> list[str]:
    """Warnings about ``--units`` and ``--up`` for an open shell S (in mm, internal frame)."""

    out = []
    v = np.asarray(shell_internal.vertices, dtype=np.float64)
    try:
        loops = boundary_loops(shell_internal)
    except Exception:
        loops = []
    if loops:
        sizes = [float(np.ptp(v[loop], axis=0).max()) for loop in loops]
        direction = opening_direction(v, loops[int(np.argmax(sizes))], v.mean(axis=0))
        warning = up_axis_warning(direction, rotation, up)
        if warning:
            out.append(warning)
    warning = size_warning(longest_side_mm(shell_internal), units)
    if warning:
        out.append(warning)
    return out


#: Densities of any vessel material, g/cm³ (from porous earthenware and wood to metals).
PLAUSIBLE_DENSITY_G_CM3 = (0.3, 25.0)


def density_warning(name: str, density_g_cm3: float, units: str) -> str | None:
    """A warning when a measured density fits no vessel material (wrong units or weight)."""
    lo, hi = PLAUSIBLE_DENSITY_G_CM3
    if lo <= density_g_cm3 <= hi:
        return None
    # The volume scales with the cube of the units: which would give a material's density?
    fits = [u for u, f in UNITS_TO_MM.items()
            if u != units and lo <= density_g_cm3 * (UNITS_TO_MM[units] / f) ** 3 <= hi]
    hint = f"did you mean --units {' or --units '.join(fits)}?" if fits else f"check --units {units} and the weight in g"
    return f"{name}: ρ = {density_g_cm3:.4g} g/cm³ fits no vessel material ({lo:g}–{hi:g} g/cm³); {hint}"


def scale_mismatch_warning(size_a_mm: float, size_b_mm: float) -> str | None:
    """A warning when two meshes of one vessel differ in size like a units mistake (≥ 5×)."""
    ratio = size_b_mm / size_a_mm if size_a_mm > 0 else float("inf")
    if 0.2 <= ratio <= 5.0:
        return None
    return (f"B is {ratio:.4g}× the size of A (longest sides {size_b_mm:.4g} and {size_a_mm:.4g} mm): "
            "are both in the units given (--units, or the PLY header)?")
