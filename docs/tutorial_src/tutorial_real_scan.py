"""
From a real scan to its capacity
================================

A coffee mug, scanned whole (``data/scans/coffeemug_closed_scan.ply``, CC BY). An optical scanner
sees its outside and only a band of its inside below the rim; the rest of the inside is what
vesselcgal reconstructs. Because this scan is complete, we can cut its inside away as a scanner
would miss it, reconstruct it from the weight alone, and compare with the truth.
"""

# %%
# 1. Read the scan
# ----------------
# Any format trimesh reads; millimetres and +z up unless told otherwise.
from pathlib import Path

import matplotlib.pyplot as plt
import trimesh

import vesselcgal
from vesselcgal.capacity import measure_capacity
from vesselcgal.figures import write_figures
from vesselcgal.prepare import cut_interior

ROOT = Path.cwd()
while not (ROOT / "data" / "scans").is_dir():  # the repository's root, from wherever the build runs
    ROOT = ROOT.parent
scan = trimesh.load(ROOT / "data" / "scans" / "coffeemug_closed_scan.ply", process=False)
print(f"{len(scan.faces)} faces, {scan.extents.round(1)} mm, closed: {scan.is_watertight}")
print(f"material volume {abs(scan.volume) / 1000:.2f} cm³")

# %%
# 2. What an optical scanner would see
# ------------------------------------
# ``cut_interior`` keeps the outside S (open at the mouth) and the inside I down to 20 mm under the
# rim, as a structured-light scanner sees it through the mouth. The rest of the inside is gone.
split = cut_interior(scan, band_mm=20.0)
print(f"S: {len(split.shell.faces)} faces, I: {len(split.inner.faces)} faces, "
      f"brim at {split.fill_height_mm:.1f} mm")

# %%
# 3. Reconstruct from the weight
# ------------------------------
# A potter weighs the mug (here: the scan's own volume at a density of 2.3 g/cm³, so the weight is
# what a scale would show) and gives the density. The resolution is low so that this page builds in
# seconds; the default is 300.
density = 2.3
weight = abs(scan.volume) / 1000 * density
result = vesselcgal.reconstruct(split.shell, split.inner, weight_g=weight, density_g_cm3=density, resolution=100)
rep = result.report
print(f"converged: {rep['converged']}, valid: {rep['valid']}, {len(rep['iterations'])} full builds")
for i, it in enumerate(rep["iterations"], 1):
    print(f"  iteration {i}: k = {it['k_mm']:.3f} mm, V(k) = {it['volume_cm3']:.3f} cm³, δ = {it['delta']:+.1e}")
print(f"capacity {rep['capacity_ml']:.1f} ml, wall offset k = {rep['k_mm']:.2f} mm")

# %%
# 4. The figures
# --------------
# ``vesselcgal reconstruct --figures DIR`` writes these; here ``write_figures`` does, and we show
# them. The cross-section: the reconstructed inner surface red, the shell yellow, the scanned inside blue.
import tempfile  # noqa: E402

folder = Path(tempfile.mkdtemp())
written = write_figures(result.mesh, rep, split.shell, split.inner, folder)
print("written:", ", ".join(sorted(p.name for p in written.values())))
for name in ("cross_section.png", "filling_curve.png", "thickness_profile.png", "convergence.png"):
    fig, ax = plt.subplots(figsize=(7, 7))
    ax.imshow(plt.imread(folder / name))
    ax.set_axis_off()

# %%
# 5. The report
# -------------
# ``vesselcgal reconstruct`` writes it beside the mesh as JSON (all its fields:
# :doc:`/reference/report`). A few of them:
import json  # noqa: E402

keys = ("target_volume_cm3", "material_volume_cm3", "relative_error", "converged", "valid", "k_mm", "capacity_ml",
        "fill_plane_height_mm", "floor_height_mm", "resolution", "engine")
print(json.dumps({key: rep[key] for key in keys}, indent=1))
print("levels:", json.dumps(rep["capacity"]["levels"]))
print("wall thickness (mm):", json.dumps(rep["geometry"]["wall_thickness_mm"]))

# %%
# 6. Against the truth
# --------------------
# The scan is complete, so its own capacity is the truth: measured the same way, brim-full and at the
# heights of a quarter, a half and three quarters of the scan's inner height (floor to brim).
from vesselcgal.capacity import capacity_at  # noqa: E402

truth = measure_capacity(scan)
print(f"brim-full: reconstructed {rep['capacity_ml']:.1f} ml, scan {truth.capacity_ml:.1f} ml "
      f"({(rep['capacity_ml'] / truth.capacity_ml - 1) * 100:+.2f} %)")
for fraction, height, ml in truth.levels[:-1]:
    ours = capacity_at(result.mesh, height)
    print(f"  at {height:5.1f} mm ({fraction:.0%} of the inner height): reconstructed {ours:6.1f} ml, scan {ml:6.1f} ml "
          f"({(ours - ml) / truth.capacity_ml * 100:+.2f} % of the brim-full capacity)")

# %%
# Brim-full matches because the material volume is met: what the wall does not hold, the cavity does.
# Below the brim the paper's uniform wall differs from this mug's real one: it is slip-cast, thick
# under the rim, thinner in the middle and thick at the floor, and no scan shows the middle or the floor.
#
# 7. Caliper measurements
# -----------------------
# A potter's calipers do: the base at the centre, and the wall at mid-height (40 mm above the lowest
# point: 4.0 mm). With them the fitted thickness model (:doc:`/guide/thickness`) follows the real wall
# where they were taken; how much that moves the levels depends on how the wall varies between them.
from vesselcgal.validate import closed_base_thickness  # noqa: E402

base_mm, _ = closed_base_thickness(scan, truth)  # what calipers would read on this mug
fitted = vesselcgal.reconstruct(split.shell, split.inner, weight_g=weight, density_g_cm3=density, resolution=100,
                                base_thickness_mm=base_mm, wall_thickness="40:4.0")
print(f"base {base_mm:.1f} mm, wall 4.0 mm at 40 mm: model {fitted.report['thickness_model']['model']}, "
      f"brim-full {fitted.report['capacity_ml']:.1f} ml")
for fraction, height, ml in truth.levels[:-1]:
    uniform, measured = capacity_at(result.mesh, height), capacity_at(fitted.mesh, height)
    print(f"  {fraction:.0%}: uniform {(uniform - ml) / truth.capacity_ml * 100:+.2f} %, "
          f"measured {(measured - ml) / truth.capacity_ml * 100:+.2f} % of the brim-full capacity")
