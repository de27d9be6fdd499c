#!/usr/bin/python3
"""Plane Poiseuille flow: L2 error of u_x against u(y) = a y (H - y) / (2 nu) and its order of convergence.

Runs the full channel (validation/poiseuille) and the half channel with a free-slip symmetry plane
(validation/poiseuille_half) at three or four resolutions with tau fixed (diffusive scaling), for the
bgk, central_moment and trt collisions. bgk and central_moment must converge with order >= 1.8;
TRT with magic 3/16 is exact for Poiseuille flow with half-way bounce-back, so its error is reported only.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import common  # noqa: E402

H = 0.01            # m, channel height (case.toml)
A = 8.0e-6          # m/s^2, body-force acceleration (case.toml)
NU = 1.0e-6         # m^2/s (case.toml)
MIN_ORDER = 1.8     # acceptance criterion: second-order scheme, order >= 1.8
SOURCE = "plane Poiseuille flow, White, Viscous Fluid Flow (3rd ed.) sec. 3-3.2"

# (case directory, label, cells across the simulated height for full / quick, simulated height)
GEOMETRIES = [
    ("poiseuille", "channel", [8, 16, 32, 64], [8, 16, 32], H),
    ("poiseuille_half", "half channel", [4, 8, 16, 32], [4, 8, 16], H / 2),
]
COLLISIONS = [("bgk", True), ("central_moment", True), ("trt", False)]  # (collision, order required)


def analytic(y):
    return A * y * (H - y) / (2 * NU)


def run_one(args, case, coll, n, height):
    dx = height / n
    over = {"domain.dx": dx, "domain.size": [dx, height, dx], "lattice.collision": coll}
    out, _ = common.run_leap(args.leap, os.path.join(common.VALIDATION_DIR, case), "%s/%s_N%d" % (case, coll, n), over)
    snap = common.read_last_snapshot(out)
    y = common.cell_centres(snap["velocity"].shape[1], snap["dx"])  # wall at y = 0 (domain face)
    u = snap["velocity"][0, :, 0, 0]
    ua = analytic(y)
    return y, u, float(np.sqrt(np.sum((u - ua) ** 2) / np.sum(ua ** 2)))


def main():
    args = common.parse_args(__doc__.splitlines()[0])
    res = common.Results("poiseuille", args.report, args.quick)
    fig, (ax_err, ax_prof, ax_dev) = common.new_figure(3)
    for case, label, ns_full, ns_quick, height in GEOMETRIES:
        ns = ns_quick if args.quick else ns_full
        for coll, required in COLLISIONS:
            errors = []
            for n in ns:
                y, u, e = run_one(args, case, coll, n, height)
                errors.append(e)
                print("%s  %s  L2 error (N=%d) = %.3e" % (case, coll, n, e))
                if n == ns[-1]:
                    ax_prof.plot(u / analytic(H / 2), y / H, "o", ms=3, label="%s %s N=%d" % (label, coll, n))
                    ax_dev.plot((u - analytic(y)) / analytic(H / 2), y / H, ".-", label="%s %s" % (label, coll))
            pair, fit = common.convergence_order(ns, errors)
            print("%s  %s  order (N=%d/%d) = %.3f  least-squares order = %.3f" % (case, coll, ns[-2], ns[-1], pair, fit))
            ax_err.loglog(ns, errors, "o-", label="%s %s" % (label, coll))
            tag = "%s %s" % (case, coll)
            res.report("%s L2 error N=%d" % (tag, ns[-1]), errors[-1], SOURCE)
            if required:
                res.require("%s order (N=%d/%d)" % (tag, ns[-2], ns[-1]), pair, ">= %.1f" % MIN_ORDER,
                            "acceptance criterion; " + SOURCE, pair >= MIN_ORDER)
                res.require("%s least-squares order" % tag, fit, ">= %.1f" % MIN_ORDER,
                            "acceptance criterion; " + SOURCE, fit >= MIN_ORDER)
            else:
                res.report("%s order (N=%d/%d)" % (tag, ns[-2], ns[-1]), pair, SOURCE,
                           "TRT magic 3/16 is exact for Poiseuille: error is round-off/transient, order not meaningful")
    n_ref = np.array([4, 64])
    ax_err.loglog(n_ref, 1e-2 * (n_ref / 4.0) ** -2, "k--", label="slope -2")
    ax_err.set(xlabel="cells across simulated height N", ylabel="L2 relative error of u_x", title="Poiseuille convergence")
    yy = np.linspace(0, H, 200)
    ax_prof.plot(analytic(yy) / analytic(H / 2), yy / H, "k-", label="analytic")
    ax_prof.set(xlabel="u_x / u_max", ylabel="y / H", title="profiles (finest N)")
    ax_dev.set(xlabel="(u_x - u_analytic) / u_max", ylabel="y / H", title="deviation (finest N)")
    ax_dev.ticklabel_format(axis="x", style="sci", scilimits=(0, 0))
    return res.finish(fig, (ax_err, ax_prof, ax_dev), fontsize=6)


if __name__ == "__main__":
    sys.exit(main())
