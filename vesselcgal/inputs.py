"""The three input meshes of the method (paper §II-A), checked and analysed once.

S: the outer shell, open at the mouth. I: known inner patches (optional),
normals into the cavity. E: the exterior used for the displacement (S without
solid parts), defaulting to S.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from dataclasses import replace

import numpy as np
import trimesh
from scipy.spatial import cKDTree

from .errors import BadInputError
from .io import without_unreferenced_vertices
from .memo import cached_value
from .proxy import (
    closed_surface_proxy,
    open_surface_proxy,
    PROXY_MAX_EDGE_CELLS,
    sub_mesh,
    without_long_edges,
    worth_a_proxy,
)
from .repair import clean_inner_patches
from .surface import Surface
from .topology import (
    boundary_loops,
    capped,
    caps_close_manifold,
    edge_topology,
    fan_hull_manifold,
    fan_hull_volume,
    label_members,
    match_loops,
    mesh_topology,
)
from .volume import signed_volume, to_manifold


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
    #: What was changed about the inputs, in words, for the report.
    cleaning: tuple = ()
    #: S was tested by CGAL's exact test (and repaired): no two of its faces cross.
    shell_crossing_free: bool = False
    #: Each local repair of crossing faces: (mesh name, crossing faces, largest displacement in mm,
    #: its regions as dicts, :meth:`vesselcgal.repair.RepairedRegion.to_dict`).
    repairs: tuple = ()

    @property
    def opening_min_height(self) -> float:
        """Lowest z of S's openings: the brim-full fill plane."""
        return float(min(self.shell.vertices[l][:, 2].min() for l in self.shell_loops))


