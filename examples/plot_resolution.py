"""
Choosing the resolution: accuracy against time
==============================================

The resolution r is the number of cells along the vessel's longest side. Here one generated vessel
with a handle, reconstructed at several r: the error of its brim-full capacity and of its filling
curve against the exact truth, and the time each run took on the machine that built this page.
"""

import time

import matplotlib.pyplot as plt
import numpy as np

import vesselcgal
from vesselcgal.data import build_vessel

vessel = build_vessel("mug_handle")
truth_levels = [lv["ml"] for lv in vessel.info["levels"]]
rows = []
for r in (50, 80, 120, 160):
    t0 = time.perf_counter()
    rep = vesselcgal.reconstruct(vessel.shell, vessel.inner, vessel.exterior,
                                 target_volume_cm3=vessel.info["material_volume_cm3"], resolution=r).report
    seconds = time.perf_counter() - t0
    brim = abs(rep["capacity_ml"] / vessel.info["capacity_ml"] - 1) * 100
    curve = max(abs(lv["ml"] / t - 1) * 100 for lv, t in zip(rep["capacity"]["levels"], truth_levels))
    rows.append((r, seconds, brim, curve))
    print(f"r = {r:3d}: {seconds:5.1f} s, brim-full error {brim:.3f} %, largest level error {curve:.3f} %")

r, seconds, brim, curve = map(np.array, zip(*rows))
fig, ax = plt.subplots(figsize=(6, 4))
ax.plot(r, curve, "o-", color="#d62728", label="largest error at 25/50/75/100 % (%)")
ax.plot(r, brim, "s-", color="#1f64dc", label="brim-full error (%)")
ax.set_xlabel("resolution r (cells along the longest side)")
ax.set_ylabel("error (%)")
ax2 = ax.twinx()
ax2.plot(r, seconds, "^--", color="#555555", label="seconds")
ax2.set_ylabel("seconds per vessel")
ax.legend(loc="upper center", fontsize=8)
