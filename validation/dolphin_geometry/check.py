#!/usr/bin/python3
"""Dolphin geometry: LEAP's dolphin surface (`leap mesh dolphin`) against its shape targets, and its views.

Runs `leap mesh dolphin` at L = 3 m (200 x 200), checks that `leap mesh info` accepts the STL, and requires
the targets of dolphin_stations.csv's header (sources there and in README.md): volume 0.316 m^3 within 3 %
(the paper, sec. 3.1), fineness L / max diameter 4.5-5.5 and the thickest section at 0.35-0.45 L (Fish &
Rohr 1999), the tail stock height / width >= 1.8 over 0.8-0.9 L, the fluke span 0.2-0.3 L (Fish 1998).
Writes the side, top, front and oblique views (views.py) to the report. Quick (ctest): the same (it is fast).
"""
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import common  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
SRC_VOLUME = "the paper, sec. 3.1: 316 kg at 1000 kg/m^3, L = 3 m"
SRC_FISH_ROHR = "Fish & Rohr 1999, SPAWAR TR 1801"
SRC_FISH = "Fish 1998, J Exp Biol 201:2867"


def number(pattern, text):
    m = re.search(pattern, text)
    if not m:
        raise RuntimeError("leap mesh dolphin: no match for %r in its output" % pattern)
    return float(m.group(1))


def main():
    args = common.parse_args(__doc__.splitlines()[0])
    res = common.Results("dolphin_geometry", args.report, args.quick)
    stl = os.path.join(args.report, "dolphin.stl")
    out = subprocess.run([args.leap, "mesh", "dolphin", "--out", stl], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print(out.stdout)
    res.require("leap mesh dolphin exit code", out.returncode, "0", "the command", out.returncode == 0)
    info = subprocess.run([args.leap, "mesh", "info", stl], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    closed = info.returncode == 0 and "watertight: yes  consistently oriented: yes" in info.stdout
    res.require("leap mesh info accepts the STL (watertight, oriented)", "yes" if closed else "no", "yes", "the mesh check", closed)
    text = out.stdout
    volume = number(r"volume: ([0-9.eE+-]+) m\^3, mass", text)
    err = abs(volume / 0.316 - 1)
    res.require("dolphin volume (m^3), relative error against 0.316", err, "< 0.03", SRC_VOLUME, err < 0.03,
                "volume %.6f m^3" % volume)
    fineness = number(r"fineness ratio L / max diameter: ([0-9.]+)", text)
    res.require("dolphin fineness ratio L / max diameter", fineness, "in [4.5, 5.5]", SRC_FISH_ROHR, 4.5 <= fineness <= 5.5)
    thickest = number(r"thickest section: [0-9.]+ m = ([0-9.]+) L", text)
    res.require("dolphin thickest section (/ L)", thickest, "in [0.35, 0.45]", SRC_FISH_ROHR, 0.35 <= thickest <= 0.45)
    stock = number(r"tail stock height / width over 0.8-0.9 L: at least ([0-9.]+)", text)
    res.require("dolphin tail stock height / width over 0.8-0.9 L", stock, ">= 1.8", SRC_FISH_ROHR, stock >= 1.8)
    span = number(r"fluke span: [0-9.]+ m = ([0-9.]+) L", text)
    res.require("dolphin fluke span (/ L)", span, "in [0.2, 0.3]", SRC_FISH, 0.2 <= span <= 0.3)
    views = subprocess.run(["/usr/bin/python3", os.path.join(HERE, "views.py"), stl, args.report],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print(views.stdout)
    res.require("views.py renders the views", views.returncode, "0", "views.py", views.returncode == 0)
    res.plots += ["dolphin_side.png", "dolphin_top.png", "dolphin_front.png", "dolphin_oblique.png"]
    return res.write()


if __name__ == "__main__":
    sys.exit(main())
