"""Tests of vesselcgal.capacity on analytic shapes built with manifold3d."""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import numpy as np
import pytest
import trimesh

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import manifold3d  # noqa: E402

from vesselcgal import capacity as cap  # noqa: E402
from vesselcgal.errors import BadInputError  # noqa: E402
from vesselcgal.volume import from_manifold  # noqa: E402

M = manifold3d.Manifold
SEG = 256
R_OUT, R_IN, H, FLOOR = 40.0, 35.0, 100.0, 5.0


def polygon_area(r: float, n: int = SEG) -> float:
    """Area of the regular n-gon inscribed in a circle of radius r (manifold's cylinder)."""
    return 0.5 * n * r * r * math.sin(2 * math.pi / n)


A_IN = polygon_area(R_IN)


def cup_manifold() -> manifold3d.Manifold:
    outer = M.cylinder(H, R_OUT, circular_segments=SEG)
    inner = M.cylinder(H, R_IN, circular_segments=SEG).translate((0, 0, FLOOR))
    return outer - inner


def box(lo, hi) -> manifold3d.Manifold:
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    return M.cube(tuple(hi - lo)).translate(tuple(lo))


@pytest.fixture(scope="module")
def cup() -> trimesh.Trimesh:
    return from_manifold(cup_manifold())


@pytest.fixture(scope="module")
def cup_result(cup):
    return cap.measure_capacity(cup)


# --------------------------------------------------------------------------- #
def test_cylinder_cup_capacity(cup_result):
    r = cup_result
    exact_ml = math.pi * R_IN**2 * (H - FLOOR) / 1000.0
    assert r.capacity_ml == pytest.approx(exact_ml, rel=1e-3)
    assert r.capacity_ml == pytest.approx(A_IN * (H - FLOOR) / 1000.0, rel=1e-8)
    # a flat rim is found exactly (the spill level is snapped to a vertex height)
    assert r.fill_plane_height_mm == pytest.approx(H, abs=1e-9)
    assert r.floor_height_mm == pytest.approx(FLOOR, abs=1e-9)
    assert r.inner_height_mm == pytest.approx(H - FLOOR, abs=1e-4 * H)


def test_cylinder_cup_levels(cup_result):
    fracs = [f for f, _, _ in cup_result.levels]
    assert fracs == [0.25, 0.5, 0.75, 1.0]
    for f, h, ml in cup_result.levels:
        assert h == pytest.approx(FLOOR + f * (H - FLOOR), abs=1e-4 * H)
        assert ml == pytest.approx(math.pi * R_IN**2 * f * (H - FLOOR) / 1000.0, rel=1e-3)


def test_cylinder_cup_curve_monotone_and_linear(cup_result):
    h, ml = cup_result.curve_heights_mm, cup_result.curve_ml
    assert len(h) == 64 and len(ml) == 64
    assert np.all(np.diff(h) > 0)
    assert np.all(np.diff(ml) >= 0)
    assert h[0] == pytest.approx(FLOOR) and ml[0] == pytest.approx(0.0, abs=1e-9)
    assert ml[-1] == pytest.approx(cup_result.capacity_ml, rel=1e-12)
    expected = A_IN * (h - FLOOR) / 1000.0
    np.testing.assert_allclose(ml, expected, rtol=0, atol=1e-6 * ml[-1])


def test_to_dict_and_csv(cup_result, tmp_path):
    d = cup_result.to_dict()
    json.dumps(d)  # JSON-ready
    assert set(d) == {
        "capacity_ml",
        "fill_plane_height_mm",
        "floor_height_mm",
        "inner_height_mm",
        "levels",
        "filling_curve",
    }
    assert d["levels"][1] == {
        "fraction": 0.5,
        "height_mm": pytest.approx(cup_result.levels[1][1]),
        "ml": pytest.approx(cup_result.levels[1][2]),
    }
    assert len(d["filling_curve"]) == 64 and len(d["filling_curve"][0]) == 2
    path = cup_result.write_curve_csv(tmp_path / "curve.csv")
    rows = path.read_text().strip().splitlines()
    assert rows[0] == "height_mm,volume_ml"
    assert len(rows) == 65
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    np.testing.assert_allclose(data[:, 1], cup_result.curve_ml, atol=1e-5)


