"""Plausibility of what the user said about the inputs: the up axis and the units.

Two mistakes run without an error and give a wrong answer or a baffling one: an
``--up`` that lays the vessel on its side (the capacity is then that of a pot
lying down), and ``--units`` off by 10, 1000 or 25.4 (the target is then far off
the reachable range). These functions only look and say; nothing is changed.
"""

from __future__ import annotations

import numpy as np

from .io import UNITS_TO_MM

#: The mouth may tilt this far from the up axis (a jug's spout, an askos) before it is questioned.
MAX_MOUTH_TILT_DEG = 45.0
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


def size_warning(size_mm: float, units: str) -> str | None:
    """A warning when the shell's longest side is implausible for a vessel in these units."""
    lo, hi = PLAUSIBLE_SIZE_MM
    if lo <= size_mm <= hi:
        return None
    fits = _fitting_units(size_mm, units)
    hint = f"; did you mean --units {' or --units '.join(fits)}?" if fits else ""
    return f"the shell is {size_mm:.4g} mm along its longest side with --units {units}, unlike any vessel{hint}"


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


def longest_side_mm(mesh) -> float:
    """The longest side of a mesh's axis-aligned bounding box."""
    return float(np.ptp(np.asarray(mesh.vertices, dtype=np.float64), axis=0).max())


def input_warnings(inputs, rotation: np.ndarray, up: str, units: str) -> list[str]:
    """Warnings about the up axis and the units of loaded inputs (``VesselInputs``, internal frame)."""
    out = []
    v = np.asarray(inputs.shell.vertices, dtype=np.float64)
    directions = [opening_direction(v, loop, v.mean(axis=0)) for loop in inputs.shell_loops]
    sizes = [float(np.ptp(v[loop], axis=0).max()) for loop in inputs.shell_loops]
    if directions:
        main = directions[int(np.argmax(sizes))]
        warning = up_axis_warning(main, rotation, up)
        if warning:
            out.append(warning)
    warning = size_warning(longest_side_mm(inputs.shell), units)
    if warning:
        out.append(warning)
    return out
