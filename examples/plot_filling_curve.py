"""
A filling curve against the truth
=================================

Archaeologists compare capacities at working levels (two thirds, three quarters full). The report's
``capacity.filling_curve`` gives the volume held at every height; here against a generated bowl's
exact curve.
"""

import matplotlib.pyplot as plt

import vesselcgal
from vesselcgal.data import build_vessel

vessel = build_vessel("bowl")
rep = vesselcgal.reconstruct(vessel.shell, vessel.inner, vessel.exterior,
                             target_volume_cm3=vessel.info["material_volume_cm3"], resolution=80).report
ours = rep["capacity"]["filling_curve"]
truth = vessel.info["filling_curve"]
fig, ax = plt.subplots(figsize=(6, 4))
ax.plot([h for h, _ in truth], [v for _, v in truth], color="#1f64dc", lw=3, alpha=0.5, label="truth")
ax.plot([h for h, _ in ours], [v for _, v in ours], color="#d62728", label="reconstructed, r = 80")
for level in rep["capacity"]["levels"]:
    ax.plot(level["height_mm"], level["ml"], "o", color="#d62728")
ax.set_xlabel("fill height (mm)")
ax.set_ylabel("volume (ml)")
ax.legend()
for level, true in zip(rep["capacity"]["levels"], vessel.info["levels"]):
    print(f"{level['fraction']:.0%}: {level['ml']:.1f} ml (truth {true['ml']:.1f} ml)")