@dataclass(frozen=True)
class CappedSurfaces:
    """The closed surfaces derived from S and E, built once per reconstruction.

    The feasibility check, the first guess of k and the engine all read these.

    Attributes
    ----------
    cap_method : {"fan", "cgal"}
        How holes were closed (see :func:`vesselcgal.topology.capped`).
    shell_hull : trimesh.Trimesh
        S with its openings closed: the solid the vessel occupies when full.
    shell_solid : manifold3d.Manifold
        The same solid for manifold3d's booleans (a property: converted on
        first use, which the CGAL engine makes only when its corefinement refuses).
    shell_hull_mm3 : float
        Its volume.
    exterior_hull : trimesh.Trimesh
        E with every hole closed: bounds B_inner.
    exterior_hull_mm3 : float
        Its volume.
    opening_caps : trimesh.Trimesh
        The caps of S's openings (the mouth disks).
    distance_surface : trimesh.Trimesh
        E plus the caps of its non-opening holes: the surface D_E measures to.
    fan_hull_mm3 : (float, float)
        The shell's and E's hull volumes with fan caps, whatever ``cap_method``:
        the first guess of k reads these (see :func:`vesselcgal.solver.first_guess`).
    """

    cap_method: str
    shell_hull: trimesh.Trimesh
    shell_hull_mm3: float
    exterior_hull: trimesh.Trimesh
    exterior_hull_mm3: float
    opening_caps: trimesh.Trimesh
    distance_surface: trimesh.Trimesh
    fan_hull_mm3: tuple
    #: Per face of ``shell_hull`` / ``exterior_hull``: 0 for S's / E's own faces, 1 for the cap of a
    #: hole left by a removed solid part, 2 for an opening's cap (what the field proxies keep apart).
    shell_hull_groups: np.ndarray = None
    exterior_hull_groups: np.ndarray = None
    #: One :class:`vesselcgal.surface.Surface` per mesh above, built on first use (see :meth:`surface`).
    _surfaces: dict = field(default_factory=dict, init=False, repr=False, compare=False)
    #: Field proxies by (surface, tolerance), and the spacing they were last asked for (see :meth:`field_surface`).
    _proxies: dict = field(default_factory=dict, init=False, repr=False, compare=False)
    #: The manifold3d solid of ``shell_hull``, once made (see :attr:`shell_solid`).
    _solid: dict = field(default_factory=dict, init=False, repr=False, compare=False)

    @property
    def shell_solid(self):
        """``shell_hull`` as a ``manifold3d.Manifold``, converted once, on first use.

        Raises
        ------
        InvalidOutputError
            When manifold3d rejects the capped shell.
        """
        if "shell" not in self._solid:
            self._solid["shell"] = to_manifold(self.shell_hull, what="shell S with its openings capped")
        return self._solid["shell"]

    def surface(self, name: str):
        """The :class:`~vesselcgal.surface.Surface` of one of these meshes, shared by every stage and check.

        ``name``: ``"shell_hull"``, ``"exterior_hull"`` (closed), ``"opening_caps"`` or
        ``"distance_surface"`` (open). Its AABB tree and inside test are built once, on
        first use, however many stages query it.
        """
        if name not in self._surfaces:

            if name not in _SURFACE_CLOSED:
                raise KeyError(f"no capped surface named {name!r}; one of {sorted(_SURFACE_CLOSED)}")
            self._surfaces[name] = Surface(getattr(self, name), closed=_SURFACE_CLOSED[name])
        return self._surfaces[name]

    def field_surface(self, name: str, spacing: float | None = None):
        """The :class:`~vesselcgal.surface.Surface` the fields measure on a grid of ``spacing``.

        :meth:`field_proxy` where the surface is dense, else the exact :meth:`surface`.
        ``name``: ``"exterior_hull"``, ``"distance_surface"`` or ``"shell_hull"``.
        """
        proxy = self.field_proxy(name, spacing)
        return proxy if proxy is not None else self.surface(name)

    def field_proxy(self, name: str, spacing: float | None = None, *, make: bool = True):
        """The proxy :class:`~vesselcgal.surface.Surface` of a dense surface, or None (measure it exactly).

        ``name``: ``"exterior_hull"``, ``"distance_surface"``, ``"shell_hull"``,
        ``"shell"`` (S itself, open) or ``"exterior"`` (E itself, open). The proxy is the capped surface simplified
        within ``proxy.PROXY_TOLERANCE_CELLS * spacing``, a rough one smoothed first (see :mod:`vesselcgal.proxy`;
        its bound: :meth:`field_proxy_bound`),
        made once and shared by every stage; None for a surface too light to
        pay for one or that hardly simplifies. ``spacing=None``: the spacing the
        fields asked for last (None if they did not). ``make=False``: only a
        proxy whose capped surface was simplified already (else None).
        """

        if name not in _PROXY_SOURCE:
            raise KeyError(f"no field surface named {name!r}; one of {sorted(_PROXY_SOURCE)}")
        spacing = self._proxies.get("spacing") if spacing is None else float(spacing)
        source, kept_groups = _PROXY_SOURCE[name]
        if source == "shell_hull" and self._same_hulls():
            source = "exterior_hull"  # E is S: one proxy serves both
        mesh, groups = getattr(self, source), getattr(self, source + "_groups")
        if spacing is None or groups is None or not worth_a_proxy(mesh):
            return None
        if not make and ("made", source, spacing) not in self._proxies:
            return None
        self._proxies["spacing"] = spacing
        if ("made", source, spacing) not in self._proxies:
            self._proxies[("made", source, spacing)] = closed_surface_proxy(mesh, groups, spacing)
        made = self._proxies[("made", source, spacing)]
        if made is None:
            return None
        if ("surface", name, spacing) not in self._proxies:
            if kept_groups is None:
                # The closed proxy holds the inside tests: its long slivers are split (see proxy.py).
                part = without_long_edges(made.mesh, PROXY_MAX_EDGE_CELLS * spacing)
            else:
                part = sub_mesh(made.mesh, np.isin(made.groups, kept_groups))
            exact_faces = int(np.isin(groups, kept_groups).sum()) if kept_groups is not None else len(mesh.faces)
            self._proxies[("surface", name, spacing)] = (Surface(part, closed=kept_groups is None), exact_faces, made)
        return self._proxies[("surface", name, spacing)][0]

    def field_proxy_bound(self, name: str, spacing: float) -> float:
        """The bound (mm) of the proxy :meth:`field_proxy` gives for ``name`` (see
        :attr:`vesselcgal.proxy.Proxy.bound_mm`); 0 where the surface is measured exactly."""
        made = self._proxies.get(("surface", name, float(spacing)))
        return float(made[2].bound_mm) if made is not None else 0.0

    def inner_proxy(self, inner: trimesh.Trimesh, spacing: float) -> trimesh.Trimesh | None:
        """The proxy of I for the constraint fields (see :func:`vesselcgal.proxy.open_surface_proxy`), or None.

        Made once per spacing; None where I is light or hardly simplifies.
        """

        key = ("surface", "inner", float(spacing))
        if key not in self._proxies:
            proxy = open_surface_proxy(inner, float(spacing))
            self._proxies[key] = (Surface(proxy.mesh, closed=False), len(inner.faces), proxy) \
                if proxy is not None else None
        made = self._proxies[key]
        return made[0].mesh if made is not None else None

    def proxy_report(self) -> dict:
        """The field proxies made, for the report: their largest bound (mm), faces (exact, proxy) per surface
        and, where a rough surface was smoothed first, its largest vertex move (mm) per surface."""
        made = {key[1]: value for key, value in self._proxies.items()
                if isinstance(key, tuple) and key[0] == "surface" and value is not None}
        if not made:
            return {}
        out = {"bound_mm": max(proxy.bound_mm for _, _, proxy in made.values()),
               "faces": {name: [int(exact), int(len(surface.mesh.faces))]
                         for name, (surface, exact, _) in sorted(made.items())}}
        smoothed = {name: proxy.smoothed_mm for name, (_, _, proxy) in sorted(made.items()) if proxy.smoothed_mm > 0}
        if smoothed:
            out["smoothed_mm"] = smoothed
        return out

    @property
    def shell_hull_is_exterior_hull(self) -> bool:
        """Whether the capped shell and the capped exterior are one mesh (E defaults to S): one proxy serves both."""
        return self._same_hulls()

    def _same_hulls(self) -> bool:
        """Whether the capped shell and the capped exterior are one mesh (E defaults to S)."""
        if "same" not in self._proxies:
            a, b = self.shell_hull, self.exterior_hull
            self._proxies["same"] = (
                a.faces.shape == b.faces.shape and a.vertices.shape == b.vertices.shape
                and np.array_equal(self.shell_hull_groups, self.exterior_hull_groups)
                and np.array_equal(a.faces, b.faces) and np.array_equal(a.vertices, b.vertices))
        return self._proxies["same"]


