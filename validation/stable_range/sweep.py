#!/usr/bin/python3
"""The stable range of the light phase (docs/two-phase.md, "Stable range"): a static drop and a rising
bubble over the air's tau, the density ratio, the capillary number and gravity, each run printed
as completed or blown up at step N. Not a pass/fail validation: it measures where leap check's
bounds (drivers/units.cpp) come from. Bounds beyond which leap check refuses cannot be run here.

  sweep.py --leap build/leap [--out DIR] drop|sigma|bubble|refine

Set-up: micrometre scale (dx = 6.25e-8 m) so that a water tau near 0.7 and a resolved surface
tension go together; D3Q27, double, W = 5, M = 0.05; the kinematic viscosity ratio air/water is
10 (dynamic viscosity ratio = density ratio / 10). The air's tau is set through the water's,
sigma through sigma_lat = sigma dt^2 / (rho_water dx^3) and gravity through g_lat = g dt^2 / dx.
  drop:   octant drop, R = 12 cells, 32^3 box, symmetry planes; sigma_lat 0.01.
  bubble: quarter bubble, R = 10 cells, centre 16 cells above a no-slip floor, 32 x 64 x 32 box.
"""
import argparse
import os
import re
import subprocess

DX, NU_W, RHO_W = 6.25e-8, 1e-6, 1000.0


def case_text(kind, rr, tau_air, g_lat, sigma_lat, steps, nu_ratio=10.0):
    tau_w = 0.5 + (tau_air - 0.5) / nu_ratio
    dt = (tau_w - 0.5) / 3 * DX * DX / NU_W
    n = 32
    L = n * DX
    sigma = sigma_lat * RHO_W * DX ** 3 / dt ** 2
    g = g_lat * DX / dt ** 2
    faces = {f: "free_slip" for f in ["x_min", "x_max", "y_min", "y_max", "z_min", "z_max"]}
    size, forcing = [L, L, L], ""
    if kind == "drop":
        water = '{ type = "sphere", center = [0.0, 0.0, 0.0], radius = %r }' % (12 * DX)
    else:
        size = [L, 2 * L, L]
        water = ('{ type = "box", min = [-1.0, -1.0, -1.0], max = [1.0, 1.0, 1.0] }, '
                 '{ type = "sphere", center = [0.0, %r, 0.0], radius = %r, operation = "difference" }' % (16 * DX, 10 * DX))
        forcing = "[forcing]\nacceleration = [0.0, %r, 0.0]\n" % (-g)
        faces["y_min"] = faces["y_max"] = "no_slip"
    bnd = "\n".join('%s = "%s"' % kv for kv in faces.items())
    return f"""[case]
name = "stable_range"
[domain]
size = [{size[0]!r}, {size[1]!r}, {size[2]!r}]
dx = {DX!r}
[fluids]
water = {{ density = {RHO_W!r}, kinematic_viscosity = {NU_W!r} }}
air = {{ density = {RHO_W / rr!r}, kinematic_viscosity = {NU_W * nu_ratio!r} }}
surface_tension = {sigma!r}
[interface]
width = 5.0
mobility = 0.05
[time]
peak_speed = 1.0
tau = {tau_w!r}
end_time = {steps * dt * (1 + 1e-7)!r}
[lattice]
velocity_set = "D3Q27"
{forcing}[boundary]
{bnd}
[initial.water]
shapes = [{water}]
[output]
series_every = {dt * (1 + 1e-7)!r}
fields = ["phase"]
"""


def run(leap, out, kind, rr, tau_air, g_lat=0.0, sigma_lat=0.01, steps=1000):
    d = os.path.join(out, f"{kind}_r{rr}_tau{tau_air}_g{g_lat}_s{sigma_lat}")
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "case.toml"), "w") as f:
        f.write(case_text(kind, rr, tau_air, g_lat, sigma_lat, steps))
    p = subprocess.run([leap, "run", d], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    m = re.search(r"blow-up at step (\d+)", p.stdout)
    st = re.search(r"status (\w+)", p.stdout)
    if not st:
        return "refused: " + p.stdout.strip().splitlines()[-1][-160:]
    return st.group(1) + (" at step " + m.group(1) if m else "")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--leap", default="build/leap")
    ap.add_argument("--out", default="build/stable_range")
    ap.add_argument("which", choices=["drop", "sigma", "bubble", "refine"])
    a = ap.parse_args()
    cases = []
    if a.which == "drop":
        cases = [("drop", rr, ta, 0.0, 0.01, 1000) for rr in [100, 1000, 10000] for ta in [1.5, 2.4, 4.0, 6.0, 10.0]]
    elif a.which == "sigma":
        cases = [("drop", rr, 2.4, 0.0, sl, 1000) for rr in [100, 1000, 3000, 10000] for sl in [0.02, 0.03, 0.04, 0.06, 0.08]]
    elif a.which == "bubble":
        cases = [("bubble", rr, ta, g, 0.01, 1000) for rr in [100, 1000] for ta in [1.5, 2.4, 4.0] for g in [1e-5, 3e-5, 1e-4, 3e-4]]
    else:
        cases = [("bubble", rr, 2.4, g, 0.01, 2000) for rr, g in
                 [(1000, 3e-5), (1000, 5e-5), (1000, 7e-5), (300, 1e-4), (300, 2e-4), (3000, 1e-5), (3000, 2e-5)]]
    print("kind    ratio  tau_air  g_lat    sigma_lat  G = g_lat sqrt(ratio)  result")
    for kind, rr, ta, g, sl, steps in cases:
        r = run(a.leap, a.out, kind, rr, ta, g, sl, steps)
        print(f"{kind:7s} {rr:<6d} {ta:<8g} {g:<8.0e} {sl:<10g} {g * rr ** 0.5:<22.3g} {r}", flush=True)


if __name__ == "__main__":
    main()
