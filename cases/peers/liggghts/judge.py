#!/usr/bin/python3
"""Judge LIGGGHTS 3.8's EEPA with demkit: the ctest `peers` test and the report generator.

    /usr/bin/python3 cases/peers/liggghts/judge.py --demkit build/demkit --out OUT
        [--traces DIR] [--report FILE] [--expected FILE]

1. runs run_liggghts.py --out OUT (unless --traces DIR points at its output already); exit 77
   (ctest's skip code) when LIGGGHTS is not installed;
2. runs `demkit verify trace --format json` on every OUT/<variant>.trace.csv with its
   params.json, and `demkit verify collision` on every collision's restitution;
3. compares each verdict (and the recognised cause of a failure) with expected_verdicts.csv;
4. writes the markdown section (--report, default OUT/report.md): every agreement and every
   deviation with its cause.
Exit 0 when every verdict is the expected one, 1 otherwise, 2 on a usage error, 77 skipped.
"""
import argparse
import csv
import glob
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def run_demkit(demkit, args):
    r = subprocess.run([demkit] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if r.returncode not in (0, 1):
        raise RuntimeError("%s %s: exit %d: %s" % (demkit, " ".join(args), r.returncode, r.stderr.strip()))
    return json.loads(r.stdout)


def read_expected(path):
    """expected_verdicts.csv -> {variant: {verdict, cause, finding}} (# lines are comments)."""
    with open(path) as fh:
        rows = list(csv.DictReader(l for l in fh if not l.startswith("#")))
    return {"variants": {r["variant"]: dict(verdict=r["verdict"], cause=r["cause"] or None,
                                             finding=r["finding"]) for r in rows}}


def expected_for(exp, name):
    if name in exp["variants"]:
        return dict(exp["variants"][name])
    return dict(verdict="pass", cause=None, finding="A1" if name.startswith("path-") else "A3")


def judge(demkit, traces, summary, exp):
    rows = []
    for path in sorted(glob.glob(os.path.join(traces, "*.trace.csv"))):
        name = os.path.basename(path)[:-len(".trace.csv")]
        params = os.path.join(traces, name + ".params.json")
        v = run_demkit(demkit, ["verify", "trace", "--params", params, "--trace", path, "--format", "json"])
        row = dict(name=name, trace=v, expected=expected_for(exp, name),
                   settings=summary["variants"].get(name, {}).get("liggghts_settings", {}))
        info = summary["variants"].get(name, {})
        if info.get("kind") == "coll":
            e = info.get("restitution")
            c = run_demkit(demkit, ["verify", "collision", "--params", params,
                                    "--v0", repr(summary["collision"]["v0"]),
                                    "--restitution", repr(0.0 if e is None else e),
                                    "--dt", repr(summary["collision"]["dt"]), "--format", "json"])
            row["collision"] = c
        rows.append(row)
    return rows


def check(rows, exp):
    problems = []
    seen = {r["name"] for r in rows}
    for name in exp["variants"]:
        if name not in seen:
            problems.append("%s: expected a trace, none was produced" % name)
    for r in rows:
        want, got = r["expected"], r["trace"]
        if got["verdict"] != want["verdict"]:
            problems.append("%s: verdict %s, expected %s" % (r["name"], got["verdict"], want["verdict"]))
        elif want["verdict"] == "fail" and got["cause"] != want.get("cause"):
            problems.append("%s: cause %s, expected %s" % (r["name"], got["cause"], want.get("cause")))
    return problems


def g(x, digits=3):
    return "-" if x is None else ("%.*g" % (digits, x))


def report(rows, summary, problems):
    n_pass = sum(r["trace"]["verdict"] == "pass" for r in rows)
    out = ["## LIGGGHTS 3.8 `edinburgh/stiffness` judged by `demkit verify`", "",
           "Produced by `cases/peers/liggghts/judge.py` (ctest `peers:liggghts`): %d LIGGGHTS runs "
           "(`run_liggghts.py`), each trace judged by `demkit verify trace` against the oracle along "
           "LIGGGHTS' own (δ, δ̇) rows, each collision's restitution by `demkit verify collision` "
           "(v0 = %g m/s, Δt = %g s). Default tolerances: |Δf_n| ≤ 1e-6 |f| + 1e-6 max|f|; see "
           "docs/validating-your-code.md. Background and the source lines: FINDINGS.md." % (
               len(rows), summary["collision"]["v0"], summary["collision"]["dt"]), "",
           "**%d traces agree with SPEC §1, %d deviate.** %s" % (
               n_pass, len(rows) - n_pass,
               "Every verdict is the expected one (expected_verdicts.csv)." if not problems else
               "UNEXPECTED: " + "; ".join(problems)), ""]
    out += ["| variant | fixKc / limitForce | verdict | max abs Δf_n (N) | rel | rows out of tol. | first failing row | recognised cause | finding |",
            "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        t = r["trace"]
        ff = t["first_failure"]
        first = "-" if ff is None else "line %d: t = %s s, δ = %s m, oracle branch %s" % (
            ff["line"], g(ff["t"], 4), g(ff["delta"], 4), ff["branch"])
        s = r["settings"]
        out.append("| %s | %s / %s | %s | %s | %s | %d of %d | %s | %s | %s |" % (
            r["name"], s.get("fixKc", "?"), s.get("limitForce", "?"), t["verdict"].upper(),
            g(t["max_abs_error"]), g(t["max_rel_error"]), t["rows_out_of_tolerance"], t["rows"], first,
            "-" if t["cause"] is None else "`%s`" % t["cause"], r["expected"]["finding"]))
    out += ["", "### Agreements", ""]
    for r in rows:
        if r["trace"]["verdict"] == "pass":
            nj = r["trace"]["not_judged"]
            extra = ""
            if nj.get("delta_p_max_abs") and nj["delta_p_max_abs"] > 1e-12:
                extra = " (δp column differs by up to %s m: LIGGGHTS' own history bookkeeping, not judged)" % g(nj["delta_p_max_abs"])
            out.append("- **%s** (%s): agrees with SPEC §1 to %s N = %s of F (the force level) on %d rows%s." % (
                r["name"], r["expected"]["finding"], g(r["trace"]["max_abs_error"]),
                g(r["trace"]["max_rel_error"]), r["trace"]["rows"], extra))
    out += ["", "### Deviations", ""]
    for r in rows:
        t = r["trace"]
        if t["verdict"] == "fail":
            ff = t["first_failure"]
            c = t["causes"][0] if t["causes"] else None
            out.append("- **%s** (%s): first off at line %d (t = %s s, δ = %s m): LIGGGHTS %s N, oracle %s N "
                       "(oracle branch %s); %d of %d rows out of tolerance, max error %s N. Cause `%s`%s: %s" % (
                           r["name"], r["expected"]["finding"], ff["line"], g(ff["t"], 4), g(ff["delta"], 4),
                           g(ff["f_n_trace"], 6), g(ff["f_n_oracle"], 6), ff["branch"],
                           t["rows_out_of_tolerance"], t["rows"], g(t["max_abs_error"]),
                           t["cause"], " (explains every row)" if c and c["explains_all"] else " (partly)",
                           c["cause"] if c else "not recognised"))
    out += ["", "### Collisions: restitution by `demkit verify collision` (tolerance C_e θ_e, docs/validating-your-code.md §4)", "",
            "| variant | LIGGGHTS | oracle | tolerance | verdict |", "|---|---|---|---|---|"]
    for r in rows:
        c = r.get("collision")
        if not c:
            continue
        chk = c["checks"][0]
        out.append("| %s | %s | %s | %s | %s |" % (
            r["name"], "captured" if chk["claimed"] == 0 else "%.6f" % chk["claimed"],
            "captured" if c["oracle"]["stuck"] else "%.6f" % chk["oracle"], g(chk["tolerance"]),
            c["verdict"].upper()))
    out += ["", "A collision verdict judges the outcome only: the D1 collisions are captured in both codes "
            "(LIGGGHTS' pair sinks into itself, FINDINGS.md D1), so only their traces fail; D3 turns a "
            "capture into a rebound and fails both.", ""]
    return "\n".join(out)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--demkit", required=True)
    ap.add_argument("--out", required=True, help="directory for the LIGGGHTS traces and the report")
    ap.add_argument("--traces", help="use the traces already in this directory (skip running LIGGGHTS)")
    ap.add_argument("--report", help="write the markdown section here (default OUT/report.md)")
    ap.add_argument("--expected", default=os.path.join(HERE, "expected_verdicts.csv"))
    a = ap.parse_args(argv)
    traces = a.traces or a.out
    os.makedirs(a.out, exist_ok=True)
    if not a.traces:
        r = subprocess.run([sys.executable, os.path.join(HERE, "run_liggghts.py"), "--out", a.out])
        if r.returncode == 77:
            print("liggghts not installed: skipped")
            return 77
        if r.returncode != 0:
            print("judge: run_liggghts.py failed (exit %d)" % r.returncode, file=sys.stderr)
            return 1
    with open(os.path.join(traces, "summary.json")) as fh:
        summary = json.load(fh)
    exp = read_expected(a.expected)
    rows = judge(a.demkit, traces, summary, exp)
    problems = check(rows, exp)
    text = report(rows, summary, problems)
    dest = a.report or os.path.join(a.out, "report.md")
    tmp = dest + ".tmp"
    with open(tmp, "w") as fh:
        fh.write(text)
    os.replace(tmp, dest)
    for r in rows:
        print("%-40s %s%s" % (r["name"], r["trace"]["verdict"],
                               "" if r["trace"]["cause"] is None else "  " + r["trace"]["cause"]))
    print("report: %s" % dest)
    if problems:
        for p in problems:
            print("UNEXPECTED: " + p, file=sys.stderr)
        return 1
    print("%d verdicts, all as expected" % len(rows))
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except (RuntimeError, OSError, ValueError) as exc:
        print("judge: %s" % exc, file=sys.stderr)
        sys.exit(1)
