"""Ground-truth vessels: closed solids with exactly known capacity.

Every test of the reconstruction needs a vessel whose cavity is known, so this
module builds synthetic vessels and the pieces a scan of them would give.

Construction
------------
1. **Profile.**  A vessel is described in the (r, z) half-plane (z up, mm).  The
   inner wall is a smooth function ``r_i(z)`` (PCHIP through knots, optionally
   sitting on a half-ellipsoid "round" bottom); the outer wall is
   ``r_i(z) + t(z)`` with a wall thickness ``t`` that may grow toward the base;
   the floor is ``floor`` thick.  An optional solid foot (ring foot, or disk
   plus stem) is part of the same profile.  One closed polyline is assembled:
   bottom pole on the axis -> (foot) -> outer wall -> flat rim top at ``H`` ->
   rim inner edge -> inner wall -> floor pole on the axis.  Each smooth piece is
   resampled at ~``step_mm`` arclength with the points placed exactly on the
   analytic curve, and every profile segment carries a label
   (outer / rim / inner / floor / foot).
2. **Revolution.**  Each profile point becomes a ring; the ring count is
   ``segments`` halved near the axis so that triangles stay ~1-2 mm (poles are
   single vertices with triangle fans).  Consecutive rings are zipped by angle,
   oriented so that normals point out of the material.  The label of every
   triangle is the label of the profile segment it came from.
3. **Warp.**  Oval (x*a, y*b) or lobed (r*(1 + c*cos(n*theta))) warps move the
   vertices of the body.  Both scale every horizontal cross-section by a known
   area factor (a*b, resp. 1 + c**2/2), so capacities stay analytic.
4. **Handles.**  A circle swept along a planar C (straight stubs along the wall
   normal, joined by a cubic Bezier) is united with the body by manifold3d.
   The stub ends lie inside the wall, and every handle vertex is checked to stay
   clear of the cavity.  Triangle labels survive the union through MeshGL
   ``face_id`` (body triangles keep their index, handle triangles are offset).
5. **Noise.**  Optional smooth "scan" noise: a divergence-free, horizontal
   displacement ``(f(y, z), g(x, z), 0)`` made of a few long-wavelength
   sinusoids.  It never moves z (the rim stays planar at ``H``) and preserves
   volume to second order, so the analytic capacity remains valid.
6. **Split.**  ``truth`` is the material; the cavity faces (inner + floor) form
   ``inner_truth``; the rest is the scanned shell ``S``; ``E`` additionally
   drops handle and foot faces (a ring foot around a recess stays); ``I`` is a band of inner wall below the rim plus
   an optional floor patch.

Capacities (``info``) come from 1-D integration of ``A(z) = k*pi*r_i(z)**2``
over the analytic inner profile, never from the mesh, so that they can be used
to check mesh-based measurements.
"""

from __future__ import annotations

import dataclasses
import functools
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import manifold3d
import numpy as np
import trimesh
from scipy import integrate
from scipy.interpolate import PchipInterpolator
from scipy.spatial import cKDTree

from ..errors import BadInputError
from ..volume import manifold_volume

__all__ = [
    "LABEL_NAMES",
    "FootSpec",
    "HandleSpec",
    "VesselSpec",
    "GeneratedVessel",
    "CATALOGUE",
    "catalogue_names",
    "build_vessel",
    "write_vessel",
    "boundary_loops",
]

# Face labels of the truth mesh (``GeneratedVessel.labels``).
OUTER, RIM, INNER, FLOOR, FOOT, HANDLE = range(6)
LABEL_NAMES: tuple[str, ...] = ("outer", "rim", "inner", "floor", "foot", "handle")

_MIN_MOUTH_RADIUS = 20.0  # mm; reconstruction at 1 mm cells needs a wide mouth
_HANDLE_CAVITY_CLEARANCE = 1.0  # mm between any handle vertex and the cavity
_SLIVER_EDGE = 0.25  # mm; shorter edges left by the handle union are collapsed
_SLIVER_HEIGHT = 0.1  # mm; flatter triangles get their longest edge flipped


# --------------------------------------------------------------------------- specs
@dataclass(frozen=True)
class FootSpec:
    """Solid foot below the body, part of the revolved profile.

    Parameters
    ----------
    radius : float
        Radius of the ground contact disk (mm).
    height : float
        Ring foot: height of the foot.  Stem foot: thickness of the foot disk.
    top_radius : float or None
        Ring foot only: radius where the foot meets the body base
        (default ``radius - 1``, a slight taper).
    stem_radius : float
        If > 0 the foot is a disk plus a cylindrical stem of this radius.
    stem_length : float
        Length of the straight stem between the foot shoulder and the body.
    shoulder : float
        Rise of the sloped top of the foot disk, from its edge to the stem.
    recess : float
        Ring foot only: height of the underside at the centre above the ground
        (0: a solid foot). A recessed base: the ring stands on the ground from
        ``inner_radius`` to ``radius``, the underside inside it is ``recess`` up
        (at most ``height``; below the body's base the centre is solid).
    inner_radius : float or None
        Ring foot only: inner radius of the ring on the ground (default ``radius - 6``).
    """

    radius: float
    height: float
    top_radius: float | None = None
    stem_radius: float = 0.0
    stem_length: float = 0.0
    shoulder: float = 4.0
    recess: float = 0.0
    inner_radius: float | None = None

    @property
    def recessed(self) -> bool:
        """A ring foot around a recess (which E keeps, as `vesselcgal split` does)."""
        return self.stem_radius == 0 and self.recess > 0


@dataclass(frozen=True)
class HandleSpec:
    """A solid C-shaped handle: a circle swept along a planar arc.

    Parameters
    ----------
    z_low, z_high : float
        Absolute heights (mm) where the centreline meets the outer wall.
    azimuth_deg : float
        Direction of the handle plane around the z axis.
    tube_radius : float
        Radius of the swept circle (mm).
    stub : float
        Length of the straight stubs along the wall normal, measured from the
        outer wall (mm).  They keep the tube crossing the wall cleanly.
    bulge : float
        Bezier handle length as a fraction of ``z_high - z_low``; larger values
        give a rounder, wider C.
    depth : float or None
        How deep the stub ends sit inside the wall along its normal (mm);
        default 45 % of the local wall thickness.
    """

    z_low: float
    z_high: float
    azimuth_deg: float = 0.0
    tube_radius: float = 4.5
    stub: float = 9.0
    bulge: float = 0.75
    depth: float | None = None


