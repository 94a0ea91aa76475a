"""
The paper's stages, drawn from the voxel reference engine
=========================================================

Each field of the method on the cross-section through a generated thick-floored beaker's axis (the x–z plane), at a
low resolution. The voxel engine is the paper-faithful reference; the cgal engine computes the same
fields in blocks near the surface only.
"""

import matplotlib.pyplot as plt
import numpy as np

from vesselcgal.data import build_vessel
from vesselcgal.engines.voxel import VoxelEngine
from vesselcgal.options import ReconstructOptions
from vesselcgal.pipeline import check_inputs
from vesselcgal.stages.constraints import extrude_patch, out_depth, signed_distance_in_box
from vesselcgal.stages.offset import offset_field

vessel = build_vessel("beaker_thick_floor")
options = ReconstructOptions(target_volume_cm3=vessel.info["material_volume_cm3"], resolution=90, engine="voxel")
checked = check_inputs(vessel.shell, vessel.inner, vessel.exterior, options)
engine = VoxelEngine(checked.inputs, options.resolution, checked.hull, grid=checked.grid)
k = 4.0
fields = {
    "distance": engine.distance_e,                     # D_E (§II-B)
    "inside": engine.inside_e,                         # B_inner (§II-C)
    "offset": np.where(engine.inside_e, offset_field(engine.distance_e, k), np.nan),  # D(k), Eq. 2
    "constrained": engine.cavity_field(k),             # with I_in / I_out (Eq. 3) and the mouth: > 0 is cavity
}
grid = engine.grid
xs, ys, zs = grid.axes()
j = int(np.argmin(np.abs(ys - 0.0)))  # the plane y = 0 through the axis
extent = [xs[0], xs[-1], zs[0], zs[-1]]


def show(ax, field, title, cmap="RdBu", symmetric=True, lim=None):
    sl = np.asarray(field[:, j, :], dtype=float).T
    lim = lim or (float(np.nanmax(np.abs(sl))) if symmetric else None)
    im = ax.imshow(sl, origin="lower", extent=extent, cmap=cmap, vmin=-lim if symmetric else None,
                   vmax=lim if symmetric else None)
    ax.set_title(title, fontsize=10)
    ax.set_xlabel("x (mm)")
    plt.colorbar(im, ax=ax, shrink=0.7)


# %%
# D_E, the unsigned distance to E, and B_inner, the inside of E with its holes closed
fig, axes = plt.subplots(1, 2, figsize=(10, 4.5))
show(axes[0], fields["distance"], "D_E (mm)", cmap="viridis", symmetric=False)
show(axes[1], fields["inside"].astype(float), "B_inner (1 inside)", cmap="Greys", symmetric=False)
axes[0].set_ylabel("z (mm)")

# %%
# ``D(k) = |D_E − k/2| − k/2`` inside B_inner (Eq. 2), and the constraints of I: D_new (Eq. 3)
fig, axes = plt.subplots(1, 2, figsize=(10, 4.5))
show(axes[0], fields["offset"], f"D(k), k = {k} mm")
show(axes[1], fields["constrained"], "the cavity field: D_new (Eq. 3) with the mouth; > 0 cavity")
axes[0].set_ylabel("z (mm)")

# %%
# I_in and I_out: the scanned inside I extruded along its normals by k (into the cavity) and against
# them to the offset wall, as signed distance fields (negative inside each solid). Eq. 3 keeps the
# cavity out of I_out's solid and in I_in's, so the scanned inside stays exact.
inner = checked.inputs.inner
n = len(inner.vertices)
solids = {"I_in": extrude_patch(inner.vertices, inner.faces, engine.inner_normals, np.full(n, k)),
          "I_out": extrude_patch(inner.vertices, inner.faces, engine.inner_normals,
                                 -out_depth(engine.inner_wall, k, grid.spacing))}
fig, axes = plt.subplots(1, 2, figsize=(10, 4.5))
for ax, (name, solid) in zip(axes, solids.items()):
    box, values = signed_distance_in_box(solid, grid)
    full = np.full(grid.shape, np.nan)
    full[box] = values
    show(ax, full, f"D_{name[2:]}: signed distance to {name} (mm)", lim=2 * k)  # ±2k: the solids show
axes[0].set_ylabel("z (mm)")

# %%
# The zero isosurface of D_new is the inner surface: here its section against the shell's
fig, ax = plt.subplots(figsize=(5, 5))
sl = np.asarray(fields["constrained"][:, j, :], dtype=float).T
ax.contour(xs, zs, sl, levels=[0], colors="#d62728")
ax.contour(xs, zs, np.asarray(fields["distance"][:, j, :], dtype=float).T, levels=[0.5 * grid.spacing],
           colors="#f0be14")
ax.set_aspect("equal")
ax.set_title("inner surface (red) and E (yellow) at k = 4 mm", fontsize=10)
