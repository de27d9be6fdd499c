#!/usr/bin/python3
"""The dolphin jump (the paper's sec. 3): the swimming dolphin leaves the water, flies and dives back.

Runs the case at theta_0 = 60 degrees, v0 = 4 m/s with the presets demo (dx = 0.1 m) and medium
(0.05 m), and the demo at theta_0 = 70 degrees for the paper's event times (fig. 13). Required, at
both resolutions for theta_0 = 60: the airborne trajectory from y_G = y_I + 0.8 m to the re-entry
follows the ballistic curve (35) fitted there within 2 % of the fitted apex height above y_I
(summary.json jump.ballistic_max_deviation_of_apex). Reported: v_G at t_I+ against the paper's
6.4 m/s (LEAP's target: within 15 % at medium), and the `leap compare` table against the paper's
results (paper_results.csv). Plots in the style of the paper's figs. 7, 8 and 13, and the rendered
snapshots of figs. 9-11 (render_snapshots.py, ParaView's pvpython, offscreen).
Quick (ctest): the demo for its first 0.3 s: the schedule's p follows (32) (0 to 1 over T = 0.2 s),
the dolphin starts at theta_z = 60 degrees and (0, 4, 0) m/s, and rises; and the dolphin held still
and straight at theta_z = 60 degrees in still water for 0.05 s: its load is its buoyancy (Archimedes,
rho V g = its weight at the water's density) within 2 % of the weight, with no side force beyond 1 %
(the surface cells' load gave it (-1050, -917) N against 3095 N; the mesh's (1, 14) N: docs/bodies.md).
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import common  # noqa: E402
from report import compare_table, plots, render  # noqa: E402

CASE = os.path.join(common.VALIDATION_DIR, "dolphin_jump")
Y_I, G = 4.5, 9.81
TOL = 0.02
SOURCE = "paper eq. (35), ballistic trajectory, fitted at y_I + 0.8 m (sec. 3.2, fig. 13)"
V_UP_PAPER = 6.4  # m/s, sec. 3.2, fig. 8(b)


def main():
    args = common.parse_args(__doc__.splitlines()[0])
    res = common.Results("dolphin_jump", args.report, args.quick)
    if args.quick:
        out, s = common.run_leap(args.leap, CASE, "dolphin_jump/quick", until=0.3)
        b = common.read_csv_table(os.path.join(out, "body.csv"))
        t, p = b["time_s"], b["p"]
        want = np.clip(t / 0.2, 0, 1)
        err = float(np.max(np.abs(p - want)))
        res.require("dolphin_jump quick: p(t) against (32), 0 to 1 over T = 0.2 s", err, "< 1e-9",
                    "paper eq. (32)", err < 1e-9)
        res.require("dolphin_jump quick: theta_z at the start (deg)", float(b["theta_z_deg"][0]), "60 +- 1e-9",
                    "paper sec. 3.1: theta_0", abs(b["theta_z_deg"][0] - 60) < 1e-9)
        rise = float(b["y_m"][-1] - b["y_m"][0])
        res.require("dolphin_jump quick: rise of y_G over 0.3 s (m)", rise, "> 0", "sec. 3.1: v0 = 4 m/s upwards",
                    rise > 0)
        held = {"body.velocity": [0.0, 0.0, 0.0], "body.swimming.amplitude": 0.0, "output.fields": [],
                "body.translation": ["prescribed", "prescribed", "fixed"], "body.rotation": ["fixed", "fixed", "fixed"]}
        still, ss = common.run_leap(args.leap, CASE, "dolphin_jump/quick_still", held, until=0.05)
        h = common.read_csv_table(os.path.join(still, "body.csv"))
        weight = float(ss["body"]["mass_kg"]) * G
        fx, fy = float(np.mean(h["fx_N"][1:])), float(np.mean(h["fy_N"][1:]))
        res.require("dolphin_jump quick: still dolphin at 60 degrees, vertical load / weight", fy / weight,
                    "1 +- 0.02", "Archimedes: rho_water V g, the body at the water's density", abs(fy / weight - 1) < 0.02)
        res.require("dolphin_jump quick: still dolphin at 60 degrees, horizontal load / weight", fx / weight,
                    "|.| < 0.01", "Archimedes: no horizontal force in a fluid at rest", abs(fx / weight) < 0.01)
        fig, axes = plots([("demo, 0.3 s", out, s)])
        return res.finish(fig, axes[:2])
    runs = []
    for preset, theta in (("demo", 60.0), ("demo", 70.0), ("medium", 60.0)):
        tag = "%s_theta%g" % (preset, theta)
        try:
            out, s = common.run_leap(args.leap, CASE, "dolphin_jump/" + tag, {"body.theta_z": theta}, preset=preset)
        except RuntimeError as e:
            res.require("dolphin_jump %s: the run" % tag, "failed", "completes", "-", False, str(e)[-200:])
            continue
        runs.append((tag, out, s))
        j = s.get("jump", {})
        dev = j.get("ballistic_max_deviation_of_apex")
        print("dolphin_jump %s: %s" % (tag, {k: j.get(k) for k in sorted(j)}))
        if theta == 60.0:
            res.require("dolphin_jump %s: max |x_G - x_b| / apex above y_I, y_I + 0.8 m to re-entry" % tag,
                        float(dev) if dev is not None else "not reached", "< %g" % TOL, SOURCE,
                        dev is not None and dev < TOL)
            v = j.get("v_G_at_tI_plus_m_s")
            res.report("dolphin_jump %s: v_G at t_I+ (m/s)" % tag, float(v) if v is not None else "not reached",
                       "paper sec. 3.2: 6.4 m/s (LEAP's target: within 15 % at medium)",
                       "" if v is None else "%+.1f %%" % (100 * (v / V_UP_PAPER - 1)))
        res.report("dolphin_jump %s: wall time (s)" % tag, float(s["wall_time_s"]),
                   note="peak memory %.2f GB" % (s["memory"]["peak_resident_bytes"] / 1e9))
        table = compare_table(args.leap, out)
        with open(os.path.join(args.report, "dolphin_jump_compare_%s.md" % tag), "w") as f:
            f.write(table)
        print(table)
        for png in render(out, args.report, tag):
            res.plots.append(png)
    fig, axes = plots(runs)
    return res.finish(fig, axes[:4])


if __name__ == "__main__":
    sys.exit(main())
