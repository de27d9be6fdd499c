#!/usr/bin/python3
"""Layered Poiseuille flow: water over air in a channel, density ratio 833, viscosity ratios 53 and 1000.

Reference: the steady two-layer solution in layered_poiseuille_analytic.csv (formula from Fakhari,
Mitchell, Leonardi & Bolster 2017, Phys. Rev. E 96, 053301; its header gives it), fluid A = water
(0 < y - h < h), fluid B = air, M = mu_A / mu_B. The formula below is first checked against the CSV's
tabulated values (M = 1, 10, 100, 1000). Required: L2 error of u(y) relative to the
analytic profile, sqrt(sum (u - u_a)^2 / sum u_a^2) over the cell centres, below 2 % for M = 53 and
M = 1000 at the finest resolution (2h = 128 cells); convergence shown at 32, 64, 128 cells. Steady
state: the profile changes by less than 1e-4 (relative L2) over the last tenth of the run (this check).
Quick (ctest): M = 53 at 64 cells, L2 below 4 % (the 2 % at 128 cells scaled to 64 cells at first order;
the exact diffuse-interface solution with W = 4 is itself 2.4 % from the sharp profile there, and 7.4 % at
32 cells, so 32 cells cannot test the coupling).
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import common  # noqa: E402

CASE = os.path.join(common.VALIDATION_DIR, "layered_poiseuille")
CSV = os.path.join(CASE, "layered_poiseuille_analytic.csv")
SOURCE = "two-layer Poiseuille formula, Fakhari et al. 2017 PRE 96 053301 (layered_poiseuille_analytic.csv)"
H2 = 0.064                      # m, channel height 2h (case.toml)
RHO_W, RHO_A = 1000.0, 1.2      # kg/m^3 (case.toml)
MU_A = 1.7996e-5                # Pa s, air (case.toml)
NU_AIR_LAT = 0.3                # air lattice viscosity at every resolution
U_PEAK_LAT = 0.02               # peak lattice velocity the driving force is set for
TOL, TOL_QUICK, TOL_STEADY = 0.02, 0.04, 1e-4
SIGMA_LAT = 1e-4                # lattice surface tension (a flat interface feels none at equilibrium)


def analytic(Y, M):
    """u / u_c at Y = y/h in [-1, 1] (fluid A above, Y > 0); u_c = G h^2 / (mu_A + mu_B)."""
    q = (M - 1.0) / (M + 1.0)
    a = (M + 1.0) / (2.0 * M) * (-Y * Y - Y * q + 2.0 * M / (M + 1.0))   # mu_A = M mu_B
    b = (M + 1.0) / 2.0 * (-Y * Y - Y * q + 2.0 / (M + 1.0))
    return np.where(Y > 0, a, b)


def check_formula():
    ref = common.read_csv_table(CSV)
    dev = 0.0
    for M in np.unique(ref["M_muA_over_muB"]):
        sel = ref["M_muA_over_muB"] == M
        dev = max(dev, float(np.abs(analytic(ref["y_over_h"][sel], M) - ref["u_over_uc"][sel]).max()))
    return dev


def run(args, M, n):
    dx = H2 / n
    nu_a = MU_A / RHO_A
    dt = NU_AIR_LAT * dx * dx / nu_a
    mu_w = M * MU_A
    nu_w_lat = mu_w / RHO_W * dt / (dx * dx)
    h = n / 2
    # 6 viscous times h^2 / nu bring the slowest mode to below 1e-6 at M = 53. At M = 1000 (nu_water about
    # nu_air) a slower mode remains: at 32 cells it decays with a time constant of 3.2 h^2 / nu (measured),
    # so those runs take 40 viscous times.
    steps = int(np.ceil((40.0 if M >= 1000 else 6.0) * h * h / min(nu_w_lat, NU_AIR_LAT)))
    Y = np.linspace(-1, 1, 2001)
    peak = float(analytic(Y, M).max())
    u_c = U_PEAK_LAT / peak * dx / dt                                # m/s
    G = u_c * (mu_w + MU_A) / (0.5 * H2) ** 2                       # Pa/m
    end = steps * dt
    over = {"domain.cells": [1, n, 1], "domain.dx": dx, "time.dt": dt, "time.end_time": end,
            "time.peak_speed": 1.2 * peak * u_c, "forcing.pressure_gradient": [G, 0.0, 0.0],
            "fluids.water": common.RawToml("{ density = %r, dynamic_viscosity = %r }" % (RHO_W, mu_w)),
            "fluids.air": common.RawToml("{ density = %r, dynamic_viscosity = %r }" % (RHO_A, MU_A)),
            "fluids.surface_tension": SIGMA_LAT * RHO_W * dx ** 3 / dt ** 2,
            "output.fields_every": end / 10, "output.series_every": end / 100}
    out, summary = common.run_leap(args.leap, CASE, "layered_poiseuille/%s_M%d_n%d" % (
        "quick" if args.quick else "full", M, n), over)
    snaps = common.read_all_snapshots(out)
    yc = (np.arange(n) + 0.5) / h - 1.0
    ua = analytic(yc, M) * u_c
    u = snaps[-1]["velocity"][0, :, 0, 0]
    prev = snaps[-2]["velocity"][0, :, 0, 0]
    err = float(np.sqrt(((u - ua) ** 2).sum() / (ua ** 2).sum()))
    steady = float(np.sqrt(((u - prev) ** 2).sum() / (u ** 2).sum()))
    return err, steady, yc, u / u_c, summary


def main():
    args = common.parse_args(__doc__.splitlines()[0])
    res = common.Results("layered_poiseuille", args.report, args.quick)
    dev = check_formula()
    res.require("layered_poiseuille formula vs tabulated CSV (max |du/u_c|)", dev, "< 1e-5",
                "CSV rounding is 5e-7", dev < 1e-5)
    plan = {53: [64]} if args.quick else {53: [32, 64, 128], 1000: [32, 64, 128]}
    tol = TOL_QUICK if args.quick else TOL
    fig, (ax_u, ax_e) = common.new_figure(2)
    for M, ns in plan.items():
        errs = []
        for n in ns:
            err, steady, yc, un, summary = run(args, M, n)
            errs.append(err)
            print("layered_poiseuille M = %d, 2h = %d cells: L2 error %.4f, last-tenth change %.2e, %.1f s wall"
                  % (M, n, err, steady, summary["wall_time_s"]))
            res.report("layered_poiseuille M=%d 2h=%d cells: L2 error" % (M, n), err, SOURCE,
                       "wall %.1f s" % summary["wall_time_s"])
            res.require("layered_poiseuille M=%d 2h=%d cells: steady (relative change over last tenth)" % (M, n),
                        steady, "< %g" % TOL_STEADY, "this check", steady < TOL_STEADY)
            if n == ns[-1]:
                ax_u.plot(un, yc, "o", ms=3, mfc="none", label="LEAP M = %d, %d cells" % (M, n))
                Y = np.linspace(-1, 1, 401)
                ax_u.plot(analytic(Y, M), Y, "-", lw=0.8, label="analytic M = %d" % M)
        res.require("layered_poiseuille M=%d L2 error at %d cells" % (M, ns[-1]), errs[-1], "< %g" % tol, SOURCE,
                    errs[-1] < tol, "quick: 64 cells" if args.quick else "")
        if len(ns) > 1:
            pair, fit = common.convergence_order(ns, errs)
            res.report("layered_poiseuille M=%d convergence order" % M, pair, note="finest pair; fit over %s: %.2f" % (ns, fit))
            ax_e.plot(ns, errs, "o-", label="M = %d" % M)
    ax_u.set(xlabel="u / u_c", ylabel="(y - h) / h", title="velocity profile (water above, air below)")
    ax_e.set(xscale="log", yscale="log", xlabel="2h (cells)", ylabel="L2 error", title="convergence")
    return res.finish(fig, (ax_u, ax_e))


if __name__ == "__main__":
    sys.exit(main())
