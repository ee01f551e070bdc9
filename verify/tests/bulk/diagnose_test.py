#!/usr/bin/python3
"""ctest verify:bulk-diagnose: `demkit verify uniaxial --diagnose` (issue 24 item 3) against the
12-seed reduced golden source (SPEC defaults, friction_limit eq13; its case.json beside it):

  total-normal-seeds-13-15      the kit's curves run with friction_limit total-normal, declared so
                                in run.json: deviate (eta_f, eta_c, Z), exit 1 (the diagnosis does
                                not change it); one kit run, friction_limit=total-normal, at the
                                run's seeds 13-15 and 16 kPa (about 20 CPU-s), removes every
                                deviation: removed_by names it, the run agrees with it, and its
                                eta_c is the run's (same seeds and build: 2.3e-10; asserted to
                                half the variant's effect)
  the same curves, undeclared   run.json without friction_limit: deviate, no declared difference,
                                no kit run, "no declared variant"
  the same, --contact-verdict   verify plugin's JSON verdict of the plug-in mutant
                                friction-total-normal as the source (a tangential failure: the
                                other friction limit); one kit run at seeds 13, 14 (--seeds); the
                                friction limit removes the deviation
  kit-seeds-13-15 + --variant   agree, exit 0: nothing to diagnose, the planned variants not run
  and --contact-verdict         and nothing left below --out; k2-as-ratio's verdict listed as
                                k2 = k1 k2
  selftest-kit.json --seeds 13  a kit case file as the reference: the kit runs it (one seed:
                                undecided, nothing diagnosed; its eta_c the SPEC defaults')
  against the variant's --out   the folder (case.json + result.json) is itself a reference: the
                                total-normal curves agree with it, text output

Usage: diagnose_test.py DEMKIT WORK
"""
import json
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
REF = os.path.join(ROOT, "reports", "golden-sources", "uniaxial-reduced-12-seeds")
fails = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        fails.append(what)


def judge(demkit, run, ref, *extra, fmt="json"):
    p = subprocess.run([demkit, "verify", "uniaxial", "--run", run, "--reference", ref,
                        "--format", fmt, "--quiet", "--jobs", "2", *extra],
                       capture_output=True, text=True)
    if fmt == "json":
        return p.returncode, (json.loads(p.stdout) if p.stdout else None), p.stderr
    return p.returncode, p.stdout, p.stderr


def row(judgement, quantity):
    return next(c for c in judgement["comparisons"] if c["quantity"] == quantity)