@dataclass(frozen=True)
class VesselSpec:
    """Full description of a synthetic vessel (all lengths in mm).

    Parameters
    ----------
    name : str
        Catalogue name.
    inner_profile : tuple of (float, float)
        Knots ``(height above the cavity bottom, inner radius)`` of the inner
        wall, increasing in height, interpolated by PCHIP.  The last knot is the
        rim.  For ``bottom="flat"`` the first height is 0; for ``"round"`` it is
        ``bottom_depth``.
    bottom : {"flat", "round"}
        Flat floor, or a half-ellipsoid bottom of depth ``bottom_depth``.
    bottom_depth : float
        Depth of the round bottom below the first knot.
    wall : float
        Horizontal wall thickness at the rim.
    wall_base : float or None
        Wall thickness at the bottom of the wall (linear in between); default
        ``wall``.
    floor : float or None
        Floor thickness (round bottom: extra vertical semi-axis); default
        ``wall``.
    foot : FootSpec or None
        Optional solid foot or stem.
    handles : tuple of HandleSpec
        Handles united with the body.
    warp : {"none", "oval", "lobed"}
        Non-rotational warp of the body.
    oval : (float, float)
        x and y scale of the oval warp.
    lobes : int
        Number of lobes n of the lobed warp.
    lobe_amplitude : float
        Relative amplitude c of the lobed warp.
    noise_mm : float
        Amplitude of the smooth displacement noise (0 disables it).
    noise_seed : int
        Seed of the noise phases and directions.
    inner_band_mm : float
        Height of the known inner band below the rim (0: none).
    floor_patch_radius_mm : float
        Radius of the known floor patch around the axis (0: none).
    uniform_wall : bool
        Whether the wall is (nominally) of uniform thickness.
    segments : int
        Angular segments of full rings (halved near the axis).
    step_mm : float
        Target profile sampling step.
    description : str
        Free text.
    """

    name: str
    inner_profile: tuple[tuple[float, float], ...]
    bottom: str = "flat"
    bottom_depth: float = 0.0
    wall: float = 4.0
    wall_base: float | None = None
    floor: float | None = None
    foot: FootSpec | None = None
    handles: tuple[HandleSpec, ...] = ()
    warp: str = "none"
    oval: tuple[float, float] = (1.0, 1.0)
    lobes: int = 0
    lobe_amplitude: float = 0.0
    noise_mm: float = 0.0
    noise_seed: int = 0
    inner_band_mm: float = 15.0
    floor_patch_radius_mm: float = 0.0
    uniform_wall: bool = False
    segments: int = 192
    step_mm: float = 1.8
    description: str = ""


@dataclass(frozen=True, eq=False)  # holds arrays: compare by identity, not by value
class GeneratedVessel:
    """A generated vessel and its scan-like parts.

    Attributes
    ----------
    name : str
        Vessel name.
    spec : VesselSpec
        Spec it was built from.
    truth : trimesh.Trimesh
        Closed, outward-oriented material solid (body and handles).
    shell : trimesh.Trimesh
        ``S``: truth minus the cavity faces; open at the mouth only.
    inner : trimesh.Trimesh or None
        ``I``: known inner patches (normals into the cavity), or None.
    exterior : trimesh.Trimesh
        ``E``: ``S`` minus handle and foot faces.
    inner_truth : trimesh.Trimesh
        The true cavity surface (inner wall + floor), open at the mouth.
    labels : numpy.ndarray
        Per-face label of ``truth`` (index into ``LABEL_NAMES``).
    info : dict
        JSON-serialisable ground truth (capacities, heights, flags).
    """

    name: str
    spec: VesselSpec
    truth: trimesh.Trimesh
    shell: trimesh.Trimesh
    inner: trimesh.Trimesh | None
    exterior: trimesh.Trimesh
    inner_truth: trimesh.Trimesh
    labels: np.ndarray = field(repr=False)
    info: dict = field(repr=False)


# ----------------------------------------------------------------------- catalogue
CATALOGUE: dict[str, VesselSpec] = {
    s.name: s
    for s in (
        VesselSpec(
            name="cylinder_cup",
            inner_profile=((0.0, 36.0), (90.0, 36.0)),
            wall=4.0,
            floor=4.0,
            inner_band_mm=15.0,
            floor_patch_radius_mm=20.0,
            uniform_wall=True,
            description="straight cylinder, flat floor; capacity pi r^2 h",
        ),
        VesselSpec(
            name="bowl",
            inner_profile=((55.0, 55.0), (67.0, 55.0)),
            bottom="round",
            bottom_depth=55.0,
            wall=4.0,
            floor=4.0,
            inner_band_mm=12.0,
            floor_patch_radius_mm=15.0,
            uniform_wall=True,
            description="hemispherical bowl with a short vertical lip, concentric outer sphere",
        ),
        VesselSpec(
            name="beaker_thick_floor",
            inner_profile=((0.0, 32.0), (50.0, 34.0), (100.0, 37.0)),
            wall=3.5,
            floor=7.0,
            inner_band_mm=15.0,
            floor_patch_radius_mm=18.0,
            description="slightly flared beaker, floor twice the wall",
        ),
        VesselSpec(
            name="mug_handle",
            inner_profile=((0.0, 38.0), (40.0, 39.5), (85.0, 38.0)),
            wall=4.5,
            floor=4.5,
            handles=(HandleSpec(z_low=28.0, z_high=76.0, azimuth_deg=0.0, tube_radius=5.0),),
            inner_band_mm=15.0,
            floor_patch_radius_mm=20.0,
            uniform_wall=True,
            description="barrel-ish mug with one C handle",
        ),
        VesselSpec(
            name="goblet_stem",
            inner_profile=((30.0, 38.0), (55.0, 40.0), (70.0, 39.0)),
            bottom="round",
            bottom_depth=30.0,
            wall=3.0,
            floor=4.0,
            foot=FootSpec(radius=35.0, height=5.0, stem_radius=7.0, stem_length=45.0),
            inner_band_mm=15.0,
            floor_patch_radius_mm=12.0,
            description="round-bottomed cup on a solid stem and foot disk",
        ),
        VesselSpec(
            name="oval_jar",
            inner_profile=((0.0, 30.0), (35.0, 40.0), (75.0, 36.0), (100.0, 28.0)),
            wall=4.0,
            floor=5.0,
            warp="oval",
            oval=(1.15, 0.85),
            inner_band_mm=15.0,
            floor_patch_radius_mm=15.0,
            description="bulging jar with an oval cross-section, mouth narrower than belly",
        ),
        VesselSpec(
            name="lobed_vase",
            inner_profile=((0.0, 28.0), (40.0, 34.0), (90.0, 30.0), (130.0, 34.0)),
            wall=3.5,
            wall_base=5.0,
            floor=6.0,
            warp="lobed",
            lobes=6,
            lobe_amplitude=0.08,
            noise_mm=0.1,
            noise_seed=7,
            inner_band_mm=20.0,
            floor_patch_radius_mm=0.0,
            description="six-lobed vase, wall thickening toward the base, smooth scan noise",
        ),
        VesselSpec(
            name="amphora_two_handles",
            inner_profile=(
                (0.0, 24.0),
                (20.0, 40.0),
                (55.0, 46.0),
                (90.0, 36.0),
                (115.0, 25.0),
                (135.0, 24.0),
            ),
            wall=4.0,
            floor=5.0,
            foot=FootSpec(radius=22.0, height=8.0, top_radius=20.0),
            handles=(
                HandleSpec(z_low=88.0, z_high=134.0, azimuth_deg=0.0, tube_radius=4.5, bulge=0.6),
                HandleSpec(z_low=88.0, z_high=134.0, azimuth_deg=180.0, tube_radius=4.5, bulge=0.6),
            ),
            inner_band_mm=15.0,
            floor_patch_radius_mm=0.0,
            description="amphora with ring foot and two handles from shoulder to neck",
        ),
        VesselSpec(
            name="tapered_tumbler",
            inner_profile=((0.0, 28.0), (110.0, 38.0)),
            wall=3.0,
            wall_base=4.5,
            floor=6.0,
            noise_mm=0.05,
            noise_seed=3,
            inner_band_mm=0.0,
            floor_patch_radius_mm=0.0,
            description="conical tumbler, no known interior (I is None)",
        ),
        VesselSpec(
            name="footed_bowl",
            inner_profile=((0.0, 45.0), (25.0, 60.0), (50.0, 70.0)),
            wall=5.0,
            wall_base=6.5,
            floor=7.5,
            foot=FootSpec(radius=38.0, height=9.0, top_radius=36.0, recess=9.0, inner_radius=30.0),
            inner_band_mm=12.0,
            floor_patch_radius_mm=0.0,
            description="flaring bowl on a recessed ring foot (the underside at the centre 9 mm above the ring's "
                        "rim), wall thickening towards a thick floor",
        ),
        VesselSpec(
            name="thin_cup_ring_foot",
            inner_profile=((0.0, 32.0), (70.0, 38.0)),
            wall=2.6,
            floor=3.5,
            foot=FootSpec(radius=30.0, height=10.0, top_radius=27.0, recess=10.0, inner_radius=20.0),
            inner_band_mm=15.0,
            floor_patch_radius_mm=0.0,
            description="thin-walled cup on a thick ring foot (10 mm wide, 10 mm tall)",
        ),
        VesselSpec(
            name="narrow_neck_jar",
            inner_profile=((0.0, 35.0), (30.0, 55.0), (70.0, 58.0), (110.0, 40.0), (130.0, 24.0), (145.0, 22.0)),
            wall=4.0,
            wall_base=6.0,
            floor=7.5,
            inner_band_mm=15.0,
            floor_patch_radius_mm=0.0,
            description="closed form: a globular jar with a narrow neck; I covers only the neck",
        ),
    )
}


