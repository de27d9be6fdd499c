#!/usr/bin/python3
"""Side (x-y), top (x-z), front (z-y) and oblique views of a closed triangle mesh as PNG.

Usage: /usr/bin/python3 views.py MESH.stl OUTDIR
Writes OUTDIR/dolphin_side.png, dolphin_top.png, dolphin_front.png and dolphin_oblique.png:
orthographic projections of the triangles facing the viewer, drawn far to near by their mean depth
(painter's algorithm), shaded by the angle of their normal to a light from the viewer's upper
left. Reads binary STL (what `leap mesh dolphin` writes).
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402
from matplotlib.ticker import FuncFormatter  # noqa: E402

# Binary STL: 80-byte header, uint32 count, per triangle 12 float32 (normal, 3 vertices) + uint16.
STL_TRIANGLE = np.dtype([("normal", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])


def read_binary_stl(path):
    with open(path, "rb") as f:
        data = f.read()
    count = int(np.frombuffer(data, "<u4", 1, 80)[0])
    if len(data) != 84 + STL_TRIANGLE.itemsize * count:
        sys.exit(f"{path}: not a binary STL ({len(data)} bytes for {count} triangles)")
    return np.frombuffer(data, STL_TRIANGLE, count, 84)["v"].astype(float)


def axes(toward, up):
    """Rows: the screen's right, up and towards the viewer, in mesh coordinates, for a viewer in the
    direction `toward` and the screen's up as close to `up` as it can be."""
    t = np.asarray(toward, float) / np.linalg.norm(toward)
    r = np.cross(up, t)
    r /= np.linalg.norm(r)
    return np.array([r, np.cross(t, r), t])


# Each view: file, title, screen axes in mesh coordinates (right, up), axis labels (None: no ticks).
VIEWS = [
    ("dolphin_side.png", "side view, from +z (head to the left)", axes([0, 0, 1], [0, 1, 0]), "x (m)",
     "y (m)"),
    ("dolphin_top.png", "top view, from +y (dorsal)", axes([0, 1, 0], [0, 0, -1]), "x (m)", "z (m)"),
    ("dolphin_front.png", "front view, from -x (the rostrum towards the viewer)", axes([-1, 0, 0], [0, 1, 0]),
     "z (m)", "y (m)"),
    ("dolphin_oblique.png", "oblique view, from the front left and above",
     axes([-0.6, 0.5, 0.62], [0, 1, 0]), None, None),
]


def draw(tri, out, title, frame, xlabel, ylabel):
    normals = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    normals /= np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-300)
    screen = tri @ frame.T  # (right, up, toward)
    n = normals @ frame.T
    facing = n[:, 2] > 0
    screen, n = screen[facing], n[facing]
    order = np.argsort(screen[:, :, 2].mean(axis=1))  # far first
    screen, n = screen[order], n[order]
    # Light from the viewer, up and to the left; a little specular for the curvature.
    light = np.array([-0.4, 0.6, 0.7])
    light /= np.linalg.norm(light)
    lambert = np.clip(n @ light, 0, 1)
    base = np.array([0.42, 0.52, 0.62])  # dolphin grey-blue
    colours = np.clip((0.25 + 0.75 * lambert)[:, None] * base[None, :] + 0.15 * lambert[:, None] ** 8, 0, 1)
    polys = screen[:, :, :2]
    lo, hi = polys.reshape(-1, 2).min(axis=0), polys.reshape(-1, 2).max(axis=0)
    pad = 0.05 * (hi - lo).max()
    width = 11.0
    height = max(2.5, width * (hi[1] - lo[1] + 2 * pad) / (hi[0] - lo[0] + 2 * pad))
    fig, ax = plt.subplots(figsize=(width, height + 0.8))
    ax.add_collection(PolyCollection(polys, facecolors=colours, edgecolors=colours, linewidths=0.2))
    ax.set_xlim(lo[0] - pad, hi[0] + pad)
    ax.set_ylim(lo[1] - pad, hi[1] + pad)
    ax.set_aspect("equal")
    ax.set_title(title)
    if xlabel is None:
        ax.set_axis_off()
    else:
        # Tick labels in mesh coordinates (the top view's screen up is -z).
        for axis, row in ((ax.xaxis, frame[0]), (ax.yaxis, frame[1])):
            sign = row[np.argmax(np.abs(row))]
            axis.set_major_formatter(FuncFormatter(lambda v, _, s=sign: f"{s * v + 0.0:g}"))
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.grid(True, lw=0.3, alpha=0.5)
    fig.tight_layout()
    fig.savefig(out, dpi=150)
    plt.close(fig)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    tri = read_binary_stl(sys.argv[1])
    os.makedirs(sys.argv[2], exist_ok=True)
    for name, title, frame, xlabel, ylabel in VIEWS:
        out = os.path.join(sys.argv[2], name)
        draw(tri, out, title, frame, xlabel, ylabel)
        print(out)


if __name__ == "__main__":
    main()
