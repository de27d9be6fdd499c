"""Shared helpers for the LEAP validation checks (run with /usr/bin/python3: numpy, h5py, matplotlib)."""
import argparse
import csv
import glob
import json
import os
import subprocess
import sys
import time

import h5py
import numpy as np

VALIDATION_DIR = os.path.dirname(os.path.abspath(__file__))
REPO_ROOT = os.path.dirname(VALIDATION_DIR)
BUILD_DIR = os.path.join(REPO_ROOT, "build")
DEFAULT_LEAP = os.path.join(BUILD_DIR, "leap")
DEFAULT_REPORT = os.path.join(VALIDATION_DIR, "report")
RUNS_DIR = os.path.join(BUILD_DIR, "validation")
PRECISION = None  # --precision: lattice.precision for every run, None for the case's own
REFUSED = "leap refused the case (exit 2): "  # the line run_leap prints before it raises on bad input


def parse_args(description):
    """The options every check.py takes."""
    global PRECISION, RUNS_DIR
    p = argparse.ArgumentParser(description=description)
    p.add_argument("--leap", default=DEFAULT_LEAP, help="leap binary (default: build/leap)")
    p.add_argument("--quick", action="store_true", help="coarse, fast version (ctest)")
    p.add_argument("--report", default=DEFAULT_REPORT, help="directory for PNG plots and results JSON")
    p.add_argument("--precision", choices=("double", "float"),
                   help="lattice.precision of every run, into build/validation/<precision>/ (default: the case's)")
    args = p.parse_args()
    if args.precision:
        PRECISION, RUNS_DIR = args.precision, os.path.join(BUILD_DIR, "validation", args.precision)
    args.leap = os.path.abspath(args.leap)
    args.report = os.path.abspath(args.report)
    os.makedirs(args.report, exist_ok=True)
    return args


class RawToml(str):
    """A value passed to --set verbatim (already TOML)."""


def toml_value(v):
    """A Python value as a TOML literal for --set."""
    if isinstance(v, RawToml):
        return str(v)
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return '"%s"' % v
    if isinstance(v, (list, tuple)):
        return "[" + ",".join(toml_value(x) for x in v) + "]"
    return repr(v)


def run_leap(leap, case_dir, out_name, overrides=None, steps=None, until=None, preset=None):
    """Runs `leap run` on a case directory into build/validation/<out_name>; returns (out_dir, summary).

    overrides: {"section.key": python value}; preset: the case's [presets.NAME]; with --precision, lattice.precision too unless set there, and
    the run goes to build/validation/<precision>/<out_name>. Raises RuntimeError on a non-zero exit (2 bad
    input, 3 blow-up); on exit 2 it first prints REFUSED and leap's last line.
    """
    overrides = dict(overrides or {})
    if PRECISION:
        overrides.setdefault("lattice.precision", PRECISION)
    out_dir = os.path.join(RUNS_DIR, out_name)
    cmd = [leap, "run", case_dir, "-o", out_dir] + (["--preset", preset] if preset else [])
    for k, v in overrides.items():
        cmd += ["--set", "%s=%s" % (k, toml_value(v))]
    if steps is not None:
        cmd += ["--steps", str(int(steps))]
    if until is not None:
        cmd += ["--until", repr(float(until))]
    os.makedirs(out_dir, exist_ok=True)
    for old in glob.glob(os.path.join(out_dir, "fields", "fields_*.h5")):
        os.remove(old)  # stale snapshots from an earlier run must not be read
    t0 = time.time()
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    wall = time.time() - t0
    if proc.returncode != 0:
        sys.stdout.write(proc.stdout[-4000:])
        if proc.returncode == 2:
            print(REFUSED + (proc.stdout.strip().splitlines() or [""])[-1], flush=True)
        raise RuntimeError("leap exited with %d: %s" % (proc.returncode, " ".join(cmd)))
    summary = read_summary(out_dir)
    print("  ran %-40s %7d steps  %6.1f s wall  %s" % (out_name, summary.get("steps", -1), wall, summary.get("status")))
    return out_dir, summary


def read_summary(out_dir):
    with open(os.path.join(out_dir, "summary.json")) as f:
        return json.load(f)


def read_csv_table(path):
    """A CSV file with '#' comment lines and one header row, as a dict of numpy arrays."""
    with open(path) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def read_series(out_dir):
    """series.csv as a dict of numpy arrays keyed by column name."""
    return read_csv_table(os.path.join(out_dir, "series.csv"))


def snapshot_files(out_dir):
    return sorted(glob.glob(os.path.join(out_dir, "fields", "fields_*.h5")))