def main():
    demkit, work = sys.argv[1], sys.argv[2]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    tn = os.path.join(HERE, "total-normal-seeds-13-15")

    # 1. the declared variant found and run
    out = os.path.join(work, "diag")
    rc, j, err = judge(demkit, tn, REF, "--diagnose", "--out", out)
    check(rc == 1 and j and j["verdict"] == "deviate",
          "total-normal: deviate, exit 1 with --diagnose (got %d %s)" % (rc, err.strip()[-300:]))
    d = j["diagnosis"]
    check([(x["key"], x["run"], x["reference"]) for x in d["differences"]] ==
          [("friction_limit", "total-normal", "eq13")],
          "total-normal: the one declared difference is friction_limit (got %s)" % d["differences"])
    check(set(d["deviating"]) >= {"fill_porosity@16kPa", "porosity_c@16kPa", "Z_peak@16kPa"},
          "total-normal: eta_f, eta_c, Z deviate against the reference (got %s)" % d["deviating"])
    check(d["kit_runs"]["seeds"] == [13, 14, 15] and d["kit_runs"]["sigma1"] == [16000.0],
          "total-normal: the kit runs use the run's seeds and level")
    v = d["variants"]
    check(len(v) == 1 and v[0]["name"] == "friction_limit=total-normal" and v[0]["ran"],
          "total-normal: one variant run, friction_limit=total-normal (got %s)"
          % [(x["name"], x["error"]) for x in v])
    check(d["removed_by"] == "friction_limit=total-normal" and
          sorted(v[0]["removes"]) == sorted(d["deviating"]) and v[0]["not_removed"] == [] and
          v[0]["verdict"] == "agree",
          "total-normal: friction_limit=total-normal removes every deviation (got %s)"
          % d["conclusion"])
    check(d["conclusion"].startswith("the deviation of ") and
          "is removed by friction_limit=total-normal" in d["conclusion"],
          "total-normal: the conclusion names the variant (%s)" % d["conclusion"])
    # the variant ran the run's physics: its eta_c mean within half of what the variant moves
    # (-0.022 against eq13) of the run's. The same seeds through the same build reproduce the run
    # (measured 2.3e-10: the 9 printed digits of H); a solver change that reshuffles the packings
    # moves a 3-seed difference by sd ~0.0025 (seed sds 0.0031 and ~0.003), 4.4 of them to 0.011,
    # while an eq13 run sits 0.022 away
    diff = row(v[0]["judgement"], "porosity_c")["difference"]
    check(abs(diff) < 0.011, "total-normal: the variant's eta_c is the run's (difference %.3g)"
          % diff)
    case = json.load(open(os.path.join(out, "friction_limit=total-normal", "case.json")))
    check(case["material"]["friction_limit"] == "total-normal" and case["seeds"] == [13, 14, 15]
          and case["sigma1"] == [16000.0] and case["material"]["kt"] == 1000 * 2 / 7,
          "total-normal: the variant's case.json switches friction_limit only (kt explicit)")
    check(os.path.exists(os.path.join(out, "friction_limit=total-normal", "result.json")),
          "total-normal: the variant's result.json kept below --out")

    # 2. a run that declares no difference
    und = os.path.join(work, "undeclared")
    shutil.copytree(tn, und)
    meta = json.load(open(os.path.join(und, "run.json")))
    del meta["law"]["friction_limit"]
    json.dump(meta, open(os.path.join(und, "run.json"), "w"), indent=1)
    rc, j, err = judge(demkit, und, REF, "--diagnose")
    d = j and j["diagnosis"]
    check(rc == 1 and j["verdict"] == "deviate" and d["differences"] == [] and
          d["variants"] == [] and d["removed_by"] is None and
          d["conclusion"].startswith("no declared variant"),
          "undeclared: deviate, no declared difference, no kit run, 'no declared variant' (got %d %s)"
          % (rc, d and d["conclusion"]))
    rc, text, err = judge(demkit, und, REF, "--diagnose", fmt="text")
    check(rc == 1 and "declared differences: none" in text and
          "conclusion: no declared variant" in text, "undeclared: the text says so")

    # 2b. the same run with a contact-level verdict as the source of variants: the plug-in mutant
    # friction-total-normal fails `verify plugin` tangentially, which stands for the other
    # friction limit; two seeds of the kit (--seeds) to keep the test cheap (about 13 CPU-s)
    cv = os.path.join(HERE, "contact-verdicts")
    rc, j, err = judge(demkit, und, REF, "--diagnose", "--seeds", "13,14", "--contact-verdict",
                       os.path.join(cv, "friction-total-normal.json"))
    d = j and j["diagnosis"]
    names = d and [v["name"] for v in d["variants"]]
    check(rc == 1 and names == ["friction_limit=total-normal"] and
          d["kit_runs"]["seeds"] == [13, 14],
          "contact verdict: the variant friction_limit=total-normal (a tangential failure), seeds "
          "13, 14 (got %s %s)" % (names, err.strip()[-300:]))
    check(d and d["removed_by"] == "friction_limit=total-normal",
          "contact verdict: friction_limit=total-normal removes the deviation (got %s)"
          % (d and d["conclusion"]))

    # 3. nothing deviates: nothing run, nothing left
    agree = os.path.join(work, "agree")
    rc, j, err = judge(demkit, os.path.join(HERE, "kit-seeds-13-15"), REF, "--diagnose",
                       "--variant", "mu=0.3", "--out", agree, "--contact-verdict",
                       os.path.join(cv, "k2-as-ratio.json"), "--contact-verdict",
                       os.path.join(cv, "friction-total-normal.json"))
    d = j and j["diagnosis"]
    check(rc == 0 and j["verdict"] == "agree" and d["variants"] == [] and
          d["conclusion"].startswith("nothing to diagnose") and os.listdir(agree) == [],
          "kit seeds 13-15: agree, exit 0, nothing run or left below --out (got %d %s)"
          % (rc, d and d["conclusion"]))
    # k2-as-ratio: the code used k1 k2 = 1000 x 3500 N/m (a run of it would take a 31x smaller
    # dt: listed here, not run)
    check([(x["key"], x["run"]) for x in d["differences"]] ==
          [("mu", 0.3), ("k2", 3.5e6), ("friction_limit", "total-normal")],
          "contact verdicts: --variant, then k2-as-ratio as k2 = k1 k2, then the tangential "
          "failure as the other friction limit (got %s)" % d["differences"])

    # 4b. a kit case file as the reference: the kit runs it (one seed, --seeds 13: about 9 CPU-s)
    # and the comparison is undecided (one seed on the kit's side), so nothing is diagnosed
    rc, j, err = judge(demkit, os.path.join(HERE, "kit-seeds-13-15"),
                       os.path.join(HERE, "uniaxial", "selftest-kit.json"), "--diagnose",
                       "--seeds", "13")
    c = j and row(j, "porosity_c")
    check(rc == 1 and j["verdict"] == "undecided" and c["reference"]["seeds"] == 1 and
          "demkit uniaxial/selftest-kit" in j["reference"] and
          j["diagnosis"]["variants"] == [],
          "case reference: the kit runs it, one seed: undecided, exit 1 (got %d %s)"
          % (rc, err.strip()[-300:]))
    # it ran SPEC's defaults (eq13): within 4 seed sds (0.0047) of the 12-seed golden source's
    # eta_c mean 0.4964; total-normal's 0.474 is 4.7 sds away
    check(c and abs(c["reference"]["mean"] - 0.4964) < 4 * 0.0047,
          "case reference: its eta_c %.4g is the SPEC-default physics'" % c["reference"]["mean"])

    # 4. the variant's folder as a reference (case.json + result.json)
    rc, text, err = judge(demkit, tn, os.path.join(out, "friction_limit=total-normal"),
                          "--diagnose", fmt="text")
    check(rc == 0 and text.startswith("bulk verdict: agree") and
          "conclusion: nothing to diagnose" in text,
          "the variant's --out folder as a reference: agree (got %d %s)" % (rc, err.strip()))

    print("%d check(s) failed" % len(fails) if fails else "all checks passed")
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
