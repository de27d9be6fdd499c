#!/usr/bin/python3
"""Rigid-body dynamics alone (CVODE): torque-free asymmetric top and a body under constant force.

The ODE has no case file of its own: this check runs the RigidBody unit tests (tests/test_rigid_body.cpp,
next to the leap binary in build/tests/leap_tests) and reads the figures they record. Required:
the torque-free asymmetric top (moments 1, 2, 3) conserves its kinetic energy and |L| to 1e-8 relative over
100 rotation periods; a body under constant force plus gravity follows x0 + v0 t + (F/m + g) t^2 / 2
(closed form, 1e-9 relative over 2 s). The other RigidBody tests (Euler's equations against RK4, event
times against the roots of the quadratic, fixed and prescribed axes) must pass too. Quick and full are the
same run (under a second).
"""
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import common  # noqa: E402

SOURCE_TOP = "torque-free rigid body: E and |L| invariants"
SOURCE_FORCE = "constant force: closed-form parabola"


def main():
    args = common.parse_args(__doc__.splitlines()[0])
    res = common.Results("rigid_body", args.report, args.quick)
    tests = os.path.join(os.path.dirname(args.leap), "tests", "leap_tests")
    with tempfile.TemporaryDirectory() as tmp:
        xml = os.path.join(tmp, "rigid.xml")
        proc = subprocess.run([tests, "--gtest_filter=RigidBody.*", "--gtest_output=xml:" + xml],
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        print(proc.stdout[-3000:])
        root = ET.parse(xml).getroot()
    cases = {c.get("name"): c for c in root.iter("testcase")}
    for name, c in sorted(cases.items()):
        ok = c.find("failure") is None and c.get("result", "completed") == "completed"
        res.require("rigid_body test %s" % name, "passed" if ok else "failed", "passes", "tests/test_rigid_body.cpp", ok)
    top = cases["TorqueFreeAsymmetricTopConservesEnergyAndAngularMomentum"]
    dE, dL = (float(v) for v in top.find("properties/property[@name='energy_and_L_drift']").get("value").split(" / "))
    res.require("rigid_body top: max relative energy drift over 100 periods", dE, "< 1e-8", SOURCE_TOP, dE < 1e-8)
    res.require("rigid_body top: max relative |L| drift over 100 periods", dL, "< 1e-8", SOURCE_TOP, dL < 1e-8)
    par = cases["ConstantForceFollowsTheParabola"]
    ex, ev = (float(v) for v in par.find("properties/property[@name='position_and_velocity_error']").get("value").split(" / "))
    res.require("rigid_body constant force: relative position error at 2 s", ex, "< 1e-9", SOURCE_FORCE, ex < 1e-9)
    res.require("rigid_body constant force: relative velocity error at 2 s", ev, "< 1e-9", SOURCE_FORCE, ev < 1e-9)
    fig, (ax,) = common.new_figure(1)
    ax.bar(["energy", "|L|", "x", "v"], [max(dE, 1e-17), max(dL, 1e-17), max(ex, 1e-17), max(ev, 1e-17)])
    ax.set_yscale("log")
    ax.axhline(1e-8, color="0.6", lw=0.8)
    ax.set(title="rigid body: relative errors (line: 1e-8)")
    return res.finish(fig)


if __name__ == "__main__":
    sys.exit(main())
