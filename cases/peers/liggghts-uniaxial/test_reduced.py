#!/usr/bin/python3
"""ctest peers:liggghts-uniaxial (label peers, default tier): LIGGGHTS 3.8 runs the kit's reduced
uniaxial case (cases/uniaxial/reduced.json: 300 paired particles, 6 mm mould) for one seed and one
level (16 kPa) through the adapter; every SPEC §6 quantity of the run is measured by
`demkit verify uniaxial` (the kit's own measurement, one implementation), and the run is checked
against truths that do not come from the adapter's own arithmetic:

  mass      LIGGGHTS' template report (its log) = the exact union mass and principal moments of
            protocol.paired_particle (closed-form polynomial integrals), to its printed 7 digits
  platen    the height the input script tracks (start + speed x time) = the mesh's moved
            reference point that LIGGGHTS reports (f_top[9]), to 1e-12 m, on every row
  balance   at the end of the relaxation (mould removed, platen clear, sample at rest) the bottom
            platen carries the weight: mean F_bottom over the last 0.02 s = N m g to 1 %
  protocol  SPEC §6 stop rules fired in LIGGGHTS (level.in's log, result.json's run facts): the
            loading stopped at sigma_a >= sigma1, the unconfined stage at a peak rule (eps_a below
            the 25 % strain cap)
  judge     LIGGGHTS' curves in the interchange format (interchange.py) go through
            `demkit verify uniaxial --run OUT/interchange` against the kit's 12-seed reduced golden
            source: read (exit 1 with a verdict, not exit 2, nothing on stderr), one seed is
            "undecided" in every comparison (never "agree"), the judge names the declared
            friction limit and kt = k1 (against the golden's eq13 and 2/7 k1), sigma_u, eps_a
            at the peak, eta_f, eta_c and lambda_b are measured (finite) and Z, f_at are
            reported not judged (no such columns); the platen speeds the judge reads from the
            curves = the protocol's (protocol.py) to the rounding of LIGGGHTS' 6-digit H

Exit 0 pass, 1 fail, 77 LIGGGHTS missing (skipped).
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
sys.path.insert(0, HERE)
import adapter  # noqa: E402
import verify_uniaxial  # noqa: E402
import liggghts_output  # noqa: E402
import protocol  # noqa: E402

# judged quantities with a value for LIGGGHTS' curves (no Z, f_at columns: interchange.py)
MEASURED = ("sigma_u", "strain_at_peak", "fill_porosity", "porosity_c", "bulk_plasticity")


FALLBACK_CASE = {
    "case": "uniaxial/reduced", "kind": "uniaxial", "labels": ["uniaxial"],
    "material": {"k1": 1000, "k2": 3500, "f0": -0.003, "kadh": 0, "e": 0.4, "mu": 0.5,
                 "mu_r": 0.001},
    "particles": 300, "sigma1": [16000, 36000], "seeds": [1, 2, 3],
    "geometry": {"mould_radius": 3e-3, "platen_radius": 4e-3}, "vtk": False}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    ap.add_argument("--case", default=os.path.join(ROOT, "cases", "uniaxial", "reduced.json"))
    ap.add_argument("--level", type=float, default=16e3)
    ap.add_argument("--demkit", required=True,
                    help="the demkit binary: its `verify uniaxial` measures the run")
    ap.add_argument("--no-run", action="store_true",
                    help="check an existing OUT (a kept run: raw/ is removed only on success)")
    a = ap.parse_args()
    if adapter.find_liggghts() is None:
        print("liggghts not installed: skipped")
        return 77
    if not os.path.exists(a.case):
        # the kit's case belongs to the uniaxial case (issue 8); until it is on this branch, its
        # content as of 2026-12-15 (no .json under cases/ here: every one becomes a case test)
        a.case = os.path.abspath(a.out) + "-case.json"
        os.makedirs(os.path.dirname(a.case), exist_ok=True)
        with open(a.case, "w") as f:
            json.dump(FALLBACK_CASE, f, indent=1)
        print("note: cases/uniaxial/reduced.json absent, using a copy (%s)" % a.case)
    out = os.path.abspath(a.out)
    if not a.no_run:
        shutil.rmtree(out, ignore_errors=True)
        r = subprocess.run(["/usr/bin/python3", os.path.join(HERE, "run_uniaxial.py"), a.case,
                            "--out", out, "--seeds", "1", "--levels", "%g" % a.level,
                            "--keep-raw"])
        if r.returncode != 0:
            print("FAIL: run_uniaxial.py exited %d" % r.returncode)
            return 1
    p = protocol.protocol(json.load(open(a.case)))
    res = json.load(open(os.path.join(out, "result.json")))
    lv = res["seeds"][0]["levels"][0]
    fails = []

    def check(ok, what):
        print(("ok    " if ok else "FAIL  ") + what)
        if not ok:
            fails.append(what)

    # mass: the template report in LIGGGHTS' log
    log = open(os.path.join(out, "raw", "seed1", "fill", "log.fill"), errors="replace").read()
    m = re.search(r"mass = ([0-9.e+-]+), radius of bounding sphere", log)
    mom = re.search(r"Principal moments of inertia_: ([0-9.e+-]+), ([0-9.e+-]+), ([0-9.e+-]+)", log)
    if m and mom:
        got = [float(m.group(1))] + sorted(float(x) for x in mom.groups())
        want = [p["body_mass"]] + sorted([p["inertia_axial"], p["inertia_trans"],
                                          p["inertia_trans"]])
        rel = max(abs(g - w) / w for g, w in zip(got, want))
        check(rel < 1e-6, "mass and inertia in LIGGGHTS = exact union (max rel diff %.1e)" % rel)
    else:
        check(False, "LIGGGHTS' log reports the template's mass and moments")
    # platen bookkeeping, force balance
    lvdir = os.path.join(out, "raw", "seed1", "%gkPa" % (a.level / 1000))
    s = liggghts_output.read_liggghts_series(os.path.join(lvdir, "level_series.txt"))
    dz = float(np.max(np.abs(s["H"] - s["ref_z"])))
    check(dz <= 1e-12, "tracked platen height = LIGGGHTS' mesh reference point (max %.1e m)" % dz)
    relax = np.where(s["stage"] == 3)[0]
    tail = relax[s["t"][relax] >= s["t"][relax[-1]] - 0.02]
    w = p["n_bodies"] * p["body_mass"] * p["g"]
    fb = float(np.mean(s["F_bottom"][tail]))
    check(abs(fb - w) <= 0.01 * w and float(np.max(np.abs(s["F"][tail]))) == 0.0,
          "end of relaxation: bottom platen %.6g N = weight %.6g N (1 %%), top platen clear"
          % (fb, w))
    # protocol: where level.in's stop rules fired
    check(lv.get("sigma_cross", 0) >= a.level,
          "the loading stopped once sigma_a >= sigma1 (%.0f Pa)" % lv.get("sigma_cross", 0))
    ea = lv.get("unconfined_stop_strain", p["strain_max"])
    check(ea < p["strain_max"], "the unconfined stage stopped at a peak rule (eps_a %.4f < the "
          "%.2f strain cap)" % (ea, p["strain_max"]))
    # the judge: every measurement of the run
    ich = os.path.join(out, "interchange")
    ref = os.path.join(ROOT, "reports", "golden-sources", "uniaxial-reduced-12-seeds",
                       "result.json")
    try:
        code, j, err = verify_uniaxial.judge(a.demkit, ich, ref)
    except verify_uniaxial.BadInput as e:
        check(False, "demkit verify uniaxial reads LIGGGHTS' interchange files (%s)" % e)
        j = None
    if j is not None:
        check(code == 1 and not err, "demkit verify uniaxial reads LIGGGHTS' interchange files "
              "(exit %d%s)" % (code, ": " + err.strip() if err else ""))
        check(j["verdict"] == "undecided" and
              all(c["verdict"] == "undecided" for c in j["comparisons"]),
              "one seed: verdict undecided in every comparison (got %s)" % j["verdict"])
        check(any("friction_limit" in n for n in j["notes"]) and
              any(n.startswith("law.kt: the run declares %g" % p["k1"]) for n in j["notes"]),
              "the judge names LIGGGHTS' declared friction limit (total-normal) and kt = k1 "
              "(edinburgh: kt = kn; README.md, difference 2)")
        got = {c["quantity"]: c for c in j["comparisons"]}
        vals = {q: got[q]["run"]["mean"] if q in got else None for q in MEASURED}
        check(all(v is not None and np.isfinite(v) for v in vals.values()),
              "measured from LIGGGHTS' curves: " +
              ", ".join("%s %s" % (q, "%.5g" % v if v is not None else "MISSING")
                        for q, v in vals.items()))
        check(all(q not in got for q in ("Z_peak", "f_atp")) and
              sum("not judged" in n for n in j["notes"]) == 2,
              "Z_peak and f_atp reported not judged (LIGGGHTS' files have no Z, f_at column)")
        # platen speeds: the judge's (first H - last H) / duration of each stage against the
        # speeds the adapter drove (protocol.py). t = step x dt is exact; H is printed by
        # LIGGGHTS' fix ave/time with %g (6 significant digits), so each end is off by at most
        # half a unit of the 6th digit: relative bound ulp(H) / |H_last - H_first|
        files = {"consolidation_speed": ("confined", p["v_consolidate"]),
                 "unloading_speed": ("unloading", p["v_consolidate"]),
                 "unconfined_speed": ("unconfined", p["v_unconfined"])}
        lvich = os.path.join(ich, "seed1", "sigma%gkPa" % (a.level / 1000))
        for pr in j["protocol"]:
            name, want = files[pr["rate"]]
            c = np.genfromtxt(os.path.join(lvich, name + ".csv"), delimiter=",", names=True)
            ulp = 10.0 ** (np.floor(np.log10(np.max(c["H"]))) - 5)
            bound = ulp / abs(c["H"][-1] - c["H"][0])
            rel = abs(pr["run"] - want) / want if pr["run"] is not None else float("inf")
            check(pr["verdict"] == "agree" and rel <= bound,
                  "%s from LIGGGHTS' curves %.7g m/s = the protocol's %g (rel %.1e <= %.1e, "
                  "6-digit H)" % (pr["rate"], pr["run"] or float("nan"), want, rel, bound))
        if "sigma_u" in got:
            c = got["sigma_u"]
            print("sigma_u: LIGGGHTS %.1f Pa, the kit's 12-seed golden %.1f +- %.1f Pa (L/K %.3f;"
                  " the reference runs SPEC defaults, eq13)" % (c["run"]["mean"],
                                                                 c["reference"]["mean"],
                                                                 c["reference"]["sd"],
                                                                 c["run"]["mean"] /
                                                                 c["reference"]["mean"]))
    if fails:
        print("%d check(s) failed" % len(fails))
        return 1
    shutil.rmtree(os.path.join(out, "raw"), ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