def catalogue_names() -> list[str]:
    """Names of the catalogue vessels, in catalogue order.

    Returns
    -------
    list of str
    """
    return list(CATALOGUE)


# ------------------------------------------------------------------ profile maths
class _Profile:
    """Analytic profile of a spec: inner/outer radius functions and the polyline."""

    def __init__(self, spec: VesselSpec):
        self.spec = spec
        knots = np.asarray(spec.inner_profile, dtype=float)
        if knots.ndim != 2 or knots.shape[1] != 2 or len(knots) < 2:
            raise BadInputError(f"{spec.name}: inner_profile needs >= 2 (height, radius) knots")
        if np.any(np.diff(knots[:, 0]) <= 0) or np.any(knots[:, 1] <= 0):
            raise BadInputError(f"{spec.name}: inner_profile heights must increase, radii be > 0")
        if spec.bottom not in ("flat", "round"):
            raise BadInputError(f"{spec.name}: bottom must be 'flat' or 'round'")
        start = 0.0 if spec.bottom == "flat" else spec.bottom_depth
        if spec.bottom == "round" and spec.bottom_depth <= 0:
            raise BadInputError(f"{spec.name}: a round bottom needs bottom_depth > 0")
        if abs(knots[0, 0] - start) > 1e-9:
            raise BadInputError(f"{spec.name}: first inner_profile height must be {start}")
        self.wall = float(spec.wall)
        self.wall_base = float(spec.wall if spec.wall_base is None else spec.wall_base)
        self.floor = float(spec.wall if spec.floor is None else spec.floor)
        if min(self.wall, self.wall_base, self.floor) < 1.0:
            raise BadInputError(f"{spec.name}: wall and floor must be at least 1 mm thick")
        self._pchip = PchipInterpolator(knots[:, 0], knots[:, 1])
        self.knots_rel = knots
        self.r0 = float(knots[0, 1])  # inner radius at the bottom of the wall
        self.depth = float(spec.bottom_depth) if spec.bottom == "round" else 0.0

        # Vertical placement: z = 0 is the lowest point of the vessel.
        foot = spec.foot
        if foot is None:
            self.r_junction = 0.0
            z_junction = 0.0
        elif foot.stem_radius > 0:
            self.r_junction = float(foot.stem_radius)
            z_junction = foot.height + foot.shoulder + foot.stem_length
        else:
            self.r_junction = float(foot.radius - 1.0 if foot.top_radius is None else foot.top_radius)
            z_junction = float(foot.height)
        if spec.bottom == "flat":
            self.base_z = z_junction
            self.z_floor = self.base_z + self.floor
            self.z_wall = self.z_floor
        else:
            self.ell_a = self.r0 + self.wall_base  # outer ellipse semi-axes
            self.ell_b = self.depth + self.floor
            if self.r_junction >= self.ell_a:
                raise BadInputError(f"{spec.name}: foot junction radius exceeds the body")
            rise = self.ell_b * (1.0 - math.sqrt(1.0 - (self.r_junction / self.ell_a) ** 2))
            self.base_z = z_junction - rise  # virtual outer pole (inside the foot if any)
            self.z_wall = self.base_z + self.ell_b  # equator: ellipse centre height
            self.z_floor = self.z_wall - self.depth
        self.z_junction = z_junction
        self.H = self.z_floor + float(knots[-1, 0])
        #: The lowest point of the vessel on its axis: a foot's underside (or its recess), else the body's.
        self.underside_at_centre = self.base_z if foot is None else float(foot.recess if foot.stem_radius == 0 else 0.0)
        self.area_factor = _area_factor(spec)

    # radius functions (absolute z) -------------------------------------------------
    def r_inner(self, z):
        """Inner radius at absolute height z in [z_floor, H] (before warp)."""
        z = np.asarray(z, dtype=float)
        out = self._pchip(np.clip(z, self.z_wall, self.H) - self.z_floor)
        if self.depth > 0:
            u = np.clip((self.z_wall - z) / self.depth, 0.0, 1.0)
            out = np.where(z < self.z_wall, self.r0 * np.sqrt(np.maximum(1.0 - u * u, 0.0)), out)
        return out

    def thickness(self, z):
        """Horizontal wall thickness at absolute height z (linear toward the base)."""
        z = np.asarray(z, dtype=float)
        f = np.clip((z - self.z_wall) / (self.H - self.z_wall), 0.0, 1.0)
        return self.wall_base + (self.wall - self.wall_base) * f

    def r_outer(self, z):
        """Outer radius of the body at absolute z (flat: vertical below the floor level)."""
        z = np.asarray(z, dtype=float)
        zc = np.clip(z, self.z_wall, self.H)
        out = self._pchip(zc - self.z_floor) + self.thickness(zc)
        if self.depth > 0:
            u = np.clip((self.z_wall - z) / self.ell_b, 0.0, 1.0)
            out = np.where(z < self.z_wall, self.ell_a * np.sqrt(np.maximum(1.0 - u * u, 0.0)), out)
        return out

    def dr_outer(self, z):
        """d r_outer / dz on the wall part (used for handle stub directions)."""
        zc = float(np.clip(z, self.z_wall, self.H))
        slope = (self.wall - self.wall_base) / (self.H - self.z_wall)
        return float(self._pchip.derivative()(zc - self.z_floor)) + slope

    # capacity -----------------------------------------------------------------------
    def area(self, z):
        """Cavity cross-section area A(z) in mm^2 (analytic, warp included)."""
        return self.area_factor * math.pi * float(self.r_inner(z)) ** 2

    def volume_below(self, h: float) -> float:
        """Cavity volume (mm^3) between the floor and height h, by quadrature."""
        h = float(min(max(h, self.z_floor), self.H))
        total = 0.0
        if self.depth > 0 and h > self.z_floor:
            # half-ellipsoid part: A = k*pi*r0^2*(1 - u^2), u = (z_wall - z)/depth
            zt = min(h, self.z_wall)
            u0 = (self.z_wall - zt) / self.depth
            total += self.area_factor * math.pi * self.r0**2 * self.depth * (
                (1.0 - u0) - (1.0 - u0**3) / 3.0
            )
        if h > self.z_wall:
            pts = [self.z_floor + k for k in self.knots_rel[1:-1, 0] if self.z_floor + k < h]
            val, _ = integrate.quad(
                self.area, self.z_wall, h, points=pts or None, limit=200, epsabs=1e-6, epsrel=1e-10
            )
            total += val
        return total

    # polyline ----------------------------------------------------------------------
    def polyline(self):
        """Closed profile polyline from bottom pole to floor pole, with segment labels."""
        spec, step = self.spec, float(self.spec.step_mm)
        pieces: list[tuple[np.ndarray, int | None]] = []

        def line(p0, p1, label):
            p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
            pieces.append((_resample(lambda t: p0 + (p1 - p0) * t[:, None], 0.0, 1.0, step), label))

        foot = spec.foot
        if foot is not None:
            if foot.stem_radius > 0:
                rs, hf = foot.stem_radius, foot.height
                line((0.0, 0.0), (foot.radius, 0.0), FOOT)
                line((foot.radius, 0.0), (foot.radius, hf), FOOT)
                line((foot.radius, hf), (rs, hf + foot.shoulder), FOOT)
                line((rs, hf + foot.shoulder), (rs, self.z_junction), FOOT)
            elif foot.recess > 0:
                # A recessed base: the underside inside the ring is the body's (outer, kept in E).
                r_in = float(foot.radius - 6.0 if foot.inner_radius is None else foot.inner_radius)
                if not (0 < r_in < foot.radius and foot.recess <= foot.height):
                    raise BadInputError(f"{spec.name}: a recessed ring foot needs 0 < inner_radius < radius and "
                                        f"recess <= height")
                line((0.0, foot.recess), (r_in, foot.recess), OUTER)
                line((r_in, foot.recess), (r_in, 0.0), FOOT)
                line((r_in, 0.0), (foot.radius, 0.0), FOOT)
                line((foot.radius, 0.0), (self.r_junction, self.z_junction), FOOT)
            else:
                line((0.0, 0.0), (foot.radius, 0.0), FOOT)
                line((foot.radius, 0.0), (self.r_junction, self.z_junction), FOOT)

        # outer body: bottom, wall
        if self.depth == 0:
            r_base = float(self.r_outer(self.z_floor))
            if self.r_junction >= r_base - 1.0:
                raise BadInputError(f"{spec.name}: foot is wider than the body base")
            line((self.r_junction, self.base_z), (r_base, self.base_z), OUTER)
            line((r_base, self.base_z), (r_base, self.z_floor), OUTER)
        else:
            a, b, zc = self.ell_a, self.ell_b, self.z_wall
            phi0 = math.asin(self.r_junction / a)
            pieces.append(
                (
                    _resample(
                        lambda t: np.stack([a * _libm(math.sin, t), zc - b * _libm(math.cos, t)], axis=1),
                        phi0,
                        math.pi / 2,
                        step,
                    ),
                    OUTER,
                )
            )
        pieces.append(
            (
                _resample(
                    lambda t: np.stack([self.r_outer(t), t], axis=1), self.z_wall, self.H, step
                ),
                OUTER,
            )
        )
        line((float(self.r_outer(self.H)), self.H), (float(self.r_inner(self.H)), self.H), RIM)
        pieces.append(
            (
                _resample(
                    lambda t: np.stack([self.r_inner(t), t], axis=1), self.H, self.z_wall, step
                ),
                INNER,
            )
        )
        if self.depth == 0:
            line((self.r0, self.z_floor), (0.0, self.z_floor), FLOOR)
        else:
            r0, d, zc = self.r0, self.depth, self.z_wall
            pieces.append(
                (
                    _resample(
                        lambda t: np.stack([r0 * _libm(math.sin, t), zc - d * _libm(math.cos, t)], axis=1),
                        math.pi / 2,
                        0.0,
                        step,
                    ),
                    None,  # labelled per segment by slope below
                )
            )

        pts = [pieces[0][0][:1]]
        labels: list[np.ndarray] = []
        for arr, label in pieces:
            seg = np.diff(arr, axis=0)
            if label is None:
                # round bottom: shallow segments are "floor", steep ones "inner"
                lab = np.where(np.abs(seg[:, 1]) < np.abs(seg[:, 0]), FLOOR, INNER)
            else:
                lab = np.full(len(seg), label)
            pts.append(arr[1:])
            labels.append(lab)
        prof = np.concatenate(pts)
        prof[0, 0] = 0.0
        prof[-1, 0] = 0.0
        return prof, np.concatenate(labels).astype(np.int64)

    def wall_thickness_range(self) -> tuple[float, float]:
        """Min and max distance from the inner profile to the outer body profile (mm)."""

        zi = np.linspace(self.z_floor + 1e-9, self.H, 4001)
        inner = np.stack([self.r_inner(zi), zi], axis=1)
        if self.depth == 0:
            floor = np.stack([np.linspace(0, self.r0, 801), np.full(801, self.z_floor)], 1)
            inner = np.concatenate([inner, floor])
        zo = np.linspace(self.base_z, self.H, 8001)
        outer = np.stack([self.r_outer(zo), zo], axis=1)
        if self.depth == 0:
            r_base = float(self.r_outer(self.z_floor))
            base = np.stack([np.linspace(0, r_base, 1601), np.full(1601, self.base_z)], 1)
            outer = np.concatenate([outer, base])
        d, _ = cKDTree(outer).query(inner)
        return float(d.min()), float(d.max())