def test_public_helpers_on_cup(cup):
    vessel = cap.prepare_vessel(cup)
    assert cap.spill_height(vessel) == pytest.approx(H, abs=1e-4 * H)
    assert cap.floor_height(vessel, H) == pytest.approx(FLOOR)
    assert cap.capacity_at(vessel, 50.0) == pytest.approx(A_IN * 45.0 / 1000.0, rel=1e-9)
    assert cap.capacity_at(vessel, 3.0) == 0.0  # below the floor
    assert cap.capacity_at(vessel, -10.0) == 0.0  # below the vessel
    with pytest.raises(BadInputError, match="above the top"):
        cap.capacity_at(vessel, 150.0)
    liquid = cap.liquid_below(cup, 50.0)  # a plain trimesh works too
    assert liquid.volume() == pytest.approx(A_IN * 45.0, rel=1e-9)
    assert liquid.bounding_box()[5] == pytest.approx(50.0)
    assert cap.liquid_below(vessel, 120.0).is_empty()
    # known fill height skips the search
    assert cap.spill_height(vessel, 80.0) == 80.0
    h, ml = cap.filling_curve(vessel, n=50, fill_height=80.0)
    assert len(h) == 50 and h[-1] == 80.0 and ml[-1] == pytest.approx(A_IN * 75.0 / 1000.0)
    r = cap.measure_capacity(vessel, fill_height_mm=80.0, levels=(0.0, 0.5), n_curve=50)
    assert r.levels[0][2] == 0.0
    assert r.levels[1][1] == pytest.approx(42.5)
    assert r.capacity_ml == pytest.approx(A_IN * 75.0 / 1000.0, rel=1e-9)


# --------------------------------------------------------------------------- #
def test_notched_rim_spill_height():
    notch_z = 80.0
    notched = cup_manifold() - box((30, -10, notch_z), (50, 10, 110))
    r = cap.measure_capacity(from_manifold(notched), n_curve=50)
    assert r.fill_plane_height_mm == pytest.approx(notch_z, abs=1e-9)
    assert r.capacity_ml == pytest.approx(A_IN * (notch_z - FLOOR) / 1000.0, rel=1e-3)


def test_slanted_rim_spill_height():
    # rim cut by the plane z = 90 + 0.1 x: the lowest point of the wall top
    # crossed by the liquid is the inner rim at x = -R_IN: z = 86.5
    n = np.array([-0.1, 0.0, 1.0])
    off = 90.0 / np.linalg.norm(n)
    slanted = cup_manifold().trim_by_plane(tuple(-n / np.linalg.norm(n)), -off)
    expected = 90.0 - 0.1 * R_IN
    h = cap.spill_height(from_manifold(slanted))
    assert h == pytest.approx(expected, abs=1e-6)
    assert cap.capacity_at(from_manifold(slanted), h) == pytest.approx(
        A_IN * (expected - FLOOR) / 1000.0, rel=1e-3
    )


def test_mug_with_handle_same_capacity(cup_result):
    # torus in the xz plane beside the cup, the part inside the wall removed
    ring = manifold3d.CrossSection.circle(5.0, 64).translate((22.0, 0.0))
    torus = M.revolve(ring, 128).rotate((90.0, 0.0, 0.0)).translate((R_OUT + 5.0, 0.0, 50.0))
    handle = torus.trim_by_plane((1.0, 0.0, 0.0), R_OUT - 2.0)
    mug = cup_manifold() + handle
    assert len(mug.decompose()) == 1
    assert mug.genus() == 1
    r = cap.measure_capacity(from_manifold(mug), n_curve=50)
    assert r.capacity_ml == pytest.approx(cup_result.capacity_ml, rel=1e-6)
    assert r.fill_plane_height_mm == pytest.approx(H, abs=1e-4 * H)
    assert r.floor_height_mm == pytest.approx(FLOOR)


