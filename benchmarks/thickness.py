"""Benchmark: the fitted thickness model against the uniform one, per vessel at r = 300.

    python -m benchmarks.thickness                          # every generated vessel, CGAL engine, r = 300
    python -m benchmarks.thickness --vessels beaker_thick_floor,tapered_tumbler --resolution 300
    python -m benchmarks.thickness --voxel beaker_thick_floor   # + the voxel reference on these, same run
    python -m benchmarks.thickness --out benchmarks/results

Each vessel is reconstructed to its true material volume under the uniform model, the fitted one
(scan alone) and the fitted one with the true base thickness given, in that order and in this process
(the native module warmed up by a first small run). The table gives the seconds of each, the ratios
fitted / uniform (the issue's bound: 1.3), the full builds, and the filling curve's largest error against
the truth at 25/50/75/100 % of the inner height. With ``--voxel``, the voxel reference runs the uniform
model on the vessels named, and the ratio voxel / CGAL of the same run is printed.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path


def run(name: str, resolution: int, model: str, engine: str = "cgal") -> dict:
    import vesselcgal
    from vesselcgal.capacity import capacity_at
    from vesselcgal.data import build_vessel
    from vesselcgal.validate import model_options

    v = build_vessel(name)
    extra = model_options(model, v.info["base_thickness_mm"])
    t = time.perf_counter()
    res = vesselcgal.reconstruct(v.shell, v.inner, v.exterior, target_volume_cm3=v.info["material_volume_cm3"],
                                 resolution=resolution, engine=engine, **extra)
    seconds = time.perf_counter() - t
    errors = [(capacity_at(res.mesh, lv["height_mm"]) - lv["ml"]) / lv["ml"] for lv in v.info["levels"]]
    rep = res.report
    return {"vessel": name, "model": model, "engine": engine, "seconds": seconds, "builds": rep["full_builds"],
            "valid": rep["valid"] and rep["converged"], "curve_error_max": max(abs(e) for e in errors)}


def main(argv: list[str] | None = None) -> int:
    from vesselcgal.data import catalogue_names

    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--vessels", help="comma-separated catalogue names (default: all)")
    p.add_argument("--resolution", type=int, default=300)
    p.add_argument("--voxel", default="", help="comma-separated vessels to run the voxel reference on too")
    p.add_argument("--out", help="folder for thickness.json")
    a = p.parse_args(argv)
    names = a.vessels.split(",") if a.vessels else catalogue_names()
    run("cylinder_cup", 40, "uniform")  # warm-up: the native module, the generator's cache
    rows = []
    print(f"| vessel (r = {a.resolution}) | uniform s | fitted s (×) | base given s (×) | builds u / f / b | "
          "curve err max u / f / b | valid |\n|---|---|---|---|---|---|---|")
    for name in names:
        r = {m: run(name, a.resolution, m) for m in ("uniform", "fitted", "base")}
        rows += list(r.values())
        u = r["uniform"]["seconds"]
        print(f"| {name} | {u:.2f} | {r['fitted']['seconds']:.2f} ({r['fitted']['seconds'] / u:.2f}) | "
              f"{r['base']['seconds']:.2f} ({r['base']['seconds'] / u:.2f}) | "
              + " / ".join(str(r[m]["builds"]) for m in r) + " | "
              + " / ".join(f"{100 * r[m]['curve_error_max']:.2f} %" for m in r) + " | "
              + str(all(x["valid"] for x in r.values())) + " |", flush=True)
    total = {m: sum(x["seconds"] for x in rows if x["model"] == m) for m in ("uniform", "fitted", "base")}
    print(f"\nall: uniform {total['uniform']:.1f} s, fitted {total['fitted']:.1f} s "
          f"({total['fitted'] / total['uniform']:.2f}×), base given {total['base']:.1f} s "
          f"({total['base'] / total['uniform']:.2f}×)")
    for name in [n for n in a.voxel.split(",") if n]:
        vox = run(name, a.resolution, "uniform", "voxel")
        cg = next(x for x in rows if x["vessel"] == name and x["model"] == "uniform") if name in names else \
            run(name, a.resolution, "uniform")
        rows.append(vox)
        print(f"voxel reference {name}: {vox['seconds']:.1f} s, CGAL {cg['seconds']:.2f} s: {vox['seconds'] / cg['seconds']:.1f}× "
              f"faster on CGAL (uniform model, same run)")
    if a.out:
        Path(a.out).mkdir(parents=True, exist_ok=True)
        (Path(a.out) / "thickness.json").write_text(json.dumps(rows, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
