"""Renders the dolphin jump like the paper's figs. 9-11: the water surface (the phase field's 0.5
iso-surface) with the body, at the paper's times t_i = 0.6 + 0.45 (i - 1) s, i = 1..8 (the nearest
snapshot), offscreen with ParaView's VTK.
Usage: pvpython render_snapshots.py RUN_DIR OUT_DIR [VIEW]   (without a display: xvfb-run -a pvpython ...;
Debian's ParaView renders through X)
VIEW: "side" (the default; the x-y plane, the jump from right to left as in fig. 13), "front" or
"top". Writes OUT_DIR/snapshot_<i>_<view>.png and prints the time of each."""
import glob
import os
import sys

import h5py
import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkImageData, vtkPolyData
from vtkmodules.vtkFiltersCore import vtkCellDataToPointData, vtkContourFilter, vtkPolyDataNormals
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderWindow, vtkRenderer,
                                         vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the rendering backend)

TIMES = [0.6 + 0.45 * (i - 1) for i in range(1, 9)]


def snapshots(run):
    out = []
    for p in sorted(glob.glob(os.path.join(run, "fields", "fields_*.h5"))):
        with h5py.File(p, "r") as f:
            out.append((float(np.ravel(f.attrs["time"])[0]), p))
    return out


def surface_actor(path, origin, mirror_z):
    with h5py.File(path, "r") as f:
        phi = f["phase"][()]  # (nz, ny, nx)
        dx = float(np.ravel(f.attrs["dx"])[0])
    if mirror_z:  # the half box z >= 0 and its mirror image
        phi = np.concatenate([phi[::-1], phi], axis=0)
        origin = (origin[0], origin[1], origin[2] - phi.shape[0] // 2 * dx)
    nz, ny, nx = phi.shape
    img = vtkImageData()
    img.SetDimensions(nx + 1, ny + 1, nz + 1)
    img.SetOrigin(*origin)
    img.SetSpacing(dx, dx, dx)
    arr = numpy_to_vtk(np.ascontiguousarray(phi.ravel()), deep=True)
    arr.SetName("phase")
    img.GetCellData().SetScalars(arr)
    c2p = vtkCellDataToPointData()
    c2p.SetInputData(img)
    iso = vtkContourFilter()
    iso.SetInputConnection(c2p.GetOutputPort())
    iso.SetValue(0, 0.5)
    nrm = vtkPolyDataNormals()
    nrm.SetInputConnection(iso.GetOutputPort())
    m = vtkPolyDataMapper()
    m.SetInputConnection(nrm.GetOutputPort())
    m.ScalarVisibilityOff()
    a = vtkActor()
    a.SetMapper(m)
    a.GetProperty().SetColor(0.35, 0.6, 0.9)
    a.GetProperty().SetAmbient(0.35)
    a.GetProperty().SetDiffuse(0.65)
    a.GetProperty().SetOpacity(0.85)
    return a


def body_actor(path, mirror_z):
    with h5py.File(path, "r") as f:
        if "body_vertices" not in f:
            return None
        v = f["body_vertices"][()]
        t = f["body_triangles"][()].astype(np.int64)
    pts = vtkPoints()
    pts.SetData(numpy_to_vtk(np.ascontiguousarray(v), deep=True))
    cells = vtkCellArray()
    conn = np.hstack([np.full((len(t), 1), 3, dtype=np.int64), t]).ravel()
    cells.SetCells(len(t), numpy_to_vtkIdTypeArray(conn, deep=True))
    pd = vtkPolyData()
    pd.SetPoints(pts)
    pd.SetPolys(cells)
    nrm = vtkPolyDataNormals()
    nrm.SetInputData(pd)
    m = vtkPolyDataMapper()
    m.SetInputConnection(nrm.GetOutputPort())
    a = vtkActor()
    a.SetMapper(m)
    a.GetProperty().SetColor(0.45, 0.45, 0.5)
    return a


def main():
    run, out = sys.argv[1], sys.argv[2]
    view = sys.argv[3] if len(sys.argv) > 3 else "side"
    os.makedirs(out, exist_ok=True)
    snaps = snapshots(run)
    if not snaps:
        sys.exit("render_snapshots: no snapshots in %s" % run)
    import json
    with open(os.path.join(run, "summary.json")) as f:
        s = json.load(f)
    origin = tuple(s["origin_m"]) if "origin_m" in s else (-12.0, -3.0, 0.0)
    mirror_z = abs(origin[2]) < 1e-12  # the half box of the symmetric case
    for i, want in enumerate(TIMES, start=1):
        t, path = min(snaps, key=lambda x: abs(x[0] - want))
        if abs(t - want) > 0.05:  # the fields come every 0.15 s; past the run's end
            print("snapshot %d: t_%d = %.2f s: no field within 0.05 s (nearest %.3f s), not rendered" % (i, i, want, t))
            continue
        ren = vtkRenderer()
        ren.SetBackground(1, 1, 1)
        ren.TwoSidedLightingOn()
        ren.AddActor(surface_actor(path, origin, mirror_z))
        b = body_actor(path, mirror_z)
        if b:
            ren.AddActor(b)
        cam = ren.GetActiveCamera()
        focus = (-4.0, 4.5, 0.0)
        cam.SetFocalPoint(*focus)
        if view == "front":
            cam.SetPosition(focus[0] - 18, focus[1] + 4, focus[2])
        elif view == "top":
            cam.SetPosition(focus[0], focus[1] + 18, focus[2] + 0.01)
        else:
            cam.SetPosition(focus[0] + 2, focus[1] + 6, focus[2] + 18)
        cam.SetViewUp(0, 1, 0) if view != "top" else cam.SetViewUp(-1, 0, 0)
        cam.SetViewAngle(40)
        win = vtkRenderWindow()
        win.SetOffScreenRendering(1)
        win.AddRenderer(ren)
        win.SetSize(800, 500)
        win.Render()
        grab = vtkWindowToImageFilter()
        grab.SetInput(win)
        grab.Update()
        w = vtkPNGWriter()
        name = os.path.join(out, "snapshot_%d_%s.png" % (i, view))
        w.SetFileName(name)
        w.SetInputConnection(grab.GetOutputPort())
        w.Write()
        print("snapshot %d: t_%d = %.2f s, rendered at t = %.3f s: %s" % (i, i, want, t, name))


if __name__ == "__main__":
    main()