def test_two_openings_lowest_wins():
    hole_z = 60.0
    holed = cup_manifold() - box((30, -3, hole_z), (45, 3, hole_z + 6))
    mesh = from_manifold(holed)
    r = cap.measure_capacity(mesh, n_curve=50)
    assert r.fill_plane_height_mm == pytest.approx(hole_z, abs=1e-9)
    assert r.capacity_ml == pytest.approx(A_IN * (hole_z - FLOOR) / 1000.0, rel=1e-3)
    assert r.capacity_ml == pytest.approx(cap.capacity_at(mesh, hole_z), rel=1e-7)
    # above the hole the liquid runs out
    assert cap.capacity_at(mesh, hole_z + 1.0) == 0.0


def test_several_pockets():
    # a block with two wells open at the top; a sealed void must not count
    block = box((0, 0, 0), (100, 40, 50))
    wells = box((5, 5, 10), (45, 35, 60)) + box((55, 5, 20), (95, 35, 60))
    void = box((10, 10, 2), (20, 20, 8))
    solid = block - wells - void
    mesh = from_manifold(solid)
    liquid = cap.liquid_below(mesh, 30.0)
    assert len(liquid.decompose()) == 2
    assert liquid.volume() == pytest.approx(40 * 30 * 20 + 40 * 30 * 10, rel=1e-9)
    r = cap.measure_capacity(mesh, n_curve=50)
    assert r.fill_plane_height_mm == pytest.approx(50.0, abs=1e-9)
    assert r.capacity_ml == pytest.approx((40 * 30 * 40 + 40 * 30 * 30) / 1000.0, rel=1e-6)
    assert r.floor_height_mm == pytest.approx(10.0)
    assert np.all(np.diff(r.curve_ml) >= 0)


def test_loose_bodies(cup_result):
    # a separate ball immersed in the liquid displaces it; one outside does not matter
    ball = M.sphere(10.0, 64)
    inside = cup_manifold() + ball.translate((0, 0, 30))
    outside = cup_manifold() + ball.translate((80, 0, 30))
    assert len(inside.decompose()) == 2
    r_in = cap.measure_capacity(inside, n_curve=50)
    assert r_in.capacity_ml == pytest.approx(cup_result.capacity_ml - ball.volume() / 1000.0, rel=1e-8)
    assert cap.capacity_at(inside, 30.0) == pytest.approx(
        (A_IN * 25.0 - ball.volume() / 2) / 1000.0, rel=1e-8
    )
    assert np.all(np.diff(r_in.curve_ml) >= 0)
    r_out = cap.measure_capacity(outside, n_curve=50)
    assert r_out.capacity_ml == pytest.approx(cup_result.capacity_ml, rel=1e-8)


# --------------------------------------------------------------------------- #
@pytest.mark.parametrize("up", ["+z", "-z", "+x", "-x", "+y", "-y"])
def test_up_axis_rotation_is_proper(up):
    rot = cap.up_axis_rotation(up)
    axis = {"x": 0, "y": 1, "z": 2}[up[1]]
    v = np.zeros(3)
    v[axis] = 1.0 if up[0] == "+" else -1.0
    np.testing.assert_allclose(rot @ v, [0, 0, 1], atol=1e-15)
    assert np.linalg.det(rot) == pytest.approx(1.0)
    np.testing.assert_allclose(rot @ rot.T, np.eye(3), atol=1e-15)


def test_rotated_cup_same_capacity(cup, cup_result):
    rot = cap.up_axis_rotation("+y")
    tf = np.eye(4)
    tf[:3, :3] = rot.T  # sends +z to +y: the cup now opens towards +y
    lying = cup.copy()
    lying.apply_transform(tf)
    assert lying.bounds[1, 1] == pytest.approx(H)
    upright = cap.to_z_up(lying, "+y")
    np.testing.assert_allclose(upright.bounds, cup.bounds, atol=1e-9)
    assert lying.bounds[1, 1] == pytest.approx(H)  # input untouched
    r = cap.measure_capacity(upright, n_curve=50)
    assert r.capacity_ml == pytest.approx(cup_result.capacity_ml, rel=1e-9)
    # lying on its side, it holds (almost) nothing compared to upright
    with pytest.raises(BadInputError):
        cap.to_z_up(lying, "sideways")


# --------------------------------------------------------------------------- #
def test_open_mesh_rejected(cup):
    open_mesh = trimesh.Trimesh(cup.vertices, cup.faces[:-10], process=False)
    with pytest.raises(BadInputError, match="not watertight"):
        cap.measure_capacity(open_mesh)
    with pytest.raises(BadInputError, match="not watertight"):
        cap.liquid_below(open_mesh, 50.0)


