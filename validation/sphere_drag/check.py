#!/usr/bin/python3
"""Fixed sphere in a uniform stream: drag coefficient against Schiller & Naumann at Re = 20 and 100.

C_D = 24 / Re (1 + 0.15 Re^0.687) (Schiller & Naumann 1933, as given by Clift, Grace & Weber 1978,
"Bubbles, Drops and Particles", table 5.2); required within 5 % at the finest resolution (the project's
acceptance criterion), with the trend over D = 8, 12 and 16 cells shown for both. One quarter of the flow
(symmetry planes through the axis), inflow at the free-stream speed upstream, zero-gradient outflow downstream,
free-slip sides. The domain depends on Re, since the slower the flow the farther its disturbance reaches:
Re 20: inflow 15 D upstream, outflow 8 D downstream, sides 8 D from the axis (a domain study at 8 cells,
docs/bodies.md: the case file's old 5 D / 15 D / 4 D domain read 2.2 points higher; 20 D upstream or
12 D sides change it by 0.00 and about 0.2 points); Re 100: 5 D / 15 D / 4 D (blockage
pi D^2 / 4 / (8 D)^2 = 1.2 %). The drag is the hydrodynamic force LEAP writes to body.csv (momentum exchange
of the direct forcing; LEAP mirrors the quarter's load to the whole sphere), averaged over the last fifth
of the run; the run must have settled: the mean force of the last tenth within 0.5 % of that of the
tenth before (this check's criterion). Quick (ctest): Re = 20 at D = 8 cells, within 10 %.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import common  # noqa: E402

CASE = os.path.join(common.VALIDATION_DIR, "sphere_drag")
D = 0.01            # m (case.toml: radius 5 mm)
NU = 1.0e-6         # m^2/s (water, case.toml)
RHO = 1000.0        # kg/m^3
U_LAT = 0.04        # case.toml [time] lattice_velocity
TOL, TOL_QUICK, TOL_STEADY = 0.05, 0.10, 0.005
SOURCE = "Schiller & Naumann 1933, C_D = 24/Re (1 + 0.15 Re^0.687)"
# Domains in D: (upstream, downstream, sides from the axis).
DOMAIN = {20.0: (15.0, 8.0, 8.0), 100.0: (5.0, 15.0, 4.0)}
# (Re, cells per diameter, run length in D / U). Re 20 settles within 0.04 % by 12 D / U (domain study).
FULL = [(20.0, 8, 12.0), (20.0, 12, 12.0), (20.0, 16, 12.0), (100.0, 8, 30.0), (100.0, 12, 30.0), (100.0, 16, 30.0)]
# Measured (2 threads, 2-core machine): Re 20 +8.31 / +4.78 / +4.45 % in 146 / 778 / 2169 s,
# Re 100 +18.63 / +3.42 / +0.51 % in 93 / 455 / 1195 s.
QUICK = [(20.0, 8, 12.0)]


def schiller_naumann(re):
    return 24.0 / re * (1.0 + 0.15 * re ** 0.687)


def main():
    args = common.parse_args(__doc__.splitlines()[0])
    res = common.Results("sphere_drag", args.report, args.quick)
    runs = QUICK if args.quick else FULL
    fig, (ax_t, ax_n) = common.new_figure(2)
    results = {}
    for re, n, lengths in runs:
        U = re * NU / D
        dx = D / n
        up, down, side = DOMAIN[re]
        over = {"domain.dx": dx, "domain.size": [(up + down) * D, side * D, side * D],
                "domain.origin": [-up * D, 0.0, 0.0], "time.peak_speed": U, "time.end_time": lengths * D / U,
                "boundary.x_min": common.RawToml('{ type = "velocity", velocity = [%r, 0.0, 0.0] }' % U),
                "initial.velocity": [U, 0.0, 0.0], "output.series_every": lengths * D / U / 200,
                "output.fields_every": lengths * D / U / 2}
        out, summary = common.run_leap(args.leap, CASE, "sphere_drag/Re%g_D%d" % (re, n), over)
        b = common.read_csv_table(os.path.join(out, "body.csv"))
        t, fx = np.asarray(b["time_s"]), np.asarray(b["fx_N"])
        cd = fx / (0.5 * RHO * U * U * np.pi * D * D / 4.0)  # body.csv: the whole sphere's force (mirrored)
        T = t[-1]
        last5, last10, prev10 = t >= 0.8 * T, t >= 0.9 * T, (t >= 0.8 * T) & (t < 0.9 * T)
        value = float(cd[last5].mean())
        settle = abs(cd[last10].mean() / cd[prev10].mean() - 1.0)
        ref = schiller_naumann(re)
        err = value / ref - 1.0
        results.setdefault(re, []).append((n, value, err))
        print("sphere_drag Re %g D %d cells: C_D %.4f (Schiller-Naumann %.4f, %+.2f %%), settled to %.3f %%, %.0f s wall"
              % (re, n, value, ref, 100 * err, 100 * settle, summary["wall_time_s"]))
        finest = n == max(r[1] for r in runs if r[0] == re)
        tol = TOL_QUICK if args.quick else TOL
        if finest:
            res.require("sphere_drag Re %g: C_D / C_D(Schiller-Naumann) - 1 at D = %d cells" % (re, n), err,
                        "|.| < %g" % tol, SOURCE, abs(err) < tol, "C_D = %.4f vs %.4f" % (value, ref))
        else:
            res.report("sphere_drag Re %g: C_D / C_D(Schiller-Naumann) - 1 at D = %d cells" % (re, n), err, SOURCE,
                       "C_D = %.4f" % value)
        res.require("sphere_drag Re %g D %d: settled (change of the mean C_D between the last two tenths)" % (re, n),
                    settle, "< %g" % TOL_STEADY, "this check", settle < TOL_STEADY)
        res.report("sphere_drag Re %g D %d run time" % (re, n), float(summary["wall_time_s"]), note="s wall")
        ax_t.plot(t * U / D, cd, label="Re %g, D = %d" % (re, n))
        ax_t.axhline(ref, color="0.6", lw=0.8)
    for re, rows in results.items():
        rows = np.array(rows)
        ax_n.plot(rows[:, 0], 100 * rows[:, 2], "o-", label="Re %g" % re)
    ax_n.axhspan(-100 * TOL, 100 * TOL, color="0.9")
    ax_t.set(xlabel="t U / D", ylabel="C_D", ylim=(0, 6), title="drag coefficient (grey: Schiller-Naumann)")
    ax_n.set(xlabel="cells per diameter", ylabel="C_D error (%)", title="against Schiller-Naumann (band: 5 %)")
    return res.finish(fig, (ax_t, ax_n))


if __name__ == "__main__":
    sys.exit(main())
