"""
How the capacity depends on the density
=======================================

The weight is measured; the density often is not (paper, Fig. 6). ``density_sensitivity`` reconstructs
the vessel for each density of a range (the fields that do not depend on k are built once) and
measures each capacity.
"""

import tempfile
from pathlib import Path

import matplotlib.pyplot as plt

from vesselcgal.data import build_vessel
from vesselcgal.sensitivity import density_sensitivity, plot_sensitivity

vessel = build_vessel("cylinder_cup")
weight = vessel.info["material_volume_cm3"] * 2.0  # a 2.0 g/cm³ cup
result = density_sensitivity(vessel.shell, vessel.inner, vessel.exterior, weight_g=weight,
                             densities=[1.8, 2.0, 2.2], resolution=60)
for row in result.rows:
    print(f"ρ = {row.density_g_cm3:.1f} g/cm³: capacity {row.capacity_ml:.1f} ml, k = {row.k_mm:.2f} mm")
path = plot_sensitivity(result, Path(tempfile.mkdtemp()) / "sensitivity.png")
fig, ax = plt.subplots(figsize=(7, 5))
ax.imshow(plt.imread(path))
ax.set_axis_off()
