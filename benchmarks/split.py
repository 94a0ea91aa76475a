"""Benchmark: ``vesselcgal split`` on one scan at 100 k and 1.5 M faces, and the split route against S/I/E.

    python -m benchmarks.split                      # the speed table and the capacity table
    python -m benchmarks.split --speed-only
    python -m benchmarks.split --out benchmarks/results

Speed: the real seaVase scan (a handled jug, open at the base, 24 stray pieces)
at scanner density: every triangle split in four twice (568 k faces), then the
first triangles split at their centroids until the scan has the faces asked
for (a conforming mesh: the same surface, more triangles). Each case runs the
command line in a fresh subprocess (its wall time and peak memory are its own:
read, split, write S, I, E, labelled.ply, preview.png and split.json); the
reference measured in the same run is reading the same file (``load_mesh``),
so the ratio split / read says how many reads of the scan a split costs.

Capacity: each real scan and some generated vessels reconstructed at r = 150
from the split (``reconstruct --scan``) and from the S/I/E route (the
generator's S, I and E; a closed scan cut open by ``prepare.cut_interior``; an
open scan prepared by ``prepare.prepare_open_scan`` with E = S), at one target.
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SIZES = (100_000, 1_500_000)


def dense_scan(faces: int, path: Path) -> int:
    """Write seaVase at ``faces`` triangles to ``path`` (binary PLY); returns the faces written."""
    import numpy as np
    import trimesh

    from vesselcgal.io import load_mesh

    m = load_mesh(ROOT / "data" / "scans" / "seaVase_open_scan.ply", what="seaVase")
    v, f = np.asarray(m.vertices), np.asarray(m.faces)
    while len(f) * 4 <= faces:
        v, f = trimesh.remesh.subdivide(v, f)
    k = max(0, min(len(f), (faces - len(f)) // 2))
    centre = v[f[:k]].mean(axis=1)
    ci = len(v) + np.arange(k)
    v = np.vstack([v, centre])
    a, b, c = f[:k, 0], f[:k, 1], f[:k, 2]
    f = np.vstack([f[k:], np.stack([a, b, ci], 1), np.stack([b, c, ci], 1), np.stack([c, a, ci], 1)])
    trimesh.Trimesh(v, f, process=False).export(path)
    return len(f)


def _child(code: str) -> dict:
    """Run ``code`` in a fresh interpreter; it prints one JSON line; add its wall seconds and peak MB."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    t = time.perf_counter()
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    seconds = time.perf_counter() - t
    if out.returncode != 0:
        raise SystemExit(f"benchmark child failed:\n{out.stderr}")
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    result = json.loads(out.stdout.strip().splitlines()[-1])
    result["wall_s"] = seconds
    result["peak_mb_child"] = max(peak, before) / 1024.0  # RUSAGE_CHILDREN: the largest child so far
    return result


def speed_table(work: Path) -> list[dict]:
    rows = []
    for size in SIZES:
        path = work / f"seaVase_{size}.ply"
        faces = dense_scan(size, path)
        read = _child(f"import json,time,resource; t=time.perf_counter(); from vesselcgal.io import load_mesh; "
                      f"load_mesh({str(path)!r}, what='scan'); print(json.dumps({{'s': time.perf_counter()-t, "
                      f"'mb': resource.getrusage(resource.RUSAGE_SELF).ru_maxrss/1024}}))")
        split = _child(f"import json,time,resource; t=time.perf_counter(); from vesselcgal.cli import main; "
                       f"rc = main(['split', {str(path)!r}, '--out', {str(work / f'out_{size}')!r}, '--force', "
                       f"'--quiet']); print(json.dumps({{'rc': rc, 's': time.perf_counter()-t, "
                       f"'mb': resource.getrusage(resource.RUSAGE_SELF).ru_maxrss/1024}}))")
        decisions = json.loads((work / f"out_{size}" / "split.json").read_text())
        rows.append({"faces": faces, "read_s": read["s"], "split_s": split["s"], "split_mb": split["mb"],
                     "ratio": split["s"] / read["s"], "steps": decisions["seconds"],
                     "handles": decisions["handles"], "parts": decisions["faces_per_part"]})
    return rows


CAPACITY_CASES = ("mug_handle", "goblet_stem", "amphora_two_handles", "coffeemug_closed_scan",
                  "room_essentials_mug_closed_scan", "yellow_bowl_closed_scan", "seaVase_open_scan",
                  "blackVase_open_scan", "plasticVase_open_scan")


