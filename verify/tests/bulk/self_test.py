#!/usr/bin/python3
"""ctest verify:bulk-self-test: `demkit verify uniaxial` judges the kit's own curves
(verify/tests/bulk/README.md) and must give, against the 12-seed reduced golden source:

  kit-seeds-13-15            agree, exit 0 (another seed set of the same physics)
  total-normal-seeds-13-15   deviate, exit 1, eta_c among the deviating quantities (the variant
                             moves eta_c by -0.022, 4.8 sd of the reference's seeds)
  speed2-seed-13             deviate, exit 1, by the protocol: consolidation_speed 2x
  one seed of the kit run    undecided, exit 1, every comparison undecided (never agree)
  unloading cut early        exit 2, nothing on stdout: eta_c read before the unloading ends
                             (the last unloading row at sigma_a >= 1 % sigma1) is refused
  kit run against itself     agree, every difference 0 (a reference folder in the format)

and kit_to_interchange.py must turn a miniature kit folder into the format (relaxation rows and
the repeated last unloading step dropped, the columns kept).

Usage: self_test.py DEMKIT WORK
"""
import json
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
REF = os.path.join(ROOT, "reports", "golden-sources", "uniaxial-reduced-12-seeds", "result.json")
fails = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        fails.append(what)


def judge(demkit, run, ref=REF):
    p = subprocess.run([demkit, "verify", "uniaxial", "--run", run, "--reference", ref,
                        "--format", "json"], capture_output=True, text=True)
    return p.returncode, (json.loads(p.stdout) if p.stdout else None), p.stderr


def verdicts(j):
    return {(c["quantity"], c["sigma1"]): c["verdict"] for c in j["comparisons"]}


def main():
    demkit, work = sys.argv[1], sys.argv[2]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    kit = os.path.join(HERE, "kit-seeds-13-15")

    rc, j, err = judge(demkit, kit)
    check(rc == 0 and j["verdict"] == "agree", "kit seeds 13-15: agree, exit 0 (got %d %s)"
          % (rc, j and j["verdict"]))
    check(len(j["comparisons"]) == 7 and all(p["verdict"] == "agree" for p in j["protocol"]),
          "kit seeds 13-15: 7 quantities at 16 kPa, protocol agrees")

    rc, j, err = judge(demkit, os.path.join(HERE, "total-normal-seeds-13-15"))
    v = verdicts(j)
    check(rc == 1 and j["verdict"] == "deviate" and v[("porosity_c", 16000.0)] == "deviate",
          "total-normal: deviate in eta_c, exit 1 (got %d %s %s)" % (rc, j["verdict"], v))
    check(any("friction_limit" in n and "total-normal" in n for n in j["notes"]),
          "total-normal: the declared variant is named in the notes")

    rc, j, err = judge(demkit, os.path.join(HERE, "speed2-seed-13"))
    prot = {p["rate"]: p for p in j["protocol"]}
    check(rc == 1 and j["verdict"] == "deviate" and prot["consolidation_speed"]["verdict"] ==
          "deviate" and abs(prot["consolidation_speed"]["run"] / 5e-3 - 2) < 1e-3,
          "speed doubled: protocol deviation, consolidation speed read as 2x (got %s)"
          % prot["consolidation_speed"])

    one = os.path.join(work, "one-seed")
    os.makedirs(one)
    shutil.copytree(os.path.join(kit, "seed13"), os.path.join(one, "seed13"))
    meta = json.load(open(os.path.join(kit, "run.json")))
    meta["seeds"] = [13]
    json.dump(meta, open(os.path.join(one, "run.json"), "w"))
    rc, j, err = judge(demkit, one)
    check(rc == 1 and j["verdict"] == "undecided" and
          all(c["verdict"] == "undecided" for c in j["comparisons"]),
          "one seed: undecided everywhere, exit 1 (got %d %s)" % (rc, j and j["verdict"]))

    early = os.path.join(work, "eta-c-early")
    shutil.copytree(kit, early)
    for s in (13, 14, 15):
        f = os.path.join(early, "seed%d" % s, "sigma16kPa", "unloading.csv")
        lines = open(f).read().splitlines()
        cut = next(i for i in range(1, len(lines)) if float(lines[i].split(",")[2]) < 160)
        open(f, "w").write("\n".join(lines[:cut + 1]) + "\n")
    rc, j, err = judge(demkit, early)
    check(rc == 2 and j is None and "the last row must be the first with no particle touching "
          "the platen" in err and err.count("\n") == 1,
          "eta_c read early: exit 2, one stderr line naming the rule (got %d: %s)"
          % (rc, err.strip()))

    rc, j, err = judge(demkit, kit, kit)
    check(rc == 0 and j["verdict"] == "agree" and all(c["difference"] == 0
                                                      for c in j["comparisons"]),
          "kit run against itself: agree, every difference 0")

    # kit_to_interchange.py on a miniature kit --out folder
    mini = os.path.join(work, "mini-kit")
    lv = os.path.join(mini, "seed1", "sigma16kPa")
    os.makedirs(lv)
    head = ("stage,t,step,H,eps_a,sigma_a,eta,Z,f_at,tensile_contacts,F_top,F_bottom,F_side,"
            "kinetic_energy,potential_energy,inertial_number\n")
    row = lambda st, t, step, H, s: "%d,%r,%d,%r,nan,%r,0.5314,5,0.001,3,0,0,0,0,0,0\n" % (
        st, t, step, H, s)
    open(os.path.join(lv, "confined.csv"), "w").write(
        head + row(1, 0.0, 0, 0.02, 0.0) + row(1, 1e-4, 10, 0.0199995, 600.0) +
        row(1, 2e-4, 20, 0.019999, 16500.0))
    open(os.path.join(lv, "unloading.csv"), "w").write(
        head + row(2, 3e-4, 30, 0.0199995, 900.0) + row(2, 4e-4, 40, 0.02, 2.0) +
        row(2, 4e-4, 40, 0.02, 2.0))
    open(os.path.join(lv, "unconfined.csv"), "w").write(
        head + row(3, 0.1, 1000, 0.02, 0.0) + row(4, 0.1001, 1010, 0.0199998, 0.0) +
        row(4, 0.1002, 1020, 0.0199996, 800.0))
    json.dump({"case": "uniaxial/mini", "parameters": {
        "material": {"k1": 1000, "k2": 3500, "f0": -0.003, "kadh": 0, "e": 0.4},
        "particles": 300, "geometry": {"mould_radius": 3e-3, "platen_radius": 4e-3},
        "stages": {}, "seeds": [1], "sigma1": [16000]},
        "geometry": {"solid_volume": 2.65e-7}}, open(os.path.join(mini, "result.json"), "w"))
    out = os.path.join(work, "mini-out")
    p = subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "verify", "tools",
                                                         "kit_to_interchange.py"), mini, out])
    got = lambda n: open(os.path.join(out, "seed1", "sigma16kPa", n)).read().splitlines()
    check(p.returncode == 0 and got("confined.csv")[0] == "t,H,sigma_a,eta,Z,f_at,tensile_contacts"
          and len(got("confined.csv")) == 4 and len(got("unloading.csv")) == 3 and
          len(got("unconfined.csv")) == 3 and got("unconfined.csv")[1].startswith("0.1001,"),
          "kit_to_interchange.py: columns kept, relaxation row and repeated step dropped")
    rc, j, err = judge(demkit, out)
    check(rc == 1 and j["verdict"] == "undecided",
          "kit_to_interchange.py: its output reads (one seed: undecided) (got %d %s)" % (rc, err))

    print("%d check(s) failed" % len(fails) if fails else "all checks passed")
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