#: The capped surfaces and whether each bounds a solid.
_SURFACE_CLOSED = {"shell_hull": True, "exterior_hull": True, "opening_caps": False, "distance_surface": False}
#: Field surfaces: the capped surface each is simplified from and the face groups it keeps (None: all, closed).
_PROXY_SOURCE = {"exterior_hull": ("exterior_hull", None), "distance_surface": ("exterior_hull", (0, 1)),
                 "shell_hull": ("shell_hull", None), "shell": ("shell_hull", (0,)),
                 "exterior": ("exterior_hull", (0,))}


def capped_surfaces(inputs: VesselInputs, cap_method: str = "fan") -> CappedSurfaces:
    """Cap S's openings and E's holes once (``cap_method`` "fan" or "cgal").

    Raises
    ------
    BadInputError
        When the capped shell is not a closed 2-manifold.
    """
    caps: dict = {}  # each loop triangulated once for the four capped surfaces

    def fan_volume(mesh: trimesh.Trimesh, loops: tuple) -> float:
        # Fan-capped volumes over every loop are kept on the mesh since the cleaning.
        if _all_loops(mesh, loops):
            return fan_hull_volume(mesh)
        return float(signed_volume(capped(mesh, list(loops))[0]))

    shell_hull, shell_owner = capped(inputs.shell, list(inputs.shell_loops), cap_method, caps)
    exterior_hull, exterior_owner = capped(inputs.exterior, list(inputs.exterior_loops), cap_method, caps)
    holes = [l for l, is_open in zip(inputs.exterior_loops, inputs.exterior_opening) if not is_open]
    opening = np.asarray(inputs.exterior_opening, dtype=bool)
    shell_groups = np.r_[np.zeros(len(inputs.shell.faces), dtype=np.int8), np.full(len(shell_owner), 2, dtype=np.int8)]
    exterior_groups = np.r_[np.zeros(len(inputs.exterior.faces), dtype=np.int8),
                            np.where(opening[exterior_owner], 2, 1).astype(np.int8) if len(exterior_owner) else []]
    fan = fan_volume(inputs.shell, inputs.shell_loops), fan_volume(inputs.exterior, inputs.exterior_loops)
    if cap_method == "fan":
        shell_mm3, exterior_mm3 = fan
    else:
        shell_mm3, exterior_mm3 = float(signed_volume(shell_hull)), float(signed_volume(exterior_hull))
    surfaces = CappedSurfaces(
        cap_method=cap_method,
        shell_hull=shell_hull,
        shell_hull_mm3=shell_mm3,
        exterior_hull=exterior_hull,
        exterior_hull_mm3=exterior_mm3,
        opening_caps=_cap_faces(shell_hull, len(inputs.shell.faces)),
        distance_surface=capped(inputs.exterior, holes, cap_method, caps)[0],
        fan_hull_mm3=fan,
        shell_hull_groups=shell_groups,
        exterior_hull_groups=exterior_groups.astype(np.int8),
    )
    # manifold3d converts the hull when a boolean needs it (see CappedSurfaces.shell_solid); the edge
    # tests prove nearly every hull valid without that, the others are converted now, so that a hull
    # manifold3d refuses is still refused here.
    if not (fan_hull_manifold(inputs.shell, shell_hull) and caps_close_manifold(inputs.shell, shell_hull)):
        surfaces._solid["shell"] = to_manifold(shell_hull, what="shell S with its openings capped")
    return surfaces


