#!/usr/bin/python3
"""The verdict (SPEC §6 flow function, LIGGGHTS 3.8 against the kit) and the report, from
`demkit verify uniaxial`.

    /usr/bin/python3 cases/peers/liggghts-uniaxial/compare.py --demkit build/demkit \
        --case CASE.json --kit KIT_MATCHED_OUT --liggghts LIG_OUT [--kit-defaults KIT_SPEC_OUT]
        [--race race.json] --report report.md [--json verdict.json]

Nothing is measured here. Both codes' quantities (sigma_u, eps_a at the peak, eta_f, eta_c,
lambda_b) come from the judge's JSON, which measures LIGGGHTS' curves (LIG_OUT/interchange,
written by run_uniaxial.py) with the C++ code that measures the kit's own runs and takes the
kit's values from its result.json:

    demkit verify uniaxial --run LIG_OUT/interchange --reference KIT_MATCHED_OUT --format json
    demkit verify uniaxial --run LIG_OUT/interchange --reference KIT_SPEC_OUT --format json

(KIT_SPEC_OUT may be a folder holding only a result.json, e.g. a committed paper-size run). The
test is the judge's: per quantity and level Welch's t-test at alpha = 0.05 / m (Bonferroni),
"undecided" below 2 seeds a side, the detectable difference and the seeds a 10 % difference
needs (docs/validating-your-code.md §9). The flow-function plot is drawn from the judge's sigma_u
rows; the sigma_a - eps_a plots from the CSV curves (plotting only: eps_a = (H0 - H) / H0 with
H0 at a stage's first row with sigma_a > 0, the format's rule, for both codes alike).
Exit 0 judged (whatever the verdict), 2 bad input (the judge's message).
"""
import argparse
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import verify_uniaxial  # noqa: E402

# Contact-level verdicts of cases/peers/liggghts/ (FINDINGS.md) and the matched-variant list:
# the candidate causes of a bulk deviation for an n = 1, chi = n, f0 != 0 material.
CANDIDATES = [
    "rolling torque: LIGGGHTS cdt = mu_r k1 delta R_ij (R_ij = r/2 for equal spheres) along the "
    "relative spin, torsion removed, no stop cap; the kit mu_r |f_hys| R_i along each body's own "
    "spin, R_i = contact point to centre of mass (0.25 to 0.75 mm here), capped at stopping",
    "tangential spring rotation: LIGGGHTS projects the stored displacement without rescaling it "
    "(FINDINGS D6), the kit rescales it to its old magnitude (SPEC §2 R)",
    "Hertz-Mindlin walls: LIGGGHTS accumulates the tangential displacement and multiplies by the "
    "current St (total spring), the kit increments the force (SPEC §4); LIGGGHTS caps with "
    "mu_w |F_n| including damping, the kit with mu_w F_elastic",
    "rigid-body integrator (LIGGGHTS fix multisphere vs the kit's NO_SQUISH) and the insertion "
    "algorithm (insert/pack: bounding-sphere overlap test; the kit: sphere test) - statistical",
]

NAMES = {"sigma_u": "σu (Pa)", "strain_at_peak": "εa at peak", "fill_porosity": "ηf",
         "porosity_c": "ηc", "bulk_plasticity": "λb", "Z_peak": "Z at peak", "f_atp": "f_atp (N)"}

# Not judged for LIGGGHTS, and why (README.md, "Measures")
NOT_JUDGED = ("Z and f_at at the peak: LIGGGHTS' interchange files have no Z or f_at column — its "
              "contact dump (level.in) is every 2000 steps confined and 200 steps unconfined, not "
              "at every series row, and the judge reads them at the peak's row")


def load_json(path):
    try:
        return json.load(open(path))
    except (OSError, ValueError):
        return None


def fmt(x, f="%.4g"):
    return "—" if x is None else f % x


def num(x):
    """A judged number for the tables: whole units from 100 up (Pa), else 4 digits."""
    return "—" if x is None else "%.0f" % x if abs(x) >= 100 else "%.4g" % x


def resolves(c):
    """The comparison could have detected 10 % of the reference mean (docs §9's power line)."""
    d, m = c.get("detectable_difference"), c["reference"]["mean"]
    return d is not None and m is not None and d <= 0.1 * abs(m)


def stage_curves(folder, seed, sigma1, kit):
    """(confined+unloading, unconfined) as (eps_a, sigma_a) lists from one level's CSVs; kit curves
    hold relaxation rows (stage 3) in unconfined.csv and stage 0 rows before loading: dropped."""
    import numpy as np
    d = os.path.join(folder, "seed%d" % seed, "sigma%gkPa" % (sigma1 / 1000))
    parts = {}
    for name in ("confined", "unloading", "unconfined"):
        path = os.path.join(d, name + ".csv")
        if not os.path.exists(path):
            return None
        a = np.genfromtxt(path, delimiter=",", names=True)
        a = np.atleast_1d(a)
        if kit:
            a = a[np.isin(a["stage"].astype(int), (1, 2) if name != "unconfined" else (4,))]
        parts[name] = a

    def strain(H, first):
        pos = first["H"][first["sigma_a"] > 0]
        h0 = pos[0] if pos.size else first["H"][0]
        return (h0 - H) / h0

    H = np.concatenate([parts["confined"]["H"], parts["unloading"]["H"]])
    sa = np.concatenate([parts["confined"]["sigma_a"], parts["unloading"]["sigma_a"]])
    unc = parts["unconfined"]
    return ((strain(H, parts["confined"]), sa), (strain(unc["H"], unc), unc["sigma_a"]))


