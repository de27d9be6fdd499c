#!/usr/bin/python3
"""Static contact angle: a water drop on a flat wall at 30, 90 and 150 degrees, density ratio 833.

Quasi-2D (cylindrical) drop; the wall y = 0 carries the imposed angle through the wetting condition of
Fakhari & Bolster (2017, J. Comput. Phys. 334, 620). Each drop starts as a circular cap 30 degrees away
from its target (60 -> 30, 60 -> 90, 120 -> 150), with the area of a half-disc of radius R0, and must
move there: a half-disc start at 150 degrees throws the drop off the wall, and without gravity it never
comes back. At the end of the run a
circle is fitted (least squares, Kasa's algebraic fit) to the phi = 1/2 contour points more than two
interface widths above the wall, and the angle follows from the circle's centre height y_c and radius R:
cos(theta) = -y_c / R (Young's equilibrium: the free surface of a static drop is a circular arc that
meets the wall at theta). Required: |theta - theta_imposed| < 3 degrees at equilibrium, at a
drop radius of 40 cells. Equilibrium is checked: the angle changes by less than 0.5 degrees over the
last fifth of the run (this check's criterion). Quick (ctest): radius 20 cells, shorter run, within 5 degrees.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import common  # noqa: E402

CASE = os.path.join(common.VALIDATION_DIR, "contact_angle")
ANGLES = (30.0, 90.0, 150.0)
DX = 3.125e-8        # m (case.toml)
W = 4.0              # cells (case.toml [interface] width)
TOL, TOL_QUICK = 3.0, 5.0       # degrees: acceptance criterion; quick (R0 = 20 cells) tolerance
TOL_STEADY = 0.5                # degrees over the last fifth of the run (this check)
SOURCE = "imposed contact angle (Young); wetting condition of Fakhari & Bolster 2017"
# Full: drop of radius 40 cells on a 256 x 72 wall; quick: 20 cells on 128 x 40. tau = 0.65 (nu_lat = 0.05
# in water, 0.78 in air) damps the drop's capillary oscillations within the run (Ohnesorge number 0.3).
FULL = dict(cells=[256, 72, 1], radius=40, steps=60000)
QUICK = dict(cells=[128, 40, 1], radius=20, steps=16000)
START = {30.0: 60.0, 90.0: 60.0, 150.0: 120.0}  # initial cap angle (degrees)
TAU = 0.65
NU_W = 1.0e-6        # m^2/s, water (case.toml)


def contour_points(phi):
    """Points (x, y) in cells where phi crosses 1/2, by linear interpolation along rows and columns."""
    ny, nx = phi.shape
    xs, ys = np.arange(nx) + 0.5, np.arange(ny) + 0.5
    pts = [(x, ys[j]) for j in range(ny) for x in common.half_crossings(phi[j], xs)]
    pts += [(xs[i], y) for i in range(nx) for y in common.half_crossings(phi[:, i], ys)]
    return np.array(pts)


def fitted_angle(phi):
    """(theta in degrees, circle centre, radius) from the phi = 1/2 contour above y = 2 W (cells)."""
    p = contour_points(phi)
    p = p[p[:, 1] > 2 * W]
    x, y = p[:, 0], p[:, 1]
    A = np.c_[2 * x, 2 * y, np.ones_like(x)]
    sx, sy, s0 = np.linalg.lstsq(A, x * x + y * y, rcond=None)[0]
    R = np.sqrt(s0 + sx * sx + sy * sy)
    return float(np.degrees(np.arccos(np.clip(-sy / R, -1.0, 1.0)))), (sx, sy), R


def main():
    args = common.parse_args(__doc__.splitlines()[0])
    res = common.Results("contact_angle", args.report, args.quick)
    g = QUICK if args.quick else FULL
    tol = TOL_QUICK if args.quick else TOL
    dt = (TAU - 0.5) / 3.0 * DX * DX / NU_W
    end = g["steps"] * dt
    nx = g["cells"][0]
    fig, (ax_s, ax_t) = common.new_figure(2, width=5.0)
    for theta in ANGLES:
        t0 = np.radians(START[theta])
        Rc = g["radius"] * np.sqrt(0.5 * np.pi / (t0 - np.sin(t0) * np.cos(t0)))  # cap of the half-disc's area
        yc0 = -Rc * np.cos(t0)
        over = {"domain.cells": g["cells"], "time.tau": TAU, "time.end_time": end, "output.fields_every": end / 10,
                "boundary.y_min": common.RawToml('{ type = "no_slip", contact_angle = %r }' % theta),
                "initial.water.shapes": common.RawToml(
                    '[{ type = "cylinder", center = [%r, %r, 0.0], axis = [0.0, 0.0, 1.0], radius = %r }]'
                    % (0.5 * nx * DX, yc0 * DX, Rc * DX))}
        name = "contact_angle/%s_%d" % ("quick" if args.quick else "full", int(theta))
        out, summary = common.run_leap(args.leap, CASE, name, over)
        snaps = common.read_all_snapshots(out)
        times = np.array([s["time"] for s in snaps]) / end
        angles = np.array([fitted_angle(s["phase"][0])[0] for s in snaps])
        th, (xc, yc), R = fitted_angle(snaps[-1]["phase"][0])
        err = th - theta
        late = angles[times >= 0.8 - 1e-9]
        drift = float(late.max() - late.min())
        print("contact_angle %5.1f deg: measured %.2f deg (circle R = %.1f cells, centre height %.1f), "
              "change over the last fifth %.3f deg" % (theta, th, R, yc, drift))
        res.require("contact_angle %g deg: measured - imposed (deg)" % theta, err, "|.| < %g" % tol,
                    SOURCE, abs(err) < tol, "drop radius %d cells" % g["radius"])
        res.require("contact_angle %g deg: equilibrium, angle change over the last fifth (deg)" % theta, drift,
                    "< %g" % TOL_STEADY, "this check", drift < TOL_STEADY)
        res.report("contact_angle %g deg run time" % theta, float(summary["wall_time_s"]), note="s wall")
        phi = snaps[-1]["phase"][0]
        col = "C%d" % ANGLES.index(theta)
        ax_s.contour(np.arange(phi.shape[1]) + 0.5, np.arange(phi.shape[0]) + 0.5, phi, [0.5], colors=[col])
        s = np.linspace(0, 2 * np.pi, 400)
        ax_s.plot(xc + R * np.cos(s), yc + R * np.sin(s), ":", color="k", lw=0.8)
        ax_s.plot([], [], "-", color=col, label="%g deg: %.1f" % (theta, th))
        ax_t.plot(times, angles, "o-", ms=3, color=col, label="imposed %g deg" % theta)
        ax_t.axhline(theta, color="0.6", lw=0.8)
    ax_s.set(xlim=(0, nx), ylim=(0, g["cells"][1]), aspect="equal", xlabel="x (cells)", ylabel="y (cells)",
             title="phi = 1/2 (solid) and fitted circle (dotted)")
    ax_t.set(xlabel="t / t_end", ylabel="fitted angle (deg)", title="approach to equilibrium")
    return res.finish(fig, (ax_s, ax_t))


if __name__ == "__main__":
    sys.exit(main())
