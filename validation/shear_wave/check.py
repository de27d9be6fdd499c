#!/usr/bin/python3
"""Decaying shear wave: measured viscosity from the amplitude decay A(t) = A0 exp(-nu k^2 t), k = 2 pi / L.

The amplitude of each snapshot is the projection a(t) = (2 / ny) sum_j u_x(y_j) sin(k y_j) on the cell
centres y_j = (j + 0.5) dx; nu_measured = -slope(log a, t) / k^2 from a least-squares line through all
snapshots after t = 0. Required for bgk, trt and central_moment: |nu_measured / nu - 1| < 1 %.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import common  # noqa: E402

NU = 1.0e-6        # m^2/s (case.toml)
TOL = 0.01         # acceptance criterion: |nu_measured / nu - 1| < 1 %
SOURCE = "linearised Navier-Stokes decaying shear wave u = A exp(-nu k^2 t) sin(k y)"
COLLISIONS = ["bgk", "trt", "central_moment"]
CASE = os.path.join(common.VALIDATION_DIR, "shear_wave")


def amplitudes(out_dir):
    """(times, projected amplitudes) over all snapshots."""
    ts, amps = [], []
    for snap in common.read_all_snapshots(out_dir):
        ny = snap["velocity"].shape[1]
        y = common.cell_centres(ny, snap["dx"])
        k = 2 * np.pi / (ny * snap["dx"])
        ts.append(snap["time"])
        amps.append(2.0 / ny * np.sum(snap["velocity"][0, :, 0, 0] * np.sin(k * y)))
    return np.array(ts), np.array(amps), k


def main():
    args = common.parse_args(__doc__.splitlines()[0])
    res = common.Results("shear_wave", args.report, args.quick)
    # quick: 0.3 e-folding times (30 s); full: the case's end_time, 100 s, about one e-folding time (103.8 s)
    over = {"output.fields_every": 2.0, "time.end_time": 30.0} if args.quick else {}
    fig, (ax_a, ax_r) = common.new_figure(2)
    for coll in COLLISIONS:
        out, summary = common.run_leap(args.leap, CASE, "shear_wave/%s%s" % (coll, "_quick" if args.quick else ""),
                                       dict(over, **{"lattice.collision": coll}))
        t, a, k = amplitudes(out)
        m = t > 0
        slope, log_a0 = np.polyfit(t[m], np.log(a[m]), 1)
        nu_m = -slope / k ** 2
        err = nu_m / NU - 1
        print("shear_wave  %s  nu_measured = %.6e m^2/s  (nu = %.1e, tau = %.3f, %d snapshots, t_end = %.0f s, "
              "nu k^2 t_end = %.2f)" % (coll, nu_m, NU, summary["tau"], m.sum(), t[-1], NU * k ** 2 * t[-1]))
        res.require("shear_wave %s nu_measured/nu - 1" % coll, float(err), "|.| < %g" % TOL,
                    "acceptance criterion; " + SOURCE, abs(err) < TOL)
        ax_a.semilogy(t, a, "o", ms=3, label="%s" % coll)
        ax_r.plot(t, a / (a[0] * np.exp(-NU * k ** 2 * t)) - 1, ".-", label=coll)
    ax_a.semilogy(t, a[0] * np.exp(-NU * k ** 2 * t), "k-", label="A0 exp(-nu k^2 t)")
    ax_a.set(xlabel="t (s)", ylabel="amplitude of u_x (m/s)", title="shear wave decay")
    ax_r.set(xlabel="t (s)", ylabel="A / A_analytic - 1", title="relative deviation")
    return res.finish(fig, (ax_a, ax_r))


if __name__ == "__main__":
    sys.exit(main())
