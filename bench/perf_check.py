#!/usr/bin/python3
"""Instruction-count regression check (ctest label `perf`).

Runs every workload of bench/perf_counts under `valgrind --tool=callgrind --collect-atstart=no`
(only the region between the binary's CALLGRIND_TOGGLE_COLLECT marks is counted), compares the
instruction counts (Ir) with the committed baseline bench/baselines/callgrind.json and fails when
one grew by more than the threshold (3 %). Counts are deterministic for a given binary, so the
check does not depend on the machine's load.

usage: perf_check.py --binary build/bench/perf_counts --baseline bench/baselines/callgrind.json
                     [--only PREFIX]... [--threshold 0.03] [--accept] [--expect-regression]
  --accept             write the measured counts into the baseline and print the diff
                       (what `./kit bench --accept-baseline` runs)
  --expect-regression  invert: pass only when every workload run grew beyond the threshold
                       (the test that a deliberately slowed kernel is caught)
Exit: 0 pass, 1 regression (or, with --expect-regression, a slowdown not caught), 2 usage or
baseline error, 77 valgrind not installed (ctest skip)."""
import argparse
import json
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile

from common import run_main  # bench/common.py


def count(valgrind, binary, workload, work):
    out = os.path.join(work, "callgrind.%s.out" % workload)
    cmd = [valgrind, "--tool=callgrind", "--collect-atstart=no", "--callgrind-out-file=" + out,
           binary, workload]
    env = dict(os.environ, OMP_NUM_THREADS="1")
    r = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        raise RuntimeError("%s failed (rc %d): %s" % (" ".join(cmd), r.returncode, r.stderr[-800:]))
    with open(out) as f:
        text = f.read()
    m = re.search(r"^totals:\s+(\d+)", text, re.M) or re.search(r"^summary:\s+(\d+)", text, re.M)
    if not m:
        raise RuntimeError(out + ": no totals line")
    return int(m.group(1))


def tool_versions(valgrind):
    v = subprocess.run([valgrind, "--version"], capture_output=True, text=True).stdout.strip()
    cxx = shutil.which("c++") or shutil.which("g++")
    c = subprocess.run([cxx, "--version"], capture_output=True, text=True).stdout.splitlines()[0] if cxx else "?"
    return {"valgrind": v, "compiler": c, "machine": platform.machine()}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--binary", required=True)
    ap.add_argument("--baseline", required=True)
    ap.add_argument("--only", action="append", default=[])
    ap.add_argument("--threshold", type=float, default=0.03)
    ap.add_argument("--accept", action="store_true")
    ap.add_argument("--expect-regression", action="store_true")
    ap.add_argument("--json", help="also write the measured counts here")
    a = ap.parse_args()
    valgrind = shutil.which("valgrind")
    if not valgrind:
        print("valgrind not installed: skipped (./kit installs it)")
        return 77
    names = subprocess.run([a.binary, "--list"], capture_output=True, text=True, check=True).stdout.split()
    if a.only:
        names = [n for n in names if any(n.startswith(p) for p in a.only)]
    base = {"counts": {}}
    if os.path.exists(a.baseline):
        with open(a.baseline) as f:
            base = json.load(f)
    elif not a.accept:
        print("perf_check: %s: no baseline; create it with ./kit bench --accept-baseline" % a.baseline,
              file=sys.stderr)
        return 2
    counts = {}
    with tempfile.TemporaryDirectory() as work:
        for n in names:
            counts[n] = count(valgrind, a.binary, n, work)
            print("  measured %-22s %14d Ir" % (n, counts[n]), flush=True)
    print("%-22s %14s %14s %9s  %s" % ("workload", "baseline Ir", "now Ir", "change", "verdict"))
    grew, failed = [], False
    for n in names:
        b = base["counts"].get(n)
        if b is None:
            print("%-22s %14s %14d %9s  %s" % (n, "-", counts[n], "-", "new"))
            if not a.accept:
                failed = True
            continue
        ch = counts[n] / b - 1.0
        verdict = "ok"
        if ch > a.threshold:
            verdict = "REGRESSION (> +%.0f %%)" % (100 * a.threshold)
            grew.append(n)
        elif ch < -a.threshold:
            verdict = "faster (accept with ./kit bench --accept-baseline)"
        print("%-22s %14d %14d %+8.2f%%  %s" % (n, b, counts[n], 100 * ch, verdict))
    if a.json:
        os.makedirs(os.path.dirname(os.path.abspath(a.json)), exist_ok=True)
        with open(a.json, "w") as f:
            json.dump({"counts": counts, "baseline": base["counts"], **tool_versions(valgrind)}, f, indent=1)
    if a.accept:
        base["counts"].update(counts)
        base.update(tool_versions(valgrind))
        base["note"] = ("callgrind Ir inside each workload's measured region (bench/perf_counts.cpp), "
                        "Release build, one thread; written by ./kit bench --accept-baseline")
        tmp = a.baseline + ".tmp"
        with open(tmp, "w") as f:
            json.dump(base, f, indent=1, sort_keys=True)
            f.write("\n")
        os.replace(tmp, a.baseline)
        print("baseline written: " + a.baseline)
        return 0
    if a.expect_regression:
        missed = [n for n in names if n not in grew]
        if missed:
            print("slowdown NOT caught for: " + ", ".join(missed))
            return 1
        print("slowdown caught for every workload run (%d)" % len(names))
        return 0
    if grew or failed:
        print("instruction count grew by more than %.0f %%: %s" % (100 * a.threshold, ", ".join(grew) or "new workload without baseline"))
        return 1
    return 0


if __name__ == "__main__":
    run_main(main, "perf_check", 2)
