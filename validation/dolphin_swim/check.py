#!/usr/bin/python3
"""Dolphin swim: the paper's swimming law alone, fully submerged, started at 4 m/s along its axis.

The dolphin (L = 3 m, 316 kg) swims with A = 1.5 m and f = 4 Hz (the paper's stage (i), sec. 3.1), p
ramping from 0 to 1 over T = 0.2 s as in (32), free in all six degrees of freedom, in a periodic box of
water without gravity (its density is the water's). Required:
  - it swims head first: its mean speed over the last beat exceeds the 4 m/s it started with;
  - the momentum of fluid and body stays within 2 % of the start's (periodic box, no gravity);
  - body and fluid stay stable (the run completes) at dx = 0.1 m over 1.5 s and at dx = 0.05 m over 0.3 s.
Reported against their sources: the speed curve; the Strouhal number St = f A_tail / U (A_tail the tail's
peak-to-peak excursion across the swimming direction over the last beat); the fluke-beat frequency of the
Rohr & Fish (2004) regression f = 0.89 U / L + 0.59 at LEAP's speed; Tanaka et al. (2019), 5.0 to 8.7 m/s in
0.7 s; the paper, 4 to 6.4 m/s while the dolphin swims up.
Also run, reported only: wall = "free_slip" at dx = 0.1 m (the surface pressure alone: no friction, and a
load that does not conserve fluid plus body momentum).
Quick (ctest): dx = 0.1 m over 0.15 s (the ramp's first three quarters); required: stable, momentum within 2 %.
(At dx = 0.2 m the dolphin is 15 cells long and its flukes a forced plate a cell thick: its phase field
left [-0.05, 1.05] within 60 steps.)
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import common  # noqa: E402

CASE = os.path.join(common.VALIDATION_DIR, "dolphin_swim")
L, F, U0 = 3.0, 4.0, 4.0                 # case.toml: m, Hz, m/s
MOMENTUM_TOL = 0.02
SOURCE_MOMENTUM = "momentum of fluid and body in a periodic box without gravity (the swimmer's test: 2 % over 5 beats)"
SOURCE_TANAKA = "Tanaka et al. 2019, PLoS ONE 14:e0210860: 5.0 to 8.7 m/s in 0.7 s"
SOURCE_PAPER = "paper sec. 3.2, Fig. 8(b): v_G 4 to 6.4 m/s at t_I+"
SOURCE_ROHR = "Rohr & Fish 2004, J. Exp. Biol. 207:1633, Fig. 2: f = 0.89 U/L + 0.59"
SOURCE_ST = "Rohr & Fish 2004: St of swimming cetaceans 0.2-0.4 (optimal flapping foils 0.25-0.35)"


def forward_speed(b):
    """Speed along the dolphin's initial heading (-x, head first), m/s."""
    return -b["vx_m_s"]


def last_beat(b):
    t = b["time_s"]
    return (t >= t[-1] - 1.0 / F) & (t <= t[-1])


def run(args, res, name, over, ax_u, required=True):
    out, summary = common.run_leap(args.leap, CASE, "dolphin_swim/" + name, over)
    b = common.read_csv_table(os.path.join(out, "body.csv"))
    body = summary["body"]
    p0, p1 = np.array(body["system_momentum_first_kg_m_s"]), np.array(body["system_momentum_last_kg_m_s"])
    drift = float(np.linalg.norm(p1 - p0) / np.linalg.norm(p0))
    if required:
        res.require("dolphin_swim %s: the run completes" % name, summary.get("status"), "completed",
                    "stable body and fluid (the swimmer's acceptance)", summary.get("status") == "completed")
        res.require("dolphin_swim %s: fluid + body momentum change / start" % name, drift, "< %g" % MOMENTUM_TOL,
                    SOURCE_MOMENTUM, drift < MOMENTUM_TOL)
    else:
        res.report("dolphin_swim %s: fluid + body momentum change / start" % name, drift)
    u = forward_speed(b)
    ax_u.plot(b["time_s"], u, lw=0.8, label=name)
    res.report("dolphin_swim %s: run time" % name, float(summary["wall_time_s"]), note="s wall")
    return b, u


def main():
    args = common.parse_args(__doc__.splitlines()[0])
    res = common.Results("dolphin_swim", args.report, args.quick)
    fig, (ax_u, ax_tail) = common.new_figure(2)
    if args.quick:
        run(args, res, "quick_dx0.1", {"time.end_time": 0.15}, ax_u)
    else:
        b, u = run(args, res, "dx0.1", {}, ax_u)
        beat = last_beat(b)
        U = float(np.mean(u[beat]))
        res.require("dolphin_swim dx0.1: mean speed over the last beat (m/s)", U, "> %g" % U0,
                    "swims head first: its mean speed grows from the start's 4 m/s", U > U0)
        t = b["time_s"]
        res.report("dolphin_swim dx0.1: speed at 0.7 s and at 1.5 s (m/s)",
                   "%.3f, %.3f" % (np.interp(0.7, t, u), u[-1]))
        res.report("dolphin_swim dx0.1: speed gain over the first 0.7 s (m/s)", float(np.interp(0.7, t, u) - u[0]),
                   SOURCE_TANAKA, "Tanaka: +3.7 m/s")
        res.report("dolphin_swim dx0.1: speed gain over 1.5 s (m/s)", float(u[-1] - u[0]), SOURCE_PAPER, "paper: +2.4 m/s")
        # The tail's excursion across the swimming direction: world y (the dolphin bends in x-y).
        a_tail = float(np.ptp(b["tail_y_m"][beat] - b["y_m"][beat]))
        res.report("dolphin_swim dx0.1: tail excursion A_tail, peak to peak over the last beat (m)", a_tail)
        res.report("dolphin_swim dx0.1: Strouhal number f A_tail / U", F * a_tail / U, SOURCE_ST)
        res.report("dolphin_swim dx0.1: Rohr & Fish frequency at LEAP's speed (Hz)", 0.89 * U / L + 0.59, SOURCE_ROHR,
                   "the law's f = 4 Hz")
        ax_tail.plot(t, b["tail_y_m"] - b["y_m"], lw=0.8, label="tail - centre of mass, y")
        ax_tail.plot(t, b["p"], lw=0.8, label="p")
        bf, uf = run(args, res, "dx0.1_free_slip", {"body.wall": "free_slip"}, ax_u, required=False)
        res.report("dolphin_swim dx0.1_free_slip: mean speed over the last beat (m/s)", float(np.mean(uf[last_beat(bf)])))
        run(args, res, "dx0.05", {"domain.dx": 0.05, "domain.size": [9.0, 4.0, 3.0], "domain.origin": [-7.0, -2.0, -1.5],
                                  "time.end_time": 0.3}, ax_u)
    ax_u.axhline(U0, color="0.6", lw=0.8)
    ax_u.set(xlabel="t (s)", ylabel="forward speed (m/s)", title="dolphin swimming law, submerged")
    ax_tail.set(xlabel="t (s)", ylabel="m, -", title="tail excursion and p")
    return res.finish(fig, (ax_u, ax_tail))


if __name__ == "__main__":
    sys.exit(main())
