#!/usr/bin/python3
"""A failed write stops the run with an error naming the file, and the last good checkpoint stays
intact and usable:
 1. the checkpoints on a tmpfs with room for one checkpoint (needs root and mount; reported as
    skipped, exit 77, where it cannot be mounted): the second checkpoint fails, the run stops
    with exit 1 naming it, the first checkpoint is still there, whole, no temporary file is left,
    and a restart from it (with room again) reproduces the uninterrupted run's last snapshot;
 2. the checkpoint directory's path taken by a plain file: the run stops naming it.

usage: check_write_failure.py LEAP CASE_DIR OUT_DIR
"""
import glob
import os
import shutil
import subprocess
import sys

import h5py

leap, case_dir, out = sys.argv[1:4]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
failures = []
skipped = False
steps = "200"
every = ["--set", "output.checkpoint_every=0.3"]  # steps 60, 120, 180 (dt = 5 ms)


def run(target, extra):
    return subprocess.run([leap, "run", case_dir, "-o", target, "--steps", steps] + every + extra,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


full = os.path.join(out, "full")
run(full, [])
size = os.path.getsize(sorted(glob.glob(os.path.join(full, "checkpoints", "*.h5")))[0])

# 1. A disk with room for one checkpoint.
mnt = os.path.join(out, "small_disk")
os.makedirs(mnt)
room = (size * 3) // 2 // 4096 * 4096 + 4096
m = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=%d" % room, "tmpfs", mnt], stdout=subprocess.PIPE,
                   stderr=subprocess.STDOUT, text=True)
if m.returncode != 0:
    print("tmpfs: cannot mount (%s): the full-disk part is skipped" % m.stdout.strip())
    skipped = True
else:
    try:
        target = os.path.join(out, "full_disk")
        os.makedirs(target)
        os.symlink(mnt, os.path.join(target, "checkpoints"))
        p = run(target, [])
        last = p.stdout.strip().splitlines()[-1] if p.stdout.strip() else ""
        print("full disk (%d B for checkpoints of %d B): exit %d: %s" % (room, size, p.returncode, last))
        if p.returncode != 1 or "checkpoint" not in last or "checkpoint_0000000120.h5" not in last:
            failures.append("full disk: exit %d, message %r (expected exit 1 naming checkpoint_0000000120.h5)" % (p.returncode, last))
        left = sorted(os.listdir(mnt))
        if left != ["checkpoint_0000000060.h5"]:
            failures.append("full disk: the checkpoint directory holds %s, expected only the first checkpoint" % left)
        else:
            with h5py.File(os.path.join(mnt, left[0]), "r") as f:
                if int(f["run/step"][0]) != 60:
                    failures.append("full disk: the first checkpoint's step is %s" % f["run/step"][0])
            # Room again: continue from the good checkpoint; the end must equal the uninterrupted run.
            os.remove(os.path.join(target, "checkpoints"))
            os.makedirs(os.path.join(target, "checkpoints"))
            shutil.copy(os.path.join(mnt, left[0]), os.path.join(target, "checkpoints"))
            p = run(target, ["--restart", "latest"])
            a = os.path.join(full, "fields", "fields_00000200.h5")
            b = os.path.join(target, "fields", "fields_00000200.h5")
            if p.returncode != 0 or not os.path.exists(b):
                failures.append("restart from the kept checkpoint: exit %d\n%s" % (p.returncode, p.stdout[-1500:]))
            else:
                with h5py.File(a, "r") as x, h5py.File(b, "r") as y:
                    for k in x.keys():
                        if x[k][()].tobytes() != y[k][()].tobytes():
                            failures.append("restart from the kept checkpoint: /%s differs" % k)
                print("restart from the kept checkpoint: the last snapshot compared bitwise")
    finally:
        subprocess.run(["umount", mnt])

# 2. The checkpoint directory cannot be created.
target = os.path.join(out, "blocked")
os.makedirs(target)
open(os.path.join(target, "checkpoints"), "w").close()
p = run(target, [])
last = p.stdout.strip().splitlines()[-1] if p.stdout.strip() else ""
print("blocked directory: exit %d: %s" % (p.returncode, last))
if p.returncode != 1 or os.path.join(target, "checkpoints") not in last:
    failures.append("blocked directory: exit %d, message %r" % (p.returncode, last))

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else (77 if skipped else 0))