def test_ball_and_plate_rejected():
    ball = from_manifold(M.sphere(30.0, 64))
    with pytest.raises(BadInputError, match="no cavity"):
        cap.spill_height(ball)
    with pytest.raises(BadInputError, match="no cavity"):
        cap.measure_capacity(ball)
    plate = from_manifold(box((-50, -50, 0), (50, 50, 3)))
    with pytest.raises(BadInputError, match="no cavity"):
        cap.measure_capacity(plate)


def test_bad_arguments(cup):
    for bad in ("z+", "up", "", 3):
        with pytest.raises(BadInputError, match=r"\+z, -z, \+x, -x, \+y, -y"):
            cap.up_axis_rotation(bad)
    with pytest.raises(BadInputError):
        cap.measure_capacity("not a mesh")
    with pytest.raises(BadInputError, match="outside"):
        cap.measure_capacity(cup, fill_height_mm=150.0)
    with pytest.raises(BadInputError, match="no liquid"):
        cap.measure_capacity(cup, fill_height_mm=2.0)  # below the floor
    with pytest.raises(BadInputError, match="fractions"):
        cap.measure_capacity(cup, fill_height_mm=50.0, levels=(0.5, 1.5))
    with pytest.raises(BadInputError, match="n_curve"):
        cap.measure_capacity(cup, fill_height_mm=50.0, n_curve=1)
    with pytest.raises(BadInputError, match="finite"):
        cap.capacity_at(cup, float("nan"))


def test_inverted_mesh_is_fixed(cup, cup_result):
    inv = cup.copy()
    inv.invert()
    assert inv.volume < 0
    r = cap.measure_capacity(inv, fill_height_mm=H, n_curve=50)
    assert r.capacity_ml == pytest.approx(cup_result.capacity_ml, rel=1e-9)


@pytest.mark.parametrize("name", ["mug_handle", "goblet_stem"])
def test_spill_hint_gives_the_searched_result_or_falls_back(name):
    from vesselcgal.data import build_vessel

    v = build_vessel(name)
    rim = float(min(v.shell.vertices[:, 2].max(), v.truth.vertices[:, 2].max()))
    searched = cap.measure_capacity(v.truth)
    vessel = cap.prepare_vessel(v.truth)
    # At the rim: verified with two cuts, the same level and volume as the search.
    assert cap._spill_at(vessel, searched.fill_plane_height_mm) is not None
    hinted = cap.measure_capacity(v.truth, spill_hint_mm=searched.fill_plane_height_mm)
    assert hinted.capacity_ml == searched.capacity_ml
    assert hinted.fill_plane_height_mm == searched.fill_plane_height_mm
    # Half-way up the liquid does not spill yet: the search goes on from there, to the same level.
    low = searched.floor_height_mm + 0.5 * searched.inner_height_mm
    level, _ = cap._spill_at(vessel, low)
    assert level == searched.fill_plane_height_mm
    assert cap.measure_capacity(v.truth, spill_hint_mm=low).capacity_ml == searched.capacity_ml
    # Below the floor nothing is held: the full search runs.
    assert cap._spill_at(vessel, searched.floor_height_mm - 1.0) is None
    assert rim >= searched.fill_plane_height_mm - 1e-9


def test_dense_vessels_cut_by_booleans_give_the_trimmed_capacity(monkeypatch):
    """A dense vessel's air is cut by booleans (box below the plane less the solid) instead of
    trims of the evaluated air: the same capacity, fill and curve; the hint and the search
    still give the same bits."""
    from vesselcgal.data import build_vessel

    truth = build_vessel("mug_handle").truth
    trimmed = cap.measure_capacity(truth, n_curve=20).to_dict()
    monkeypatch.setattr(cap, "BOOLEAN_CUTS_FROM_TRIANGLES", 0)
    vessel = cap.prepare_vessel(truth)
    searched = cap.measure_capacity(vessel, n_curve=20)
    cut = searched.to_dict()
    assert cut["capacity_ml"] == pytest.approx(trimmed["capacity_ml"], rel=1e-12)
    assert cut["fill_plane_height_mm"] == trimmed["fill_plane_height_mm"]
    assert np.allclose(np.asarray(cut["filling_curve"], float), np.asarray(trimmed["filling_curve"], float), rtol=1e-12)
    hinted = cap.measure_capacity(truth, n_curve=20, spill_hint_mm=searched.fill_plane_height_mm)
    assert hinted.capacity_ml == searched.capacity_ml


