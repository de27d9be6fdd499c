#!/usr/bin/python3
"""The sphere entry in a smaller quarter box, for resolution studies that the full box makes too costly.

    docs/experiments/sphere_entry_reduced_box.py LEAP OUT_DIR D_CELLS ANGLE [--half-width M] [--bottom M]
        [--top M] [--end S] [--set KEY=VALUE ...]

Writes OUT_DIR/case/case.toml (validation/sphere_entry's case with the box cut to x, z in [0, half
width], y in [bottom, top], dx = 25.4 mm / D_CELLS, the bottom on a whole number of cells from the
full box's -0.20 m), runs it with the given contact angle into OUT_DIR/run, and prints per phase
snapshot after the entry the contact line's polar angle and the cavity depth, with the measures of
validation/sphere_entry/check.py. Defaults: half width 3 cm (2.4 R; the full box has 6 cm), bottom
-12 cm, top +5 cm, end 48 ms from the start (about 41 ms after the entry). The walls are nearer, so
the figures are for comparing resolutions with each other, not with the full check. A record, not a
validation: docs/bodies.md (Known limits) gives what it measured.
"""
import argparse
import os
import re
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
VALIDATION = os.path.join(os.path.dirname(os.path.dirname(HERE)), "validation")
sys.path.insert(0, VALIDATION)
sys.path.insert(0, os.path.join(VALIDATION, "sphere_entry"))
import check  # noqa: E402
import common  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("leap")
    ap.add_argument("out")
    ap.add_argument("d_cells", type=float)
    ap.add_argument("angle", type=float)
    ap.add_argument("--half-width", type=float, default=0.03)
    ap.add_argument("--bottom", type=float, default=-0.12)
    ap.add_argument("--top", type=float, default=0.05)
    ap.add_argument("--end", type=float, default=0.048)
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="a further case override (a number, or a string), as leap run --set")
    a = ap.parse_args()
    dx = 0.0254 / a.d_cells
    k = round((a.bottom + 0.20) / dx)
    y0 = -0.20 + k * dx
    nx, ny = round(a.half_width / dx), round((a.top - y0) / dx)
    with open(os.path.join(VALIDATION, "sphere_entry", "case.toml")) as f:
        src = f.read()
    for pat, rep in ((r"size = \[.*?\][^\n]*\n", "cells = [%d, %d, %d]\n" % (nx, ny, nx)),
                     (r"origin = \[.*?\]", "origin = [0.0, %.12g, 0.0]" % y0),
                     (r"\ndx = [^\n]*\n", "\ndx = %.12g\n" % dx)):
        src, n = re.subn(pat, rep, src, count=1)
        if n != 1:
            raise RuntimeError("validation/sphere_entry/case.toml: no match for %r" % pat)
    case = os.path.join(a.out, "case")
    os.makedirs(case, exist_ok=True)
    with open(os.path.join(case, "case.toml"), "w") as f:
        f.write(src)
    print("%d x %d x %d cells, dx = %.4g mm, y from %.4f m" % (nx, ny, nx, 1e3 * dx, y0), flush=True)
    overrides = {"body.contact_angle": a.angle, "time.end_time": a.end, "output.fields": ["phase"],
                 "output.fields_every": 0.0025}
    for kv in a.set:
        key, value = kv.split("=", 1)
        try:
            overrides[key] = float(value)
        except ValueError:
            overrides[key] = value
    run, _ = common.run_leap(a.leap, case, os.path.abspath(os.path.join(a.out, "run")), overrides)
    b = common.read_csv_table(os.path.join(run, "body.csv"))
    t0 = check.entry_time(run)
    print("entry at %.2f ms, speed %.3f m/s" % (1e3 * t0, -np.interp(t0, b["time_s"], b["vy_m_s"])))
    print("t after entry (ms), centre speed (m/s), contact line (deg from the bottom), cavity depth (cm)")
    for s in common.read_all_snapshots(run):
        if s["time"] < t0 or s["time"] > b["time_s"][-1]:
            continue
        yc = float(np.interp(s["time"], b["time_s"], b["y_m"]))
        print("%.1f, %.2f, %g, %.2f" % (1e3 * (s["time"] - t0), -np.interp(s["time"], b["time_s"], b["vy_m_s"]),
                                        check.contact_line_angle(s, dx, yc, y0=y0),
                                        1e2 * check.cavity_depth(s, dx, yc, y0=y0)))


if __name__ == "__main__":
    main()