def _cap_faces(hull: trimesh.Trimesh, n_mesh_faces: int) -> trimesh.Trimesh:
    """``cap_faces_mesh`` of the mesh whose ``capped`` hull this is: the faces after the mesh's own, on the vertices they use."""

    return trimesh.Trimesh(*without_unreferenced_vertices(np.asarray(hull.vertices), np.asarray(hull.faces)[n_mesh_faces:]),
                           process=False)


def _all_loops(mesh: trimesh.Trimesh, loops) -> bool:
    """Whether ``loops`` are ``boundary_loops(mesh)`` (whose fan-capped volume the mesh keeps)."""
    try:
        own = boundary_loops(mesh)
    except BadInputError:
        return False
    return len(own) == len(loops) and all(np.array_equal(a, b) for a, b in zip(own, loops))


def _named_loops(mesh: trimesh.Trimesh, what: str) -> list:
    try:
        return boundary_loops(mesh)
    except BadInputError as exc:
        raise BadInputError(f"{what}: {exc}") from None


def _rows_found(points: np.ndarray, pool: np.ndarray) -> np.ndarray:
    """(n,) bool: which rows of ``points`` (n, 3) are exactly rows of ``pool`` (m, 3), by hashing the coordinates.

    True is certain (each match is checked coordinate by coordinate); False
    may also mean two rows of ``pool`` share a hash, which only costs the
    caller its exact fallback.
    """
    def hashes(rows: np.ndarray) -> np.ndarray:
        bits = (np.asarray(rows, dtype=np.float64) + 0.0).view(np.uint64)  # + 0.0: -0.0 and 0.0 alike
        h = np.zeros(len(bits), dtype=np.uint64)
        for c in range(3):  # a multiply and an xor-shift per coordinate: mirrored points do not collide
            h ^= bits[:, c]
            h *= np.uint64(0x9E3779B97F4A7C15)
            h ^= h >> np.uint64(31)
        return h

    points = np.asarray(points, dtype=np.float64)
    pool = np.asarray(pool, dtype=np.float64)
    if len(pool) == 0:
        return np.zeros(len(points), dtype=bool)
    pool_hash = hashes(pool)
    order = np.argsort(pool_hash)
    at = np.minimum(np.searchsorted(pool_hash[order], hashes(points)), len(pool) - 1)
    return np.all(pool[order[at]] == points, axis=1)


def _farthest_from_points(points: np.ndarray, pool: np.ndarray, limit: float) -> float:
    """The largest distance from a row of ``points`` to its nearest row of ``pool``, exact when above ``limit``.

    The tree holds only the rows of ``pool`` within ``limit`` of the points' bounding box: every
    distance up to ``limit`` is the same as to all of ``pool``, and a larger one is measured again
    on all of it (a dense S: a million vertices in a tree, for the few of E that are not S's).
    """

    lo, hi = points.min(axis=0) - limit, points.max(axis=0) + limit
    near = pool[np.all((pool >= lo) & (pool <= hi), axis=1)]
    d = cKDTree(near).query(points)[0] if len(near) else np.full(len(points), np.inf)
    if np.max(d) > limit:
        d = cKDTree(pool).query(points)[0]
    return float(np.max(d))


def _triangles_of(mesh: trimesh.Trimesh, other: trimesh.Trimesh) -> bool:
    """Whether every triangle of ``mesh`` was found to be one of ``other``'s (so every vertex, all
    being used, is one of its vertices), as the self-intersection check recorded; False if unknown."""

    found = cached_value(mesh, "triangles_also_in")
    return found is not None and found[0] is other and bool(np.all(found[1]))


