#!/usr/bin/python3
"""Rayleigh-Taylor instability, single mode, At = 0.5, Re = 3000: bubble and spike positions against Fakhari et al. (2017).

Reference: Fakhari, Mitchell, Leonardi & Bolster, Phys. Rev. E 96, 053301 (2017), Fig. 6, as digitised by the CEA
LBM_Saclay authors (rayleigh_taylor_At0.5_Re3000_Fakhari2017.csv). Set-up (case.toml): L x 4L, periodic in x,
no-slip walls at y = 0 and 4L, heavy fluid above y = 2L + 0.1 L cos(2 pi x_ref / L), density ratio 3, the same
nu in both fluids, Re = L sqrt(g L) / nu = 3000, Ca = mu_heavy sqrt(g L) / sigma = 0.26, Pe = L sqrt(g L) / M = 1000,
W = 4 cells, u_lat = sqrt(g L) dt / dx = 0.02 at every resolution (acoustic scaling, so Pe needs
M = N u_lat / Pe in lattice units: set here per resolution). The groups are recomputed from case.toml.
Positions (y - 2L) / L of the phi = 1/2 contour, linear interpolation in y between cell centres: bubble = the
highest crossing in the edge column (x_ref = 0, cell 0), spike = the lowest crossing in the centre column
(x_ref = L/2, cell N/2); t* = t / sqrt(L / (g At)), snapshots every 0.05 in t*, interpolated linearly to the
reference times.
Required: max |y_LEAP - y_ref| / L < 0.05 for the bubble and for the spike over the reference points with
t* <= 2.5, at L = 128 cells (full run: 32, 64, 128 cells; a run that blows up before t* = 2.5 fails).
Quick (ctest): L = 32 cells up to t* = 1.25, the same figure < 0.20 (looser: the 5 % at 128 cells scaled to
32 cells at first order; the window is shorter because at L = 32 cells, with the reference's Pe = 1000, the
phase field leaves [-0.05, 1.05] at t* = 1.45 and LEAP stops the run: M = 6.4e-4 is far below the
boundedness bound |u| W / 4 that LEAP warns about).
"""
import csv
import os
import sys
import tomllib

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import common  # noqa: E402

CASE = os.path.join(common.VALIDATION_DIR, "rayleigh_taylor")
REF = os.path.join(CASE, "rayleigh_taylor_At0.5_Re3000_Fakhari2017.csv")
SOURCE = "Fakhari et al. (2017) PRE 96 053301 Fig. 6 (CEA LBM_Saclay digitisation)"
T_END = 2.5          # acceptance criterion: up to t* = 2.5
TOL = 0.05           # acceptance criterion: |y - y_ref| / L
TOL_QUICK = 0.20     # quick (L = 32 cells), see the docstring
T_END_QUICK = 1.25   # quick window (see the docstring)
CELLS = [32, 64, 128]
CELLS_QUICK = [32]
GROUPS = {"At": 0.5, "Re": 3000.0, "Ca": 0.26, "Pe": 1000.0, "amplitude/L": 0.1, "nu_light/nu_heavy": 1.0}


def case_parameters():
    with open(os.path.join(CASE, "case.toml"), "rb") as f:
        c = tomllib.load(f)
    fl, sh = c["fluids"], c["initial"]["water"]["shapes"][0]
    L, H = c["domain"]["size"][0], c["domain"]["size"][1]
    g = abs(c["forcing"]["acceleration"][1])
    rh, rl = fl["water"]["density"], fl["air"]["density"]
    nu_h, nu_l = fl["water"]["kinematic_viscosity"], fl["air"]["kinematic_viscosity"]
    U = np.sqrt(g * L)
    dx = c["domain"]["dx"]
    dt = c["time"]["lattice_velocity"] * dx / c["time"]["peak_speed"]
    M_si = c["interface"]["mobility"] * dx * dx / dt
    At = (rh - rl) / (rh + rl)
    groups = {"At": At, "Re": L * U / nu_h, "Ca": rh * nu_h * U / fl["surface_tension"], "Pe": L * U / M_si,
              "amplitude/L": sh["amplitude"] / L, "nu_light/nu_heavy": nu_l / nu_h}
    return dict(L=L, H=H, g=g, At=At, T=np.sqrt(L / (g * At)), groups=groups, u_lat=c["time"]["lattice_velocity"],
                peak=c["time"]["peak_speed"], U=U)


def read_reference():
    """(series labels, {"t_star", "y_over_L"}) from the reference CSV (its first column is text)."""
    with open(REF) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    return (np.array([r["series"] for r in rows]),
            {k: np.array([float(r[k]) for r in rows]) for k in ("t_star", "y_over_L")})