@pytest.mark.parametrize("levels", [1, 2])
@pytest.mark.parametrize("rim", ["slanted", "notched"])
def test_search_from_a_low_hint_on_the_surface_guess_is_the_search_by_cuts(monkeypatch, rim, levels):
    """From a hint below the spill level the bisection runs on a guess read off the surface: with one cavity
    from the floor of its piece of surface and one cut, else from the hint's pocket, checked by a cut. The same
    level, volume and curve as the bisection by cuts, with fewer cuts."""
    from shapes import split_faces

    if rim == "slanted":
        n = np.array([-0.1, 0.0, 1.0])
        solid = cup_manifold().trim_by_plane(tuple(-n / np.linalg.norm(n)), -90.0 / np.linalg.norm(n))
    else:
        solid = cup_manifold() - box((30, -10, 80.0), (50, 10, 110))
    mesh = split_faces(from_manifold(solid), levels)
    cuts = []
    pockets = cap._pockets
    monkeypatch.setattr(cap, "_pockets", lambda v, h: cuts.append(h) or pockets(v, h))
    guessed = cap.measure_capacity(mesh, spill_hint_mm=50.0)
    n_guessed = len(cuts)
    monkeypatch.setattr(cap, "_one_cavity_spill", lambda *a: None)
    cuts.clear()
    from_pocket = cap.measure_capacity(mesh.copy(), spill_hint_mm=50.0)
    n_from_pocket = len(cuts)
    surface_guess = cap._surface_guess
    monkeypatch.setattr(cap, "_surface_guess", lambda *a: None)
    cuts.clear()
    by_cuts = cap.measure_capacity(mesh.copy(), spill_hint_mm=50.0)
    assert json.dumps(guessed.to_dict()) == json.dumps(by_cuts.to_dict())
    assert json.dumps(from_pocket.to_dict()) == json.dumps(by_cuts.to_dict())
    assert n_guessed == 1 and n_from_pocket == 2 < len(cuts)
    # Its "not held" is right at every height (it is not checked by a cut); its "held" holds below the spill level.
    vessel = cap.prepare_vessel(mesh)
    h0 = float(vessel.vertex_z[np.searchsorted(vessel.vertex_z, 50.0 + vessel.z_eps, side="right") - 1])
    ref = max(pockets(vessel, h0), key=lambda p: p.volume())
    guess = surface_guess(vessel, ref, h0)
    top = guessed.fill_plane_height_mm
    for h in np.linspace(h0, vessel.z_max + 1.0, 40):
        if not guess(h):
            assert h > top and not cap._still_held(vessel, pockets(vessel, h), ref)
        elif h <= top:
            assert cap._still_held(vessel, pockets(vessel, h), ref)


@pytest.mark.parametrize("extra", ["immersed body", "second cavity"])
def test_a_slanted_cup_with_more_than_one_pocket_is_cut_at_the_hint(monkeypatch, extra):
    """More pieces of surface below the hint than the cavity's and the outside's (a body immersed in the
    liquid, a second cavity): the surface does not tell the one pocket, so the hint's pockets are cut; the
    same level, volume and curve as the search by cuts."""
    n = np.array([-0.1, 0.0, 1.0])
    solid = cup_manifold().trim_by_plane(tuple(-n / np.linalg.norm(n)), -90.0 / np.linalg.norm(n))
    if extra == "immersed body":
        solid = M.compose([solid, box((-5, -5, 20), (5, 5, 30))])
    else:
        solid = solid + (box((50, -10, 0), (70, 10, 60)) - box((54, -6, 4), (66, 6, 61)))
    mesh = from_manifold(solid)
    vessel = cap.prepare_vessel(mesh)
    h0 = float(vessel.vertex_z[np.searchsorted(vessel.vertex_z, 50.0 + vessel.z_eps, side="right") - 1])
    assert cap._SurfaceBelow.of(vessel, h0).one_cavity_floor() is None
    cuts = []
    pockets = cap._pockets
    monkeypatch.setattr(cap, "_pockets", lambda v, h: cuts.append(h) or pockets(v, h))
    hinted = cap.measure_capacity(mesh, spill_hint_mm=50.0)
    assert cuts[0] == h0
    monkeypatch.setattr(cap, "_surface_guess", lambda *a: None)
    by_cuts = cap.measure_capacity(mesh.copy(), spill_hint_mm=50.0)
    assert json.dumps(hinted.to_dict()) == json.dumps(by_cuts.to_dict())


