"""
A real scan, cut open and reconstructed
=======================================

The yellow bowl of ``data/scans/`` is a complete scan: cut open as a scanner would see it, then
reconstructed from its material volume, its filling curve can be compared with the scan's own.
"""

from pathlib import Path

import matplotlib.pyplot as plt
import trimesh

import vesselcgal
from vesselcgal.capacity import measure_capacity
from vesselcgal.prepare import cut_interior

ROOT = Path.cwd()
while not (ROOT / "data" / "scans").is_dir():
    ROOT = ROOT.parent
scan = trimesh.load(ROOT / "data" / "scans" / "yellow_bowl_closed_scan.ply", process=False)
split = cut_interior(scan, band_mm=15.0)
result = vesselcgal.reconstruct(split.shell, split.inner, target_volume_cm3=abs(scan.volume) / 1000, resolution=80)
truth = measure_capacity(scan)
curve = result.report["capacity"]["filling_curve"]

fig, ax = plt.subplots(figsize=(6, 4))
ax.plot([c[0] for c in curve], [c[1] for c in curve], label="reconstructed", color="#d62728")
ax.plot(truth.curve_heights_mm, truth.curve_ml, "--", label="the scan itself", color="#1f64dc")
ax.set_xlabel("fill height (mm)")
ax.set_ylabel("volume (ml)")
ax.legend()
print(f"brim-full: {result.report['capacity_ml']:.1f} ml vs {truth.capacity_ml:.1f} ml")
