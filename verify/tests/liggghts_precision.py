#!/usr/bin/python3
"""peers:liggghts-precision: real LIGGGHTS 3.8 traces, printed as other codes print numbers.

Runs LIGGGHTS (cases/peers/liggghts/run_liggghts.py) on two standard-path variants whose verdict
is known (expected_verdicts.csv): path-n1-f0m3-kadh500-e0.4 passes, path-n1.5-f0m3-kadh500-e0.4
fails with adhesive-update-linear (FINDINGS.md D1). Every cell of each trace is reprinted with
%.6g and %.4g, and `demkit verify trace` must give:
  correct, 6 digits  pass (the rounding is added to the tolerance)
  correct, 4 digits  fail, cause trace-precision, and pass with the --atol it names
  faulty,  6 digits  fail, cause adhesive-update-linear (the widening hides no fault)
  faulty,  4 digits  fail, cause adhesive-update-linear (recognised at the trace's precision)
Exit 77 (skipped) when LIGGGHTS is not installed.
"""
import argparse
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
PEER = os.path.join(HERE, "..", "..", "cases", "peers", "liggghts")
CORRECT, FAULTY = "path-n1-f0m3-kadh500-e0.4", "path-n1.5-f0m3-kadh500-e0.4"


def reprint(src, dst, digits):
    with open(src) as f:
        lines = f.read().split("\n")
    out = [lines[0]]
    out += [",".join("%.*g" % (digits, float(x)) for x in l.split(",")) for l in lines[1:] if l]
    with open(dst, "w") as f:
        f.write("\n".join(out) + "\n")


def verify(demkit, params, trace, extra=()):
    r = subprocess.run([demkit, "verify", "trace", "--params", params, "--trace", trace,
                        "--format", "json", *extra], capture_output=True, text=True)
    if r.returncode not in (0, 1):
        raise RuntimeError("verify trace exit %d: %s" % (r.returncode, r.stderr.strip()))
    return r.returncode, json.loads(r.stdout)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--demkit", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    r = subprocess.run([sys.executable, os.path.join(PEER, "run_liggghts.py"), "--out", a.out,
                        "--only", CORRECT, "--only", FAULTY], capture_output=True, text=True)
    if r.returncode == 77:
        print(r.stdout + r.stderr)
        return 77
    if r.returncode != 0:
        print("run_liggghts.py failed (%d): %s" % (r.returncode, r.stderr[-2000:]))
        return 1
    problems = []

    def expect(ok, what):
        print(("ok    " if ok else "FAIL  ") + what)
        if not ok:
            problems.append(what)

    for variant, cause in ((CORRECT, None), (FAULTY, "adhesive-update-linear")):
        params = os.path.join(a.out, variant + ".params.json")
        src = os.path.join(a.out, variant + ".trace.csv")
        rc, v = verify(a.demkit, params, src)
        expect(rc == (0 if cause is None else 1) and v["cause"] == cause,
               "%s full precision: %s, cause %s" % (variant, v["verdict"], v["cause"]))
        for digits in (6, 4):
            t = os.path.join(a.out, "%s.g%d.csv" % (variant, digits))
            reprint(src, t, digits)
            rc, v = verify(a.demkit, params, t)
            p = v["precision"]
            desc = "%s %%.%dg: %s, cause %s, resolution %.2g F, widened %s" % (
                variant, digits, v["verdict"], v["cause"], p["resolution_max_rel"], p["widened"])
            if cause is not None:
                expect(rc == 1 and v["cause"] == cause, desc)
            elif digits == 6:
                expect(rc == 0 and p["widened"] and p["digits"] == 6, desc)
            else:
                expect(rc == 1 and v["cause"] == "trace-precision" and p["atol_to_pass"], desc)
                atol = "%.1g" % p["atol_to_pass"]
                rc2, v2 = verify(a.demkit, params, t, ("--atol", atol))
                expect(rc2 == 0, "%s %%.4g with --atol %s: %s" % (variant, atol, v2["verdict"]))
    print("%d problems" % len(problems))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