def read_snapshot(path):
    """One HDF5 snapshot: dict with time, step, dx and the arrays present ((nz,ny,nx) or (nz,ny,nx,3))."""
    with h5py.File(path, "r") as f:
        snap = {k: f[k][()] for k in f.keys()}
        for a in ("time", "step", "dx"):
            snap[a] = float(np.ravel(f.attrs[a])[0])
    return snap


def read_last_snapshot(out_dir):
    return read_snapshot(snapshot_files(out_dir)[-1])


def read_all_snapshots(out_dir):
    return [read_snapshot(p) for p in snapshot_files(out_dir)]


def cell_centres(n, dx, origin=0.0):
    """Cell-centre coordinates origin + (i + 0.5) dx, i = 0..n-1."""
    return origin + (np.arange(n) + 0.5) * dx


def half_crossings(values, coords, direction=None):
    """Coordinates where a sampled phase field crosses 1/2, by linear interpolation between neighbouring samples.

    direction: None for every crossing, "down" for those from >= 1/2 to < 1/2 as the coordinate grows.
    """
    a = np.asarray(values, float) - 0.5
    if direction == "down":
        j = np.nonzero((a[:-1] >= 0) & (a[1:] < 0))[0]
    else:
        j = np.nonzero(a[:-1] * a[1:] < 0)[0]
    return coords[j] + a[j] / (a[j] - a[j + 1]) * (coords[j + 1] - coords[j])


def convergence_order(ns, errors):
    """(order from the finest pair, least-squares slope of -log e against log N)."""
    ns, errors = np.asarray(ns, float), np.asarray(errors, float)
    pair = np.log(errors[-2] / errors[-1]) / np.log(ns[-1] / ns[-2])
    fit = -np.polyfit(np.log(ns), np.log(errors), 1)[0]
    return float(pair), float(fit)


class Results:
    """Collects requirement checks and reported figures of one check.py; writes <report>/<name>[_quick].json."""

    def __init__(self, name, report_dir, quick):
        self.name, self.report_dir, self.quick = name, report_dir, quick
        self.records, self.plots, self.t0 = [], [], time.time()

    def require(self, figure, value, tolerance, source, passed, note=""):
        """A requirement: prints `PASS/FAIL  figure = value  tolerance tol  source: ...`."""
        tag = "PASS" if passed else "FAIL"
        print("%s  %s = %s  tolerance %s  source: %s%s" % (tag, figure, fmt(value), tolerance, source,
                                                           ("  (" + note + ")") if note else ""))
        self.records.append(dict(figure=figure, value=value, tolerance=tolerance, source=source,
                                 status=tag, note=note))
        return passed

    def report(self, figure, value, source="", note=""):
        """A figure that is reported but not required."""
        print("INFO  %s = %s  (reported, no requirement)%s" % (figure, fmt(value), ("  " + note) if note else ""))
        self.records.append(dict(figure=figure, value=value, tolerance="-", source=source, status="INFO", note=note))

    def plot(self, fig, filename):
        path = os.path.join(self.report_dir, filename)
        fig.tight_layout()
        fig.savefig(path, dpi=110, bbox_inches="tight")
        self.plots.append(filename)
        print("  plot: %s" % path)

    def finish(self, fig, legend_axes=(), fontsize=7):
        """Legends on legend_axes, the figure as <name>[_quick].png, the results JSON; returns the exit code."""
        for ax in legend_axes:
            ax.legend(fontsize=fontsize)
        self.plot(fig, "%s%s.png" % (self.name, "_quick" if self.quick else ""))
        return self.write()

    @property
    def failed(self):
        return any(r["status"] == "FAIL" for r in self.records)

    def write(self):
        out = dict(name=self.name, quick=self.quick, precision=PRECISION, passed=not self.failed,
                   wall_time_s=time.time() - self.t0, records=self.records, plots=self.plots)
        path = os.path.join(self.report_dir, results_name(self.name, self.quick))
        with open(path, "w") as f:
            json.dump(out, f, indent=2)
        print("%s: %s (%.1f s)  results: %s" % (self.name, "FAIL" if self.failed else "PASS", out["wall_time_s"], path))
        return 1 if self.failed else 0


def results_name(name, quick):
    """The results JSON of one check: <name>.json, or <name>_quick.json (a quick run never overwrites the full one)."""
    return name + ("_quick" if quick else "") + ".json"


def fmt(v):
    return "%.3e" % v if isinstance(v, float) else str(v)


def new_figure(ncols=1, width=5.0, height=4.0):
    """A matplotlib figure with ncols axes, using the non-interactive Agg backend."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, ncols, figsize=(width * ncols, height), squeeze=False)
    return fig, list(axes[0])
