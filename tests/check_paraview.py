"""Opens a run's fields.xdmf with ParaView's XDMF reader (pvpython, headless) and checks the
grid, time steps and arrays. Usage: pvpython --force-offscreen-rendering check_paraview.py OUT_DIR"""
import os
import sys

from paraview.simple import UpdatePipeline, XDMFReader

out = sys.argv[1]
r = XDMFReader(FileNames=[os.path.join(out, "fields.xdmf")])
times = list(r.TimestepValues)
assert len(times) == 5 and abs(times[-1] - 1.0) < 1e-12, times
UpdatePipeline(time=times[-1], proxy=r)
info = r.GetDataInformation()
assert info.GetNumberOfCells() == 16 * 8 * 4, info.GetNumberOfCells()
b = info.GetBounds()
assert all(abs(x - y) < 1e-12 for x, y in zip(b, (0, 0.016, 0, 0.008, 0, 0.004))), b
names = set(r.CellData.keys())
assert {"density", "velocity", "pressure"} <= names, names
vel = r.CellData["velocity"]
assert vel.GetNumberOfComponents() == 3
lo, hi = vel.GetRange(0)
assert 0 < hi <= 0.0101, (lo, hi)  # the lid speed bounds u_x
print("paraview check passed: cells", info.GetNumberOfCells(), "times", len(times), "u_x range", lo, hi)
