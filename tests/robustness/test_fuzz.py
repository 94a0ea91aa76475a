"""Malformed and random meshes through load → checks → reconstruct: a clean error or a valid result.

Never a crash of the interpreter, never a hang (each example is time-boxed by
hypothesis' deadline), never a result that calls itself valid without being so.
"""

import numpy as np
import pytest
import trimesh
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import vesselcgal
from vesselcgal.checks import mesh_checks
from vesselcgal.errors import BadInputError, InfeasibleTargetError, VesselError
from shapes import cylinder_cup

BASE = cylinder_cup(radius=20.0, wall=3.0, height=30.0, floor=3.0, max_edge=12.0)
SHELL = BASE["shell"]
MATERIAL = BASE["material_cm3"]


def mutate(kind: str, rng: np.random.Generator) -> trimesh.Trimesh:
    v = np.array(SHELL.vertices, dtype=np.float64)
    f = np.array(SHELL.faces, dtype=np.int64)
    if kind == "drop_faces":
        keep = rng.random(len(f)) > rng.uniform(0.001, 0.3)
        f = f[keep]
    elif kind == "flip_faces":
        sel = rng.random(len(f)) < rng.uniform(0.001, 0.2)
        f[sel] = f[sel][:, ::-1]
    elif kind == "duplicate_faces":
        f = np.concatenate([f, f[rng.integers(0, len(f), rng.integers(1, 20))]])
    elif kind == "jitter":
        v = v + rng.normal(0, rng.uniform(0.01, 3.0), v.shape)
    elif kind == "nan":
        v[rng.integers(0, len(v))] = np.nan
    elif kind == "inf":
        v[rng.integers(0, len(v)), rng.integers(0, 3)] = np.inf
    elif kind == "soup":
        n = int(rng.integers(1, 60))
        v = rng.uniform(-30, 30, (3 * n, 3))
        f = np.arange(3 * n).reshape(n, 3)
    elif kind == "degenerate":
        v[f[:, 1]] = v[f[:, 0]]
    elif kind == "scale":
        v = v * rng.choice([1e-3, 1e-2, 10.0, 1000.0])
    elif kind == "stray":
        extra = trimesh.creation.icosphere(1, rng.uniform(0.1, 15.0))
        extra.apply_translation(rng.uniform(-60, 60, 3))
        v, f = np.concatenate([v, extra.vertices]), np.concatenate([f, extra.faces + len(v)])
    elif kind == "empty":
        v, f = np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64)
    elif kind == "closed":
        closed = BASE["truth"]
        v, f = np.array(closed.vertices), np.array(closed.faces)
    return trimesh.Trimesh(v, f, process=False, validate=False)


KINDS = ["drop_faces", "flip_faces", "duplicate_faces", "jitter", "nan", "inf", "soup", "degenerate", "scale", "stray", "empty", "closed", "none"]

#: What each kind of damage may lead to: a valid vessel (VALID) or one of these exact error classes.
VALID = "valid vessel"
REPAIRABLE = {VALID, InfeasibleTargetError}
EXPECTED = {
    "none": REPAIRABLE,
    "flip_faces": REPAIRABLE,  # re-wound
    "duplicate_faces": REPAIRABLE,  # dropped
    "drop_faces": REPAIRABLE | {BadInputError},  # more openings, or a boundary that is no longer loops
    "jitter": REPAIRABLE | {BadInputError},  # crossings repaired, or a repair that cannot work
    "stray": REPAIRABLE | {BadInputError},  # dropped when small, "several large pieces" when not
    "scale": REPAIRABLE | {BadInputError},  # far too small or too large for the resolution or memory
    "nan": {BadInputError},
    "inf": {BadInputError},
    "soup": {BadInputError},
    "degenerate": {BadInputError},
    "empty": {BadInputError},
    "closed": {BadInputError},
}


@settings(max_examples=220, deadline=30000, suppress_health_check=[HealthCheck.too_slow], derandomize=True)
@given(kind=st.sampled_from(KINDS), seed=st.integers(0, 2**32 - 1), target=st.floats(-10.0, 400.0), engine=st.sampled_from(["voxel", "cgal"]))
def test_bad_meshes_give_clean_errors_or_valid_results(kind, seed, target, engine):
    rng = np.random.default_rng(seed)
    mesh = mutate(kind, rng)
    allowed = {BadInputError} if target <= 0 else EXPECTED[kind]
    try:
        res = vesselcgal.reconstruct(mesh, target_volume_cm3=target, resolution=24, epsilon=1e-2, engine=engine, max_iterations=12)
    except VesselError as exc:
        assert type(exc) in allowed, f"{kind}: {type(exc).__name__}: {exc}"
        assert len(str(exc)) > 20  # a message that names the problem
        return
    assert VALID in allowed, f"{kind} gave a result"
    rep = res.report
    assert rep["converged"] and rep["valid"], f"{kind}: {rep['checks']}"
    again = mesh_checks(res.mesh)
    assert again["closed"] and again["manifold"] and again["components"] == 1
    assert again["self_intersecting_faces"] == 0 and again["volume_mm3"] > 0
    assert abs(again["volume_mm3"] / 1000.0 - target) <= 1e-2 * target


@pytest.mark.parametrize("engine", ["voxel", "cgal"])
@pytest.mark.parametrize("kind", ["none", "flip_faces", "duplicate_faces", "stray"])
def test_repairable_damage_gives_a_valid_vessel_at_the_true_target(kind, engine):
    """The fuzz test above allows errors; here, damage the loader repairs must give the true vessel."""
    mesh = mutate(kind, np.random.default_rng(3))
    if kind == "stray":  # a small stray piece, far from the cup: dropped
        extra = trimesh.creation.icosphere(1, 0.5)
        extra.apply_translation([80.0, 0.0, 0.0])
        mesh = trimesh.util.concatenate([trimesh.Trimesh(SHELL.vertices, SHELL.faces, process=False), extra])
    res = vesselcgal.reconstruct(mesh, target_volume_cm3=MATERIAL, resolution=40, epsilon=1e-3, engine=engine)
    rep = res.report
    assert rep["converged"] and rep["valid"]
    assert (kind == "none") == (not rep["cleaning"])  # every repair is reported
    assert abs(rep["material_volume_cm3"] - MATERIAL) <= 1e-3 * MATERIAL


@pytest.mark.parametrize("kind", KINDS)
def test_check_never_crashes(kind):
    mesh = mutate(kind, np.random.default_rng(7))
    if len(mesh.faces) == 0 or not np.all(np.isfinite(mesh.vertices)):
        return
    checks = mesh_checks(mesh)
    assert checks["valid"] == (checks["closed"] and checks["manifold"] and checks["components"] == 1
                               and checks["self_intersecting_faces"] == 0 and checks["volume_mm3"] > 0)