def _libm(fn, *args) -> np.ndarray:
    """``fn`` (a function of :mod:`math`) applied elementwise to float64 arrays.

    numpy sends float64 sin, cos, arctan2 and power to SIMD code that differs from
    machine to machine in the last bits (SVML on AVX-512 CPUs, libm elsewhere); the
    generated vessels, and with them the output hashes the tests freeze, must be the
    same bits on every machine.
    """
    arrays = np.broadcast_arrays(*(np.asarray(a, dtype=np.float64) for a in args))
    flat = np.fromiter(map(fn, *(a.ravel().tolist() for a in arrays)), dtype=np.float64, count=arrays[0].size)
    return flat.reshape(arrays[0].shape)


def _area_factor(spec: VesselSpec) -> float:
    if spec.warp == "none":
        return 1.0
    if spec.warp == "oval":
        a, b = spec.oval
        if a <= 0 or b <= 0:
            raise BadInputError(f"{spec.name}: oval scales must be > 0")
        return float(a * b)
    if spec.warp == "lobed":
        c = float(spec.lobe_amplitude)
        if spec.lobes < 1 or not 0 <= c < 0.5:
            raise BadInputError(f"{spec.name}: lobed warp needs lobes >= 1 and 0 <= c < 0.5")
        # mean of (1 + c cos n theta)^2 over a turn
        return 1.0 + c * c / 2.0
    raise BadInputError(f"{spec.name}: warp must be 'none', 'oval' or 'lobed'")


def _resample(fn, t0: float, t1: float, step: float, dense: int = 4001) -> np.ndarray:
    """Points on the curve ``fn(t)`` at ~uniform arclength ``step``, endpoints exact."""
    t = np.linspace(t0, t1, dense)
    p = fn(t)
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(p, axis=0).T))])
    n = max(1, int(math.ceil(s[-1] / step)))
    ts = np.interp(np.linspace(0.0, s[-1], n + 1), s, t)
    ts[0], ts[-1] = t0, t1
    return fn(ts)


def _check_simple(prof: np.ndarray, name: str) -> None:
    """Raise if the closed profile polygon self-intersects (it would revolve badly)."""
    p = np.concatenate([prof, prof[:1]])  # closing segment runs along the axis
    a, b = p[:-1], p[1:]
    n = len(a)
    d = b - a

    def cross(u, v):
        return u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]

    ai, di = a[:, None, :], d[:, None, :]
    aj, dj = a[None, :, :], d[None, :, :]
    denom = cross(di, dj)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = cross(aj - ai, dj) / denom
        u = cross(aj - ai, di) / denom
    hit = (np.abs(denom) > 1e-12) & (t > 1e-9) & (t < 1 - 1e-9) & (u > 1e-9) & (u < 1 - 1e-9)
    idx = np.arange(n)
    near = np.abs(idx[:, None] - idx[None, :])
    hit &= (near > 1) & (near < n - 1)
    if hit.any():
        raise BadInputError(f"{name}: the wall profile intersects itself (wall too thick or foot too wide?)")
    area = 0.5 * np.sum(cross(a, b))
    if area <= 0:
        raise BadInputError(f"{name}: the wall profile encloses no material")


