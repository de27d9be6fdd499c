#!/usr/bin/python3
"""Sphere water entry (paper sec. 2.7): pinch-off time of the cavity behind a hydrophobic sphere.

D = 25.4 mm, V0 = 2.17 m/s, rho_s = 1.14 rho_water, contact angle 120 degrees, quarter of the paper's
12 x 30 x 12 cm box. Time is counted from the event "entry" (the sphere's centre crossing the surface).
LEAP detects the pinch-off from the air-phase connected components (summary.json pinch_off_time and
depth_at_pinch_off). Required: within 5 % of 63.5 ms (experiment of Aristoff et al. 2010, as quoted in
the paper; ABAQUS 64.9 ms, the paper's own 65 ms) at the finest resolution, with the trend over the
resolutions shown (D = 12.7, 19.05, 25.4 cells). Reported: the depth-versus-time curve, cavity slices
(phi = 1/2 on the symmetry plane z = 0) near 0, 20, 40 and 60 ms, the cavity depth 40 ms after the entry,
and the same run with a hydrophilic sphere (contact angle 30 degrees) at the finest resolution, with its
cavity depth 40 ms after the entry set beside the one diameter under which Duez et al. 2007 expect the air
to stay (reported, not required: a known limit, docs/bodies.md), and the contact line's polar angle on the
sphere at 10, 20 and 40 ms for both angles. Quick (ctest): D = 12.7 cells, 120 and 30 degrees, each run
must reach 25 ms after the entry without a blow-up.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import common  # noqa: E402

CASE = os.path.join(common.VALIDATION_DIR, "sphere_entry")
T_REF, TOL = 0.0635, 0.05
SOURCE = "Aristoff et al. 2010 (Phys. Fluids 22, 032102), 63.5 ms as quoted in the paper sec. 2.7"
# The hydrophilic run, reported beside the requirement. Below its threshold speed a wetting sphere
# entrains no air: the contact line follows the sphere to its top and the splash closes at the surface
# (Duez, Ybert, Clanet & Bocquet 2007, Nature Phys. 3, 180; at 2.17 m/s a 30-degree sphere is below it).
# The experiments' figure: 40 ms after the entry the air above the sphere reaches less than one diameter
# below the surface (the 120-degree cavity is then 4 to 5 cm deep). LEAP does not reproduce it: a contact
# line on a moving, under-resolved wall follows the flow and not the contact angle (docs/bodies.md, Known
# limits), so the figure is reported with that limit, not required.
NO_CAVITY_DEPTH = 0.0254
NO_CAVITY_SOURCE = "Duez et al. 2007 (Nature Phys. 3, 180): no air cavity below the threshold speed"
NO_CAVITY_LIMIT = ("known limit: a contact line on a moving, under-resolved wall follows the flow and not the "
                   "contact angle (docs/bodies.md)")
FULL = [0.002, 0.0013333333333333333, 0.001]   # dx (m): D = 12.7, 19.05, 25.4 cells
QUICK = [0.002]


def entry_time(out):
    """Time (s) of the first "entry" event in events.csv (event name, time, state)."""
    with open(os.path.join(out, "events.csv")) as f:
        rows = [line.strip().split(",") for line in f if line.strip()]
    times = [float(r[1]) for r in rows[1:] if r[0] == "entry"]
    if not times:
        raise RuntimeError("%s: no entry event" % out)
    return times[0]


def cavity_depth(snap, dx, yc, radius=0.0127, y0=-0.20):
    """Depth (m, below y = 0) of the deepest air (phi < 1/2) above the sphere's centre yc on the
    symmetry plane z = 0 within 2 radii of the axis, leaving out the cells within R + 2 dx of the
    centre (the body's own cells). 0 when there is no air below the surface. y0: the domain's lower y (m)."""
    phi = snap["phase"][0]
    ny, nx = phi.shape
    x = (np.arange(nx) + 0.5) * dx
    y = y0 + (np.arange(ny) + 0.5) * dx
    X, Y = np.meshgrid(x, y)
    air = (phi < 0.5) & (X < 2 * radius) & (Y > yc) & (Y < 0) & (np.hypot(X, Y - yc) > radius + 2 * dx)
    return float(-Y[air].min()) if air.any() else 0.0


def connected_cavity_depth(snap, dx, yc, radius=0.0127, y0=-0.20):
    """As cavity_depth, but only the air that is a cavity: connected (6-neighbour, in 3D, through air outside
    the sphere) to the atmosphere above y = 0 or to the sphere (air within 2 dx of its surface). Air bubbles
    that have left both are not counted. 3D window: within 2 radii of the axis, above the centre yc."""
    phi = snap["phase"]
    nz, ny, nx = phi.shape
    x = (np.arange(nx) + 0.5) * dx
    y = y0 + (np.arange(ny) + 0.5) * dx
    z = (np.arange(nz) + 0.5) * dx
    Z, Y, X = np.meshgrid(z, y, x, indexing="ij")
    r = np.sqrt(X ** 2 + (Y - yc) ** 2 + Z ** 2)
    air = (phi < 0.5) & (r > radius)
    reach = air & ((Y > 0.0) | (r <= radius + 2 * dx))
    count = int(reach.sum())
    while True:  # flood fill by repeated dilation within the air
        g = reach.copy()
        g[1:] |= reach[:-1]
        g[:-1] |= reach[1:]
        g[:, 1:] |= reach[:, :-1]
        g[:, :-1] |= reach[:, 1:]
        g[:, :, 1:] |= reach[:, :, :-1]
        g[:, :, :-1] |= reach[:, :, 1:]
        g &= air
        n = int(g.sum())
        reach = g
        if n == count:
            break
        count = n
    win = reach & (np.hypot(X, Z) < 2 * radius) & (Y > yc) & (Y < 0) & (r > radius + 2 * dx)
    return float(-Y[win].min()) if win.any() else 0.0


def contact_line_angle(snap, dx, yc, radius=0.0127, y0=-0.20):
    """Polar angle (degrees from the sphere's lowest point) where the fluid one cell outside the sphere
    turns from water to air, on the symmetry plane z = 0: phi interpolated (bilinear) on the circle
    r = R + dx every 2 degrees from the bottom up, the first sample below 1/2 above the first one at or
    above 1/2 (a hydrophobic sphere can hold a film of low phi at its bottom); 180 when the water covers
    the sphere's top there, 0 when there is no water next to it. A wetting sphere is covered from below as it enters (Duez et al. 2007,
    Nature Phys. 3, 180: below the threshold speed the contact line follows the sphere to its top)."""
    phi = snap["phase"][0]
    ny, nx = phi.shape
    al = np.radians(np.arange(0.0, 181.0, 2.0))
    r = radius + dx
    fi = r * np.sin(al) / dx - 0.5
    fj = (yc - r * np.cos(al) - y0) / dx - 0.5
    i0 = np.clip(np.floor(fi).astype(int), 0, nx - 2)
    j0 = np.clip(np.floor(fj).astype(int), 0, ny - 2)
    a, c = np.clip(fi - i0, 0, 1), np.clip(fj - j0, 0, 1)
    v = (phi[j0, i0] * (1 - a) * (1 - c) + phi[j0, i0 + 1] * a * (1 - c) + phi[j0 + 1, i0] * (1 - a) * c
         + phi[j0 + 1, i0 + 1] * a * c)
    wet = np.nonzero(v >= 0.5)[0]
    if not len(wet):
        return 0.0
    k = np.nonzero(v[wet[0]:] < 0.5)[0]
    return round(float(np.degrees(al[wet[0] + k[0]])), 1) if len(k) else 180.0


def draw_slices(ax, snaps, t0, dx):
    for k, want in enumerate((0.0, 0.02, 0.04, 0.06)):
        s = min(snaps, key=lambda s: abs(s["time"] - t0 - want))
        phi = s["phase"][0]  # z = 0 plane (the symmetry plane), rows y, columns x
        ny, nx = phi.shape
        xs = (np.arange(nx) + 0.5) * dx
        ys = -0.20 + (np.arange(ny) + 0.5) * dx
        ax.contour(1e2 * np.r_[-xs[::-1], xs], 1e2 * ys, np.c_[phi[:, ::-1], phi], [0.5], colors=["C%d" % k],
                   linewidths=0.8)
        ax.plot([], [], color="C%d" % k, label="t = %.1f ms" % (1e3 * (s["time"] - t0)))


def main():
    args = common.parse_args(__doc__.splitlines()[0])
    res = common.Results("sphere_entry", args.report, args.quick)
    runs = [(dx, 120.0) for dx in (QUICK if args.quick else FULL)]
    runs.append(((QUICK if args.quick else FULL)[-1], 30.0))
    fig, (ax_d, ax_s, ax_h) = common.new_figure(3, width=5.0)
    finest = min(dx for dx, _ in runs)
    for dx, theta in runs:
        over = {"domain.dx": dx, "body.contact_angle": theta, "output.fields": ["phase"], "output.fields_every": 0.0025}
        if args.quick:
            over["time.end_time"] = 0.032
        name = "sphere_entry/dx%.2fmm_%ddeg" % (1e3 * dx, theta)
        out, summary = common.run_leap(args.leap, CASE, name, over)
        t0 = entry_time(out)
        b = common.read_csv_table(os.path.join(out, "body.csv"))
        t, y = b["time_s"] - t0, b["y_m"]
        label = "D = %.1f cells, %g deg" % (0.0254 / dx, theta)
        ax_d.plot(1e3 * t, -1e2 * y, label=label)
        tp, dp = summary.get("pinch_off_time"), summary.get("depth_at_pinch_off")
        print("sphere_entry %s: entry at %.2f ms, pinch-off %s, depth %s, %.0f s wall"
              % (label, 1e3 * t0, "%.2f ms" % (1e3 * tp) if tp is not None else "none",
                 "%.2f cm" % (1e2 * dp) if dp is not None else "-", summary["wall_time_s"]))
        res.report("sphere_entry %s run time" % label, float(summary["wall_time_s"]), note="s wall")
        if args.quick:
            ok = summary["status"] == "completed"
            res.require("sphere_entry quick %g deg: reaches 25 ms after the entry without a blow-up" % theta,
                        summary["status"], "completed", "this check", ok)
            continue
        if theta == 120.0:
            err = (tp / T_REF - 1.0) if tp is not None else float("inf")
            if dx == finest:
                res.require("sphere_entry 120 deg: pinch-off time / 63.5 ms - 1 at D = %.1f cells" % (0.0254 / dx), err,
                            "|.| < %g" % TOL, SOURCE, abs(err) < TOL,
                            "pinch-off %s" % ("%.2f ms" % (1e3 * tp) if tp is not None else "not found"))
            else:
                res.report("sphere_entry 120 deg: pinch-off time / 63.5 ms - 1 at D = %.1f cells" % (0.0254 / dx), err,
                           SOURCE)
            if dp is not None:
                res.report("sphere_entry 120 deg: depth at pinch-off at D = %.1f cells (m)" % (0.0254 / dx), float(dp))
        else:
            res.report("sphere_entry 30 deg (hydrophilic): pinch-off time (s)", tp if tp is not None else "none",
                       note="the experiments: no deep cavity; " + NO_CAVITY_LIMIT)
        if dx == finest:
            snaps = common.read_all_snapshots(out)
            draw_slices(ax_s if theta == 120.0 else ax_h, snaps, t0, dx)
            for want in (0.01, 0.02, 0.04):
                sw = min(snaps, key=lambda s: abs(s["time"] - t0 - want))
                res.report("sphere_entry %g deg: contact-line polar angle %d ms after the entry, D = %.1f cells (deg)"
                           % (theta, round(1e3 * want), 0.0254 / dx),
                           contact_line_angle(sw, dx, float(np.interp(sw["time"], b["time_s"], y))),
                           note="from the bottom, z = 0 plane, one cell outside the sphere; 180: top covered")
            s40 = min(snaps, key=lambda s: abs(s["time"] - t0 - 0.04))
            yc = float(np.interp(s40["time"], b["time_s"], y))
            depth40 = cavity_depth(s40, dx, yc)
            note40 = "deepest air above the sphere, z = 0 plane; centre at %.2f cm" % (-1e2 * yc)
            res.report("sphere_entry %g deg: cavity depth 40 ms after the entry, D = %.1f cells, connected air only (m)"
                       % (theta, 0.0254 / dx), connected_cavity_depth(s40, dx, yc),
                       note="air connected to the atmosphere or the sphere; bubbles left out (reported, not required)")
            if theta == 120.0:
                res.report("sphere_entry 120 deg: cavity depth 40 ms after the entry, D = %.1f cells (m)" % (0.0254 / dx),
                           depth40, note=note40)
            else:
                res.report("sphere_entry 30 deg: cavity depth 40 ms after the entry, D = %.1f cells (m)" % (0.0254 / dx),
                           depth40, NO_CAVITY_SOURCE,
                           "%s; the experiments: < %g m (one diameter, no deep cavity); %s"
                           % (note40, NO_CAVITY_DEPTH, NO_CAVITY_LIMIT))
    ax_d.axvline(1e3 * T_REF, color="0.6", lw=0.8)
    ax_d.set(xlabel="t after entry (ms)", ylabel="centre depth (cm)", title="depth (grey: pinch-off, experiment)")
    ax_s.set(xlabel="x (cm)", ylabel="y (cm)", aspect="equal", title="120 deg: phi = 1/2 on z = 0 (finest run)")
    ax_h.set(xlabel="x (cm)", ylabel="y (cm)", aspect="equal", title="30 deg: phi = 1/2 on z = 0 (finest run)")
    return res.finish(fig, (ax_d, ax_s, ax_h))


if __name__ == "__main__":
    sys.exit(main())