def plots(outdir, levels, ich_dir, lseeds, kit_dir, kseeds, vm, vs, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    made = []
    fig, ax = plt.subplots(figsize=(5.5, 4))
    series = [("run", vm, "LIGGGHTS 3.8", "s--"), ("reference", vm, "demkit matched", "o-")]
    if vs:
        series.append(("reference", vs, "demkit SPEC defaults", "^:"))
    for side, v, lab, mk in series:
        r = sorted(verify_uniaxial.rows(v, "sigma_u").items())
        r = [(s1, c[side]) for s1, c in r if c[side]["mean"] is not None]
        if r:
            ax.errorbar([s1 / 1e3 for s1, _ in r], [c["mean"] / 1e3 for _, c in r],
                        yerr=[(c["sd"] or 0) / 1e3 for _, c in r], fmt=mk, capsize=3, label=lab)
    ax.set_xlabel("σ1 (kPa)")
    ax.set_ylabel("σu (kPa)")
    ax.set_title("Flow function, " + title)
    ax.legend()
    ax.grid(alpha=0.3)
    fn = os.path.join(outdir, "flow_function.png")
    fig.tight_layout()
    fig.savefig(fn, dpi=110)
    plt.close(fig)
    made.append(fn)
    for k, stage in enumerate(("confined", "unconfined")):
        fig, axes = plt.subplots(1, len(levels), figsize=(4.5 * len(levels), 3.8), squeeze=False)
        for ax, s1 in zip(axes[0], levels):
            for folder, seeds, kit, style, lab in ((kit_dir, kseeds, True, "C0-", "demkit"),
                                                   (ich_dir, lseeds, False, "C3--", "LIGGGHTS")):
                for seed in seeds:
                    c = stage_curves(folder, seed, s1, kit)
                    if c:
                        ax.plot(c[k][0], c[k][1] / 1e3, style, lw=1,
                                label=lab if seed == seeds[0] else None)
            ax.set_title("%s, σ1 = %g kPa" % (stage, s1 / 1e3))
            ax.set_xlabel("εa")
            ax.set_ylabel("σa (kPa)")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
        fn = os.path.join(outdir, "sigma_eps_%s.png" % stage)
        fig.tight_layout()
        fig.savefig(fn, dpi=110)
        plt.close(fig)
        made.append(fn)
    return made


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--demkit", required=True, help="the demkit binary (its verify uniaxial)")
    ap.add_argument("--case", required=True)
    ap.add_argument("--kit", required=True, help="kit output dir of the matched case")
    ap.add_argument("--liggghts", required=True, help="run_uniaxial.py output dir (matched)")
    ap.add_argument("--kit-defaults", help="kit output dir (or result.json folder), SPEC defaults")
    ap.add_argument("--race")
    ap.add_argument("--report", required=True)
    ap.add_argument("--json")
    ap.add_argument("--title", default="")
    a = ap.parse_args(argv)

    ich = os.path.join(a.liggghts, "interchange")
    run_meta = load_json(os.path.join(ich, "run.json"))
    if run_meta is None:
        sys.stderr.write("%s: no interchange run.json (run_uniaxial.py's output?)\n"
                         % os.path.join(ich, "run.json"))
        return 2
    lres = load_json(os.path.join(a.liggghts, "result.json")) or {}
    out = dict(case=a.case, commands={}, candidates=CANDIDATES, not_judged=NOT_JUDGED,
               liggghts_seeds=run_meta["seeds"], liggghts_failed=lres.get("seeds_failed") or [])
    verdicts = {}
    refs = [("matched", a.kit)]
    if a.kit_defaults:
        refs.append(("spec", a.kit_defaults))
    for key, ref in refs:
        try:
            code, v, _ = verify_uniaxial.judge(a.demkit, ich, ref)
        except verify_uniaxial.BadInput as e:
            sys.stderr.write(str(e) + "\n")
            return 2
        out["commands"][key] = " ".join(verify_uniaxial.command(a.demkit, ich, ref))
        out[key] = v
        verdicts[key] = v
    if a.race and os.path.exists(a.race):
        out["race"] = json.load(open(a.race))
    rdir = os.path.dirname(os.path.abspath(a.report))
    os.makedirs(rdir, exist_ok=True)
    kres = load_json(os.path.join(a.kit, "result.json")) or {}
    kseeds = [int(s) for s in kres.get("parameters", {}).get("seeds", [])]
    levels = [float(s) for s in run_meta["sigma1"]]
    out["plots"] = plots(rdir, levels, ich, run_meta["seeds"], a.kit, kseeds, verdicts["matched"],
                         verdicts.get("spec"), a.title or os.path.basename(a.case))
    if a.json:
        with open(a.json + ".tmp", "w") as f:
            json.dump(out, f, indent=1)
            f.write("\n")
        os.replace(a.json + ".tmp", a.json)
    write_report(a.report, out)
    for key in ("matched", "spec"):
        if key in out:
            print("LIGGGHTS against the kit (%s): %s" % (key, out[key]["verdict"]))
            for s1, c in sorted(verify_uniaxial.rows(out[key], "sigma_u").items()):
                print("  sigma1 %6.0f Pa: sigma_u LIGGGHTS %s ± %s, kit %s ± %s, p %s -> %s"
                      % (s1, fmt(c["run"]["mean"]), fmt(c["run"]["sd"]),
                         fmt(c["reference"]["mean"]), fmt(c["reference"]["sd"]), fmt(c["p"]),
                         c["verdict"]))
    return 0


def table(L, v, ref_name):
    L.append("| quantity | σ1 (kPa) | LIGGGHTS mean ± sd (n) | %s mean ± sd (n) | Δ (rel) | "
             "Welch p | detectable | seeds for 10 %% | verdict |" % ref_name)
    L.append("|---|---|---|---|---|---|---|---|---|")
    for c in v["comparisons"]:
        r, k = c["run"], c["reference"]
        verdict = {"deviate": "**deviate**"}.get(c["verdict"], c["verdict"])
        if c["verdict"] == "agree" and not resolves(c):
            verdict += " (cannot resolve 10 %)"
        L.append("| %s | %g | %s ± %s (%d) | %s ± %s (%d) | %s (%s) | %s | %s | %s | %s |" % (
            NAMES.get(c["quantity"], c["quantity"]), c["sigma1"] / 1e3, num(r["mean"]),
            num(r["sd"]), r["seeds"], num(k["mean"]), num(k["sd"]), k["seeds"],
            num(c["difference"]),
            fmt(c["relative_difference"] and 100 * c["relative_difference"], "%+.1f %%"),
            fmt(c["p"], "%.2g"), num(c["detectable_difference"]),
            fmt(c.get("seeds_for_10pct"), "%d"), verdict))
    L.append("")
    for p in v["protocol"]:
        L.append("- protocol: %s from LIGGGHTS' curves %s m/s, the reference's %s m/s: %s"
                 % (p["rate"], fmt(p["run"], "%.6g"), fmt(p["reference"], "%.6g"), p["verdict"]))
    for n in v["notes"]:
        L.append("- note: " + n)
    L.append("")


def write_report(path, out):
    L = ["## Verdict (generated by compare.py from `demkit verify uniaxial`)\n"]
    L.append("Every number below is the judge's: it measures LIGGGHTS' curves (interchange "
             "format, docs/validating-your-code.md §9) with the kit's own measurement and takes "
             "the kit's from its result.json. Welch's t-test per quantity and level at "
             "α = %g / m (Bonferroni); \"undecided\" below 2 seeds a side; *detectable* = the "
             "difference these seeds find with power %g.\n"
             % (out["matched"]["alpha"], out["matched"]["power"]))
    L.append("```")
    for key in ("matched", "spec"):
        if key in out["commands"]:
            L.append(out["commands"][key])
    L.append("```\n")
    for f in out["liggghts_failed"]:
        L.append("LIGGGHTS stopped on seed %s (not in its interchange files): `%s`\n"
                 % (f["seed"], f["error"]))
    L.append("### Against the kit in LIGGGHTS' choices (matched): **%s**\n"
             % out["matched"]["verdict"])
    table(L, out["matched"], "demkit matched")
    if "spec" in out:
        L.append("### Against the kit in SPEC defaults (friction limit eq13, kt = 2/7 k1): **%s**\n"
                 % out["spec"]["verdict"])
        table(L, out["spec"], "demkit SPEC defaults")
    L.append("Not judged for LIGGGHTS: %s.\n" % out["not_judged"])
    if any(c["verdict"] == "deviate" for c in out["matched"]["comparisons"]):
        L.append("Candidate causes of a deviation from the matched kit (LIGGGHTS' EEPA law itself "
                 "is SPEC §1 to rounding for n = 1, fixKc on, limitForce off: cases/peers/liggghts "
                 "FINDINGS A1):\n")
        for c in out["candidates"]:
            L.append("- " + c)
        L.append("")
    if "race" in out:
        L.append("### Race\n")
        L.append(out["race"].get("what", "") + "\n")
        L.append("| code | parallel | wall (s) | CPU user+sys (s) | conditions |")
        L.append("|---|---|---|---|---|")
        for e in out["race"]["entries"]:
            L.append("| %s | %s | %.1f | %s | %s |" % (e["code"], e["parallel"], e["wall_seconds"],
                                                      fmt(e.get("cpu_seconds"), "%.1f"),
                                                      e.get("conditions", "")))
        L.append("")
    for pl in out["plots"]:
        L.append("![%s](%s)\n" % (os.path.basename(pl), os.path.basename(pl)))
    with open(path + ".tmp", "w") as f:
        f.write("\n".join(L) + "\n")
    os.replace(path + ".tmp", path)


if __name__ == "__main__":
    sys.exit(main())