# -------------------------------------------------------------------- revolution
def _ring_count(r: float, segments: int, min_edge: float) -> int:
    # halve near the axis so that fans and inner rings do not become needles
    n = segments
    while n % 2 == 0 and n // 2 >= 6 and 2 * math.pi * r / n < min_edge:
        n //= 2
    return n


def _revolve(prof: np.ndarray, segments: int, min_edge: float):
    """Revolve a profile (first/last point on the axis); return verts, faces, segment index."""
    counts = [1 if r <= 0 else _ring_count(r, segments, min_edge) for r in prof[:, 0]]
    offsets = np.concatenate([[0], np.cumsum(counts)])
    verts = []
    for (r, z), n in zip(prof, counts):
        if n == 1:
            verts.append(np.array([[0.0, 0.0, z]]))
        else:
            th = 2 * math.pi * np.arange(n) / n
            verts.append(np.stack([r * _libm(math.cos, th), r * _libm(math.sin, th), np.full(n, z)], axis=1))
    faces: list[list[int]] = []
    seg: list[int] = []
    for k in range(len(prof) - 1):
        na, nb = counts[k], counts[k + 1]
        oa, ob = offsets[k], offsets[k + 1]
        tris = []
        if na == 1:
            tris = [(oa, ob + (j + 1) % nb, ob + j) for j in range(nb)]
        elif nb == 1:
            tris = [(oa + i, oa + (i + 1) % na, ob) for i in range(na)]
        else:
            # zip two rings by angle; integer comparison keeps ties exact
            i = j = 0
            while i < na or j < nb:
                if i < na and ((i + 1) * nb <= (j + 1) * na or j >= nb):
                    tris.append((oa + i, oa + (i + 1) % na, ob + j % nb))
                    i += 1
                else:
                    tris.append((oa + i % na, ob + (j + 1) % nb, ob + j))
                    j += 1
        faces.extend(tris)
        seg.extend([k] * len(tris))
    return (
        np.concatenate(verts),
        np.asarray(faces, dtype=np.int64),
        np.asarray(seg, dtype=np.int64),
        np.asarray(counts),
    )


def _warp(spec: VesselSpec, v: np.ndarray) -> np.ndarray:
    v = v.copy()
    if spec.warp == "oval":
        v[:, 0] *= spec.oval[0]
        v[:, 1] *= spec.oval[1]
    elif spec.warp == "lobed":
        th = _libm(math.atan2, v[:, 1], v[:, 0])
        f = 1.0 + spec.lobe_amplitude * _libm(math.cos, spec.lobes * th)
        v[:, :2] *= f[:, None]
    return v


def _unwarp_radius(spec: VesselSpec, v: np.ndarray) -> np.ndarray:
    """Profile-plane radius of points, undoing the warp (exact inverse)."""
    x, y = v[:, 0], v[:, 1]
    if spec.warp == "oval":
        return np.hypot(x / spec.oval[0], y / spec.oval[1])
    r = np.hypot(x, y)
    if spec.warp == "lobed":
        r = r / (1.0 + spec.lobe_amplitude * _libm(math.cos, spec.lobes * _libm(math.atan2, y, x)))
    return r


def _radial_scale(spec: VesselSpec, azimuth: float) -> float:
    """Distance from the axis to the warped surface, per unit profile radius, along azimuth."""
    if spec.warp == "oval":
        a, b = spec.oval
        return 1.0 / math.hypot(math.cos(azimuth) / a, math.sin(azimuth) / b)
    if spec.warp == "lobed":
        return 1.0 + spec.lobe_amplitude * math.cos(spec.lobes * azimuth)
    return 1.0


