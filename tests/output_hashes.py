"""SHA-256 of the written output of every generated vessel, both engines (the behaviour freeze).

``python tests/output_hashes.py [--write]`` recomputes them; ``--write`` stores them in
``tests/data/output_hashes_r150.json``. ``tests/test_output_hashes.py`` checks them.
"""

from __future__ import annotations

import hashlib
import json
import sys
import tempfile
import time
from pathlib import Path

HASHES = Path(__file__).parent / "data" / "output_hashes_r150.json"
RESOLUTION = 150
ENGINES = ("cgal", "voxel")


def output_sha256(name: str, engine: str, resolution: int = RESOLUTION) -> str:
    """SHA-256 of the PLY that :func:`vesselcgal.io.write_mesh` writes for the reconstruction."""
    import vesselcgal
    from vesselcgal.data import build_vessel
    from vesselcgal.io import write_mesh

    v = build_vessel(name)
    res = vesselcgal.reconstruct(v.shell, v.inner, v.exterior, target_volume_cm3=v.info["material_volume_cm3"],
                                 resolution=resolution, engine=engine)
    with tempfile.TemporaryDirectory() as tmp:
        path = write_mesh(res.mesh, Path(tmp) / "out.ply")
        return hashlib.sha256(path.read_bytes()).hexdigest()


def main(argv: list[str]) -> int:
    from vesselcgal.data import catalogue_names

    stored = json.loads(HASHES.read_text()) if HASHES.exists() else {}
    found: dict[str, str] = {}
    bad = 0
    names = [a for a in argv if not a.startswith("--")] or catalogue_names()
    for name in names:
        for engine in ENGINES:
            t = time.perf_counter()
            key = f"{name}/{engine}"
            found[key] = output_sha256(name, engine)
            same = stored.get(key) == found[key]
            bad += not same
            verdict = "same" if same else ("DIFFERENT" if key in stored else "new")
            print(f"{key:40s} {found[key][:16]} {verdict} {time.perf_counter() - t:6.1f} s",
                  flush=True)
    if "--write" in argv:
        HASHES.parent.mkdir(exist_ok=True)
        HASHES.write_text(json.dumps(dict(sorted({**stored, **found}.items())), indent=1) + "\n")
    return 1 if bad and "--write" not in argv else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
