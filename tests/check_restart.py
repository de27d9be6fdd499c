#!/usr/bin/python3
"""Kill-and-restart: a run killed with SIGKILL at a random moment after a checkpoint, then continued
with `leap run --restart latest`, must reproduce the uninterrupted run bit for bit (every field
snapshot, series.csv, fields.xdmf, and with a body body.csv and events.csv). Also: SIGTERM stops after a checkpoint with exit 143 and the
run continues from it bitwise; a checkpoint that does not match the case is refused with exit 2.

usage: check_restart.py LEAP OUT_DIR NAME CASE_DIR STEPS [--set KEY=VALUE ...]
"""
import glob
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import time

import h5py
import numpy as np

leap, out, name, case_dir, steps = sys.argv[1:6]
sets = sys.argv[6:]
steps = int(steps)
failures = []
out = os.path.join(out, name)
shutil.rmtree(out, ignore_errors=True)
seed = int(time.time() * 1000) % 100000
rng = random.Random(seed)
print("%s: %d steps, random seed %d" % (name, steps, seed))


def leap_run(target, extra=(), wait=True):
    cmd = [leap, "run", case_dir, "-o", target, "--steps", str(steps)] + sets + list(extra)
    if not wait:
        return subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def dt_of():
    p = subprocess.run([leap, "check", case_dir] + sets, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return float(re.search(r"dt = ([0-9.eE+-]+) s", p.stdout).group(1))


def same_run(a, b, what):
    """Every snapshot's datasets and attributes, series.csv and fields.xdmf bitwise equal."""
    fa = sorted(os.path.basename(p) for p in glob.glob(os.path.join(a, "fields", "*.h5")))
    fb = sorted(os.path.basename(p) for p in glob.glob(os.path.join(b, "fields", "*.h5")))
    if fa != fb:
        failures.append("%s: snapshots %s, uninterrupted %s" % (what, fb, fa))
        return
    for f in fa:
        with h5py.File(os.path.join(a, "fields", f), "r") as x, h5py.File(os.path.join(b, "fields", f), "r") as y:
            for k in x.keys():
                if x[k][()].tobytes() != y[k][()].tobytes():
                    failures.append("%s: %s /%s differs" % (what, f, k))
            for k in x.attrs:
                if np.asarray(x.attrs[k]).tobytes() != np.asarray(y.attrs[k]).tobytes():
                    failures.append("%s: %s attribute %s differs" % (what, f, k))
    logs = [f for f in ("series.csv", "fields.xdmf", "body.csv", "events.csv") if os.path.exists(os.path.join(a, f))]
    for f in logs:
        if open(os.path.join(a, f), "rb").read() != open(os.path.join(b, f), "rb").read():
            failures.append("%s: %s differs" % (what, f))
    print("%s: compared %d snapshots, %s" % (what, len(fa), ", ".join(logs)))


def wait_for_checkpoint(proc, target):
    while proc.poll() is None:
        if glob.glob(os.path.join(target, "checkpoints", "checkpoint_*.h5")):
            return True
        time.sleep(0.01)
    return False


full = os.path.join(out, "uninterrupted")
p = leap_run(full)
if p.returncode != 0:
    failures.append("uninterrupted run exited %d:\n%s" % (p.returncode, p.stdout[-2000:]))
every = ["--set", "output.checkpoint_every=%r" % (dt_of() * steps / 8)]

# SIGKILL at a random moment after the first checkpoint.
killed = os.path.join(out, "killed")
proc = leap_run(killed, every, wait=False)
if not wait_for_checkpoint(proc, killed):
    failures.append("SIGKILL: the run ended (exit %s) before its first checkpoint" % proc.returncode)
else:
    time.sleep(rng.uniform(0.0, 0.5))
    if proc.poll() is None:
        proc.send_signal(signal.SIGKILL)
        print("SIGKILL sent after %s" % sorted(os.listdir(os.path.join(killed, "checkpoints"))))
    else:
        print("the run ended before the kill (exit %d): the restart continues its last checkpoint" % proc.returncode)
    proc.wait()
    p = leap_run(killed, every + ["--restart", "latest"])
    if p.returncode != 0:
        failures.append("restart after SIGKILL exited %d:\n%s" % (p.returncode, p.stdout[-2000:]))
    else:
        same_run(full, killed, "SIGKILL + restart")

# SIGTERM: a checkpoint at the step it stops after, exit 143, then the rest.
termed = os.path.join(out, "terminated")
proc = leap_run(termed, every, wait=False)
if wait_for_checkpoint(proc, termed):
    proc.send_signal(signal.SIGTERM)
    rc = proc.wait()
    if rc != 143:
        failures.append("SIGTERM: exit %d, not 143" % rc)
    log = open(os.path.join(termed, "log.txt")).read()
    if "--restart latest" not in log:
        failures.append("SIGTERM: the log does not say how to continue")
    p = leap_run(termed, every + ["--restart", "latest"])
    if p.returncode != 0:
        failures.append("restart after SIGTERM exited %d:\n%s" % (p.returncode, p.stdout[-2000:]))
    else:
        same_run(full, termed, "SIGTERM + restart")
else:
    failures.append("SIGTERM: the run ended before its first checkpoint")
if len(glob.glob(os.path.join(termed, "checkpoints", "*.h5"))) > 2:
    failures.append("more than checkpoint_keep = 2 checkpoints kept")

# A checkpoint of another storage: refused with exit 2, naming what differs.
other = "double" if 'lattice.precision="float"' in sets else "float"
p2 = subprocess.run([leap, "run", case_dir, "-o", termed, "--steps", str(steps)] +
                    [x for i in range(0, len(sets), 2) if not sets[i + 1].startswith("lattice.precision")
                     for x in sets[i:i + 2]] +
                    ["--set", 'lattice.precision="%s"' % other, "--restart", "latest"], stdout=subprocess.PIPE,
                    stderr=subprocess.STDOUT, text=True)
if p2.returncode != 2 or "does not match the case: precision" not in p2.stdout:
    failures.append("a float run from a double checkpoint: exit %d, %s" % (p2.returncode, p2.stdout.strip()[-300:]))
print("mismatch: exit %d: %s" % (p2.returncode, p2.stdout.strip().splitlines()[-1] if p2.stdout.strip() else ""))

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