# ------------------------------------------------------------------------ handles
def _handle_mesh(spec: VesselSpec, prof: _Profile, h: HandleSpec, tube_segments: int = 32):
    """Sweep a circle along a planar C; return (verts, faces, end-vertex mask)."""
    name = spec.name
    rho = float(h.tube_radius)
    if not (prof.z_wall + rho < h.z_low < h.z_high < prof.H - rho - 1.0):
        raise BadInputError(f"{name}: handle heights must lie on the wall, below the rim")
    if h.z_high - h.z_low < 4 * rho:
        raise BadInputError(f"{name}: handle too short for its tube radius")
    az = math.radians(h.azimuth_deg)
    s = _radial_scale(spec, az)

    def attach(z):
        depth = 0.45 * float(prof.thickness(z)) if h.depth is None else float(h.depth)
        u = s * float(prof.r_outer(z))
        n = np.array([1.0, -s * prof.dr_outer(z)])
        n /= np.linalg.norm(n)
        p_out = np.array([u, z])
        return p_out - depth * n, p_out + h.stub * n, n

    p_lo, q_lo, n_lo = attach(h.z_low)
    p_hi, q_hi, n_hi = attach(h.z_high)
    k = h.bulge * (h.z_high - h.z_low)
    ctrl = np.array([q_lo, q_lo + k * n_lo, q_hi + k * n_hi, q_hi])

    def bez(t):
        t = t[:, None]
        return (
            _libm(math.pow, 1 - t, 3.0) * ctrl[0]
            + 3 * (1 - t) ** 2 * t * ctrl[1]
            + 3 * (1 - t) * t**2 * ctrl[2]
            + _libm(math.pow, t, 3.0) * ctrl[3]
        )

    step = 1.5
    stub_lo = _resample(lambda t: p_lo + (q_lo - p_lo) * t[:, None], 0.0, 1.0, step)
    arc = _resample(bez, 0.0, 1.0, step)
    stub_hi = _resample(lambda t: q_hi + (p_hi - q_hi) * t[:, None], 0.0, 1.0, step)
    path = np.concatenate([stub_lo, arc[1:], stub_hi[1:]])  # (m, 2) in (u, z)

    # the C is tangent-continuous; check its bend radius against the tube radius
    tb = np.linspace(0.0, 1.0, 2001)
    d1 = np.gradient(bez(tb), tb, axis=0)
    d2 = np.gradient(d1, tb, axis=0)
    curv = np.abs(d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / np.maximum(_libm(math.pow, np.hypot(*d1.T), 3.0), 1e-12)
    if curv.max() * rho > 0.8:
        raise BadInputError(f"{name}: handle bends too sharply for its tube radius")

    tang = np.gradient(path, axis=0)
    tang /= np.linalg.norm(tang, axis=1)[:, None]
    normal = np.stack([-tang[:, 1], tang[:, 0]], axis=1)  # in-plane normal, (u, z)
    e_u = np.array([math.cos(az), math.sin(az), 0.0])
    e_b = np.array([-math.sin(az), math.cos(az), 0.0])  # plane normal, constant
    centre = path[:, :1] * e_u + path[:, 1:] * np.array([0.0, 0.0, 1.0])
    nrm3 = normal[:, :1] * e_u + normal[:, 1:] * np.array([0.0, 0.0, 1.0])
    phi = 2 * math.pi * np.arange(tube_segments) / tube_segments
    rings = (
        centre[:, None, :]
        + rho * _libm(math.cos, phi)[None, :, None] * nrm3[:, None, :]
        + rho * _libm(math.sin, phi)[None, :, None] * e_b[None, None, :]
    )
    m = len(path)
    verts = np.concatenate([rings.reshape(-1, 3), centre[[0, -1]]])
    c0, c1 = m * tube_segments, m * tube_segments + 1
    faces = []
    for i in range(m - 1):
        for j in range(tube_segments):
            a, b = i * tube_segments + j, i * tube_segments + (j + 1) % tube_segments
            c, d = a + tube_segments, b + tube_segments
            faces.append((a, c, b))
            faces.append((b, c, d))
    last = (m - 1) * tube_segments
    for j in range(tube_segments):
        faces.append((c0, j, (j + 1) % tube_segments))
        faces.append((c1, last + (j + 1) % tube_segments, last + j))
    faces = np.asarray(faces, dtype=np.int64)
    if trimesh.Trimesh(verts, faces, process=False).volume < 0:
        faces = faces[:, ::-1].copy()
    end_mask = np.zeros(len(verts), dtype=bool)
    end_mask[:tube_segments] = True
    end_mask[last:last + tube_segments] = True
    end_mask[[c0, c1]] = True
    return verts, faces, end_mask


def _check_handle(spec: VesselSpec, prof: _Profile, verts: np.ndarray, end_mask: np.ndarray) -> None:
    """Handle vertices must stay clear of the cavity; stub ends must be inside the wall."""
    r = _unwarp_radius(spec, verts)
    z = verts[:, 2]
    in_range = (z >= prof.z_floor) & (z <= prof.H)
    # profile radius -> a horizontal distance; the warp can only stretch it by this much
    s_min = {"oval": min(spec.oval), "lobed": 1.0 - spec.lobe_amplitude}.get(spec.warp, 1.0)
    gap = (r - prof.r_inner(np.clip(z, prof.z_floor, prof.H))) * s_min
    if np.any(in_range & (gap < _HANDLE_CAVITY_CLEARANCE + 0.25)):
        raise BadInputError(
            f"{spec.name}: a handle comes within {_HANDLE_CAVITY_CLEARANCE} mm of the cavity; "
            "reduce HandleSpec.depth or tube_radius, or move it to a thicker part of the wall"
        )
    inside = r[end_mask] < prof.r_outer(z[end_mask]) - 0.2
    if not inside.all():
        raise BadInputError(
            f"{spec.name}: handle ends are not buried in the wall; increase HandleSpec.depth"
        )


# -------------------------------------------------------------------------- noise
def _noise(spec: VesselSpec, v: np.ndarray) -> np.ndarray:
    """Smooth divergence-free horizontal displacement (f(y, z), g(x, z), 0)."""
    if spec.noise_mm <= 0:
        return v
    rng = np.random.default_rng(spec.noise_seed)
    out = v.copy()
    terms = 3
    amp = spec.noise_mm / terms
    for axis, other in ((0, 1), (1, 0)):
        disp = np.zeros(len(v))
        for _ in range(terms):
            lam = rng.uniform(35.0, 90.0)
            beta = rng.uniform(0.0, 2 * math.pi)
            phase = rng.uniform(0.0, 2 * math.pi)
            arg = (v[:, other] * math.cos(beta) + v[:, 2] * math.sin(beta)) * (2 * math.pi / lam)
            disp += amp * _libm(math.sin, arg + phase)
        # the x shift depends on (y, z) only and the y shift on (x, z): div = 0
        out[:, axis] += disp
    return out


# ------------------------------------------------------------------------ helpers
def _submesh(verts: np.ndarray, faces: np.ndarray, mask: np.ndarray) -> trimesh.Trimesh:
    f = faces[mask]
    used, inv = np.unique(f, return_inverse=True)
    return trimesh.Trimesh(verts[used].copy(), inv.reshape(-1, 3).astype(np.int64), process=False)


def boundary_loops(mesh: trimesh.Trimesh) -> list[np.ndarray]:
    """Boundary loops of a triangle mesh as ordered vertex-index arrays.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        Any triangle mesh; vertices must already be shared between faces.

    Returns
    -------
    list of numpy.ndarray
        One array of vertex indices per loop, in face-winding order, sorted by
        decreasing loop length.
    """
    faces = np.asarray(mesh.faces, dtype=np.int64)
    if len(faces) == 0:
        return []
    e = faces[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2)
    key = np.sort(e, axis=1)
    _, inv, cnt = np.unique(key, axis=0, return_inverse=True, return_counts=True)
    bnd = e[cnt[inv.ravel()] == 1]
    nxt: dict[int, list[int]] = {}
    for a, b in bnd:
        nxt.setdefault(int(a), []).append(int(b))
    loops = []
    for start in sorted(nxt):
        while nxt.get(start):
            loop = [start]
            cur = nxt[start].pop()
            while cur != start:
                loop.append(cur)
                if not nxt.get(cur):
                    break  # open chain: malformed boundary, report what we found
                cur = nxt[cur].pop()
            loops.append(np.asarray(loop, dtype=np.int64))
    loops.sort(key=len, reverse=True)
    return loops


def _collapse_short_edges(verts, faces, labels, fid, protected, eps):
    """Collapse edges shorter than ``eps`` (the slivers a boolean leaves on its cut).

    An edge (a, b) is collapsed into one endpoint only if the link condition
    holds (the mesh stays a closed 2-manifold), no surviving face flips or
    degenerates, and no vertex of a ``protected`` face is involved.  Vertices on
    the label boundary (the handle/wall junction) are kept in place so that the
    junction curve survives.  Returns compacted (verts, faces, labels, fid).
    """
    faces = faces.copy()
    alive = np.ones(len(faces), dtype=bool)
    vf: list[set[int]] = [set() for _ in range(len(verts))]
    for f, tri in enumerate(faces):
        for v in tri:
            vf[v].add(f)
    locked = np.zeros(len(verts), dtype=bool)
    locked[faces[protected].ravel()] = True

    def on_junction(v):
        return len({int(labels[f]) for f in vf[v]}) > 1

    def normal(p):
        return np.cross(p[1] - p[0], p[2] - p[0])

    changed = True
    while changed:
        changed = False
        tri = faces[alive]
        e = tri[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2)
        length = np.linalg.norm(verts[e[:, 0]] - verts[e[:, 1]], axis=1)
        short = length < eps
        e, first = np.unique(np.sort(e[short], axis=1), axis=0, return_index=True)
        length = length[short][first]
        order = np.argsort(length, kind="stable")
        for k in order:
            a, b = (int(x) for x in e[k])
            if locked[a] or locked[b] or not vf[a] or not vf[b]:
                continue
            shared = vf[a] & vf[b]
            if len(shared) != 2:
                continue  # edge vanished in this pass already
            nb_a = {int(v) for f in vf[a] for v in faces[f]} - {a}
            nb_b = {int(v) for f in vf[b] for v in faces[f]} - {b}
            opp = {int(v) for f in shared for v in faces[f]} - {a, b}
            if nb_a & nb_b != opp:
                continue  # link condition: collapsing would pinch the surface
            if on_junction(a) and not on_junction(b):
                a, b = b, a  # keep the junction vertex, move the other one
            keep, gone = b, a  # `gone` moves onto `keep`
            ok = True
            for f in vf[gone] - shared:
                old = verts[faces[f]]
                new = old.copy()
                new[list(faces[f]).index(gone)] = verts[keep]
                n0, n1 = normal(old), normal(new)
                a1 = np.linalg.norm(n1)
                if a1 < 2e-3 or np.dot(n0, n1) <= 0.2 * np.linalg.norm(n0) * a1:
                    ok = False
                    break
            if not ok:
                continue
            for f in shared:
                alive[f] = False
                for v in faces[f]:
                    vf[v].discard(f)
            for f in list(vf[gone]):
                faces[f][faces[f] == gone] = keep
                vf[keep].add(f)
            vf[gone] = set()
            changed = True
    faces, labels, fid = faces[alive], labels[alive], fid[alive]
    used, inv = np.unique(faces, return_inverse=True)
    return verts[used], inv.reshape(-1, 3).astype(np.int64), labels, fid


def _flip_caps(verts, faces, labels, protected, min_height, passes=5):
    """Flip the longest edge of "cap" triangles (a vertex almost on the opposite edge).

    Only edges between two faces of the same label are flipped (the junction
    curve stays), only where both new triangles keep the old orientation and
    the worse of the two triangles gets better.
    """
    faces = faces.copy()

    def height(tri):
        p = verts[tri]
        area2 = np.linalg.norm(np.cross(p[..., 1, :] - p[..., 0, :], p[..., 2, :] - p[..., 0, :]), axis=-1)
        longest = np.max(np.linalg.norm(p - p[..., [1, 2, 0], :], axis=-1), axis=-1)
        return area2 / longest

    def normal(tri):
        p = verts[list(tri)]
        return np.cross(p[1] - p[0], p[2] - p[0])

    for _ in range(passes):
        h = height(faces)
        bad = np.flatnonzero((h < min_height) & ~protected)
        if len(bad) == 0:
            break
        # directed-edge lookup through sorted integer keys (a * nv + b)
        nv = np.int64(len(verts))
        keys = (faces * nv + np.roll(faces, -1, axis=1)).ravel()
        order = np.argsort(keys, kind="stable")
        skeys = keys[order]

        def face_of(a, b):
            k = a * nv + b
            i = np.searchsorted(skeys, k)
            return int(order[i] // 3) if i < len(skeys) and skeys[i] == k else None

        added: set[tuple[int, int]] = set()
        removed: set[tuple[int, int]] = set()

        def has_edge(a, b):
            if (a, b) in added or (b, a) in added:
                return True
            if (a, b) in removed or (b, a) in removed:
                return False
            return face_of(a, b) is not None or face_of(b, a) is not None

        touched: set[int] = set()
        flipped = 0
        for f1 in bad[np.argsort(h[bad], kind="stable")]:
            if f1 in touched:
                continue
            tri = faces[f1]
            p = verts[tri]
            lengths = np.linalg.norm(p[[1, 2, 0]] - p, axis=1)
            k = int(np.argmax(lengths))
            u, v, pv = int(tri[k]), int(tri[(k + 1) % 3]), int(tri[(k + 2) % 3])
            f2 = face_of(v, u)
            if f2 is None or f2 in touched or protected[f2] or labels[f2] != labels[f1]:
                continue
            q = int(next(x for x in faces[f2] if x != u and x != v))
            if has_edge(pv, q):
                continue  # the new diagonal already exists elsewhere
            n1, n2 = (pv, u, q), (q, v, pv)
            n_old = normal(faces[f1]) + normal(faces[f2])
            if np.dot(normal(n1), n_old) <= 0 or np.dot(normal(n2), n_old) <= 0:
                continue
            if min(height(np.array([n1, n2]))) <= min(h[f1], height(faces[f2])):
                continue
            faces[f1], faces[f2] = n1, n2
            removed.add((u, v))
            added.add((pv, q))
            touched.update((f1, f2))
            flipped += 1
        if not flipped:
            break
    return faces


def _mesh_ok(m: trimesh.Trimesh, what: str) -> None:
    if not m.is_watertight or not m.is_winding_consistent:
        raise BadInputError(f"{what} is not watertight")


# -------------------------------------------------------------------------- build
@functools.lru_cache(maxsize=32)
def _build_arrays(spec: VesselSpec) -> dict:
    """Build everything as read-only arrays (cached per frozen spec)."""

    prof = _Profile(spec)
    mouth = float(prof.r_inner(prof.H)) * {"oval": min(spec.oval), "lobed": 1.0 - spec.lobe_amplitude}.get(
        spec.warp, 1.0
    )
    if mouth < _MIN_MOUTH_RADIUS:
        raise BadInputError(f"{spec.name}: mouth radius {mouth:.1f} mm is below {_MIN_MOUTH_RADIUS} mm")
    line, seg_labels = prof.polyline()
    _check_simple(line, spec.name)
    verts, faces, seg, counts = _revolve(line, int(spec.segments), 0.6 * float(spec.step_mm))
    verts = _warp(spec, verts)
    body_labels = seg_labels[seg]
    n_body = len(faces)

    if spec.handles:
        body = manifold3d.Manifold(
            manifold3d.Mesh64(
                vert_properties=np.ascontiguousarray(verts),
                tri_verts=np.ascontiguousarray(faces, dtype=np.uint64),
                face_id=np.arange(n_body, dtype=np.uint64),
            )
        )
        hv, hf = [], []
        nv = 0
        for h in spec.handles:
            v, f, end = _handle_mesh(spec, prof, h)
            _check_handle(spec, prof, v, end)
            hv.append(v)
            hf.append(f + nv)
            nv += len(v)
        hv, hf = np.concatenate(hv), np.concatenate(hf)
        # handle triangles get face ids above the body's, so labels survive the union
        handles = manifold3d.Manifold(
            manifold3d.Mesh64(
                vert_properties=np.ascontiguousarray(hv),
                tri_verts=np.ascontiguousarray(hf, dtype=np.uint64),
                face_id=np.arange(n_body, n_body + len(hf), dtype=np.uint64),
            )
        )
        for what, m in (("body", body), ("handle", handles)):
            if m.status() != manifold3d.Error.NoError:
                raise BadInputError(f"{spec.name}: {what} mesh rejected by manifold3d ({m.status().name})")
        if handles.decompose().__len__() != len(spec.handles):
            raise BadInputError(f"{spec.name}: handles overlap each other")
        out = (body + handles).to_mesh64()
        fid = np.asarray(out.face_id, dtype=np.int64)
        run_index = np.asarray(out.run_index, dtype=np.int64) // 3
        # each run comes from one input mesh: its face ids must all be on one side
        for r0, r1 in zip(run_index[:-1], run_index[1:]):
            side = fid[r0:r1] >= n_body
            if side.any() and not side.all():
                raise BadInputError(f"{spec.name}: mixed provenance in a manifold3d run")
        labels = np.where(fid >= n_body, HANDLE, body_labels[np.minimum(fid, n_body - 1)])
        verts = np.array(out.vert_properties[:, :3], dtype=np.float64)
        faces = np.array(out.tri_verts, dtype=np.int64)
        # the boolean cut leaves needle triangles along the junction; remove them
        verts, faces, labels, fid = _collapse_short_edges(
            verts, faces, labels, fid, np.isin(labels, (INNER, FLOOR)), _SLIVER_EDGE
        )
        faces = _flip_caps(verts, faces, labels, np.isin(labels, (INNER, FLOOR)), _SLIVER_HEIGHT)
        face_seg = np.where(fid >= n_body, -1, seg[np.minimum(fid, n_body - 1)])
        # the union must not have touched a single cavity triangle
        cav_before = np.flatnonzero(np.isin(body_labels, (INNER, FLOOR)))
        cav_after = np.sort(fid[np.isin(labels, (INNER, FLOOR))])
        if not np.array_equal(cav_before, cav_after):
            raise BadInputError(f"{spec.name}: a handle modified the cavity surface")
        if trimesh.Trimesh(verts, faces, process=False).body_count != 1:
            raise BadInputError(f"{spec.name}: a handle is not attached to the body")
    else:
        labels, face_seg = body_labels, seg

    verts = _noise(spec, verts)
    truth = trimesh.Trimesh(verts, faces, process=False)
    _mesh_ok(truth, f"{spec.name} truth")
    material = manifold_volume(truth, what=f"{spec.name} truth")
    if material <= 0:
        raise BadInputError(f"{spec.name}: truth has non-positive volume")

    cavity = np.isin(labels, (INNER, FLOOR))
    # profile-segment endpoints decide band / floor-patch membership (z is never noised)
    seg_ok = face_seg >= 0
    sz0 = np.where(seg_ok, line[np.maximum(face_seg, 0), 1], np.nan)
    sz1 = np.where(seg_ok, line[np.maximum(face_seg, 0) + 1, 1], np.nan)
    sr0 = np.where(seg_ok, line[np.maximum(face_seg, 0), 0], np.nan)
    sr1 = np.where(seg_ok, line[np.maximum(face_seg, 0) + 1, 0], np.nan)
    band = np.zeros(len(faces), dtype=bool)
    if spec.inner_band_mm > 0:
        lo = prof.H - spec.inner_band_mm - 1e-9
        band = (labels == INNER) & (np.fmin(sz0, sz1) >= lo)
    patch = np.zeros(len(faces), dtype=bool)
    if spec.floor_patch_radius_mm > 0:
        patch = (labels == FLOOR) & (np.fmax(sr0, sr1) <= spec.floor_patch_radius_mm + 1e-9)
    known = band | patch

    # capacity by quadrature of the analytic section area
    H, zf = prof.H, prof.z_floor
    vol = prof.volume_below
    levels = [
        {
            "fraction": f,
            "height_mm": zf + f * (H - zf),
            "above_floor_mm": f * (H - zf),
            "ml": vol(zf + f * (H - zf)) / 1000.0,
        }
        for f in (0.25, 0.5, 0.75, 1.0)
    ]
    curve_z = np.linspace(zf, H, 65)
    wmin, wmax = prof.wall_thickness_range()
    info = {
        "name": spec.name,
        "units": "mm",
        "description": spec.description,
        "height_mm": float(H),
        "material_volume_cm3": material / 1000.0,
        "capacity_ml": vol(H) / 1000.0,
        "fill_plane_height_mm": float(H),
        "floor_height_mm": float(zf),
        "inner_height_mm": float(H - zf),
        "mouth_radius_mm": float(prof.r_inner(H)),
        "mouth_min_radius_mm": mouth,
        "levels": levels,
        "filling_curve": [[float(z), vol(float(z)) / 1000.0] for z in curve_z],
        "uniform_wall": bool(spec.uniform_wall),
        "wall_thickness_mm": {"rim": prof.wall, "base": prof.wall_base, "floor": prof.floor},
        # What calipers measure through the centre: the inner floor above the underside there (a foot's
        # or a recess's included), the inner depth below the rim plane (``vesselcgal reconstruct
        # --base-thickness / --inner-depth``).
        "base_thickness_mm": float(zf - prof.underside_at_centre),
        "inner_depth_mm": float(H - zf),
        "wall_thickness_measured_mm": {"min": wmin, "max": wmax},
        "has_handle": bool(spec.handles),
        "n_handles": len(spec.handles),
        "has_foot": spec.foot is not None,
        "warp": {
            "kind": spec.warp,
            **({"a": spec.oval[0], "b": spec.oval[1]} if spec.warp == "oval" else {}),
            **({"n": spec.lobes, "c": spec.lobe_amplitude} if spec.warp == "lobed" else {}),
            "area_factor": prof.area_factor,
        },
        "noise": {
            "kind": "smooth divergence-free horizontal sinusoids" if spec.noise_mm > 0 else "none",
            "amplitude_mm": float(spec.noise_mm),
            "seed": int(spec.noise_seed),
        },
        "inner_band_mm": float(spec.inner_band_mm),
        "floor_patch_radius_mm": float(spec.floor_patch_radius_mm),
        "spec": dataclasses.asdict(spec),
    }
    json.dumps(info)  # fail here, not in write_vessel, if something is not serialisable

    arrays = {
        "verts": verts,
        "faces": faces,
        "labels": labels.astype(np.int64),
        "cavity": cavity,
        "known": known,
        "info": json.dumps(info),
    }
    for v in arrays.values():
        if isinstance(v, np.ndarray):
            v.setflags(write=False)
    return arrays


def build_vessel(name_or_spec: str | VesselSpec, *, cache: bool = True) -> GeneratedVessel:
    """Build a ground-truth vessel and its scan-like parts.

    Parameters
    ----------
    name_or_spec : str or VesselSpec
        A catalogue name or a spec.
    cache : bool
        Reuse arrays built earlier for an equal spec (meshes are always fresh
        objects, so callers may modify them).

    Returns
    -------
    GeneratedVessel

    Raises
    ------
    BadInputError
        Unknown name, or a spec that cannot produce a valid vessel.
    """
    if isinstance(name_or_spec, str):
        try:
            spec = CATALOGUE[name_or_spec]
        except KeyError:
            raise BadInputError(
                f"unknown vessel {name_or_spec!r}; choose one of {', '.join(CATALOGUE)}"
            ) from None
    elif isinstance(name_or_spec, VesselSpec):
        spec = name_or_spec
    else:
        raise BadInputError("build_vessel expects a catalogue name or a VesselSpec")
    arr = _build_arrays(spec) if cache else _build_arrays.__wrapped__(spec)
    verts = np.array(arr["verts"])
    faces = np.array(arr["faces"])
    labels = np.array(arr["labels"])
    cavity = np.asarray(arr["cavity"])
    known = np.asarray(arr["known"])
    # E drops the solid parts; a ring foot around a recess stays (as `vesselcgal split` keeps it): without
    # it the recess's underside would be a piece of E of its own.
    recessed = spec.foot is not None and spec.foot.recessed
    drop_ext = np.isin(labels, (HANDLE,) if recessed else (HANDLE, FOOT))
    return GeneratedVessel(
        name=spec.name,
        spec=spec,
        truth=trimesh.Trimesh(verts.copy(), faces.copy(), process=False),
        shell=_submesh(verts, faces, ~cavity),
        inner=_submesh(verts, faces, known) if known.any() else None,
        exterior=_submesh(verts, faces, ~cavity & ~drop_ext),
        inner_truth=_submesh(verts, faces, cavity),
        labels=labels,
        info=json.loads(arr["info"]),
    )


def write_vessel(vessel: GeneratedVessel, directory: str | Path) -> dict[str, Path]:
    """Write a vessel's meshes (binary PLY) and ``truth.json`` into a directory.

    Parameters
    ----------
    vessel : GeneratedVessel
        Output of :func:`build_vessel`.
    directory : str or Path
        Target directory, created if needed.

    Returns
    -------
    dict of str to Path
        Keys ``S``, ``I`` (only if the vessel has known inner patches), ``E``,
        ``truth``, ``inner_truth`` and ``info`` (the JSON file).
    """
    d = Path(directory)
    d.mkdir(parents=True, exist_ok=True)
    parts = {
        "S": vessel.shell,
        "I": vessel.inner,
        "E": vessel.exterior,
        "truth": vessel.truth,
        "inner_truth": vessel.inner_truth,
    }
    paths: dict[str, Path] = {}
    for key, mesh in parts.items():
        p = d / f"{key}.ply"
        if mesh is None:
            p.unlink(missing_ok=True)  # a stale I.ply would contradict truth.json
            continue
        p.write_bytes(trimesh.exchange.ply.export_ply(mesh, encoding="binary", include_attributes=False))
        paths[key] = p
    p = d / "truth.json"
    p.write_text(json.dumps(vessel.info, indent=2) + "\n")
    paths["info"] = p
    return paths
