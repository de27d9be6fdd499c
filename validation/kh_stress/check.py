#!/usr/bin/python3
"""Stability in the paper's regime: air blown at -5 m/s over still water, 4 x 3 x 2 m, dx = 0.05 m, 2 s.

Required (the project's stability criteria): with Vreman LES on (case.toml [les]), the run completes (no blow-up), relative
phase-mass drift below 0.1 %, and phi within [-0.01, 1.01] over the whole run (from series.csv).
Quick (ctest): the same criteria over the first 0.25 s.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import common  # noqa: E402

CASE = os.path.join(common.VALIDATION_DIR, "kh_stress")
SOURCE = "the project's stability criteria (paper sec. 3 set-up)"


def main():
    args = common.parse_args(__doc__.splitlines()[0])
    res = common.Results("kh_stress", args.report, args.quick)
    out, summary = common.run_leap(args.leap, CASE, "kh_stress", until=0.25 if args.quick else None)
    series = common.read_series(out)
    phi_min, phi_max = float(np.min(series["phi_min"])), float(np.max(series["phi_max"]))
    drift = abs(summary["final"]["phase_mass_drift"])
    res.require("kh_stress LES model", summary["les"], "vreman", "the project's stability criteria: LES on", summary["les"] == "vreman")
    res.require("kh_stress run status", summary["status"], "completed", SOURCE, summary["status"] == "completed")
    res.require("kh_stress phase mass drift", drift, "< 1e-3", SOURCE, drift < 1e-3)
    res.require("kh_stress phi range", "[%.3e, %.6f]" % (phi_min, phi_max), "within [-0.01, 1.01]", SOURCE,
                phi_min >= -0.01 and phi_max <= 1.01)
    res.report("kh_stress peak lattice velocity", float(np.max(series["max_lattice_velocity"])), SOURCE,
               "wall %.1f s, %.1f MLUPS" % (summary["wall_time_s"], summary["mlups"]))
    fig, (ax_u, ax_p) = common.new_figure(2)
    ax_u.plot(series["time_s"], series["max_lattice_velocity"])
    ax_u.set(xlabel="t (s)", ylabel="max lattice velocity", title="peak lattice velocity")
    ax_p.plot(series["time_s"], series["phi_min"], label="phi min")
    ax_p.plot(series["time_s"], np.asarray(series["phi_max"]) - 1, label="phi max - 1")
    ax_p.set(xlabel="t (s)", title="phase-field bounds")
    return res.finish(fig, (ax_p,))


if __name__ == "__main__":
    sys.exit(main())
