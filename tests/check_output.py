"""Checks what `leap run` writes, without ParaView: every HDF5 dataset the XDMF file references
exists with the stated dimensions, times match the HDF5 attributes, the series and summary are
complete. Usage: check_output.py LEAP CASE_DIR OUT_DIR"""
import csv
import json
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

leap, case, out = sys.argv[1:4]
subprocess.run([leap, "run", case, "-o", out], check=True)
root = ET.parse(os.path.join(out, "fields.xdmf")).getroot()
grids = root.findall("./Domain/Grid/Grid")
assert len(grids) == 5, f"expected 5 snapshots (t = 0, 0.25, 0.5, 0.75, 1 s), got {len(grids)}"
for g in grids:
    t = float(g.find("Time").get("Value"))
    dims = [int(d) for d in g.find("Topology").get("Dimensions").split()]
    assert dims == [5, 9, 17], dims  # nodes, z y x
    for a in g.findall("Attribute"):
        item = a.find("DataItem")
        fname, path = item.text.strip().split(":")
        with h5py.File(os.path.join(out, fname), "r") as h:
            shape = list(h[path].shape)
            assert shape == [int(d) for d in item.get("Dimensions").split()], (shape, item.get("Dimensions"))
            assert abs(h.attrs["time"] - t) < 1e-12, (h.attrs["time"], t)
            assert np.all(np.isfinite(h[path][...]))
with h5py.File(os.path.join(out, "fields", "fields_00000200.h5"), "r") as h:
    u = h["velocity"][...]
    # the lid drags the top layer: mean u_x of the top row lies between 0 and the lid speed
    top = u[:, -1, :, 0].mean()
    assert 0.0 < top < 0.01, top
rows = list(csv.DictReader(open(os.path.join(out, "series.csv"))))
assert len(rows) == 21, len(rows)
assert float(rows[-1]["time_s"]) == 1.0
s = json.load(open(os.path.join(out, "summary.json")))
assert s["status"] == "completed" and s["steps"] == 200, s
assert abs(s["final"]["mass_drift"]) < 1e-12, s["final"]
print("output check passed:", len(grids), "snapshots, series rows", len(rows), "top-row u_x", top)
