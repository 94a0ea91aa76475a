"""Scanner-density input: the same vessel with every triangle split gives the same result.

Midpoint subdivision keeps every surface exactly as it is and multiplies the
faces by four, as a denser scan of the same object would; k, the capacity and
the filling curve must not move (issue #16: within 0.05 %).
"""

import numpy as np
import pytest

import vesselcgal
from vesselcgal.checks import mesh_checks
from vesselcgal.data import build_vessel
from shapes import shuffled, split_faces


@pytest.fixture(scope="module")
def light_and_dense():
    v = build_vessel("mug_handle")
    target = v.info["material_volume_cm3"]
    out = {}
    for levels in (0, 1):
        s, i, e = (split_faces(m, levels) for m in (v.shell, v.inner, v.exterior))
        out[levels] = vesselcgal.reconstruct(s, i, e, target_volume_cm3=target, resolution=120)
        out[f"shell{levels}"] = s
    return out


def test_split_inputs_give_the_light_vessel(light_and_dense):
    light, dense = light_and_dense[0].report, light_and_dense[1].report
    assert light["valid"] and dense["valid"] and light["converged"] and dense["converged"]
    # The dense fields measured proxies of E's and S's hulls; the light ones the surfaces themselves.
    assert "field_proxies" not in light
    faces = dense["field_proxies"]["faces"]
    assert {"distance_surface", "exterior_hull"} <= set(faces)
    assert all(proxy < 0.5 * exact for exact, proxy in faces.values())
    assert dense["k_mm"] == pytest.approx(light["k_mm"], rel=5e-4)
    assert dense["capacity_ml"] == pytest.approx(light["capacity_ml"], rel=5e-4)
    for a, b in zip(light["capacity"]["levels"], dense["capacity"]["levels"]):
        assert b["ml"] == pytest.approx(a["ml"], rel=5e-4, abs=1e-3)
    # The dense output keeps the dense S's triangles as they are (all but those cut at the mouth).
    from vesselcgal._native_loader import load_native

    shell, mesh = light_and_dense["shell1"], light_and_dense[1].mesh
    kept = load_native().triangles_also_in(np.asarray(shell.vertices, float), np.asarray(shell.faces, np.int64),
                                           np.asarray(mesh.vertices, float), np.asarray(mesh.faces, np.int64))
    assert kept.mean() > 0.99


def test_a_shuffled_dense_vessel_gives_the_vessel_in_order(light_and_dense):
    """The same dense S, I, E with vertices and faces shuffled (as 3 of the 7 bundled scans come):
    put in a spatial order on loading (vesselcgal.io.in_spatial_order), the same vessel. Not the
    same bits: manifold3d simplifies the field proxies in another order (k 1.3e-5 apart at r = 120)."""
    v = build_vessel("mug_handle")
    rng = np.random.default_rng(11)
    s, i, e = (shuffled(split_faces(m, 1), rng) for m in (v.shell, v.inner, v.exterior))
    assert len(s.faces) > 100_000
    res = vesselcgal.reconstruct(s, i, e, target_volume_cm3=v.info["material_volume_cm3"], resolution=120)
    ordered = light_and_dense[1].report
    assert res.report["valid"] and res.report["converged"]
    assert res.report["k_mm"] == pytest.approx(ordered["k_mm"], rel=1e-4)
    assert res.report["capacity_ml"] == pytest.approx(ordered["capacity_ml"], rel=1e-4)
    # The output keeps the dense S's triangles (all but those cut at the mouth), wherever the file had them.
    from vesselcgal._native_loader import load_native

    kept = load_native().triangles_also_in(np.asarray(s.vertices, float), np.asarray(s.faces, np.int64),
                                           np.asarray(res.mesh.vertices, float), np.asarray(res.mesh.faces, np.int64))
    assert kept.mean() > 0.99


def test_output_check_skipping_known_clean_triangles_finds_what_a_full_check_finds():
    """Pairs of two triangles of a crossing-free S are skipped; every other pair is still tested."""
    import trimesh

    a = trimesh.creation.icosphere(3, 10.0)
    b = trimesh.creation.icosphere(3, 10.0)
    b.apply_translation([12.0, 0.0, 0.0])
    both = trimesh.util.concatenate([a, b])
    full = mesh_checks(both)["self_intersecting_faces"]
    masked = mesh_checks(both, known_clean=a)["self_intersecting_faces"]
    assert full > 0 and masked == full
    # When the known-clean mesh is the whole mesh nothing is left to test.
    assert mesh_checks(a, known_clean=a)["self_intersecting_faces"] == 0
    assert np.isfinite(full)


def _oriented_triangles(vertices, faces):
    """Each triangle as its corners from the smallest one on (orientation kept), sorted: order-free identity."""
    t = np.asarray(vertices)[np.asarray(faces)]
    out = []
    for tri in t.tolist():
        i = min(range(3), key=lambda j: tri[j])
        out.append(tuple(map(tuple, tri[i:] + tri[:i])))
    return sorted(out)