def positions(out_dir, L):
    """t, bubble and spike positions (y - 2L)/L from every snapshot."""
    t, bub, spk = [], [], []
    for path in common.snapshot_files(out_dir):
        s = common.read_snapshot(path)
        phi = s["phase"][0]
        ny, nx = phi.shape
        y = (np.arange(ny) + 0.5) * s["dx"]
        cb, cs = common.half_crossings(phi[:, 0], y), common.half_crossings(phi[:, nx // 2], y)
        t.append(s["time"])
        bub.append((cb.max() - 2 * L) / L if cb.size else np.nan)
        spk.append((cs.min() - 2 * L) / L if cs.size else np.nan)
    return np.array(t), np.array(bub), np.array(spk)


def main():
    args = common.parse_args(__doc__.splitlines()[0])
    res = common.Results("rayleigh_taylor", args.report, args.quick)
    p = case_parameters()
    for name, value in GROUPS.items():
        got = p["groups"][name]
        res.require("rayleigh_taylor %s (case.toml)" % name, float(got), "= %g within 1e-4" % value,
                    "reference header; " + SOURCE, abs(got / value - 1) < 1e-4)
    res.require("rayleigh_taylor [time] peak_speed / sqrt(g L) (case.toml)", float(p["peak"] / p["U"]), "= 1 within 1e-6",
                "lattice_velocity must be sqrt(g L) in lattice units for M = N u_lat / Pe", abs(p["peak"] / p["U"] - 1) < 1e-6)
    L, T = p["L"], p["T"]
    series, ref = read_reference()
    cells = CELLS_QUICK if args.quick else CELLS
    tol = TOL_QUICK if args.quick else TOL
    t_end = T_END_QUICK if args.quick else T_END
    fig, (ax_y, ax_e) = common.new_figure(2, width=5.0)
    for kind in ("bubble", "spike"):
        m = series == kind
        ax_y.plot(ref["t_star"][m], ref["y_over_L"][m], "k*" if kind == "bubble" else "k^", ms=3,
                  label="Fakhari 2017 %s" % kind)
    devs = {"bubble": [], "spike": []}
    for n in cells:
        dx = L / n
        over = {"domain.dx": dx, "domain.size": [L, 4 * L, dx], "domain.origin": [-L / 2 - dx / 2, 0.0, 0.0],
                "interface.mobility": n * p["u_lat"] / GROUPS["Pe"]}  # Pe = N u_lat / M (lattice)
        run_name = "rayleigh_taylor/N%d%s" % (n, "_quick" if args.quick else "")
        if args.quick:
            over["time.end_time"] = T_END_QUICK * T
        try:
            out, summary = common.run_leap(args.leap, CASE, run_name, over)
        except RuntimeError as e:
            print("  %s" % e)
            out = os.path.join(common.RUNS_DIR, run_name)
            summary = common.read_summary(out)
        t, bub, spk = positions(out, L)
        ts = t / T
        reached = float(ts[-1])
        status = summary["status"]
        note = "%s at t* = %.3f, %d steps, wall %.1f s" % (status, reached, summary["steps"], summary["wall_time_s"])
        if status != "completed":
            note += "; " + summary.get("message", "")
        for kind, ysim in (("bubble", bub), ("spike", spk)):
            m = (series == kind) & (ref["t_star"] <= t_end)
            tr, yr = ref["t_star"][m], ref["y_over_L"][m]
            if reached + 1e-6 < t_end:
                dev = float("inf")
                ok = np.nonzero(tr <= reached)[0]
                partial = np.abs(np.interp(tr[ok], ts, ysim) - yr[ok]).max() if ok.size else float("nan")
                res.report("rayleigh_taylor L=%d cells %s: max |y - y_ref|/L up to t* = %.2f (run stopped)" % (n, kind, reached),
                           float(partial), SOURCE, note)
            else:
                d = np.abs(np.interp(tr, ts, ysim) - yr)
                dev = float(d.max())
                res.report("rayleigh_taylor L=%d cells %s: max |y - y_ref|/L, t* <= %g" % (n, kind, t_end), dev, SOURCE,
                           "at t* = %.2f; %s" % (tr[d.argmax()], note))
            devs[kind].append(dev)
            ax_y.plot(ts, ysim, "-", lw=1, label="LEAP %d cells %s" % (n, kind))
        ser = common.read_series(out)
        res.report("rayleigh_taylor L=%d cells phase mass drift" % n, float(summary["final"]["phase_mass_drift"]),
                   note="phi in [%.4f, %.4f] over the run, peak u_lat %.4f" % (
                       ser["phi_min"].min(), ser["phi_max"].max(), ser["max_lattice_velocity"].max()))
    for kind in ("bubble", "spike"):
        finite = [(n, d) for n, d in zip(cells, devs[kind]) if np.isfinite(d)]
        if finite:
            ax_e.plot(*zip(*finite), "o-", label=kind)
        res.require("rayleigh_taylor %s max |y - y_ref|/L, t* <= %g, at L = %d cells%s" % (
                    kind, t_end, cells[-1], " (quick)" if args.quick else ""), devs[kind][-1], "< %g" % tol,
                    ("quick tolerance (docstring); " if args.quick else "acceptance criterion; ") + SOURCE,
                    bool(devs[kind][-1] < tol))
    ax_y.axvline(t_end, color="0.6", lw=0.8, ls=":")
    ax_y.set(xlabel="t* = t / sqrt(L / (g At))", ylabel="(y - 2L) / L", title="bubble (edge) and spike (centre)")
    ax_e.axhline(tol, color="r", lw=0.8, ls="--", label="tolerance")
    ax_e.set(xscale="log", xlabel="L (cells)", ylabel="max |y - y_ref| / L (t* <= %g)" % t_end, title="deviation")
    return res.finish(fig, (ax_y, ax_e), fontsize=6)


if __name__ == "__main__":
    sys.exit(main())
