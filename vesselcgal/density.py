"""Material density from complete scans, and the porosity correction of a capacity.

The reconstruction needs the material volume ``V = w / ρ`` (paper Eq. 1).  The
density ρ of a ware is measured on complete (closed) scans of vessels of the
same material whose weight is known (paper §III): ``ρ = w / V`` with V the
exact volume of the closed scan (manifold3d).  Several such vessels give a mean
and a sample standard deviation, which :mod:`vesselcgal.sensitivity` turns into
a capacity uncertainty.

Fired clay holds air bubbles (paper §IV): :func:`porosity_corrected_capacity`
corrects a capacity measured on a reconstruction that targeted the *solid*
volume of the material.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Iterable, Sequence

import numpy as np
import trimesh

from .checks import edge_use_counts
from .errors import BadInputError, InvalidOutputError
from .io import load_mesh, units_scale
from .volume import signed_volume
from .volume import to_manifold

__all__ = [
    "DensityMeasurement",
    "DensitySummary",
    "closed_volume_cm3",
    "density_from_scan",
    "measure_densities",
    "summarize_densities",
    "parse_scan_weight",
    "porosity_corrected_capacity",
]

_MM3_PER_CM3 = 1000.0


@dataclass(frozen=True)
class DensityMeasurement:
    """Density of one complete scan.

    Attributes
    ----------
    name : str
        The scan (file path or a given name).
    weight_g : float
        Weight of the vessel, g.
    volume_cm3 : float
        Material volume of the closed scan, cm³.
    density_g_cm3 : float
        ``weight_g / volume_cm3``.
    """

    name: str
    weight_g: float
    volume_cm3: float
    density_g_cm3: float

    def to_dict(self) -> dict:
        """JSON-ready ``{name, weight_g, volume_cm3, density_g_cm3}``."""
        return {
            "name": self.name,
            "weight_g": float(self.weight_g),
            "volume_cm3": float(self.volume_cm3),
            "density_g_cm3": float(self.density_g_cm3),
        }


@dataclass(frozen=True)
class DensitySummary:
    """Densities of several scans with their mean and sample standard deviation.

    Attributes
    ----------
    measurements : tuple of DensityMeasurement
    mean_g_cm3 : float
        Mean density.
    std_g_cm3 : float or None
        Sample standard deviation (n − 1 in the denominator); None for one scan.
    """

    measurements: tuple[DensityMeasurement, ...]
    mean_g_cm3: float
    std_g_cm3: float | None

    @property
    def n(self) -> int:
        """Number of scans."""
        return len(self.measurements)

    def to_dict(self) -> dict:
        """JSON-ready ``{n, mean_g_cm3, std_g_cm3, scans: [...]}``."""
        return {
            "n": self.n,
            "mean_g_cm3": float(self.mean_g_cm3),
            "std_g_cm3": None if self.std_g_cm3 is None else float(self.std_g_cm3),
            "scans": [m.to_dict() for m in self.measurements],
        }


def _positive(value: Any, what: str, unit: str) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise BadInputError(f"{what} must be a number of {unit}, got {value!r}") from None
    if not (math.isfinite(v) and v > 0):
        raise BadInputError(f"{what} must be a positive number of {unit}, got {value!r}")
    return v


def closed_volume_cm3(scan: Any, *, units: str = "mm", what: str = "scan") -> float:
    """Exact material volume of a complete (closed) scan, cm³.

    Parameters
    ----------
    scan : path or trimesh.Trimesh
        Closed, 2-manifold mesh of the whole vessel.
    units : {"mm", "cm", "m", "in"}
        Units of the mesh.
    what : str
        Name of the input, used in error messages.

    Returns
    -------
    float
        Volume enclosed by the mesh (manifold3d), cm³.

    Raises
    ------
    BadInputError
        Unreadable or empty mesh, an open scan (boundary edges: a shell, a scan
        with holes) or a mesh manifold3d rejects.
    """
    scale = units_scale(units)
    mesh = load_mesh(scan, what=what)
    if not isinstance(scan, trimesh.Trimesh):
        what = f"{what} ({scan})"
    counts = edge_use_counts(mesh.faces)
    n_open = int(np.count_nonzero(counts == 1))
    n_nonman = int(np.count_nonzero(counts > 2))
    if n_open or n_nonman:
        raise BadInputError(
            f"{what} is not closed ({n_open} boundary edges, {n_nonman} non-manifold edges): its material "
            "volume needs a complete, watertight mesh of the whole vessel, inside and outside (an open "
            "scan or a shell S will not do); close its holes first"
        )
    if not mesh.is_winding_consistent:
        raise BadInputError(f"{what} has inconsistent face winding (some faces are flipped); fix its orientation")
    mesh.vertices = np.asarray(mesh.vertices) * scale
    if signed_volume(mesh) < 0:
        mesh.invert()
    try:
        vol = float(to_manifold(mesh, what=what).volume())
    except InvalidOutputError as exc:
        raise BadInputError(str(exc)) from exc
    if not vol > 0:
        raise BadInputError(f"{what} encloses no volume")
    return vol / _MM3_PER_CM3


def density_from_scan(scan: Any, weight_g: float, *, units: str = "mm", name: str | None = None) -> DensityMeasurement:
    """Density ρ = w / V of a vessel from its complete scan and its weight.

    Parameters
    ----------
    scan : path or trimesh.Trimesh
        Closed scan of the whole vessel.
    weight_g : float
        Weight of the vessel, g.
    units : {"mm", "cm", "m", "in"}
        Units of the mesh.
    name : str, optional
        Name reported for the scan (default: the path, or "scan").

    Returns
    -------
    DensityMeasurement

    Raises
    ------
    BadInputError
        A non-positive weight, or a scan that is not closed (see :func:`closed_volume_cm3`).
    """
    if name is None:
        name = "scan" if isinstance(scan, trimesh.Trimesh) else str(scan)
    w = _positive(weight_g, f"weight of {name}", "grams")
    vol = closed_volume_cm3(scan, units=units, what="scan")
    return DensityMeasurement(name=name, weight_g=w, volume_cm3=vol, density_g_cm3=w / vol)


def summarize_densities(measurements: Iterable[DensityMeasurement]) -> DensitySummary:
    """Mean and sample standard deviation (n − 1) of several densities.

    Parameters
    ----------
    measurements : iterable of DensityMeasurement

    Returns
    -------
    DensitySummary
        ``std_g_cm3`` is None for a single measurement.

    Raises
    ------
    BadInputError
        When there is no measurement.
    """
    ms = tuple(measurements)
    if not ms:
        raise BadInputError("give at least one SCAN:WEIGHT_G pair")
    rho = np.array([m.density_g_cm3 for m in ms], dtype=np.float64)
    std = float(np.std(rho, ddof=1)) if len(rho) > 1 else None
    return DensitySummary(measurements=ms, mean_g_cm3=float(rho.mean()), std_g_cm3=std)


def measure_densities(pairs: Sequence[tuple[Any, float]], *, units: str = "mm") -> DensitySummary:
    """Densities of several complete scans with known weights, and their statistics.

    Parameters
    ----------
    pairs : sequence of (path or trimesh.Trimesh, float)
        ``(scan, weight_g)`` per vessel.
    units : {"mm", "cm", "m", "in"}
        Units of the meshes.

    Returns
    -------
    DensitySummary

    Raises
    ------
    BadInputError
        No pairs, a non-positive weight or an open scan.
    """
    return summarize_densities(density_from_scan(scan, w, units=units) for scan, w in pairs)


def parse_scan_weight(text: str) -> tuple[str, float]:
    """Split a command-line ``SCAN:WEIGHT_G`` argument.

    The weight follows the last colon, so paths containing colons work.

    Parameters
    ----------
    text : str
        E.g. ``"mug.ply:412.5"``.

    Returns
    -------
    (str, float)
        The path and the weight in grams.

    Raises
    ------
    BadInputError
        When there is no colon, the path is empty or the weight is not a positive number.
    """
    path, sep, weight = str(text).rpartition(":")
    if not sep or not path:
        raise BadInputError(f"expected SCAN:WEIGHT_G (e.g. mug.ply:412.5), got {text!r}")
    try:
        w = float(weight)
    except ValueError:
        raise BadInputError(f"{text!r}: the weight after the last ':' must be a number of grams, got {weight!r}") from None
    if not (math.isfinite(w) and w > 0):
        raise BadInputError(f"{text!r}: the weight must be a positive number of grams")
    return path, w


def porosity_corrected_capacity(capacity_ml: float, material_volume_cm3: float, porosity: float) -> float:
    """Capacity of a reconstruction corrected for the pores (air bubbles) of the material.

    The weighed material has a solid volume ``V_solid = w / ρ_solid`` (ρ_solid:
    the density of the pore-free material, which is what the reconstruction
    targeted).  Pores occupy the fraction φ of the fired body, so the body's
    bulk volume is

        V_bulk = V_solid / (1 − φ).

    A reconstruction targeting ``V_solid`` therefore builds a wall that is too
    thin and puts the pore volume ``V_bulk − V_solid = φ · V_bulk`` into the
    cavity.  The corrected capacity is

        C_corrected = C − φ / (1 − φ) · V_solid.

    This is first order: it removes the pore volume from the brim-full
    capacity but cannot say at which heights.  The exact alternative is to
    reconstruct again with the target volume ``V_bulk``.  When the density
    used was measured on complete scans of the same ware (a bulk density,
    pores included), no correction is needed (φ = 0).

    Parameters
    ----------
    capacity_ml : float
        Capacity C measured on the reconstruction, ml (= cm³).
    material_volume_cm3 : float
        ``V_solid``, the material volume the reconstruction reached, cm³.
    porosity : float
        φ, the volume fraction of pores in the fired body, ``0 <= φ < 1``.

    Returns
    -------
    float
        Corrected capacity, ml.

    Raises
    ------
    BadInputError
        φ outside [0, 1), a negative capacity or a non-positive volume, or a
        correction larger than the capacity.
    """
    try:
        c, v, phi = float(capacity_ml), float(material_volume_cm3), float(porosity)
    except (TypeError, ValueError):
        raise BadInputError(
            f"capacity, material volume and porosity must be numbers, got {capacity_ml!r}, "
            f"{material_volume_cm3!r}, {porosity!r}"
        ) from None
    if not (math.isfinite(phi) and 0.0 <= phi < 1.0):
        raise BadInputError(f"porosity must be a volume fraction in [0, 1) (e.g. 0.05 for 5 %), got {porosity!r}")
    if not (math.isfinite(c) and c >= 0):
        raise BadInputError(f"capacity must be a non-negative number of ml, got {capacity_ml!r}")
    if not (math.isfinite(v) and v > 0):
        raise BadInputError(f"material volume must be a positive number of cm³, got {material_volume_cm3!r}")
    corrected = c - phi / (1.0 - phi) * v
    if corrected < 0:
        raise BadInputError(
            f"porosity {phi:g} puts {phi / (1.0 - phi) * v:.4g} cm³ of pores into a cavity of "
            f"{c:.4g} ml: the porosity is too large (give it as a fraction, e.g. 0.05)"
        )
    return corrected

