#!/usr/bin/python3
"""Lid-driven cavity, Re = 1000: centreline velocities of the final field against Ghia, Ghia & Shin (1982).

u(y) on the vertical centreline x = L/2 and v(x) on the horizontal centreline y = L/2 are interpolated
linearly between cell centres (x = L/2 lies between two cell centres for even n: their average), with the
wall values (half-way bounce-back: walls on the domain faces) closing the profiles. Figure:
max |u - u_Ghia| / U_lid over all reference points of both profiles. Steady state is checked from
series.csv: relative change of the kinetic energy over the last 10 % of the run.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import common  # noqa: E402

CASE = os.path.join(common.VALIDATION_DIR, "lid_driven_cavity")
GHIA = os.path.join(CASE, "ghia1982_cavity_re1000.csv")
U_LID = 0.01        # m/s (case.toml, y_max moving_wall)
L = 0.1             # m (case.toml)
TOL = 0.03          # acceptance criterion: max |u - u_Ghia| / U_lid at 128 x 128
TOL_QUICK = 0.06    # looser tolerance for the coarse quick run (64 x 64 cells)
# steady state: |KE(end) - KE(90 % of run)| / KE(end) < 1 %. Not an acceptance criterion: velocities scale as
# sqrt(KE), so a 1 % KE drift moves them by about 0.5 % of U_lid, a sixth of the 0.03 figure tolerance.
TOL_STEADY = 1e-2
SOURCE = "Ghia, Ghia & Shin (1982) J. Comput. Phys. 48, 387, Tables I-II, Re = 1000"


def centreline(profile_2d, along):
    """Mean of the two middle rows (along=0: columns, i.e. x = L/2; along=1: rows, y = L/2) for even n."""
    n = profile_2d.shape[1 - along]
    idx = [n // 2 - 1, n // 2] if n % 2 == 0 else [n // 2]
    return profile_2d[:, idx].mean(axis=1) if along == 0 else profile_2d[idx, :].mean(axis=0)


def with_walls(values, wall_lo, wall_hi):
    """Normalised coordinates (cell centres plus the two wall faces) and the values there."""
    n = len(values)
    s = np.concatenate([[0.0], (np.arange(n) + 0.5) / n, [1.0]])
    return s, np.concatenate([[wall_lo], values, [wall_hi]])


def main():
    args = common.parse_args(__doc__.splitlines()[0])
    res = common.Results("lid_driven_cavity", args.report, args.quick)
    over, tol, note = {}, TOL, ""
    if args.quick:
        dx = L / 64
        over = {"domain.dx": dx, "domain.size": [L, L, dx]}
        tol, note = TOL_QUICK, "quick: 64x64"
    out, summary = common.run_leap(args.leap, CASE, "lid_driven_cavity/%s" % ("quick" if args.quick else "full"), over)
    snap = common.read_last_snapshot(out)
    vel = snap["velocity"][0]                              # (ny, nx, 3)
    u_x = centreline(vel[:, :, 0], along=0) / U_LID        # u along y at x = L/2
    v_y = centreline(vel[:, :, 1], along=1) / U_LID        # v along x at y = L/2
    ys, us = with_walls(u_x, 0.0, 1.0)                     # u = 0 at y = 0, u = U_lid at the lid
    xs, vs = with_walls(v_y, 0.0, 0.0)
    ref = common.read_csv_table(GHIA)
    du = np.interp(ref["y"], ys, us) - ref["u_over_ulid"]
    dv = np.interp(ref["x"], xs, vs) - ref["v_over_ulid"]
    dev = float(max(np.abs(du).max(), np.abs(dv).max()))
    print("lid_driven_cavity  %d x %d cells  max |u - u_Ghia|/U_lid = %.4f (u(y): %.4f at y = %.4f, "
          "v(x): %.4f at x = %.4f)" % (vel.shape[1], vel.shape[0], dev, np.abs(du).max(), ref["y"][np.abs(du).argmax()],
                                       np.abs(dv).max(), ref["x"][np.abs(dv).argmax()]))
    res.require("lid_driven_cavity max |u - u_Ghia| / U_lid", dev, "< %g" % tol, SOURCE, dev < tol, note)

    ser = common.read_series(out)
    t, ke = ser["time_s"], ser["kinetic_energy_J"]
    i90 = np.searchsorted(t, 0.9 * t[-1])
    change = float(abs(ke[-1] - ke[i90]) / ke[-1])
    print("lid_driven_cavity  kinetic energy change over t = %.0f..%.0f s: %.3e (relative)" % (t[i90], t[-1], change))
    res.require("lid_driven_cavity steady state: KE change over last 10%", change, "< %g" % TOL_STEADY,
                "0.5 % velocity drift, a sixth of the Ghia tolerance (this check)", change < TOL_STEADY)
    res.report("lid_driven_cavity run time", float(summary["wall_time_s"]), note="s wall, %.1f MLUPS" % summary["mlups"])

    fig, (ax_u, ax_v, ax_k) = common.new_figure(3, width=4.2)
    ax_u.plot(us, ys, "-", label="LEAP %d^2" % vel.shape[0])
    ax_u.plot(ref["u_over_ulid"], ref["y"], "ko", ms=4, mfc="none", label="Ghia 1982")
    ax_u.set(xlabel="u / U_lid", ylabel="y / L", title="u on x = L/2")
    ax_v.plot(xs, vs, "-", label="LEAP %d^2" % vel.shape[0])
    ax_v.plot(ref["x"], ref["v_over_ulid"], "ko", ms=4, mfc="none", label="Ghia 1982")
    ax_v.set(xlabel="x / L", ylabel="v / U_lid", title="v on y = L/2")
    ax_k.plot(t, ke, "-")
    ax_k.axvspan(t[i90], t[-1], color="0.85")
    ax_k.set(xlabel="t (s)", ylabel="kinetic energy (J)", title="approach to steady state")
    return res.finish(fig, (ax_u, ax_v))


if __name__ == "__main__":
    sys.exit(main())