def triangles_all_of(mesh: trimesh.Trimesh, other: trimesh.Trimesh) -> bool:
    """Whether every triangle of ``mesh`` is known to be a distinct one of ``other``'s (so ``mesh`` crosses
    itself nowhere ``other`` does not, and is a polygon mesh where ``other`` is)."""
    if not _triangles_of(mesh, other):
        return False
    found = cached_value(mesh, "triangles_also_in")
    seen = np.zeros(len(other.faces), dtype=bool)
    seen[found[2]] = True
    return int(np.count_nonzero(seen)) == len(found[2])


def _check_fan_hull(mesh: trimesh.Trimesh, hull: trimesh.Trimesh, what: str) -> None:
    """Raise as ``to_manifold(hull)`` would, for ``hull`` the mesh with every loop fan-capped.

    The edge test of :func:`vesselcgal.topology.fan_hull_manifold` proves most
    hulls valid without the conversion (over a second for a 2 M-face scan);
    the others go through manifold3d, whose status names the problem.
    """
    if not fan_hull_manifold(mesh, hull):
        to_manifold(hull, what=what)


def prepare_inputs(shell: trimesh.Trimesh, inner: trimesh.Trimesh | None, exterior: trimesh.Trimesh | None,
                   *, orient: bool = True) -> VesselInputs:
    """Check S, I, E and find their openings.

    ``orient=False`` leaves I's patches as they are wound: the caller orients
    them with :func:`orient_inner` on the surfaces it builds anyway.

    Raises
    ------
    BadInputError
        S without an opening, S whose capped hull is not a closed 2-manifold,
        E not lying on S, I with no faces.
    """
    shell_loops = _named_loops(shell, "shell S")
    if not shell_loops:
        raise BadInputError(
            "shell S has no opening (it is closed): give the outer shell open at the mouth, "
            "or measure a closed scan with `vesselcgal capacity`"
        )
    hull = capped(shell, shell_loops)[0]
    _check_fan_hull(shell, hull, "shell S with its openings capped")
    if fan_hull_volume(shell) <= 0:  # signed_volume(hull), kept on S
        raise BadInputError("shell S is inside out (its normals point inwards); flip its faces")
    if exterior is None:
        exterior = shell
    ext_loops = _named_loops(exterior, "exterior E")
    tol = 1e-6 * float(np.linalg.norm(shell.extents))
    if not (exterior is shell or _triangles_of(exterior, shell)):
        # The vertices of E that are not S's (after separate repairs of a crossing scan, a few) must lie
        # near S's: only they are measured (the others are 0 away).
        missing = ~_rows_found(exterior.vertices, shell.vertices)
        if missing.any():
            limit = 1e-3 * float(np.linalg.norm(shell.extents))
            far = _farthest_from_points(np.asarray(exterior.vertices)[missing], np.asarray(shell.vertices), limit)
            if far > limit:
                raise BadInputError(
                    f"exterior E does not lie on shell S (a vertex of E is {far:.3g} mm from S's vertices); "
                    "E must be S with solid parts removed"
                )
    opening = match_loops(ext_loops, exterior.vertices, shell_loops, shell.vertices, max(tol, 1e-6))
    if not any(opening):
        raise BadInputError("exterior E keeps none of S's openings: E must stay open at the mouth")
    _check_fan_hull(exterior, capped(exterior, ext_loops)[0], "exterior E with its holes capped")
    cleaning: list[str] = []
    if inner is not None and len(inner.faces) == 0:
        inner = None
    if inner is not None:

        inner = clean_inner_patches(inner, cleaning)
        if orient:
            # The vote measures to the wall surface D_E uses: E and the caps of its
            # non-opening holes, never the mouth caps (I lies right below them).

            holes = [l for l, is_open in zip(ext_loops, opening) if not is_open]
            inner = orient_inner_patches(inner, Surface(capped(exterior, holes)[0], closed=False),
                                         Surface(hull, closed=True), _vote_step(shell), cleaning)
    return VesselInputs(shell, inner, exterior, tuple(shell_loops), tuple(ext_loops), tuple(opening), cleaning=tuple(cleaning))


#: Most vertices / faces of I (per patch) that the inside test and the orientation vote query.
VOTE_SAMPLES = 20000


def _spread(n: int, most: int = VOTE_SAMPLES) -> np.ndarray:
    """Indices of at most ``most`` of ``n`` items, evenly spread (all of them when n <= most)."""
    return np.arange(n) if n <= most else np.linspace(0, n - 1, most).astype(np.int64)


