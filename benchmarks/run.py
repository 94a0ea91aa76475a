"""Benchmark: the CGAL engine against the voxel reference, in one run.

Every generated vessel (and the real closed scans, interior cut away as in
the tests) is reconstructed by both engines at each resolution, each run in
a fresh subprocess so that its peak memory is its own. Then one vessel is
reconstructed by the CGAL engine at increasing r for the scaling table.

    python -m benchmarks.run                       # everything (long: the voxel engine at r = 300)
    python -m benchmarks.run --quick               # 3 vessels, r = 150, scaling up to 300
    python -m benchmarks.run --out benchmarks/results
    python -m benchmarks.run --dense               # scanner density: every triangle split ×4, ×16, ×64, r = 300
    python -m benchmarks.run --dense --repeat 3    # the same, the median of three runs per case
    python -m benchmarks.run --dense --noisy       # every generated vessel at ×16 faces, rough, wavy, spiked
    python -m benchmarks.run --noise-matrix        # every vessel and scan at ×16 faces, ±0.02, 0.05, 0.1 mm

Prints the tables and writes ``bench.md`` and ``bench.json`` into ``--out``.
Seconds are wall-clock, load to written report; ratio = voxel s / cgal s.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

SCANS = ("coffeemug_closed_scan.ply", "room_essentials_mug_closed_scan.ply")
SCALING = (100, 200, 300, 450, 600)
#: Scanner-density cases: ``name@L`` is the vessel with every triangle of S, I and E split
#: in four L times (flat midpoint subdivision: the same surfaces, 4^L times the faces).
#: ``name@L~A``: then moved by scanner-like noise of up to A mm per axis (vesselcgal.data.scan_noise),
#: as a real scan's surface is rough at the scale of its triangles and a split one is flat.
#: ``~wB``: also a smooth waviness of up to B mm over 5 mm (vesselcgal.data.scan_waviness), as a
#: scanner's registration errors are correlated over millimetres; ``~sH``: spikes, about one vertex in
#: a thousand moved H mm (vesselcgal.data.scan_spikes). The tokens combine: ``bowl@2~0.02~w0.05~s0.3``.
#: ``...+shuffled``: the files' vertices and faces in a random order (seeded), as some scans come.
#: A closed scan's interior is cut away but a band of 15 mm (``name.ply%B``: B mm); an open scan
#: (``_open_`` in its name) is split at its rim (vesselcgal.prepare.prepare_open_scan), its target
#: the material of the CGAL engine's full build at k = 6 mm on the light split at r = 150.
DENSE = ("mug_handle", "mug_handle@1", "mug_handle@2", "mug_handle@3",
         "coffeemug_closed_scan.ply", "coffeemug_closed_scan.ply@2", "coffeemug_closed_scan.ply@3",
         "mug_handle@2~0.01", "mug_handle@3~0.01", "mug_handle@3+shuffled")
#: Noise on every generated vessel (``--noisy``): roughness, waviness and spikes at scanner density (×16).
NOISY = tuple(f"{name}@2~{noise}" for name in ("cylinder_cup", "bowl", "beaker_thick_floor", "mug_handle",
                                                "goblet_stem", "oval_jar", "lobed_vase", "amphora_two_handles",
                                                "tapered_tumbler")
              for noise in ("0.05", "0.02~w0.05~s0.3"))


#: ``--noise-matrix`` (issue 30's targets): every generated vessel, every closed scan cut at 5 and 30 mm
#: and the open scans, each noise-free and at each of NOISE_LEVELS, at ×16 faces (``--levels``).
CLOSED_SCANS = ("coffeemug_closed_scan.ply", "room_essentials_mug_closed_scan.ply", "yellow_bowl_closed_scan.ply",
                "goblet_cad_closed.ply")
OPEN_SCANS = ("seaVase_open_scan.ply", "blackVase_open_scan.ply", "plasticVase_open_scan.ply")
NOISE_LEVELS = ("0.02", "0.05", "0.1")


def noise_matrix_bases() -> list[str]:
    from vesselcgal.data import catalogue_names

    return [*catalogue_names(), *(f"{n}%{b:g}" for n in CLOSED_SCANS for b in (5.0, 30.0)), *OPEN_SCANS]


def _scans_dir() -> Path:
    return Path(__file__).resolve().parents[1] / "data" / "scans"


def densify(mesh, levels: int, noise_mm: float = 0.0, shuffled: bool = False, waviness_mm: float = 0.0,
            spikes_mm: float = 0.0):
    """``mesh`` with every triangle split in four ``levels`` times (edge midpoints shared), then ``noise_mm``
    of noise, ``waviness_mm`` of waviness and spikes of ``spikes_mm``; ``shuffled``: its vertices and faces
    then in a random (seeded) order."""
    import numpy as np
    import trimesh

    from vesselcgal.data import scan_noise, scan_spikes, scan_waviness

    for _ in range(levels):
        mesh = mesh.subdivide()
    # Spikes and waviness first, by the positions S and E share; the roughness last.
    mesh = scan_spikes(mesh, spikes_mm) if spikes_mm else mesh
    mesh = scan_waviness(mesh, waviness_mm) if waviness_mm else mesh
    mesh = scan_noise(mesh, noise_mm) if noise_mm else mesh
    if shuffled:
        rng = np.random.default_rng(len(mesh.faces))
        perm = rng.permutation(len(mesh.vertices))
        faces = np.argsort(perm)[np.asarray(mesh.faces)][rng.permutation(len(mesh.faces))]
        mesh = trimesh.Trimesh(np.asarray(mesh.vertices)[perm], faces, process=False)
    return mesh


def _inputs(name: str, workdir: Path) -> tuple[list[str], float]:
    """Input files and target volume (cm³) of a catalogue vessel or a real scan (``name@L~A``: densified, noisy)."""
    import trimesh

    name, _, level = name.partition("@")
    name, _, band = name.partition("%")
    level, plus, flag = level.partition("+")
    if plus and flag != "shuffled":
        raise ValueError(f"unknown dense variant +{flag} (only +shuffled)")
    shuffled = bool(plus)
    level, *tokens = level.split("~")
    levels, noise = int(level or 0), {"": 0.0, "w": 0.0, "s": 0.0}
    for token in tokens:
        kind = token[0] if token[:1] in ("w", "s") else ""
        noise[kind] = float(token[len(kind):])
    noise_mm = noise[""]
    tag = f"{name}%{band}@{levels}" + "".join(f"~{k}{x:g}" for k, x in noise.items() if x) + ("+shuffled" if shuffled else "")
    more = {"waviness_mm": noise["w"], "spikes_mm": noise["s"]}
    if name.endswith(".ply"):
        from vesselcgal.prepare import cut_interior, prepare_open_scan

        mesh = trimesh.load(_scans_dir() / name, process=False)
        if "_open_" in name:
            split = prepare_open_scan(mesh)
            target = _open_scan_target(name, split)
        else:
            mesh.merge_vertices()
            split = cut_interior(mesh, band_mm=float(band or 15.0))
            target = float(mesh.volume / 1000.0)
        s, i = workdir / f"{tag}.S.ply", workdir / f"{tag}.I.ply"
        densify(split.shell, levels, noise_mm, shuffled, **more).export(s)
        densify(split.inner, levels, noise_mm, shuffled, **more).export(i)
        return [str(s), str(i)], target
    from vesselcgal.data import build_vessel

    v = build_vessel(name)
    paths = []
    for part in ("shell", "inner", "exterior"):
        m = getattr(v, part)
        p = workdir / f"{tag}.{part}.ply"
        if m is not None:
            densify(m, levels, noise_mm, shuffled, **more).export(p)
        paths.append(str(p) if m is not None else "")
    return paths, float(v.info["material_volume_cm3"])


_OPEN_TARGETS: dict = {}


def _open_scan_target(name: str, split) -> float:
    """The material (cm³) of the CGAL engine's full build at k = 6 mm on an open scan's light split, r = 150."""
    if name not in _OPEN_TARGETS:
        from vesselcgal.engines import make_engine
        from vesselcgal.pipeline import load_inputs

        inputs, _ = load_inputs(split.shell, split.inner, None)
        _OPEN_TARGETS[name] = make_engine("cgal", inputs, 150).build(6.0).volume_mm3 / 1000.0
    return _OPEN_TARGETS[name]


def run_one(name: str, engine: str, resolution: int, workdir: Path) -> dict:
    """One reconstruction in a subprocess: seconds, peak memory, report fields."""
    paths, target = _inputs(name, workdir)
    out = workdir / f"{name}.{engine}.{resolution}.ply"
    cmd = [sys.executable, "-m", "benchmarks.run", "--child", engine, str(resolution), str(target), str(out), *paths]
    t = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, cwd=Path(__file__).resolve().parents[1])
    wall = time.perf_counter() - t
    if proc.returncode != 0:
        return {"vessel": name, "engine": engine, "resolution": resolution, "error": proc.stderr.strip()[-400:]}
    row = json.loads(proc.stdout.strip().splitlines()[-1])
    row.update(vessel=name, engine=engine, resolution=resolution, wall_s=wall)
    return row


def _child(argv: list[str]) -> None:
    """Run inside the subprocess: reconstruct, write, print one JSON line."""
    engine, resolution, target, out, *paths = argv
    t = time.perf_counter()
    import trimesh

    import vesselcgal
    from vesselcgal.io import write_json, write_mesh
    from vesselcgal.memory import keep_freed_memory

    keep_freed_memory()  # as the command line does

    shell, inner, exterior = (trimesh.load(p, process=False) if p else None for p in (paths + ["", "", ""])[:3])
    res = vesselcgal.reconstruct(shell, inner, exterior, target_volume_cm3=float(target), resolution=int(resolution), engine=engine)
    write_mesh(res.mesh, Path(out))
    write_json(res.report, Path(out).with_suffix(".json"))
    seconds = time.perf_counter() - t
    rep = res.report
    print(json.dumps({
        "seconds": seconds,
        "peak_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
        "full_builds": rep.get("full_builds"),
        "surrogate_evaluations": rep.get("surrogate_evaluations"),
        "converged": rep["converged"],
        "valid": rep["valid"],
        "relative_error": rep["relative_error"],
        "k_mm": rep["k_mm"],
        "triangles": len(res.mesh.faces),
        "shell_faces": len(shell.faces),
        "capacity_ml": (rep.get("capacity") or {}).get("capacity_ml"),
        "levels_ml": [lv["ml"] for lv in (rep.get("capacity") or {}).get("levels", [])],
        "repairs": rep.get("input_repairs", []),
        "field_proxies": rep.get("field_proxies", {}),
        "stages": rep["timings_s"],
    }))


def _stages(row: dict) -> str:
    st = row.get("stages", {})
    groups = {
        "dist": ("distance_field",), "inside": ("inside_mask",), "constr": ("constraints", "constraints_setup"),
        "iso": ("isosurface",), "connect": ("connect_repair",), "cap": ("capacity",),
    }
    return " ".join(f"{g} {sum(st.get(k, 0.0) for k in keys):.1f}" for g, keys in groups.items())


def comparison_table(rows: list[dict]) -> str:
    lines = ["| vessel | r | cgal s | voxel s | ratio | cgal builds / surrogate | cgal MB | voxel MB | cgal stages (s) | valid |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    by = {(r["vessel"], r["resolution"], r["engine"]): r for r in rows}
    for (name, res, eng), c in sorted(by.items(), key=lambda x: (x[0][1], x[0][0])):
        if eng != "cgal":
            continue
        v = by.get((name, res, "voxel"), {})
        if "error" in c:
            lines.append(f"| {name} | {res} | error: {c['error'][:80]} | | | | | | | |")
            continue
        ratio = v["seconds"] / c["seconds"] if "seconds" in v else math.nan
        lines.append(
            f"| {name} | {res} | {c['seconds']:.1f} | {v.get('seconds', math.nan):.1f} | {ratio:.1f} | "
            f"{c['full_builds']} / {c['surrogate_evaluations']} | {c['peak_mb']:.0f} | {v.get('peak_mb', math.nan):.0f} | "
            f"{_stages(c)} | {c['valid']} / {v.get('valid', '-')} |"
        )
    for res in sorted({r["resolution"] for r in rows}):
        cg = [r["seconds"] for r in rows if r["engine"] == "cgal" and r["resolution"] == res and "seconds" in r]
        vx = [r["seconds"] for r in rows if r["engine"] == "voxel" and r["resolution"] == res and "seconds" in r]
        if cg:
            line = f"\nr = {res}: cgal median {statistics.median(cg):.1f} s, max {max(cg):.1f} s"
            if vx:
                line += f"; voxel median {statistics.median(vx):.1f} s; ratio of medians {statistics.median(vx) / statistics.median(cg):.1f}"
            lines.append(line)
    return "\n".join(lines)


def dense_table(rows: list[dict]) -> str:
    """Seconds, memory and stages against the faces of S; voxel / CGAL on the same inputs."""
    lines = ["| vessel | S faces | cgal s | peak MB | voxel s | ratio | k mm | capacity ml | cgal stages (s) |",
             "|---|---|---|---|---|---|---|---|---|"]
    by = {(r["vessel"], r["engine"]): r for r in rows}
    for (name, eng), c in by.items():
        if eng != "cgal":
            continue
        if "error" in c:
            lines.append(f"| {name} | | error: {c['error'][:80]} | | | | | | |")
            continue
        v = by.get((name, "voxel"), {})
        ratio = v["seconds"] / c["seconds"] if "seconds" in v else math.nan
        st = c.get("stages", {})
        stages = " ".join(f"{k} {x:.1f}" for k, x in sorted(st.items(), key=lambda kv: -kv[1]) if x >= 0.3)
        lines.append(f"| {name} | {c['shell_faces']} | {c['seconds']:.1f} | {c['peak_mb']:.0f} | "
                     f"{v.get('seconds', math.nan):.1f} | {ratio:.1f} | {c['k_mm']:.6f} | {c['capacity_ml']:.4f} | {stages} |")
    # Growth against the faces of S, per vessel: each density against the lightest and the next lighter.
    series: dict[str, list[dict]] = {}
    for (name, eng), c in by.items():
        if eng == "cgal" and "seconds" in c:
            base, _, rest = name.partition("@")
            series.setdefault(base + ("~" + rest.partition("~")[2] if "~" in rest else ""), []).append(c)
    for base, runs in series.items():
        runs.sort(key=lambda c: c["shell_faces"])
        if len(runs) > 1:
            lines.append(f"\n{base}: " + ", ".join(
                f"{b['shell_faces'] / 1000:.0f}k / {a['shell_faces'] / 1000:.0f}k faces: {b['seconds'] / a['seconds']:.2f}× time, "
                f"{b['peak_mb'] / a['peak_mb']:.2f}× memory" for a, b in zip(runs, runs[1:])))
    # A noisy case against its noise-free one of the same run (#30's target: at most 2× the time).
    for (name, eng), c in by.items():
        plain = by.get((name.partition("~")[0], eng), {})
        if eng == "cgal" and "~" in name and "seconds" in c and "seconds" in plain:
            lines.append(f"\n{name} / {name.partition('~')[0]}: {c['seconds'] / plain['seconds']:.2f}× time, "
                         f"{c['peak_mb'] / plain['peak_mb']:.2f}× memory")
    return "\n".join(lines)


def scaling_table(rows: list[dict]) -> str:
    lines = ["| r | seconds | peak MB | triangles | full builds |", "|---|---|---|---|---|"]
    ok = [r for r in rows if "seconds" in r]
    for r in rows:
        if "seconds" in r:
            lines.append(f"| {r['resolution']} | {r['seconds']:.1f} | {r['peak_mb']:.0f} | {r['triangles']} | {r['full_builds']} |")
        else:
            lines.append(f"| {r['resolution']} | error: {r['error'][:80]} | | | |")
    pairs = [(a, b) for a, b in zip(ok, ok[1:])]
    if pairs:
        exps = [f"{a['resolution']}→{b['resolution']}: {math.log(b['seconds'] / a['seconds']) / math.log(b['resolution'] / a['resolution']):.2f}" for a, b in pairs]
        lines.append("\ngrowth exponent of seconds in r: " + ", ".join(exps))
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if argv and argv[0] == "--child":
        _child(argv[1:])
        return 0
    from vesselcgal.data import catalogue_names

    p = argparse.ArgumentParser(prog="python -m benchmarks.run", description=__doc__.splitlines()[0])
    p.add_argument("--quick", action="store_true", help="3 vessels at r = 150, scaling up to r = 300")
    p.add_argument("--resolutions", default=None, help="comma-separated r for the comparison (default 150,300)")
    p.add_argument("--vessels", default=None, help="comma-separated catalogue names / scan files")
    p.add_argument("--scaling-vessel", default="mug_handle")
    p.add_argument("--no-voxel", action="store_true", help="skip the voxel reference (no ratios)")
    p.add_argument("--dense", action="store_true", help="scanner-density cases (r = 300 unless --resolutions)")
    p.add_argument("--noisy", action="store_true", help="with --dense: the noisy cases of every generated vessel")
    p.add_argument("--noise-matrix", action="store_true",
                   help="every vessel and scan noise-free and at ±0.02, 0.05, 0.1 mm (r = 300 unless --resolutions)")
    p.add_argument("--levels", default="2", help="--noise-matrix: comma-separated splits into four (default 2: ×16)")
    p.add_argument("--repeat", type=int, default=1,
                   help="--dense: run each case this many times and keep the median run (a noisy machine)")
    p.add_argument("--out", type=Path, default=Path("benchmarks/results"))
    a = p.parse_args(argv)
    if a.noise_matrix:
        return _noise_matrix(a)
    if a.dense:
        return _dense(a)
    resolutions = [int(x) for x in (a.resolutions or ("150" if a.quick else "150,300")).split(",")]
    vessels = a.vessels.split(",") if a.vessels else (
        ["cylinder_cup", "mug_handle", "beaker_thick_floor"] if a.quick else [*catalogue_names(), *SCANS])
    scaling = [r for r in SCALING if not a.quick or r <= 300]
    engines = ["cgal"] if a.no_voxel else ["cgal", "voxel"]
    rows, scale_rows = [], []
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        for res in resolutions:
            for name in vessels:
                for eng in engines:
                    row = run_one(name, eng, res, work)
                    rows.append(row)
                    print(f"{name} r={res} {eng}: " + (f"{row['seconds']:.1f} s" if "seconds" in row else row["error"][:200]), flush=True)
        for res in scaling:
            row = run_one(a.scaling_vessel, "cgal", res, work)
            scale_rows.append(row)
            print(f"scaling {a.scaling_vessel} r={res}: " + (f"{row['seconds']:.1f} s" if "seconds" in row else row["error"][:200]), flush=True)
    text = (f"# Benchmark ({time.strftime('%Y-%m-%d')}, {os.cpu_count()} cores)\n\n## CGAL vs voxel\n\n"
            f"{comparison_table(rows)}\n\n## Scaling ({a.scaling_vessel}, CGAL)\n\n{scaling_table(scale_rows)}\n")
    return _written(a.out, "bench", text, {"comparison": rows, "scaling": scale_rows})


def _dense(a: argparse.Namespace) -> int:
    resolution = int((a.resolutions or "300").split(",")[0])
    vessels = a.vessels.split(",") if a.vessels else list(NOISY if a.noisy else DENSE)
    engines = ["cgal"] if a.no_voxel else ["cgal", "voxel"]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        # Rounds over every case: a slow spell of a shared machine then slows one run of each case,
        # not all the runs of one, and the ratios between cases hold.
        cases = [(name, eng) for name in vessels for eng in engines]
        all_runs: dict = {case: [] for case in cases}
        for _ in range(max(1, a.repeat)):
            for name, eng in cases:
                all_runs[(name, eng)].append(run_one(name, eng, resolution, Path(tmp)))
        for name, eng in cases:
            runs = all_runs[(name, eng)]
            timed = sorted((r for r in runs if "seconds" in r), key=lambda r: r["seconds"])
            row = timed[(len(timed) - 1) // 2] if timed else runs[0]
            if len(timed) > 1:
                row["seconds_of_runs"] = [r["seconds"] for r in runs if "seconds" in r]
            rows.append(row)
            runs_s = f" (runs {', '.join(f'{x:.1f}' for x in row['seconds_of_runs'])})" if "seconds_of_runs" in row else ""
            print(f"{name} r={resolution} {eng}: " + (f"{row['seconds']:.1f} s, {row['peak_mb']:.0f} MB{runs_s}"
                                                    if "seconds" in row else row["error"][:200]), flush=True)
    text = (f"# Dense benchmark ({time.strftime('%Y-%m-%d')}, {os.cpu_count()} cores, r = {resolution})\n\n"
            f"{dense_table(rows)}\n")
    return _written(a.out, "dense", text, rows)


def _noise_matrix(a: argparse.Namespace) -> int:
    """Every case of :func:`noise_matrix_bases` at each level, noise-free and noisy: the table of issue 30."""
    resolution = int((a.resolutions or "300").split(",")[0])
    bases = a.vessels.split(",") if a.vessels else noise_matrix_bases()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for base in bases:
            for level in (int(x) for x in a.levels.split(",")):
                plain = run_one(f"{base}@{level}", "cgal", resolution, Path(tmp))
                plain.update(base=base, level=level, noise="0")
                rows.append(plain)
                for noise in NOISE_LEVELS:
                    row = run_one(f"{base}@{level}~{noise}", "cgal", resolution, Path(tmp))
                    row.update(base=base, level=level, noise=noise)
                    rows.append(row)
                    print(noise_row(row, plain), flush=True)
    text = (f"# Noise matrix ({time.strftime('%Y-%m-%d')}, {os.cpu_count()} cores, r = {resolution})\n\n"
            f"{noise_table(rows)}\n")
    return _written(a.out, "noise", text, rows)


def _written(out: Path, stem: str, text: str, data) -> int:
    """Print the tables and write them as ``stem.md`` and the rows as ``stem.json`` into ``out``."""
    print(text)
    out.mkdir(parents=True, exist_ok=True)
    (out / f"{stem}.md").write_text(text)
    (out / f"{stem}.json").write_text(json.dumps(data, indent=1))
    return 0


def noise_row(row: dict, plain: dict) -> str:
    """One line of the noise table: a noisy run against the noise-free run of its vessel and density."""
    head = f"| {row['base']} | ×{4 ** row['level']} | ±{row['noise']} |"
    if "error" in row or "error" in plain:
        return head + f" error: {(row.get('error') or plain.get('error'))[-120:]} | | | | | | | |"
    crossing = sum(r["crossing_faces"] for r in row["repairs"])
    regions = sum(len(r["regions"]) for r in row["repairs"])
    shift = max((r["max_displacement_mm"] for r in row["repairs"]), default=0.0)
    cap = (row["capacity_ml"] / plain["capacity_ml"] - 1.0) * 100 if row["capacity_ml"] and plain["capacity_ml"] else math.nan
    curve = max((abs(x / row["capacity_ml"] - y / plain["capacity_ml"]) * 100
                 for x, y in zip(row["levels_ml"], plain["levels_ml"])), default=math.nan) if row["capacity_ml"] else math.nan
    bound = (row.get("field_proxies") or {}).get("bound_mm")
    return (head + f" {row['shell_faces']} | {crossing} | {regions} | {shift:.3f} | {cap:+.3f} | {curve:.3f} | "
            f"{row['seconds']:.1f} ({plain['seconds']:.1f}) | {row['peak_mb']:.0f} ({plain['peak_mb']:.0f}) | "
            f"{'-' if bound is None else f'{bound:.3g}'} | {row['valid'] and row['converged']} |")


def noise_table(rows: list[dict]) -> str:
    lines = ["| vessel | faces | noise mm | S faces | crossing faces | repaired regions | largest displacement mm | "
             "capacity vs noise-free % | filling curve vs noise-free (points) | seconds (noise-free) | peak MB (noise-free) | "
             "field proxy bound mm | valid |", "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    plain = {(r["base"], r["level"]): r for r in rows if r["noise"] == "0"}
    lines += [noise_row(r, plain[(r["base"], r["level"])]) for r in rows if r["noise"] != "0"]
    return "\n".join(lines)


if __name__ == "__main__":
    raise SystemExit(main())
