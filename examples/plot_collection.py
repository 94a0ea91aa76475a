"""
A whole collection
==================

A CSV manifest, one row per vessel, run on a local Dask cluster by ``run_batch`` (``vesselcgal
batch``): resumable, every vessel checked first, a summary at the end.
"""

import logging
import tempfile
from pathlib import Path

import matplotlib.pyplot as plt

from vesselcgal.batch import load_manifest, run_batch
from vesselcgal.data import build_vessel, write_vessel

logging.getLogger("distributed").setLevel(logging.WARNING)  # the local cluster's start-up chatter
folder = Path(tempfile.mkdtemp())
rows = ["id,shell,inner,exterior,target_volume"]
for name in ("cylinder_cup", "bowl"):
    vessel = build_vessel(name)
    paths = write_vessel(vessel, folder / name)
    rows.append(f"{name},{paths['S']},{paths['I']},{paths['E']},{vessel.info['material_volume_cm3']}")
(folder / "manifest.csv").write_text("\n".join(rows) + "\n")

summary = run_batch(load_manifest(folder / "manifest.csv"), folder / "out", workers=1, resolution=60,
                    progress=False)
for row in summary.rows:
    print(row["id"], row["status"], f"{row['capacity_ml']:.1f} ml")
fig, ax = plt.subplots(figsize=(8, 5))
ax.imshow(plt.imread(summary.png_path))
ax.set_axis_off()
