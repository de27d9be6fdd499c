#!/usr/bin/python3
"""The dolphin jump's report for one run: the plots in the style of the paper's figs. 7, 8 and 13, the
`leap compare` table against the paper's results, and the rendered snapshots of figs. 9-11.
Usage: /usr/bin/python3 report.py RUN_DIR [--leap build/leap] [--out DIR]  (DIR default: RUN_DIR/report)
"""
import argparse
import os
import shutil
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import common  # noqa: E402

CASE = os.path.dirname(os.path.abspath(__file__))
REFERENCE = os.path.join(CASE, "paper_results.csv")
Y_I, G = 4.5, 9.81


def compare_table(leap, out):
    p = subprocess.run([leap, "compare", out, REFERENCE, "--markdown"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       text=True)
    return p.stdout


def render(out, report, tag):
    pv = shutil.which("pvpython")
    if not pv:
        print("  pvpython not found: no snapshots")
        return []
    d = os.path.join(report, "dolphin_jump_snapshots_" + tag)
    # Debian's ParaView renders through X: without a display, in a virtual one (xvfb-run).
    xvfb = [] if os.environ.get("DISPLAY") else (["xvfb-run", "-a"] if shutil.which("xvfb-run") else None)
    if xvfb is None:
        print("  no display and no xvfb-run: no snapshots")
        return []
    subprocess.run(xvfb + [pv, os.path.join(CASE, "render_snapshots.py"), out, d], check=False)
    return sorted(os.path.join(os.path.basename(d), f) for f in os.listdir(d)) if os.path.isdir(d) else []


def plots(runs):
    fig, axs = common.new_figure(5, width=4.5)
    ax_y, ax_pq, ax_v, ax_f, ax_tr = axs
    for label, out, s in runs:
        b = common.read_csv_table(os.path.join(out, "body.csv"))
        t = b["time_s"]
        ax_y.plot(t, b["y_m"], label=label)
        if "p" in b:
            ax_pq.plot(t, b["p"], label="p " + label)
            ax_pq.plot(t, b["q"], "--", label="q " + label)
        ax_v.plot(t, b["vx_m_s"], label="u_G " + label)
        ax_v.plot(t, b["vy_m_s"], label="v_G " + label)
        ax_f.plot(t, b["fx_N"], lw=0.6, label="F_x " + label)
        ax_f.plot(t, b["fy_N"], lw=0.6, label="F_y " + label)
        ax_tr.plot(b["x_m"], b["y_m"], label=label)
        j = s.get("jump", {})
        for k, style in (("time_at_surface_s", ":"), ("time_at_tI_plus_s", "--"), ("time_at_tI_minus_s", "-.")):
            if j.get(k) is not None:
                ax_y.axvline(j[k], color="0.6", ls=style, lw=0.7)
        # the ballistic curves from y_I, y_I + 0.6 and y_I + 0.8 m (fig. 13)
        for h in (0.0, 0.6, 0.8):
            k = np.nonzero(b["y_m"] >= Y_I + h)[0]
            if len(k) == 0:
                continue
            k = int(k[0])
            tt = np.linspace(0, 2.5, 200)
            ax_tr.plot(b["x_m"][k] + b["vx_m_s"][k] * tt, b["y_m"][k] + b["vy_m_s"][k] * tt - 0.5 * G * tt * tt, lw=0.6,
                       color="0.5", ls=":")
    ax_y.axhline(Y_I, color="tab:blue", lw=0.6)
    ax_y.set(xlabel="t (s)", ylabel="y_G (m)", title="y_G; events t_surface, t_I+, t_I-")
    ax_pq.set(xlabel="t (s)", ylabel="-", title="p and q (32)-(34)")
    ax_v.set(xlabel="t (s)", ylabel="m/s", title="velocity of the centre of mass")
    ax_f.set(xlabel="t (s)", ylabel="N", title="hydrodynamic force (mean over each row)")
    ax_tr.axhline(Y_I, color="tab:blue", lw=0.6)
    ax_tr.set(xlabel="x (m)", ylabel="y (m)", title="trajectory and (35) from y_I, +0.6, +0.8 m", aspect="equal",
              ylim=(-3, 9))
    return fig, (ax_y, ax_pq, ax_v, ax_f, ax_tr)



def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("run")
    p.add_argument("--leap", default=common.DEFAULT_LEAP)
    p.add_argument("--out")
    a = p.parse_args()
    out = a.out or os.path.join(a.run, "report")
    os.makedirs(out, exist_ok=True)
    s = common.read_summary(a.run)
    fig, axes = plots([("LEAP", a.run, s)])
    for ax in axes[:4]:
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "dolphin_jump.png"), dpi=110, bbox_inches="tight")
    table = compare_table(os.path.abspath(a.leap), a.run)
    with open(os.path.join(out, "compare.md"), "w") as f:
        f.write(table)
    print(table)
    j = s.get("jump", {})
    print("jump: " + ", ".join("%s = %s" % (k, j[k]) for k in sorted(j)))
    shots = render(a.run, out, "run")
    print("report: %s (dolphin_jump.png, compare.md, %d snapshots)" % (out, len(shots)))


if __name__ == "__main__":
    main()
