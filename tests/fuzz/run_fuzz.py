#!/usr/bin/env python3
"""Runs the two libFuzzer targets of tests/fuzz/ (built by ./make.sh fuzz in BUILD_DIR) side by side,
RUNS inputs each, and reports per target the inputs run, the time, the coverage and the corpus size.

  run_fuzz.py BUILD_DIR RUNS

Corpus: BUILD_DIR/fuzz-corpus/<target> (kept between runs), started from the seeds (the case files
of validation/ and tests/data/; tests/fuzz/seeds/mesh) and the regression inputs. A crash, a hang
(over 10 s for one input), a sanitizer report or an input over 2 GB of memory stops that target;
libFuzzer writes the input to BUILD_DIR/fuzz-artifacts/<target>/, and this script exits 1 naming
it. Every such input goes into tests/fuzz/regressions/<target>/ with the fix, where ctest replays it.
"""
import glob
import os
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    build, runs = sys.argv[1], int(sys.argv[2])
    targets = {
        "case": {"seeds": glob.glob(os.path.join(ROOT, "validation", "*", "case.toml"))
                 + glob.glob(os.path.join(ROOT, "tests", "data", "*", "case.toml")),
                 "extra": ["-dict=" + os.path.join(HERE, "case.dict"), "-max_len=8192"]},
        "mesh": {"seeds": glob.glob(os.path.join(HERE, "seeds", "mesh", "*")), "extra": ["-max_len=4096"]},
    }
    procs = {}
    for name, t in targets.items():
        exe = os.path.join(build, "tests", "fuzz", "fuzz_" + name)
        if not os.path.exists(exe):
            sys.exit(f"run_fuzz: {exe} is missing (./make.sh fuzz builds it)")
        corpus = os.path.join(build, "fuzz-corpus", name)
        artifacts = os.path.join(build, "fuzz-artifacts", name) + os.sep
        os.makedirs(corpus, exist_ok=True)
        os.makedirs(artifacts, exist_ok=True)
        for i, s in enumerate(sorted(t["seeds"])):
            shutil.copyfile(s, os.path.join(corpus, f"seed-{i:03d}-" + os.path.basename(os.path.dirname(s)) + "-" + os.path.basename(s)))
        regressions = os.path.join(HERE, "regressions", name)
        log = open(os.path.join(build, f"fuzz-{name}.log"), "w")
        cmd = [exe, f"-runs={runs}", "-timeout=10", "-rss_limit_mb=2048", "-print_final_stats=1",
               "-close_fd_mask=1", f"-artifact_prefix={artifacts}"] + t["extra"] + [corpus, regressions]
        env = dict(os.environ, OMP_NUM_THREADS="1",
                   ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=1",
                   UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1")
        print("run_fuzz: " + " ".join(cmd), flush=True)
        procs[name] = (subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env), time.time(), log)
    failed = False
    rows = []
    while procs:
        for name in list(procs):
            p, t0, log = procs[name]
            if p.poll() is None:
                continue
            wall = time.time() - t0
            log.close()
            text = open(log.name, errors="replace").read()
            done = re.findall(r"Done (\d+) runs in (\d+) second", text)
            stats = dict(re.findall(r"stat::(\w+):\s+(\d+)", text))
            cov = re.findall(r"cov: (\d+) ft: (\d+) corp: (\d+)", text)
            ran = int(done[-1][0]) if done else int(stats.get("number_of_executed_units", 0))
            ok = p.returncode == 0 and ran >= runs
            failed |= not ok
            rows.append((name, ran, wall, cov[-1] if cov else ("?", "?", "?"), ok, log.name))
            if not ok:
                arts = sorted(glob.glob(os.path.join(build, "fuzz-artifacts", name, "*")), key=os.path.getmtime)
                print(f"run_fuzz: {name}: FAILED (exit {p.returncode}) after {ran} inputs; log {log.name}"
                      + (f"; input {arts[-1]}" if arts else ""), flush=True)
                tail = text.strip().splitlines()[-40:]
                print("\n".join("  " + s for s in tail))
            del procs[name]
        time.sleep(1)
    print("\ntarget  inputs      wall (s)  inputs/s  coverage  features  corpus  result")
    for name, ran, wall, (cov, ft, corp), ok, _ in sorted(rows):
        print(f"{name:7s} {ran:<11d} {wall:<9.0f} {ran / max(wall, 1e-9):<9.0f} {cov:<9s} {ft:<9s} {corp:<7s} {'PASS' if ok else 'FAIL'}")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
