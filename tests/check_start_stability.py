#!/usr/bin/python3
"""Cases that `leap check` accepts do not blow up at the start; the ones beyond a measured bound are
refused before any compute, with the bound and the time step that satisfies it (docs/two-phase.md,
"Stable range"). The high-tau light phase: density ratio 1000, viscosity ratio 100, air tau 2.4.

1. A bubble rising from rest (tests/data/rising_bubble, g_lat sqrt(rho_w / rho_a) = 9.5e-4, just
   inside the bound 1e-3) runs 600 steps and stays below the two-phase lattice-velocity limit 0.05
   (DESIGN 3). Measured: 0.019 with the start of docs/two-phase.md; started from the hydrostatic
   column alone (the start before it) it reached 0.061, and under 1e8 m/s^2 it blew up at step 11
   with a non-finite density next to the interface.
2. The same case under 3.3 times the gravity is refused by `leap check` and `leap run` (exit 2,
   nothing written), naming the bound and a tau that satisfies it; with that tau it is accepted.
3. A static drop at air tau 10 (ratio 1000) runs 600 steps: the light phase's tau alone is no bound.

usage: check_start_stability.py LEAP CASE_DIR OUT_DIR
"""
import csv
import os
import re
import shutil
import subprocess
import sys

leap, case_dir, out = sys.argv[1:4]
failures = []
shutil.rmtree(out, ignore_errors=True)


def run(args, timeout=600):
    p = subprocess.run([leap] + args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=timeout)
    return p.returncode, p.stdout


def series(run_dir):
    with open(os.path.join(run_dir, "series.csv")) as f:
        return list(csv.DictReader(f))


# 1. The rising bubble inside the bound.
d1 = os.path.join(out, "bubble")
rc, text = run(["run", case_dir, "-o", d1, "--steps", "600"])
if rc != 0:
    failures.append("rising bubble: exit %d\n%s" % (rc, text[-1500:]))
else:
    rows = series(d1)
    umax = max(float(r["max_lattice_velocity"]) for r in rows)
    print("rising bubble, 600 steps: max lattice velocity %.4f (limit 0.05)" % umax)
    if not umax < 0.05:
        failures.append("rising bubble: max lattice velocity %.4f reached the two-phase limit 0.05" % umax)

# 2. Beyond the bound: refused before any compute, with the bound and the tau that satisfies it.
heavy = ["--set", "forcing.acceleration=[0.0,-1.0e8,0.0]"]
tau = None
for cmd in ("check", "run"):
    d2 = os.path.join(out, "refused")
    rc, text = run([cmd, case_dir] + heavy + (["-o", d2] if cmd == "run" else []), timeout=60)
    last = text.strip().splitlines()[-1] if text.strip() else ""
    print("leap %s under 1e8 m/s^2: exit %d: %s" % (cmd, rc, last))
    if rc != 2:
        failures.append("leap %s beyond the gravity bound: exit %d, expected 2" % (cmd, rc))
    for needed in ("g_lat sqrt(rho_water / rho_air)", "is above 0.001", "case.toml:", "[time] tau", "satisfies it"):
        if needed not in text:
            failures.append("leap %s: the refusal does not say %r: %s" % (cmd, needed, last))
    m = re.search(r"tau <= ([0-9.]+)", text)
    if not m:
        failures.append("leap %s: no tau in the refusal" % cmd)
    else:
        tau = m.group(1)
    if cmd == "run" and os.path.exists(d2):
        failures.append("leap run wrote %s before refusing" % d2)
if tau:
    rc, text = run(["check", case_dir] + heavy + ["--set", "time.tau=" + tau], timeout=60)
    print("leap check with tau = %s: exit %d" % (tau, rc))
    if rc != 0:
        failures.append("the tau the refusal names (%s) is refused too:\n%s" % (tau, text[-800:]))

# 3. A static drop at air tau 10: tau = 1.45 in the water (nu ratio 10), no gravity; sigma_lat 0.01.
d3 = os.path.join(out, "drop")
drop = ["--set", "forcing.acceleration=[0.0,0.0,0.0]", "--set", "time.tau=1.45", "--set", "fluids.surface_tension=0.0029",
        "--set", 'initial.water.shapes=[{type="sphere",center=[0.0,1.0e-6,0.0],radius=7.5e-7}]']
rc, text = run(["run", case_dir, "-o", d3, "--steps", "600"] + drop)
if rc != 0:
    failures.append("static drop at air tau 10: exit %d\n%s" % (rc, text[-1500:]))
else:
    air_tau = re.search(r"^air .* tau = ([0-9.]+)", text, re.M)
    umax = max(float(r["max_lattice_velocity"]) for r in series(d3))
    print("static drop, air tau %s, 600 steps: max lattice velocity %.2e" % (air_tau.group(1) if air_tau else "?", umax))
    if not air_tau or abs(float(air_tau.group(1)) - 10.0) > 1e-6:
        failures.append("static drop: air tau is not 10 (%s)" % (air_tau.group(1) if air_tau else "not printed"))
    if not umax < 0.01:
        failures.append("static drop: spurious lattice velocity %.3g is not small (< 0.01)" % umax)

if failures:
    print("FAILED:\n- " + "\n- ".join(failures))
    sys.exit(1)
print("start stability: all checks pass")
