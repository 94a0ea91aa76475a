"""SHA-256 of the written output of every generated vessel, both engines (the behaviour freeze).

``python tests/output_hashes.py [--write] [names...]`` recomputes them; ``--write`` stores them in
``tests/data/output_hashes_r150.json``. ``tests/test_output_hashes.py`` checks them.

Each entry also keeps a summary of the mesh (faces, vertices, volume, bounds). The bytes are
compared on a machine of the numeric platform that stored them (CPU architecture and the SIMD
targets numpy dispatches to, :func:`platform_signature`); elsewhere the volume and bounds are,
to :data:`VOLUME_RTOL` and :data:`BOUNDS_ATOL_MM` (the counts are printed, not compared: a
last bit may flip one triangulation). A library may round differently on other
SIMD (numpy's float64 sin, cos and pow go to SVML on AVX-512 machines); the generated
vessels avoid those paths (``vesselcgal.data.vessels._libm``), so the bytes should agree
everywhere, but a machine of another kind must not fail the suite on a last bit.
"""

from __future__ import annotations

import hashlib
import json
import platform
import sys
import tempfile
import time
from pathlib import Path

HASHES = Path(__file__).parent / "data" / "output_hashes_r150.json"
RESOLUTION = 150
ENGINES = ("cgal", "voxel")
#: Off the storing platform: the output's volume within this relative tolerance and ...
VOLUME_RTOL = 1e-6
#: ... its bounds within this (mm, 0.01 cell at r = 150), the accuracy the issues hold every speed-up to.
BOUNDS_ATOL_MM = 0.01


def platform_signature() -> str:
    """The machine's architecture and the SIMD targets numpy dispatches to on it."""
    import numpy as np

    umath = np._core._multiarray_umath
    found = [f for f in umath.__cpu_dispatch__ if umath.__cpu_features__.get(f)]
    return f"{platform.machine()} numpy {np.__version__}: " + " ".join(found)


def output_record(name: str, engine: str, resolution: int = RESOLUTION) -> dict:
    """SHA-256 of the PLY that :func:`vesselcgal.io.write_mesh` writes for the reconstruction, and its summary."""
    import trimesh

    import vesselcgal
    from catalogue_runs import RESOLUTION as SHARED_RESOLUTION, catalogue_run
    from vesselcgal.data import build_vessel
    from vesselcgal.io import write_mesh

    if resolution == SHARED_RESOLUTION:
        res = catalogue_run(name, engine)  # the run the noise tests compare against, made once
    else:
        v = build_vessel(name)
        res = vesselcgal.reconstruct(v.shell, v.inner, v.exterior, target_volume_cm3=v.info["material_volume_cm3"],
                                     resolution=resolution, engine=engine)
    with tempfile.TemporaryDirectory() as tmp:
        path = write_mesh(res.mesh, Path(tmp) / "out.ply")
        sha = hashlib.sha256(path.read_bytes()).hexdigest()
        written = trimesh.load(path, process=False)
    return {"sha256": sha, "faces": int(len(written.faces)), "vertices": int(len(written.vertices)),
            "volume_mm3": float(written.volume), "bounds": written.bounds.tolist()}


def summary_differences(found: dict, stored: dict) -> list[str]:
    """What differs between two records' summaries beyond the tolerances (empty: the same mesh)."""
    import numpy as np

    out = []
    if abs(found["volume_mm3"] - stored["volume_mm3"]) > VOLUME_RTOL * abs(stored["volume_mm3"]):
        out.append(f"volume {found['volume_mm3']!r} mm³ != {stored['volume_mm3']!r}")
    worst = float(np.max(np.abs(np.asarray(found["bounds"]) - np.asarray(stored["bounds"]))))
    if worst > BOUNDS_ATOL_MM:
        out.append(f"bounds differ by {worst:.3g} mm")
    return out


def load_stored() -> dict:
    return json.loads(HASHES.read_text()) if HASHES.exists() else {"platform": None, "outputs": {}}


def main(argv: list[str]) -> int:
    from vesselcgal.data import catalogue_names

    stored = load_stored()
    here = platform_signature()
    same_platform = stored["platform"] == here
    print(f"platform: {here}" + ("" if same_platform else f" (stored on: {stored['platform']}; summaries compared)"))
    found: dict[str, dict] = {}
    bad = 0
    names = [a for a in argv if not a.startswith("--")] or catalogue_names()
    for name in names:
        for engine in ENGINES:
            t = time.perf_counter()
            key = f"{name}/{engine}"
            found[key] = output_record(name, engine)
            old = stored["outputs"].get(key)
            if old is None:
                verdict = "new"
            elif found[key]["sha256"] == old["sha256"]:
                verdict = "same"
            elif "faces" not in old:
                verdict = "other bytes (no summary stored)"
                bad += 1
            else:
                diff = summary_differences(found[key], old)
                counts = f"faces {old['faces']} -> {found[key]['faces']}" if found[key]["faces"] != old["faces"] else "same counts"
                verdict = ("DIFFERENT: " + "; ".join(diff)) if diff else f"other bytes, same volume and bounds ({counts})"
                bad += bool(diff) or same_platform
            print(f"{key:40s} {found[key]['sha256'][:16]} {verdict} {time.perf_counter() - t:6.1f} s", flush=True)
    if "--write" in argv:
        HASHES.parent.mkdir(exist_ok=True)
        outputs = {**stored["outputs"], **found} if same_platform else found
        HASHES.write_text(json.dumps({"platform": here, "resolution": RESOLUTION,
                                      "outputs": dict(sorted(outputs.items()))}, indent=1) + "\n")
    return 1 if bad and "--write" not in argv else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
