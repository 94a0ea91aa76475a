"""
A generated vessel with known truth
===================================

The generator (:mod:`vesselcgal.data`) makes vessels whose capacity and material volume are known
exactly; reconstructing one from S, I, E and its material volume shows how close the method gets.
"""

import tempfile
from pathlib import Path

import matplotlib.pyplot as plt

import vesselcgal
from vesselcgal.data import build_vessel
from vesselcgal.figures import write_figures

vessel = build_vessel("mug_handle")
result = vesselcgal.reconstruct(vessel.shell, vessel.inner, vessel.exterior,
                                target_volume_cm3=vessel.info["material_volume_cm3"], resolution=80)
rep = result.report
print(f"capacity {rep['capacity_ml']:.1f} ml (truth {vessel.info['capacity_ml']:.1f} ml), k = {rep['k_mm']:.2f} mm "
      f"(true wall {vessel.info['wall_thickness_mm']['rim']:.1f} mm)")

folder = Path(tempfile.mkdtemp())
write_figures(result.mesh, rep, vessel.shell, vessel.inner, folder)
fig, ax = plt.subplots(figsize=(6, 6))
ax.imshow(plt.imread(folder / "cross_section.png"))
ax.set_axis_off()