def test_local_corefinement_gives_the_triangles_of_whole_corefinement():
    """On a dense hull the difference is corefined near the cavity only; the result is the same triangle set."""
    from vesselcgal.engines import make_engine
    from vesselcgal.pipeline import check_inputs
    from vesselcgal._native_loader import load_native as native

    v = build_vessel("mug_handle")
    s, i, e = (split_faces(m, 2) for m in (v.shell, v.inner, v.exterior))
    c = check_inputs(s, i, e, target_volume_cm3=v.info["material_volume_cm3"], resolution=80)
    eng = make_engine("cgal", c.inputs, 80, c.hull)
    cavity = eng.build(4.5)._cavity
    hv, hf = eng._hull_arrays
    assert len(hf) >= 100_000  # the local path's size
    cv, cf = np.asarray(cavity.vertices, float), np.asarray(cavity.faces, np.int64)
    local = native().difference(hv, hf, cv, cf, None, True)
    whole = native().difference(hv, hf, cv, cf, None, False)
    assert len(local[1]) == len(whole[1]) and len(local[0]) == len(whole[0])
    assert _oriented_triangles(*local) == _oriented_triangles(*whole)
    # The sources it reports: copied vertices and faces are the hull's, exactly; whole meshes report none.
    lv, lf, v_src, f_src = native().difference(hv, hf, cv, cf, None, True, True)
    copied = v_src >= 0
    assert copied.sum() > 0.9 * len(lv) and np.array_equal(lv[copied], hv[v_src[copied]])
    kept = f_src >= 0
    assert kept.sum() > 0.9 * len(lf) and np.array_equal(v_src[lf[kept]], hf[f_src[kept]])
    assert [len(a) for a in native().difference(hv, hf, cv, cf, None, False, True)[2:]] == [0, 0]
    # The S triangles recorded on a corefined result are a subset of those found by coordinates.
    from vesselcgal.checks import faces_to_test
    from vesselcgal.stages.connect import corefine, shell_provenance

    shell = c.inputs.shell
    result, method = corefine(hv, hf, lambda: c.hull.shell_solid, cavity, None, shell)
    mesh = result.mesh()
    provenance = shell_provenance(mesh)
    assert method == "cgal-corefinement" and provenance is not None and provenance[0] is shell
    by_coordinates = ~native().triangles_also_in(mesh.vertices, mesh.faces, shell.vertices, shell.faces)
    marked = faces_to_test(mesh, shell)
    assert np.all(marked | ~by_coordinates) and marked.sum() < 1.5 * by_coordinates.sum()


def test_mouth_on_dense_shell_near_the_caps_is_the_mouth_on_all_of_it(monkeypatch):
    """A dense S with its own hull: the mouth measures S's faces near the caps and reads the cap's side.

    The chimney and the guard are those of the whole exact S and its hull's inside test.
    """
    from vesselcgal.engines import make_engine
    from vesselcgal.pipeline import check_inputs
    from vesselcgal.stages import mouth

    v = build_vessel("mug_handle")
    s, i, e = (split_faces(m, 1) for m in (v.shell, v.inner, v.exterior))
    c = check_inputs(s, i, e, target_volume_cm3=v.info["material_volume_cm3"], resolution=120)
    assert mouth._dense_own_hull(c.hull)
    eng = make_engine("cgal", c.inputs, 120, c.hull)
    on_proxy = eng.mouth  # S near the caps as E's proxy and the handle's faces of S (E is S's triangles)
    args = (c.inputs, c.hull, eng.grid, eng.lattice, eng.block_d, eng.distance_surface, eng.inside)
    assert mouth.exterior_proxy(c.inputs, c.hull, eng.grid.spacing) is not None
    with monkeypatch.context() as m:
        m.setattr(mouth, "exterior_proxy", lambda *a: None)
        near = mouth.BandMouth(*args)  # S's exact faces near the caps
    # The whole S and its hull, exactly (no proxies).
    monkeypatch.setattr(mouth, "_dense_own_hull", lambda hull: False)
    monkeypatch.setattr(type(c.hull), "field_proxy", lambda self, name, spacing=None: None)
    whole = mouth.BandMouth(*args)
    assert len(near.proxy) > 1000 and len(near.guard_values) > 1000
    for name in ("proxy", "proxy_inside", "guard_values", "forced_blocks"):
        assert np.array_equal(getattr(near, name), getattr(whole, name)), name
    for name in ("chimney_pairs", "guard_pairs"):
        assert all(np.array_equal(a, b) for a, b in zip(getattr(near, name), getattr(whole, name))), name
    # On E's proxy: S's distance within the proxy's tolerance, so the same nodes but at a border.
    from vesselcgal.proxy import PROXY_TOLERANCE_CELLS

    tol = 2.5 * PROXY_TOLERANCE_CELLS * eng.grid.spacing
    assert abs(len(on_proxy.guard_values) - len(whole.guard_values)) <= 0.001 * len(whole.guard_values)
    common = {tuple(k): val for k, val in zip(np.stack(whole.guard_pairs, axis=1).tolist(), whole.guard_values)}
    moved = [abs(val - common[tuple(k)]) for k, val in zip(np.stack(on_proxy.guard_pairs, axis=1).tolist(),
                                                         on_proxy.guard_values) if tuple(k) in common]
    assert len(moved) >= 0.999 * len(whole.guard_values) and max(moved) <= tol + 1e-6
    assert abs(len(on_proxy.proxy) - len(whole.proxy)) <= 0.001 * len(whole.proxy)
    # The faces kept: those reaching into the box (here z >= 80), a small part of S.
    kept = mouth.near_shell_faces(c.inputs.shell, np.array([-1e9, -1e9, 80.0]), np.full(3, 1e9))
    shell = c.inputs.shell
    reaching = np.asarray(shell.vertices)[np.asarray(shell.faces)][:, :, 2].max(axis=1) >= 80.0
    assert np.array_equal(kept.faces, np.asarray(shell.faces)[reaching])
    assert 0 < len(kept.faces) < 0.5 * len(shell.faces)
