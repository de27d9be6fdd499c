#!/usr/bin/python3
"""The memory estimate of `leap check` / `leap run` against a real run's peak resident size, and the
refusal of a case too big for the machine (exit 2 before any allocation, naming the grid's key).

usage: check_memory.py LEAP CASE_DIR OUT_DIR
"""
import json
import os
import shutil
import subprocess
import sys

leap, case_dir, out = sys.argv[1:4]
failures = []
shutil.rmtree(out, ignore_errors=True)

# 1. Estimate within 10% of the measured peak (VmHWM): the closed, walled box of water and air at
# 40^3 cells, a few steps with the outputs at the start and the end.
run = os.path.join(out, "run")
p = subprocess.run([leap, "run", case_dir, "-o", run, "--set", "domain.dx=0.001", "--steps", "3"],
                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
if p.returncode != 0:
    failures.append("run exited %d:\n%s" % (p.returncode, p.stdout[-2000:]))
else:
    with open(os.path.join(run, "summary.json")) as f:
        mem = json.load(f)["memory"]
    ratio = mem["estimate_peak_bytes"] / mem["peak_resident_bytes"]
    print("estimate %.4g B, measured peak %.4g B: ratio %.3f (limit 0.9 to 1.1)" %
          (mem["estimate_peak_bytes"], mem["peak_resident_bytes"], ratio))
    if not 0.9 <= ratio <= 1.1:
        failures.append("estimate/peak = %.3f, outside [0.9, 1.1]" % ratio)

# 2. A 64000^3 grid (2.6e14 cells): refused by check and by run, with exit 2, before any output.
big = ["--set", "domain.size=[128.0,128.0,128.0]", "--set", "domain.dx=0.002"]
for cmd in ("check", "run"):
    target = os.path.join(out, "big")
    args = [leap, cmd, case_dir] + big + (["-o", target] if cmd == "run" else [])
    p = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=60)
    print("leap %s: exit %d: %s" % (cmd, p.returncode, p.stdout.strip().splitlines()[-1] if p.stdout.strip() else ""))
    if p.returncode != 2:
        failures.append("leap %s of the 64000^3 grid exited %d, not 2" % (cmd, p.returncode))
    for needle in ("[domain]", "GB available", "dx >="):
        if needle not in p.stdout:
            failures.append("leap %s: the message lacks %r" % (cmd, needle))
    if "case.toml:" not in p.stdout and "--set domain.dx" not in p.stdout:
        failures.append("leap %s: the message names neither the file's line nor the override of the grid" % cmd)
    if cmd == "run" and os.path.exists(target):
        failures.append("leap run created %s before refusing" % target)

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
