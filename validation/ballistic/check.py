#!/usr/bin/python3
"""Ballistic flight: a free sphere through air against the paper's trajectory (35).

x_b(t) = x0 + v0 t cos(alpha), y_b(t) = y0 + v0 t sin(alpha) - g t^2 / 2 (paper eq. 35). Required:
the largest distance between LEAP's centre of mass (body.csv) and (35) over the flight below 0.5 % of the
range v0^2 sin(2 alpha) / g. The sphere is steel (7800 kg/m^3) so that the air drag, which (35) neglects,
stays near 0.1 % of the range; the measured deviation is reported with the air force. Quick (ctest): the
first 0.3 s at the same resolution, the same tolerance.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import common  # noqa: E402

CASE = os.path.join(common.VALIDATION_DIR, "ballistic")
V0, ALPHA, G = 6.0, np.radians(45.0), 9.81   # case.toml
X0, Y0 = 0.0, 0.0
TOL = 0.005
SOURCE = "paper eq. (35), ballistic trajectory"


def main():
    args = common.parse_args(__doc__.splitlines()[0])
    res = common.Results("ballistic", args.report, args.quick)
    over = {"time.end_time": 0.3} if args.quick else {}
    out, summary = common.run_leap(args.leap, CASE, "ballistic/%s" % ("quick" if args.quick else "full"), over)
    b = common.read_csv_table(os.path.join(out, "body.csv"))
    t, x, y = b["time_s"], b["x_m"], b["y_m"]
    xb = X0 + V0 * t * np.cos(ALPHA)
    yb = Y0 + V0 * t * np.sin(ALPHA) - 0.5 * G * t * t
    rng = V0 * V0 * np.sin(2 * ALPHA) / G
    dev = np.hypot(x - xb, y - yb)
    worst = float(dev.max() / rng)
    print("ballistic: range %.4f m, largest deviation %.4g m (%.3f %% of the range) at t = %.3f s, %.0f s wall"
          % (rng, dev.max(), 100 * worst, t[int(np.argmax(dev))], summary["wall_time_s"]))
    res.require("ballistic: max |x - x_b(t)| / range over %.2f s" % t[-1], worst, "< %g" % TOL, SOURCE, worst < TOL)
    res.report("ballistic: air force at the end (N)", float(np.hypot(b["fx_N"][-1], b["fy_N"][-1])),
               note="weight %.1f N" % (7800 * 4 / 3 * np.pi * 0.1 ** 3 * G))
    res.report("ballistic run time", float(summary["wall_time_s"]), note="s wall")
    fig, (ax_p, ax_d) = common.new_figure(2)
    ax_p.plot(xb, yb, "k-", lw=0.8, label="(35)")
    ax_p.plot(x, y, "o", ms=2, label="LEAP")
    ax_p.set(xlabel="x (m)", ylabel="y (m)", title="trajectory", aspect="equal")
    ax_d.plot(t, 100 * dev / rng)
    ax_d.axhline(100 * TOL, color="0.6", lw=0.8)
    ax_d.set(xlabel="t (s)", ylabel="deviation (% of range)", title="distance from (35)")
    return res.finish(fig, (ax_p,))


if __name__ == "__main__":
    sys.exit(main())
