#!/usr/bin/python3
"""Rigid exit: a rigid dolphin leaving the water flies the ballistic curve once it is out.

The dolphin (L = 3 m, density 1000 kg/m^3) starts with its centre 1.5 m below a still surface, at 7 m/s
along its axis, 60 degrees above the horizontal. Once no part of it is below the undisturbed surface
(body.csv low_m > y_I), only the air acts on it, and its centre of mass follows the ballistic curve
(the paper's eq. (35)) fitted to its position and velocity at that moment. Required: the largest
distance between LEAP's centre of mass and that curve, from the full exit up to the moment the body
touches the surface again, within 1 % of the apex height above the surface (the apex of the fitted
curve less y_I). Reported: the force history of the crossing, the speed at the first touch of the
surface (the head reaching y_I), at the centre's crossing and at the full exit. The full check runs dx = 0.1 m and 0.05 m (L = 30 and 60 cells), both required, and the
no-slip wall with the same inside, reported: how far it gets (docs/bodies.md, "The inside of a
body"). Quick (ctest): dx = 0.1 m, the same tolerance. (At dx = 0.2 m, L = 15 cells, the deviation
was 1.16 %: the interface, 4 cells wide, reaches 0.4 m above the surface.)
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import common  # noqa: E402

CASE = os.path.join(common.VALIDATION_DIR, "rigid_exit")
Y_I, G = 1.5, 9.81                       # case.toml: surface level (m), gravity (m/s^2)
TOL = 0.01
SOURCE = "paper eq. (35), ballistic trajectory, fitted at the full exit"


def exit_check(res, leap, dx, name, until=None):
    """One run at cell size dx: the required ballistic figure and the reported ones; returns the series."""
    out, summary = common.run_leap(leap, CASE, "rigid_exit/" + name, {"domain.dx": dx}, until=until)
    mass = float(summary["body"]["mass_kg"])
    b = common.read_csv_table(os.path.join(out, "body.csv"))
    t, x, y, vx, vy = b["time_s"], b["x_m"], b["y_m"], b["vx_m_s"], b["vy_m_s"]
    low, high, fx, fy = b["low_m"], b["high_m"], b["fx_N"], b["fy_N"]
    speed = np.hypot(vx, vy)
    label = "dx = %g m" % dx
    out_idx = np.nonzero(low > Y_I)[0]
    if len(out_idx) == 0:
        res.require("rigid_exit %s: full exit" % label, "never", "leaves the water", SOURCE, False,
                    "lowest point at most %.3f m, surface %.1f m" % (low.max(), Y_I))
        return None
    e = int(out_idx[0])
    back = np.nonzero((np.arange(len(t)) > e) & (low <= Y_I))[0]
    r = int(back[0]) if len(back) else len(t) - 1
    tt = t[e:r + 1] - t[e]
    xb = x[e] + vx[e] * tt
    yb = y[e] + vy[e] * tt - 0.5 * G * tt * tt
    apex = y[e] + vy[e] ** 2 / (2 * G) - Y_I
    dev = np.hypot(x[e:r + 1] - xb, y[e:r + 1] - yb)
    worst = float(dev.max() / apex)
    touch = int(np.nonzero(high > Y_I)[0][0])
    centre = int(np.nonzero(y > Y_I)[0][0])
    air_force = float(np.mean(np.hypot(fx[e:r + 1], fy[e:r + 1])))
    print("rigid_exit %s: first touch at %.3f s (%.2f m/s), centre at the surface at %.3f s (%.2f m/s), full exit at "
          "%.3f s (%.2f m/s), back at the surface at %.3f s; apex %.3f m above the surface; largest deviation from (35) "
          "%.4g m (%.3f %% of the apex) at %.3f s; mean air force %.2f N (weight %.0f N); %.0f s wall"
          % (label, t[touch], speed[touch], t[centre], speed[centre], t[e], speed[e], t[r], apex, dev.max(), 100 * worst,
             t[e + int(np.argmax(dev))], air_force, mass * G, summary["wall_time_s"]))
    res.require("rigid_exit %s: max |x - x_b| / apex height above the surface, full exit to re-entry" % label, worst,
                "< %g" % TOL, SOURCE, worst < TOL, "%.2f s of flight" % (t[r] - t[e]))
    res.report("rigid_exit %s: speed at the first touch / centre crossing / full exit (m/s)" % label,
               "%.3f / %.3f / %.3f" % (speed[touch], speed[centre], speed[e]))
    res.report("rigid_exit %s: apex height above the surface (m)" % label, float(apex))
    res.report("rigid_exit %s: mean air force in flight (N)" % label, air_force, note="weight %.0f N" % (mass * G))
    res.report("rigid_exit %s: run time" % label, float(summary["wall_time_s"]), note="s wall")
    return dict(t=t, x=x, y=y, xb=xb, yb=yb, e=e, r=r, fx=fx / (mass * G), fy=fy / (mass * G), speed=speed, vy=vy,
                marks=((touch, "touch"), (centre, "centre"), (e, "out"), (r, "back")), label=label)


def main():
    args = common.parse_args(__doc__.splitlines()[0])
    res = common.Results("rigid_exit", args.report, args.quick)
    # The quick run ends at 1.35 s, after the re-entry (1.23 s at dx = 0.1 m).
    runs = [exit_check(res, args.leap, 0.1, "dx0.1", until=1.35 if args.quick else None)]
    if not args.quick:
        runs.append(exit_check(res, args.leap, 0.05, "dx0.05"))
        # the no-slip wall, reported: how far it gets
        ns, _ = common.run_leap(args.leap, CASE, "rigid_exit/no_slip",
                                {"body.wall": "no_slip", "body.start_layer": 2.0}, until=1.2)
        n = common.read_csv_table(os.path.join(ns, "body.csv"))
        sp = np.hypot(n["vx_m_s"], n["vy_m_s"])
        res.report("rigid_exit dx = 0.1 m, no-slip wall: highest lowest point above the surface (m)",
                   float(n["low_m"].max() - Y_I),
                   note="speed %.2f m/s at 0.05 s, %.2f at 0.25 s (start 7 m/s)"
                   % tuple(float(sp[np.argmin(abs(n["time_s"] - tt))]) for tt in (0.05, 0.25)))
    fig, (ax_p, ax_f, ax_v) = common.new_figure(3)
    for k, run in enumerate(r for r in runs if r):
        e, r = run["e"], run["r"]
        ax_p.plot(run["x"][e:r + 1], run["yb"], "k-", lw=0.8, label="(35) from the full exit" if k == 0 else None)
        ax_p.plot(run["x"], run["y"], "o", ms=1.5, label="centre of mass, " + run["label"])
        ax_f.plot(run["t"], run["fx"], label="f_x / m g, " + run["label"])
        ax_f.plot(run["t"], run["fy"], label="f_y / m g, " + run["label"])
        ax_v.plot(run["t"], run["speed"], label="speed, " + run["label"])
        ax_v.plot(run["t"], run["vy"], label="v_y, " + run["label"])
        if k == 0:
            for i, lab in run["marks"]:
                ax_f.axvline(run["t"][i], color="0.6", lw=0.6)
                ax_f.text(run["t"][i], 0, " " + lab, fontsize=6, rotation=90)
    ax_p.axhline(Y_I, color="tab:blue", lw=0.6)
    ax_p.set(xlabel="x (m)", ylabel="y (m)", title="trajectory", aspect="equal")
    ax_f.set(xlabel="t (s)", ylabel="hydrodynamic force / weight", title="force history")
    ax_v.set(xlabel="t (s)", ylabel="m/s", title="velocity")
    return res.finish(fig, (ax_p, ax_f, ax_v))


if __name__ == "__main__":
    sys.exit(main())
