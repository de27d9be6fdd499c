#!/usr/bin/python3
"""Anguilliform swimmer: the Kern & Koumoutsakos (2006) eel, self-propelled at Re = L^2 / (T nu) = 7142.

The eel's shape and curvature law as given with the IBAMR eel3d benchmark
(swimmer_kinematics_benchmarks.csv in this directory), free in its swimming plane (x, y and the yaw),
in a periodic box of water (4 L x L x L / 2; the body must not cross its ends). Required (full run, L = 48 and 64 cells, 8 periods):
  - the mean forward speed over periods 6 to 8 lies in 0.26-0.5 L/T, the range of the simulated speeds
    that lie within the experiments (CSE-lab's summary of Kern & Koumoutsakos 2006, in the CSV; exact
    steady speeds are not published in reachable sources);
  - it changes by less than 5 % between the two resolutions.
Reported: the lateral and the yaw oscillation (peak to peak over periods 6 to 8) and the wall times.
Quick (ctest): L = 32 cells for 3 periods; required: it swims head first over the third period.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import common  # noqa: E402

CASE = os.path.join(common.VALIDATION_DIR, "anguilliform_swimmer")
L, T = 1.0, 1.0                      # case.toml: m, s
SPEED_RANGE = (0.26, 0.5)            # L/T
SOURCE_SPEED = "Kern & Koumoutsakos 2006 via CSE-lab summary (swimmer_kinematics_benchmarks.csv): 0.26-0.5 L/T"
RESOLUTION_TOL = 0.05
SOURCE_RESOLUTION = "mesh independence between L = 48 and 64 cells (the swimmer's acceptance)"


def mean_speed(b, t0, t1):
    """Forward speed (towards -x, head first) from the displacement of the centre of mass over [t0, t1], L/T."""
    t, x = b["time_s"], b["x_m"]
    x0, x1 = np.interp(t0, t, x), np.interp(t1, t, x)
    return float(-(x1 - x0) / (t1 - t0) / (L / T))


def window(b, key, t0, t1):
    m = (b["time_s"] >= t0) & (b["time_s"] <= t1)
    return b[key][m]


def main():
    args = common.parse_args(__doc__.splitlines()[0])
    res = common.Results("anguilliform_swimmer", args.report, args.quick)
    cells = [32] if args.quick else [48, 64]
    periods = 3 if args.quick else 8
    fig, (ax_x, ax_u) = common.new_figure(2)
    speeds = {}
    for n in cells:
        over = {"domain.dx": L / n, "time.end_time": periods * T}
        out, summary = common.run_leap(args.leap, CASE, "anguilliform_swimmer/%s_L%d" % ("quick" if args.quick else "full", n), over)
        b = common.read_csv_table(os.path.join(out, "body.csv"))
        t0, t1 = (periods - 1) * T if args.quick else 6 * T, periods * T
        U = mean_speed(b, t0, t1)
        speeds[n] = U
        lateral = window(b, "y_m", t0, t1)
        yaw = window(b, "yaw_deg", t0, t1)
        print("anguilliform L = %d cells: mean speed %.4f L/T over %.0f-%.0f T, lateral %.4f L, yaw %.2f deg peak to peak, %.0f s wall"
              % (n, U, t0, t1, np.ptp(lateral) / L, np.ptp(yaw), summary["wall_time_s"]))
        if args.quick:
            res.require("anguilliform L = %d: mean forward speed over period %d (L/T)" % (n, periods), U, "> 0",
                        "swims head first (its law's wave travels from head to tail)", U > 0)
        else:
            lo, hi = SPEED_RANGE
            res.require("anguilliform L = %d: mean forward speed over periods 6-8 (L/T)" % n, U, "in [%g, %g]" % (lo, hi),
                        SOURCE_SPEED, lo <= U <= hi)
        res.report("anguilliform L = %d: lateral oscillation, peak to peak (L)" % n, float(np.ptp(lateral) / L))
        res.report("anguilliform L = %d: yaw oscillation, peak to peak (deg)" % n, float(np.ptp(yaw)))
        res.report("anguilliform L = %d: run time" % n, float(summary["wall_time_s"]), note="s wall")
        ax_x.plot(b["time_s"] / T, -b["x_m"] / L, label="L = %d cells" % n)
        ax_u.plot(b["time_s"] / T, -b["vx_m_s"] / (L / T), lw=0.6, label="L = %d cells" % n)
    if not args.quick:
        change = abs(speeds[64] - speeds[48]) / abs(speeds[64])
        res.require("anguilliform: speed change between L = 48 and 64 cells", change, "< %g" % RESOLUTION_TOL,
                    SOURCE_RESOLUTION, change < RESOLUTION_TOL)
    for lim in SPEED_RANGE:
        ax_u.axhline(lim, color="0.6", lw=0.8)
    ax_x.set(xlabel="t / T", ylabel="distance swum / L", title="Kern & Koumoutsakos eel, Re = 7142")
    ax_u.set(xlabel="t / T", ylabel="forward speed (L/T)", title="speed (lines: 0.26-0.5 L/T)")
    return res.finish(fig, (ax_x, ax_u))


if __name__ == "__main__":
    sys.exit(main())
