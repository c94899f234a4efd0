#!/usr/bin/env python3
"""Local feature size on a Loop limit surface and its inner medial axis, drawn with Matplotlib.

    PYTHONPATH=build/python python3 examples/python/medial_axis.py assets/hand480.off medial_axis.png

Left: the limit surface (uniform tessellation) coloured by lfs, the distance to the medial axis.
Right: the inner medial-axis soup coloured by the radius of the maximal inscribed spheres.
Read it like a notebook: each block is one cell.
"""
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib import cm, colors  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

import medialoop  # noqa: E402

mesh_path = sys.argv[1] if len(sys.argv) > 1 else "assets/hand480.off"
png_path = sys.argv[2] if len(sys.argv) > 2 else "medial_axis.png"

# %% The control mesh, its limit surface and the medial axis at foot-point level 4.
m = medialoop.load_mesh(mesh_path)
print(m)
t0 = time.time()
ax = medialoop.medial_axis(m, level=4, progress=lambda stage, f: None)
print(f"{ax}: {time.time() - t0:.1f} s, inner {ax.inner.summary['status']}, outer {ax.outer.summary['status']}")

# %% lfs at the vertices of a finer tessellation of the limit surface.
surface = medialoop.LimitSurface(m)
V, F = surface.tessellate(6)
lfs = ax.lfs(V)
D = m.diameter
print(f"lfs over {len(V)} surface points: min {lfs.min() / D:.4f} D, median {np.median(lfs) / D:.4f} D, "
      f"max {lfs.max() / D:.4f} D")

# %% The inner medial axis: soup triangles over the inscribed spheres' centres.
MA, MF = ax.inner.soup
radius = ax.inner.soup_radii
print(f"inner MA soup: {len(MF)} triangles, radius {radius[MF].min() / D:.4f} .. {radius[MF].max() / D:.4f} D")


# %% Drawing: flat-shaded triangles, colour by a per-vertex value averaged per face.
def shaded(verts, faces, values, cmap, norm, light=np.array([0.4, -0.6, 0.7])):
    tri = verts[faces]
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    n /= np.maximum(np.linalg.norm(n, axis=1), 1e-300)[:, None]
    # Two-sided lighting (the soup has no consistent outside).
    lit = 0.35 + 0.65 * np.abs(n @ (light / np.linalg.norm(light)))
    rgba = cmap(norm(values[faces].mean(axis=1)))
    rgba[:, :3] *= lit[:, None]
    return Poly3DCollection(tri, facecolors=rgba, edgecolors=rgba, linewidths=0.2)


def frame(axes, verts, title):
    lo, hi = verts.min(0), verts.max(0)
    c, r = (lo + hi) / 2, (hi - lo).max() / 2
    axes.set_xlim(c[0] - r, c[0] + r)
    axes.set_ylim(c[1] - r, c[1] + r)
    axes.set_zlim(c[2] - r, c[2] + r)
    axes.set_box_aspect((1, 1, 1), zoom=1.4)
    axes.view_init(elev=20, azim=-60)
    axes.set_axis_off()
    axes.set_title(title)


fig = plt.figure(figsize=(12, 6), dpi=100)
left = fig.add_subplot(1, 2, 1, projection="3d")
# Log scale: lfs spans decades (it tends to 0 at singular extraordinary vertices).
lnorm = colors.LogNorm(vmin=max(np.percentile(lfs, 2), 1e-6 * D), vmax=np.percentile(lfs, 99.5))
left.add_collection3d(shaded(V, F, lfs, cm.viridis, lnorm))
frame(left, V, f"lfs on the limit surface of {m.source.split('/')[-1]}")
fig.colorbar(cm.ScalarMappable(norm=lnorm, cmap=cm.viridis), ax=left, shrink=0.6, label="lfs",
             ticks=np.geomspace(lnorm.vmin, lnorm.vmax, 5), format="%.3f")

right = fig.add_subplot(1, 2, 2, projection="3d")
rnorm = colors.Normalize(vmin=radius[MF].min(), vmax=radius[MF].max())
right.add_collection3d(shaded(MA, MF, radius, cm.plasma, rnorm))
frame(right, V, "inner medial axis (soup), by sphere radius")
fig.colorbar(cm.ScalarMappable(norm=rnorm, cmap=cm.plasma), ax=right, shrink=0.6, label="radius")

fig.tight_layout()
fig.savefig(png_path)
print("wrote", png_path)
# A drawing, not an empty canvas: both panels carry hundreds of coloured triangles.
assert len(left.collections[0].get_facecolor()) == len(F) and len(right.collections[0].get_facecolor()) == len(MF)