def _vote_step(shell: trimesh.Trimesh) -> float:
    """How far the orientation vote moves along a face's normal: 1e-3 of S's bounding-box diagonal."""
    return 1e-3 * float(np.linalg.norm(shell.extents))


def orient_inner(inputs: VesselInputs, hull: CappedSurfaces, spacing: float | None = None) -> tuple[VesselInputs, list[str]]:
    """``inputs`` with I's patches oriented into the cavity (see :func:`orient_inner_patches`), and what changed.

    The tests measure the surfaces the fields measure (``hull.field_surface``
    for a grid of ``spacing``: a dense scan's proxies, far below a cell off, or
    the exact surfaces), so their trees are built once for both: D_E's surface
    for the vote and E's capped hull, which holds the cavity and so I, for the
    inside test (B_inner's test: S's hull would be a tree for this test alone).

    Raises
    ------
    BadInputError
        When I lies outside the shell.
    """

    if inputs.inner is None:
        return inputs, []
    cleaning: list[str] = []
    exterior_hull = hull.field_surface("exterior_hull", spacing)
    bound = hull.field_proxy_bound("exterior_hull", spacing) if spacing is not None else 0.0
    inner = orient_inner_patches(inputs.inner, hull.field_surface("distance_surface", spacing), exterior_hull,
                                 _vote_step(inputs.shell), cleaning, bound=bound)
    return replace(inputs, inner=inner, cleaning=tuple(inputs.cleaning) + tuple(cleaning)), cleaning


def orient_inner_patches(inner: trimesh.Trimesh, wall, shell_hull, step: float, cleaning: list[str], *,
                         bound: float = 0.0) -> trimesh.Trimesh:
    """I with every connected patch's normals pointing into the cavity.

    A face whose normal points into the cavity moves away from the wall when
    followed along its normal: its distance to E grows. Each patch is made
    consistently wound, then flipped when most of its area votes otherwise;
    flips are recorded in ``cleaning``.

    Parameters
    ----------
    inner : trimesh.Trimesh
        I, cleaned.
    wall, shell_hull : vesselcgal.surface.Surface
        The surface D_E measures to (E and the caps of its non-opening holes,
        never the mouth caps: I lies right below them) and a closed surface
        holding the cavity (the capped shell, or E capped).
    step : float
        How far (mm) a face centre moves along its normal for its vote.
    bound : float
        How far ``shell_hull`` may lie from the exact hull (a field proxy's bound, mm): a vertex outside it
        by no more counts as inside (I meets S at the mouth, where a rough proxy's rim moved).

    Raises
    ------
    BadInputError
        When I lies outside the shell (e.g. wrong units or a misplaced file).
    """

    # Evenly spread samples decide both tests as well as every vertex and face would,
    # at a fixed cost on a dense scan's I (light inputs are sampled whole).
    samples = inner.vertices[_spread(len(inner.vertices))]
    inside = shell_hull.inside(samples)
    if bound > 0 and not inside.all():
        inside[~inside] = shell_hull.distances(samples[~inside]) <= bound
    if inside.mean() < 0.9:
        raise BadInputError(
            f"inner I is not inside the shell S: {100 * (1 - inside.mean()):.0f}% of its vertices lie outside "
            "(are I and S in the same units and frame?)"
        )
    # The patches of trimesh's face_adjacency (faces sharing an edge of exactly two faces).
    n_patches, labels = mesh_topology(inner).face_components
    faces = np.asarray(inner.faces).copy()
    flipped_patches = 0
    for sel in label_members(labels, n_patches):
        patch = trimesh.Trimesh(inner.vertices, faces[sel], process=False)
        if not edge_topology(patch.faces).winding_consistent:  # else trimesh's fix_winding does nothing
            trimesh.repair.fix_winding(patch)
            faces[sel] = patch.faces
        votes = _spread(len(sel))
        c = patch.triangles_center[votes]
        n = patch.face_normals[votes]
        d0 = wall.distances(c)
        d1 = wall.distances(c + step * n)
        vote = float(np.sum(np.sign(d1 - d0) * patch.area_faces[votes]))
        if vote < 0:
            faces[sel] = faces[sel][:, ::-1]
            flipped_patches += 1
    if flipped_patches:
        cleaning.append(f"flipped {flipped_patches} of {n_patches} inner patches whose normals pointed out of the cavity")
    return trimesh.Trimesh(inner.vertices, faces, process=False)
