"""The wall-thickness model k(x): the paper's one uniform offset, or a profile fitted to the evidence.

The paper offsets E by one k everywhere (Eq. 2). A wall or floor thicker than
k that no inner patch covers then comes out at k, which brim capacity hides
but the filling curve does not. The *fitted* model keeps Eq. 2 pointwise,
``D(x) = |D_E - k(x)/2| - k(x)/2``, with a thickness that depends on the
height z (the up axis) and on one free parameter p that the solver still
drives to V_t::

    k(z; p) = a(z) + p b(z),   0 <= b(z) <= 1   (piecewise linear in z)

* a(z), where b = 0, is the evidence: the wall at I (its distance to E,
  medians of slices of each scanned band, the lip left out), the rim (the
  wall's width just under the mouth, when nothing inside was scanned), the
  user's wall measurements;
* p (b = 1) is the wall wherever the evidence leaves a gap: without a
  measured floor at the bottom of E, the wall running linearly to it below
  the evidence (pottery thickens towards the base, by how much is what V_t
  decides); midway between two pieces of evidence; at the rim above the
  highest;
* a measured floor (the user's base thickness, the inner depth, or a scanned
  floor patch of I) holds the floor at that thickness (b = 0), joined to the
  wall by a 45° fillet (along a rounded bottom as far up as it faces down)
  whose top is p.

Because b <= 1, k(x) moves by at most ``|Δp|`` when p does: every bound the
engines keep for a change of k (the CGAL engine's band headroom, its
constraint windows, its projection of the last mesh) holds for p unchanged,
and block tests take the model's range over the block's heights
(:meth:`ThicknessModel.range_over`), so they stay exact. ``uniform`` is the
model None: every engine takes its old path, byte for byte.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..errors import BadInputError
from ..options import ReconstructOptions
from ..surface import Surface, exact_distance

#: I's vertices whose distance to E may be the rim top's, not the wall's, are left out: those within
#: this many times their distance to E below the top.
RIM_CLEARANCE = 1.5
#: The lip: I's vertices this share of the vessel's height under the rim plane are no evidence of the wall.
LIP_SHARE = 0.08
#: A vertex of I whose normal (into the cavity) is this close to up lies on a floor.
FLOOR_NORMAL_Z = 0.8
#: A measurement contradicts the scan when it differs from the scan's own by more than this
#: (mm, and as a fraction of the thickness; the larger of the two).
CONTRADICTION_MM, CONTRADICTION_SHARE = 0.75, 0.25
#: A rounded bottom is where E's outside faces down by more than this (degrees below horizontal).
DOWNWARD_DEG = 15.0
#: The free part of the wall spans at least this share of the vessel's height.
MIN_FREE_SHARE = 0.1


@dataclass(frozen=True)
class ThicknessMeasurements:
    """What the user measured on the vessel (millimetres, heights above its lowest point along up).

    Attributes
    ----------
    base_mm : float, optional
        The floor's thickness at the centre, along the up axis.
    walls : tuple of (height_mm, thickness_mm)
        The wall's thickness at a few heights (calipers, a sherd's break).
    inner_depth_mm : float, optional
        Depth from the rim plane (a ruler across the mouth) to the floor at the centre.
    """

    base_mm: float | None = None
    walls: tuple[tuple[float, float], ...] = ()
    inner_depth_mm: float | None = None

    def to_dict(self) -> dict:
        return {"base_thickness_mm": self.base_mm, "wall_thickness_mm": [list(w) for w in self.walls],
                "inner_depth_mm": self.inner_depth_mm}


@dataclass(frozen=True, eq=False)
class ThicknessModel:
    """k(z; p) = a(z) + p b(z), piecewise linear on knots ``z`` (mm, +z up), constant beyond them.

    Attributes
    ----------
    z, fixed, free : (n,) float arrays
        Knots, a and b at them (0 <= b <= 1).
    parameters : dict
        JSON-ready: the evidence and what the free parameter means (the report's).
    """

    z: np.ndarray
    fixed: np.ndarray
    free: np.ndarray
    parameters: dict = field(default_factory=dict)

    def at(self, p: float, z) -> np.ndarray:
        """k (mm) at heights ``z`` for the free parameter ``p``."""
        return np.interp(np.asarray(z, dtype=np.float64), self.z, self.fixed + float(p) * self.free)

    def range_over(self, p: float, z0: np.ndarray, z1: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Least and greatest k over each height interval [z0, z1] (exact: ends and the knots inside)."""
        z0, z1 = np.asarray(z0, dtype=np.float64), np.asarray(z1, dtype=np.float64)
        ends0, ends1 = self.at(p, z0), self.at(p, z1)
        lo, hi = np.minimum(ends0, ends1), np.maximum(ends0, ends1)
        knots = self.fixed + float(p) * self.free
        inside = (self.z[None, :] > z0[:, None]) & (self.z[None, :] < z1[:, None])
        lo = np.minimum(lo, np.where(inside, knots[None, :], np.inf).min(axis=1))
        hi = np.maximum(hi, np.where(inside, knots[None, :], -np.inf).max(axis=1))
        return lo, hi

    def extremes(self, p: float) -> tuple[float, float]:
        """Least and greatest k anywhere."""
        knots = self.fixed + float(p) * self.free
        return float(knots.min()), float(knots.max())

    def start(self, k_uniform: float, z: np.ndarray, weights: np.ndarray) -> tuple[float, float]:
        """The p whose mean k over E (heights ``z``, area ``weights``) is ``k_uniform``, and dk̄/dp.

        Steiner's guess of V(k) is linear in k to first order, so this p holds about the same
        material; the solver brackets from there.
        """
        w = np.asarray(weights, dtype=np.float64)
        w = w / max(float(w.sum()), 1e-300)
        mean_a = float(np.sum(w * np.interp(z, self.z, self.fixed)))
        mean_b = float(np.sum(w * np.interp(z, self.z, self.free)))
        if mean_b <= 1e-9:
            return float(k_uniform), 0.0
        return (float(k_uniform) - mean_a) / mean_b, mean_b

    def profile(self, p: float, z_base: float) -> list[dict]:
        """The solved model at its knots: ``height_mm`` above the vessel's lowest point, ``thickness_mm``."""
        return [{"height_mm": float(z - z_base), "thickness_mm": float(t)}
                for z, t in zip(self.z, self.fixed + float(p) * self.free)]


# --- the offset as the engines see it ---------------------------------------------------------------
def k_at(model: ThicknessModel | None, p: float, z):
    """k at heights ``z``: ``p`` itself (a number, the paper's uniform offset) when there is no model."""
    return p if model is None else model.at(p, z)


# --- the evidence --------------------------------------------------------------------------------
@dataclass(frozen=True)
class VesselFrame:
    """Where the model's heights come from (mm, +z up)."""

    z_low: float  # the vessel's lowest point (S): the user's heights are above it
    z_top: float  # the rim plane: E's highest point
    axis: np.ndarray  # (x, y) of the vessel's axis: the centre of its mouth
    z_under: float  # the underside at the centre (S's, a foot's too): where the floor's thickness is measured from
    z_bottom: float  # the bottom of E's enclosure at the centre (under a stem: where it meets the bowl)


def vessel_frame(shell, exterior, shell_hull, shell_loops, distance_surface=None) -> VesselFrame:
    """The heights and the axis the thickness model is laid out on.

    The underside at the centre is the lowest point of S (capped) on the vertical
    line through the mouth's centre: what calipers or a probe measure the floor
    from, a foot's underside or a recess's included.

    Raises
    ------
    BadInputError
        When the vertical line through the mouth's centre misses the vessel.
    """
    ev = np.asarray(exterior.vertices, dtype=np.float64)
    sv = np.asarray(shell.vertices, dtype=np.float64)
    z_top = float(ev[:, 2].max())
    # The axis: the centre of the highest opening (its loop's length-weighted mean).
    pts = _highest_opening(sv, shell_loops)
    if pts is None:
        pts = sv
    seg = np.linalg.norm(np.roll(pts, -1, axis=0) - pts, axis=1)
    mid = 0.5 * (np.roll(pts, -1, axis=0) + pts)
    axis = (mid[:, :2] * seg[:, None]).sum(axis=0) / max(float(seg.sum()), 1e-12)
    z_under = _lowest_crossing(np.asarray(shell_hull.vertices), np.asarray(shell_hull.faces), axis)
    if z_under is None:
        raise BadInputError("the thickness model: the vertical line through the mouth's centre misses the vessel "
                            "(is --up right?); use --thickness-model uniform")
    e = exterior if distance_surface is None else distance_surface
    z_bottom = _lowest_crossing(np.asarray(e.vertices), np.asarray(e.faces), axis)
    return VesselFrame(float(sv[:, 2].min()), z_top, axis, z_under, z_under if z_bottom is None else max(z_bottom, z_under))


def _highest_opening(vertices: np.ndarray, shell_loops) -> np.ndarray | None:
    """The points of S's highest boundary loop (the mouth), None when S has none."""
    loops = [np.asarray(l) for l in shell_loops]
    return vertices[max(loops, key=lambda l: float(vertices[l][:, 2].mean()))] if loops else None


def _lowest_crossing(v: np.ndarray, f: np.ndarray, axis: np.ndarray) -> float | None:
    """Lowest z where the vertical line at ``axis`` (x, y) crosses the triangles (v, f)."""
    z = vertical_crossings(v, f, axis)
    return float(z[0]) if len(z) else None


def vertical_crossings(v: np.ndarray, f: np.ndarray, axis: np.ndarray) -> np.ndarray:
    """Heights (sorted) where the vertical line at ``axis`` (x, y) crosses the triangles (v, f)."""
    tri = np.asarray(v, dtype=np.float64)[np.asarray(f, dtype=np.int64)]
    d = tri[:, :, :2] - np.asarray(axis, dtype=np.float64)[None, None, :2]
    lo, hi = d.min(axis=1), d.max(axis=1)
    cand = np.flatnonzero((lo[:, 0] <= 0) & (hi[:, 0] >= 0) & (lo[:, 1] <= 0) & (hi[:, 1] >= 0))
    if len(cand) == 0:
        return np.zeros(0)
    t, dd = tri[cand], d[cand]
    a, b, c = dd[:, 0], dd[:, 1], dd[:, 2]
    cross = lambda p, q: p[:, 0] * q[:, 1] - p[:, 1] * q[:, 0]  # noqa: E731
    w0, w1, w2 = cross(b, c), cross(c, a), cross(a, b)
    area = w0 + w1 + w2
    ok = (np.abs(area) > 1e-15) & (((w0 >= 0) & (w1 >= 0) & (w2 >= 0)) | ((w0 <= 0) & (w1 <= 0) & (w2 <= 0)))
    z = (w0[ok] * t[ok, 0, 2] + w1[ok] * t[ok, 1, 2] + w2[ok] * t[ok, 2, 2]) / area[ok]
    z = np.sort(z)
    # A line through an edge or a vertex meets each of its triangles there: one crossing.
    return z[np.concatenate([[True], np.diff(z) > 1e-9])] if len(z) else z


def inner_evidence(inner, exterior, frame: VesselFrame, h: float) -> tuple[list[tuple[float, float]], tuple | None, dict]:
    """The wall and floor thickness I shows: wall knots (z, t), the floor's (height, thickness) or None, a summary.

    A vertex of I is on the floor when its normal is near up in the vessel's
    lower half, on the wall when it is not near up; its thickness is its exact
    distance to E. Wall vertices in the lip (:data:`LIP_SHARE` of the height
    under the rim plane) or closer to the rim top than :data:`RIM_CLEARANCE`
    times their distance to E are left out. Each connected height range of wall
    vertices (a band, the neck) gives a knot per slice: the medians of its
    heights and thicknesses.
    """
    if inner is None or len(inner.faces) == 0:
        return [], None, {}
    v = np.asarray(inner.vertices, dtype=np.float64)
    n = np.asarray(inner.vertex_normals, dtype=np.float64)  # unit, into the cavity (I's orientation)
    t = exact_distance(np.asarray(exterior.vertices), np.asarray(exterior.faces), v)
    # A floor faces up in the vessel's lower half (a flat shoulder or rim top under the mouth is no floor).
    floor = (n[:, 2] >= FLOOR_NORMAL_Z) & (v[:, 2] < 0.5 * (frame.z_bottom + frame.z_top)) & (t > 0.25 * h)
    # The lip (the top LIP_SHARE of the height, or where the rim top may be nearer than the outer wall)
    # tapers or rolls: its thickness tells nothing of the wall below.
    lip = max(LIP_SHARE * (frame.z_top - frame.z_low), 0.0)
    depth = frame.z_top - v[:, 2]
    wall = (n[:, 2] < FLOOR_NORMAL_Z) & (depth > RIM_CLEARANCE * t) & (depth > lip) & (t > 0.5 * h)
    knots: list[tuple[float, float]] = []
    summary: dict = {}
    if wall.sum() >= 8:
        z, tw = v[wall, 2], t[wall]
        # Bands: heights with no gap wider than a tenth of the vessel's height between them; each band's
        # thickness as medians of slices at least four cells high (robust to the lip, a handle's root).
        order = np.argsort(z)
        gaps = np.flatnonzero(np.diff(z[order]) > 0.1 * (frame.z_top - frame.z_low))
        bands = []
        for idx in np.split(order, gaps + 1):
            if len(idx) < 8:
                continue
            zb, tb = z[idx], tw[idx]
            lo, hi = float(zb.min()), float(zb.max())
            slices = max(1, min(4, int((hi - lo) // (4.0 * h))))
            edges = np.linspace(lo, hi, slices + 1)
            which = np.clip(np.searchsorted(edges, zb, side="right") - 1, 0, slices - 1)
            for k in range(slices):
                sel = which == k
                if sel.sum() >= 4:
                    knots.append((float(np.median(zb[sel])), float(np.median(tb[sel]))))
            bands.append({"from_mm": lo - frame.z_low, "to_mm": hi - frame.z_low,
                          "thickness_mm": [float(np.percentile(tb, q)) for q in (5, 50, 95)]})
        summary["wall_bands"] = bands
    patch = None
    if floor.sum() >= 8:
        # The floor's centre: its lowest part (a round bottom's patch rises away from it), its median thickness.
        patch = (float(np.percentile(v[floor, 2], 5)), float(np.median(t[floor])))
        summary["floor_patch_thickness_mm"] = patch[1]
    return knots, patch, summary


def rim_thickness(shell, exterior_surface: Surface, shell_loops, frame: VesselFrame, h: float) -> float | None:
    """The wall's thickness just under the mouth, from S alone (no I needed): the rim top spans the wall.

    From each vertex of the highest opening, a ray runs horizontally away from
    the axis a little under the rim's inner edge to the outer wall (E); two
    depths give the wall's slope, so the width across the wall (along its
    normal) is the horizontal width times the cosine of the slope. The median
    over the loop; None when no ray meets the wall.
    """
    p = _highest_opening(np.asarray(shell.vertices, dtype=np.float64), shell_loops)
    if p is None:
        return None
    radial = p[:, :2] - frame.axis[None, :]
    r = np.linalg.norm(radial, axis=1)
    ok = r > 1e-9
    p, radial, r = p[ok], radial[ok], r[ok]
    if len(p) == 0:
        return None
    u = np.column_stack([radial / r[:, None], np.zeros(len(p))])
    reach = 0.5 * float(r.max())
    widths = []
    for depth in (max(1.0, 2.0 * h), max(3.0, 6.0 * h)):
        origins = p - np.array([0.0, 0.0, depth])
        widths.append(exterior_surface.first_hits(origins, u, reach))
    (w1, w2), d1 = widths, max(1.0, 2.0 * h)
    dz = max(3.0, 6.0 * h) - d1
    hit = (w1 < reach) & (w2 < reach)
    if hit.sum() < 3:
        return None
    # The outer wall's horizontal run between the two depths gives its slope from vertical; the width
    # extrapolated up to the rim's edge is the wall's there (under it the unknown inner wall may slope).
    run = w2[hit] - w1[hit]
    cos = dz / np.sqrt(dz * dz + run * run)
    at_edge = np.maximum(w1[hit] - run * d1 / dz, 0.5 * w1[hit])
    return float(np.median(at_edge * cos))


def fit_thickness_model(inputs, hull, measurements: ThicknessMeasurements, h: float) -> ThicknessModel:
    """The fitted model of this module's docstring, from I, the rim and the user's measurements.

    Every thickness is a distance to D_E's surface (E with the holes of its solid
    parts closed, as the engines measure it), so the model holds the zero set of
    D(x) where the evidence is.

    Parameters
    ----------
    inputs : VesselInputs
        S, I, E in millimetres, +z up.
    hull : CappedSurfaces
        S and E capped (``shell_hull``: the underside; ``distance_surface``: D_E's surface).
    measurements : ThicknessMeasurements
    h : float
        Grid spacing (mm).

    Raises
    ------
    BadInputError
        A measurement that contradicts the scan or the vessel (a floor above the rim,
        a height outside the vessel, a thickness unlike I's where I was scanned).
    """
    surface = hull.distance_surface
    frame = vessel_frame(inputs.shell, inputs.exterior, hull.shell_hull, inputs.shell_loops, surface)
    height = frame.z_top - frame.z_low
    knots, patch, summary = inner_evidence(inputs.inner, surface, frame, h)
    params: dict = {"model": "fitted", "underside_at_centre_mm": frame.z_under - frame.z_low,
                    "rim_plane_mm": frame.z_top - frame.z_low, **summary}
    if inputs.inner is None and not measurements.walls:
        # Nothing inside was scanned: the rim's width is the one evidence of the wall. (With I, S's mouth is
        # where I begins, often on the lip, whose taper tells nothing of the wall.)
        rim = rim_thickness(inputs.shell, Surface(surface, closed=False), inputs.shell_loops, frame, h)
        if rim is not None:
            knots.append((frame.z_top - max(1.0, 2.0 * h), rim))
            params["rim_thickness_mm"] = rim
    for z_user, t_user in measurements.walls:
        z = frame.z_low + z_user
        if not frame.z_low <= z <= frame.z_top:
            raise BadInputError(f"--wall-thickness {z_user:g}:{t_user:g}: height {z_user:g} mm is outside the vessel "
                                f"(0 to {height:.1f} mm above its lowest point)")
        scanned = _at_knots(knots, z, within=2.0 * h)
        if scanned is not None and _contradicts(t_user, scanned):
            raise BadInputError(f"--wall-thickness {z_user:g}:{t_user:g} contradicts the scan: the scanned inside "
                                f"(I) shows {scanned:.2f} mm there")
    knots = _merged(knots + [(frame.z_low + z, t) for z, t in measurements.walls], 1.0)
    z_floor, source = _floor(measurements, patch, frame)
    floor = None
    if z_floor is not None:
        # The floor's k: the distance of the floor's centre to D_E's surface (the zero set passes there).
        floor = float(patch[1]) if source == PATCH else float(exact_distance(
            np.asarray(surface.vertices), np.asarray(surface.faces), np.array([[*frame.axis, z_floor]]))[0])
    params.update({"floor_height_mm": None if z_floor is None else z_floor - frame.z_low,
                   "floor_thickness_mm": floor, "floor_source": source,
                   "wall_evidence": [{"height_mm": z - frame.z_low, "thickness_mm": t} for z, t in knots]})
    curve = rounded_bottom_top(surface, frame, h)
    params["rounded_bottom_to_mm"] = curve - frame.z_low
    rows = _profile_rows(knots, z_floor, floor, frame, curve, MIN_FREE_SHARE * height, h)
    if rows is None:
        if measurements.walls:
            raise BadInputError("the measurements fix the whole wall and the floor: nothing is left for the target "
                                "volume to decide; give fewer measurements or use --thickness-model uniform")
        # The scan's own evidence leaves no gap (a shallow bowl scanned down to its floor): the wall is free.
        params["evidence_left_out_mm"] = [z - frame.z_low for z, _ in knots]
        rows = _profile_rows([], z_floor, floor, frame, curve, MIN_FREE_SHARE * height, h)
    params["free_parameter"] = ("p_mm: the wall's thickness where nothing measured it (between the evidence, and "
                                + ("where the floor has turned into the wall)" if z_floor is not None else
                                   "at the floor, the wall running linearly to it below the evidence)"))
    arr = np.array(rows, dtype=np.float64)
    return ThicknessModel(arr[:, 0], arr[:, 1], arr[:, 2], params)


def _profile_rows(knots: list[tuple[float, float]], z_floor: float | None, floor: float | None, frame: VesselFrame,
                  curve: float, min_gap: float, h: float) -> list[tuple[float, float, float]] | None:
    """The model's knots (z, a, b): the evidence fixed (b = 0), the free thickness p (b = 1) in every gap.

    Without a measured floor p is the wall's at the bottom of E (pottery thickens towards its base);
    with one, the floor is held and meets the wall in a 45° fillet (or along a rounded bottom as far up
    as it faces down) whose top is p. Between two pieces of evidence at least ``min_gap`` apart, p is
    the wall's midway; above the highest, at the rim. None when no gap is left for p.
    """
    rows: list[tuple[float, float, float]] = []
    if z_floor is None:
        fixed = [(z, t) for z, t in knots if z > frame.z_bottom]
        if not fixed:
            return [(frame.z_low, 0.0, 1.0), (frame.z_top, 0.0, 1.0)]
        rows.append((frame.z_bottom, 0.0, 1.0))
    else:
        fixed = [(z_floor, floor)] + [(z, t) for z, t in knots if z > z_floor + 2.0 * h]
        if len(fixed) == 1:
            top = max(z_floor + max(floor, 2.0 * h), curve)
            return [(z_floor, floor, 0.0), (min(top, frame.z_top), 0.0, 1.0)]
    free = z_floor is None
    for i, (z, t) in enumerate(fixed):
        rows.append((z, t, 0.0))
        if i + 1 == len(fixed) or fixed[i + 1][0] - z < min_gap:
            continue
        z_next, t_next = fixed[i + 1]
        if i == 0 and z_floor is not None:
            top = max(z + max(abs(t - t_next), 2.0 * h), curve)  # the floor's fillet
            rows.append((min(top, z_next - 0.5 * min_gap), 0.0, 1.0))
        else:
            rows.append((0.5 * (z + z_next), 0.0, 1.0))
        free = True
    if frame.z_top - fixed[-1][0] >= min_gap:
        # Nothing measured the wall above the highest evidence (a lip's taper is no evidence): p up there too.
        rows.append((frame.z_top, 0.0, 1.0))
        free = True
    return rows if free else None


def rounded_bottom_top(surface, frame: VesselFrame, h: float) -> float:
    """How high E's outside still faces down (by more than :data:`DOWNWARD_DEG`), followed up from its bottom.

    The downward faces are followed up from the lowest while no gap wider than
    two cells opens between their heights (an everted rim's underside, higher
    up, is not the bottom's). The bottom itself for a flat base.
    """
    n = np.asarray(surface.face_normals, dtype=np.float64)
    z = np.asarray(surface.triangles_center, dtype=np.float64)[:, 2]
    zs = np.sort(z[(n[:, 2] <= -math.sin(math.radians(DOWNWARD_DEG))) & (z >= frame.z_bottom - 2.0 * h)])
    if len(zs) == 0:
        return frame.z_bottom
    gap = np.flatnonzero(np.diff(zs) > max(2.0 * h, 1.0))
    return float(max(zs[gap[0]] if len(gap) else zs[-1], frame.z_bottom))


def _at_knots(knots: list[tuple[float, float]], z: float, within: float) -> float | None:
    """The scanned thickness at height z (interpolated within a band, or at a knot within ``within``)."""
    if not knots:
        return None
    zs = np.array([k[0] for k in knots])
    ts = np.array([k[1] for k in knots])
    if zs.min() - within <= z <= zs.max() + within:
        # Between two bands the evidence says nothing: only inside one (or near a knot).
        near = np.abs(zs - z) <= within
        for a in range(0, len(zs) - 1):
            if zs[a] <= z <= zs[a + 1] and zs[a + 1] - zs[a] <= 0.3 * max(np.ptp(zs), 1.0) + within:
                return float(np.interp(z, zs, ts))
        if near.any():
            return float(ts[near][np.argmin(np.abs(zs[near] - z))])
    return None


def _contradicts(given: float, scanned: float, scale: float | None = None) -> bool:
    """Whether two values of one thing differ by more than the tolerance (relative to ``scale``, default ``scanned``)."""
    return abs(given - scanned) > max(CONTRADICTION_MM, CONTRADICTION_SHARE * (scanned if scale is None else scale))


def _merged(knots: list[tuple[float, float]], within: float) -> list[tuple[float, float]]:
    """Knots sorted by height, those closer than ``within`` averaged."""
    out: list[list[float]] = []
    for z, t in sorted(knots):
        if out and z - out[-1][0] < within:
            out[-1] = [0.5 * (out[-1][0] + z), 0.5 * (out[-1][1] + t)]
        else:
            out.append([z, t])
    return [(float(z), float(t)) for z, t in out]


#: Where a floor came from (the report's ``floor_source``).
PATCH = "scanned floor (I)"


def _floor(m: ThicknessMeasurements, patch: tuple[float, float] | None,
           frame: VesselFrame) -> tuple[float | None, str | None]:
    """The height of the floor's centre and where it came from; the sources checked against the vessel and
    each other (``patch``: I's floor, its height and thickness)."""
    room = frame.z_top - frame.z_under
    from_depth = from_base = None
    if m.inner_depth_mm is not None:
        from_depth = frame.z_top - m.inner_depth_mm
        if m.inner_depth_mm >= room:
            raise BadInputError(f"--inner-depth {m.inner_depth_mm:g} mm is deeper than the vessel: from its rim plane "
                                f"to its underside at the centre it is {room:.1f} mm")
    if m.base_mm is not None:
        from_base = frame.z_under + m.base_mm
        if m.base_mm >= room:
            raise BadInputError(f"--base-thickness {m.base_mm:g} mm puts the floor above the rim: from the underside "
                                f"at the centre to the rim plane it is {room:.1f} mm")
    if from_base is not None and from_depth is not None and _contradicts(from_base, from_depth, m.base_mm):
        raise BadInputError(f"--base-thickness {m.base_mm:g} mm and --inner-depth {m.inner_depth_mm:g} mm disagree: "
                            f"the depth puts the floor {from_depth - frame.z_under:.2f} mm above the underside at "
                            f"the centre")
    given = from_base if from_base is not None else from_depth
    if given is not None and patch is not None and _contradicts(given, patch[0], given - frame.z_under):
        what = "--base-thickness" if from_base is not None else "--inner-depth"
        raise BadInputError(f"{what} contradicts the scan: the scanned floor (I) lies {patch[0] - frame.z_under:.2f} "
                            f"mm above the underside at the centre, the measurement puts it at "
                            f"{given - frame.z_under:.2f} mm")
    if from_base is not None:
        return from_base, "base thickness (measured)"
    if from_depth is not None:
        return from_depth, "inner depth (measured)"
    if patch is not None:
        return patch[0], PATCH
    return None, None


def measurements_of(options: ReconstructOptions) -> ThicknessMeasurements:
    """The measurements a reconstruction's options hold."""
    return ThicknessMeasurements(options.base_thickness_mm, tuple(options.wall_thickness or ()), options.inner_depth_mm)


def model_for(options: ReconstructOptions, inputs, hull, h: float) -> ThicknessModel | None:
    """The model a reconstruction asked for: None for ``uniform`` (the paper's), else the fitted one."""
    if options.thickness_model_name == "uniform":
        return None
    return fit_thickness_model(inputs, hull, measurements_of(options), h)


def thickness_report(model: ThicknessModel | None, p: float, z_low: float, options: ReconstructOptions) -> dict:
    """The report's ``thickness_model``: the model, its evidence and parameters, the solved profile.

    Heights are above the vessel's lowest point (mm), like ``--wall-thickness``'s.
    """
    if model is None:
        return {"model": "uniform", "k_mm": float(p)}
    return {"model": "fitted", "p_mm": float(p), **model.parameters,
            "measurements": measurements_of(options).to_dict(), "profile": model.profile(p, z_low)}


def wall_profile(points: np.ndarray, thickness: np.ndarray, z_low: float, bands: int = 10) -> list[dict]:
    """Min / median / max wall thickness per height band of the reconstructed inner surface.

    Parameters
    ----------
    points : (n, 3) float
        Vertices of the output's inner surface (mm, +z up).
    thickness : (n,) float
        Their distance to E.
    z_low : float
        The vessel's lowest point: band heights are above it.
    """
    if len(points) == 0:
        return []
    z = np.asarray(points, dtype=np.float64)[:, 2]
    edges = np.linspace(float(z.min()), float(z.max()), bands + 1)
    which = np.clip(np.searchsorted(edges, z, side="right") - 1, 0, bands - 1)
    out = []
    for b in range(bands):
        t = thickness[which == b]
        if len(t) == 0:
            continue
        out.append({"from_mm": float(edges[b] - z_low), "to_mm": float(edges[b + 1] - z_low), "points": int(len(t)),
                    "min_mm": float(t.min()), "median_mm": float(np.median(t)), "max_mm": float(t.max())})
    return out