def capacity_row(name: str) -> dict:
    import trimesh

    import vesselcgal
    from vesselcgal import prepare
    from vesselcgal.data import vessels
    from vesselcgal.engines import make_engine
    from vesselcgal.io import load_mesh
    from vesselcgal.pipeline import load_inputs
    from vesselcgal.split import split_scan

    if name in vessels.CATALOGUE:
        v = vessels.build_vessel(name)
        shell, inner, exterior = v.shell, v.inner, v.exterior
        scan = trimesh.util.concatenate([shell] + ([inner] if inner is not None else []))
        target = v.info["material_volume_cm3"]
    else:
        mesh = load_mesh(ROOT / "data" / "scans" / f"{name}.ply", what=name)
        if "_open_" in name:
            prepared = prepare.prepare_open_scan(mesh)
            shell, inner, exterior, scan = prepared.shell, prepared.inner, None, mesh
        else:
            cut = prepare.cut_interior(mesh)
            shell, inner, exterior = cut.shell, cut.inner, None
            scan = trimesh.util.concatenate([shell, inner])
        inputs, _ = load_inputs(shell, inner, exterior)
        target = make_engine("cgal", inputs, 150).build(4.0).volume_mm3 / 1000.0  # a 4 mm wall
    t = time.perf_counter()
    split = split_scan(scan)
    split_s = time.perf_counter() - t
    by_parts = vesselcgal.reconstruct(shell, inner, exterior, target_volume_cm3=target, resolution=150).report
    by_scan = vesselcgal.reconstruct(scan=scan, target_volume_cm3=target, resolution=150).report
    counts = split.decisions["faces_per_part"]
    return {"name": name, "faces": int(len(scan.faces)), "parts": counts, "handles": split.decisions["handles"],
            "foot": split.decisions["foot"], "target_cm3": target, "capacity_scan_ml": by_scan["capacity_ml"],
            "capacity_parts_ml": by_parts["capacity_ml"], "valid": bool(by_scan["valid"]),
            "difference_pct": 100.0 * (by_scan["capacity_ml"] / by_parts["capacity_ml"] - 1.0),
            "split_s": split_s, "reconstruct_scan_s": by_scan["timings_s"]["total"]
            if "timings_s" in by_scan and "total" in by_scan["timings_s"] else None}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, help="write split_bench.json and split_bench.md here")
    parser.add_argument("--speed-only", action="store_true")
    parser.add_argument("--capacity-only", action="store_true")
    args = parser.parse_args(argv)
    lines = []
    result: dict = {}
    if not args.capacity_only:
        with tempfile.TemporaryDirectory() as tmp:
            rows = speed_table(Path(tmp))
        result["speed"] = rows
        lines += ["| faces | read s | split s (command: read, split, write all) | split / read | peak MB | handles |",
                  "| ---: | ---: | ---: | ---: | ---: | ---: |"]
        lines += [f"| {r['faces']:,} | {r['read_s']:.2f} | {r['split_s']:.2f} | {r['ratio']:.1f} | "
                  f"{r['split_mb']:.0f} | {r['handles']} |" for r in rows]
        lines += ["", "steps (s): " + "; ".join(f"{r['faces']:,}: " + ", ".join(f"{k} {v:.2f}" for k, v in
                                                                              r["steps"].items()) for r in rows), ""]
    if not args.speed_only:
        rows = [capacity_row(name) for name in CAPACITY_CASES]
        result["capacity"] = rows
        lines += ["| scan | faces | outside / inside / handle / foot / dropped | handles | capacity --scan ml | "
                  "capacity S/I/E ml | diff % | valid | split s |",
                  "| --- | ---: | --- | ---: | ---: | ---: | ---: | --- | ---: |"]
        for r in rows:
            p = r["parts"]
            lines.append(f"| {r['name']} | {r['faces']:,} | {p['outside']} / {p['inside']} / {p['handle']} / "
                         f"{p['foot']} / {p['dropped']} | {r['handles']} | {r['capacity_scan_ml']:.2f} | "
                         f"{r['capacity_parts_ml']:.2f} | {r['difference_pct']:+.3f} | {r['valid']} | "
                         f"{r['split_s']:.2f} |")
    text = "\n".join(lines)
    print(text)
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "split_bench.json").write_text(json.dumps(result, indent=2) + "\n")
        (args.out / "split_bench.md").write_text(text + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
