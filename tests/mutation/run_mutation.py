#!/usr/bin/env python3
"""Mutation self-test of the kit: seeded single-line faults of reference/, one at a time.

Each entry of catalogue.json (id, file, original, replacement, description) is applied to a
scratch copy of the committed tree (git archive of HEAD, never the working checkout), the copy is
rebuilt (ccache makes the unchanged objects cache hits) and the test subset is run; a mutant is
killed when a test fails (or times out), survives when every test passes. A pattern that does not
occur exactly once in its file is reported as "no match", never skipped silently; a mutant that
does not compile is reported apart and left out of the rate.

    python3 tests/mutation/run_mutation.py [--labels REGEX] [--only ID ...] [--report reports/mutation.md]

Default subset: ctest -L 'unit|single|assembly|hard' (the default tier without the oracles,
which never use reference/, and the LIGGGHTS peers). Run it niced; it is CPU-heavy.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def sh(cmd, cwd, timeout=None, log=None):
    t0 = time.time()
    p = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=timeout)
    if log is not None:
        log.write("$ %s  (%.0f s, exit %d)\n%s\n" % (" ".join(cmd), time.time() - t0, p.returncode, p.stdout[-4000:]))
        log.flush()
    return p


def failed_tests(out):
    names = []
    for line in out.splitlines():
        s = line.strip()
        if ("***Failed" in s or "***Timeout" in s or "***Exception" in s or "Subprocess aborted" in s) and ":" in s:
            # "12/40 Test #12: name ......***Failed"
            part = s.split(":", 1)[1].strip().split(" ")[0]
            names.append(part)
    return names


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--catalogue", default=os.path.join(HERE, "catalogue.json"))
    ap.add_argument("--source", default=ROOT, help="git checkout whose HEAD is mutated")
    ap.add_argument("--scratch", default=None, help="scratch directory (default: <source>-mutation next to it, so "
                    "ccache's base_dir maps its paths onto the source's)")
    ap.add_argument("--labels", default="unit|single|assembly|hard")
    ap.add_argument("--jobs", default="2")
    ap.add_argument("--test-timeout", default="600")
    ap.add_argument("--only", nargs="*")
    ap.add_argument("--reuse", action="store_true", help="reuse an existing scratch copy and its build (its commit is "
                    "read from <scratch>/.mutation-head); skips the copy and the baseline run")
    ap.add_argument("--cheap-first", action="store_true", help="mutants of .cpp files (one translation unit to "
                    "rebuild) before those of headers")
    ap.add_argument("--quick-first", action="store_true", help="per mutant, first build and run only the unit-test "
                    "executable of the mutated file's own directory (e.g. reference/contact -> test_contact, label "
                    "unit), then test_solver (unit) and test_hard (hard), each stopping at its first failing test; "
                    "the whole subset runs only when all of them pass")
    ap.add_argument("--no-baseline", action="store_true", help="skip the unmutated run of the whole subset (say so in "
                    "the report; with --quick-first the quick executables still run unmutated first)")
    ap.add_argument("--report", default=os.path.join(ROOT, "reports", "mutation.md"))
    ap.add_argument("--check-catalogue", action="store_true", help="only check that every entry's original text "
                    "occurs exactly once in --source's working tree (a refactor that moves a line must update it)")
    a = ap.parse_args()
    cat = json.load(open(a.catalogue))
    ids = [m["id"] for m in cat]
    if len(set(ids)) != len(ids):
        sys.exit("catalogue: duplicate ids")
    if a.check_catalogue:
        stale = []
        for m in cat:
            n = open(os.path.join(a.source, m["file"])).read().count(m["original"])
            if n != 1 or m["original"] == m["replacement"]:
                stale.append("%s: %s has its original %d times" % (m["id"], m["file"], n))
        if stale:
            sys.exit("catalogue.json is stale (update the entries to the current text):\n  " + "\n  ".join(stale))
        print("%d mutants, each original found once" % len(cat))
        return
    if a.only:
        cat = [m for m in cat if m["id"] in a.only]
    if a.cheap_first:
        cat.sort(key=lambda m: 0 if m["file"].endswith(".cpp") else 1)
    scratch = a.scratch or os.path.abspath(a.source.rstrip("/")) + "-mutation"
    build = os.path.join(scratch, "build")
    stamp = os.path.join(scratch, ".mutation-head")
    if a.reuse:
        head = open(stamp).read().strip()
        log = open(os.path.join(scratch, "mutation.log"), "a")
        # a previous run may have been killed with a mutant applied: restore every catalogued file
        for f in sorted(set(m["file"] for m in cat)):
            orig = subprocess.check_output(["git", "show", head + ":" + f], cwd=a.source)
            path = os.path.join(scratch, f)
            if open(path, "rb").read() != orig:
                open(path, "wb").write(orig)
    else:
        head = subprocess.check_output(["git", "rev-parse", "HEAD"], cwd=a.source, text=True).strip()
        if os.path.exists(scratch):
            shutil.rmtree(scratch)
        os.makedirs(scratch)
        open(stamp, "w").write(head + "\n")
        log = open(os.path.join(scratch, "mutation.log"), "w")
        arch = subprocess.Popen(["git", "archive", head], cwd=a.source, stdout=subprocess.PIPE)
        subprocess.run(["tar", "-x", "-C", scratch], stdin=arch.stdout, check=True)
        arch.wait()
        cfg = ["cmake", "-S", scratch, "-B", build, "-DCMAKE_BUILD_TYPE=Release", "-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"]
        if sh(cfg, scratch, log=log).returncode:
            sys.exit("configure failed (see %s)" % log.name)

    targets = []

    def build_and_test():
        cmd = ["cmake", "--build", build, "-j", a.jobs]
        if targets:  # only what the subset runs (not bench/, not the oracles' tests)
            cmd += ["--target"] + targets
        b = sh(cmd, scratch, log=log)
        if b.returncode:
            return "no-compile", []
        cost = os.path.join(build, "Testing", "Temporary", "CTestCostData.txt")
        if os.path.exists(cost):
            os.remove(cost)  # registration order: fast unit tests first, so a kill is found early
        # -E: unit:mutation-catalogue-current checks that the tree is unmutated, so it fails for every
        # mutant (a kill by it says nothing)
        t = sh(["ctest", "-L", a.labels, "-LE", "full|bench|mutation", "-E", "^unit:mutation-catalogue-current$",
                "-j", a.jobs, "--stop-on-failure",
                "--timeout", a.test_timeout], build, log=log)
        return ("pass" if t.returncode == 0 else "fail"), failed_tests(t.stdout)

    t0 = time.time()
    if not a.reuse and a.no_baseline:
        if sh(["cmake", "--build", build, "-j", a.jobs, "--target", "demkit"], scratch, log=log).returncode:
            sys.exit("the unmutated tree does not build (see %s)" % log.name)
    elif not a.reuse:
        base, _ = build_and_test()
        if base != "pass":
            sys.exit("the unmutated tree does not pass the subset (see %s)" % log.name)
    listing = json.loads(subprocess.check_output(["ctest", "-L", a.labels, "-LE", "full|bench|mutation", "-N", "--show-only=json-v1"],
                                                 cwd=build, text=True))
    exes = set()
    for t in listing.get("tests", []):
        c = t.get("command") or []
        if c and os.path.abspath(c[0]).startswith(build + os.sep):
            exes.add(os.path.basename(c[0]))
    # Without the baseline build the gtest executables are not built yet, so ctest cannot list their
    # tests: the fallback then builds every target.
    targets[:] = [] if a.no_baseline else sorted(exes | {"demkit"})
    log.write("targets per mutant: %s\n" % " ".join(targets))
    # the unit-test executable of each source directory (for --quick-first), from its CMakeLists.txt
    quick = {}
    for d in sorted(set(os.path.dirname(m["file"]) for m in cat)):
        cm = os.path.join(scratch, d, "CMakeLists.txt")
        if os.path.exists(cm):
            for line in open(cm):
                if line.startswith("add_executable(test_"):
                    quick[d] = os.path.join(build, d, line[len("add_executable("):].split()[0].rstrip(")"))
                    break
    # after the mutated directory's own executable: the solver's and the hard cases' (labels unit and
    # hard, both in the subset), which see every kernel through whole runs
    extras = [os.path.join(build, "reference", "solver", "test_solver"), os.path.join(build, "cases", "hard", "test_hard")]

    def quick_exes(m):
        own = quick.get(os.path.dirname(m["file"]))
        return ([own] if own else []) + [e for e in extras if e != own]

    def quick_test(m):
        for exe in quick_exes(m):
            b = sh(["cmake", "--build", build, "-j", a.jobs, "--target", os.path.basename(exe)], scratch, log=log)
            if b.returncode:
                return "no-compile", []
            try:
                t = sh([exe, "--gtest_fail_fast", "--gtest_brief=1"], os.path.dirname(exe), timeout=int(a.test_timeout),
                       log=log)
            except subprocess.TimeoutExpired:
                return "fail", [os.path.basename(exe) + " (timeout)"]
            if t.returncode != 0:
                names = [l.split("]", 1)[1].strip().split(" ")[0] for l in t.stdout.splitlines()
                         if l.startswith("[  FAILED  ]")]
                return "fail", (names or [os.path.basename(exe) + " (exit %d)" % t.returncode])[:1]
        return None

    if a.quick_first:  # the quick executables pass unmutated
        for exe in sorted(set(e for m in cat for e in quick_exes(m))):
            if sh(["cmake", "--build", build, "-j", a.jobs, "--target", os.path.basename(exe)], scratch, log=log).returncode \
                    or sh([exe, "--gtest_brief=1"], os.path.dirname(exe), log=log).returncode:
                sys.exit("unmutated %s does not pass (see %s)" % (exe, log.name))
    rows = []
    for m in cat:
        path = os.path.join(scratch, m["file"])
        text = open(path).read()
        n = text.count(m["original"])
        t1 = time.time()
        if n != 1:
            rows.append((m, "no match (%d occurrences)" % n, [], 0))
            print("%-34s no match (%d)" % (m["id"], n), flush=True)
            continue
        open(path, "w").write(text.replace(m["original"], m["replacement"]))
        log.write("==== mutant %s\n" % m["id"])
        log.flush()
        try:
            q = quick_test(m) if a.quick_first else None
            res, failed = q if q else build_and_test()
        finally:
            open(path, "w").write(text)
        verdict = {"pass": "survived", "fail": "killed", "no-compile": "does not compile"}[res]
        rows.append((m, verdict, failed, time.time() - t1))
        print("%-34s %-16s %s" % (m["id"], verdict, " ".join(failed[:3])), flush=True)
        report(a, head, rows, cat, time.time() - t0)  # after every mutant: an interrupted run leaves a report
    rate = report(a, head, rows, cat, time.time() - t0)
    return 0 if rate >= 0.95 else 1


def report(a, head, rows, cat, seconds):
    killed = sum(1 for r in rows if r[1] == "killed")
    counted = killed + sum(1 for r in rows if r[1] == "survived")
    rate = killed / counted if counted else float("nan")
    print("kill rate so far: %d/%d" % (killed, counted), flush=True)
    done = set(r[0]["id"] for r in rows)
    pending = [m for m in cat if m["id"] not in done]
    write_report(a, head, rows + [(m, "not run yet", [], 0) for m in pending], killed, counted, rate, seconds)
    return rate


def write_report(a, head, rows, killed, counted, rate, seconds):
    os.makedirs(os.path.dirname(a.report), exist_ok=True)
    old = {}
    if os.path.exists(a.report):  # keep the hand-written explanations of survivors
        for line in open(a.report):
            if line.startswith("- **") and "**: " in line:
                k = line[4:line.index("**: ")]
                old[k] = line.split("**: ", 1)[1].rstrip("\n")
    with open(a.report, "w") as f:
        f.write("# Mutation self-test (tests/mutation)\n\n")
        f.write("Tree: `%s` (git archive of HEAD), subset `ctest -L '%s'`, %d mutants, %.0f min.\n\n" % (head[:12], a.labels, len(rows), seconds / 60))
        if a.quick_first:
            f.write("Run with `--quick-first`: each mutant first met the unit-test executable of its own directory, "
                    "then test_solver and test_hard (all in the subset; each stopping at its first failure); the "
                    "whole subset ran only when those passed.\n\n")
        if a.no_baseline:
            f.write("Run with `--no-baseline`: the unmutated subset was not re-run here (only the quick executables).\n\n")
        f.write("**Kill rate: %d / %d = %.1f %%** (mutants that do not compile or whose pattern no longer matches are listed, not counted).\n\n" % (killed, counted, 100 * rate))
        f.write("| id | file | fault | result | first failing tests |\n|---|---|---|---|---|\n")
        for m, verdict, failed, _ in rows:
            f.write("| %s | %s | %s | %s | %s |\n" % (m["id"], m["file"], m["description"], verdict, ", ".join(failed[:3])))
        surv = [r for r in rows if r[1] not in ("killed", "not run yet")]
        if surv:
            f.write("\n## Not killed\n\n")
            for m, verdict, _, _ in surv:
                f.write("- **%s**: %s\n" % (m["id"], old.get(m["id"], "(%s; explanation to be written)" % verdict)))


if __name__ == "__main__":
    sys.exit(main())