def test_inverted_mesh_with_its_manifold_cached_is_fixed(cup, cup_result):
    """The orientation is read off the Manifold the checks kept on the mesh: inside-out is still fixed."""
    from vesselcgal.memo import cached_value
    from vesselcgal.volume import mesh_manifold

    inv = cup.copy()
    inv.invert()
    assert mesh_manifold(inv).volume() < 0 and cached_value(inv, "manifold") is not None
    r = cap.measure_capacity(inv, fill_height_mm=H, n_curve=50)
    assert r.capacity_ml == pytest.approx(cup_result.capacity_ml, rel=1e-9)
    mesh = cup.copy()
    mesh_manifold(mesh)
    assert json.dumps(cap.measure_capacity(mesh).to_dict()) == json.dumps(cap.measure_capacity(cup.copy()).to_dict())


@pytest.mark.parametrize("pits_n", [100, 0])
def test_cuts_split_like_decompose(monkeypatch, pits_n):
    """A rim top with 100 pits: cuts just below the rim leave over a hundred pieces; without pits,
    a few. Split by their own triangles, the capacity, fill height and curve are decompose()'s."""
    ring = (R_IN + R_OUT) / 2
    pits = [box((ring * math.cos(a) - 0.4, ring * math.sin(a) - 0.4, H - 0.5),
                (ring * math.cos(a) + 0.4, ring * math.sin(a) + 0.4, H + 1))
            for a in np.linspace(0, 2 * math.pi, pits_n, endpoint=False)]
    pitted = from_manifold(cup_manifold() - M.compose(pits)) if pits else from_manifold(cup_manifold())
    vessel = cap.prepare_vessel(pitted)
    cut = vessel.air.trim_by_plane((0.0, 0.0, -1.0), -(H - 0.2))
    assert len(cut.decompose()) == (pits_n + 2 if pits else 2)  # pits, cavity and outside air
    fast = cap.measure_capacity(pitted, n_curve=20).to_dict()
    monkeypatch.setattr(cap, "_BY_DECOMPOSE", True)
    slow = cap.measure_capacity(pitted, n_curve=20).to_dict()
    assert fast["capacity_ml"] == pytest.approx(slow["capacity_ml"], rel=1e-12)
    assert fast["fill_plane_height_mm"] == pytest.approx(slow["fill_plane_height_mm"], abs=1e-9)
    assert np.allclose(np.asarray(fast["filling_curve"], float), np.asarray(slow["filling_curve"], float), rtol=1e-12)
    monkeypatch.setattr(cap, "_BY_DECOMPOSE", False)
    got = cap._pockets(vessel, H - 0.2)
    assert len(got) == pits_n + 1  # the cavity and every pit


def test_many_pockets_composed_at_once_are_their_compose():
    """Many pockets (a ragged rim's dents each hold a drop) are made one manifold from their meshes at once:
    the solid ``Manifold.compose`` makes (the pockets' triangles, the same pieces, bounds and volume)."""
    pockets = [box((3 * i, 0, 0), (3 * i + 1 + 0.02 * i, 2, 1)) for i in range(40)]  # disjoint
    at_once, composed = cap._composed(pockets), M.compose(pockets)
    assert at_once.status() == manifold3d.Error.NoError
    assert at_once.num_tri() == sum(p.num_tri() for p in pockets) and len(at_once.decompose()) == len(pockets)
    assert at_once.volume() == pytest.approx(composed.volume(), rel=1e-12)
    np.testing.assert_array_equal(cap._bbox(at_once), cap._bbox(composed))
    assert cap._composed(pockets[:1]).volume() == pockets[0].volume()
