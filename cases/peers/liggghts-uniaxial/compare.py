#!/usr/bin/python3
"""The verdict (SPEC §6 flow function, LIGGGHTS 3.8 against the kit) and the report.

    /usr/bin/python3 cases/peers/liggghts-uniaxial/compare.py --case CASE.json \
        --kit KIT_OUT --liggghts LIG_OUT [--kit-defaults KIT_DEF_OUT] [--liggghts-defaults OUT]
        [--race race.json] --report report.md [--json verdict.json]

Both codes' runs are measured by the same code: postprocess.measures() on LIGGGHTS' series and
contact frames (run_uniaxial.py) and on the kit's curves (kit_curves.py); the kit's own
result.json values are shown next to the re-measured ones as a check of that claim.

The test, per sigma1 level: Delta = mean_L - mean_K of sigma_u over the seeds; the combined seed
scatter s = sqrt(sd_L^2 + sd_K^2) (sample standard deviations); **agreement when |Delta| < s**,
otherwise a deviation. Welch's t statistic and its two-sided p-value are reported with it.
"""
import argparse
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import kit_curves  # noqa: E402
import postprocess as pp  # noqa: E402
import protocol  # noqa: E402

FIELDS = ("sigma_u", "strain_at_peak", "porosity_c", "Z_peak", "f_atp", "bulk_plasticity",
          "inertial_number_max", "fill_porosity")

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


def load(path):
    f = os.path.join(path, "result.json")
    return json.load(open(f)) if os.path.exists(f) else None


def kit_seed_list(kit_out):
    """Seeds with curves in a kit output dir (result.json is absent when a seed failed)."""
    seeds = []
    for d in sorted(os.listdir(kit_out)):
        if d.startswith("seed") and d[4:].isdigit():
            seeds.append(int(d[4:]))
    return seeds


def welch(m1, s1, n1, m2, s2, n2):
    if None in (m1, s1, m2, s2) or n1 < 2 or n2 < 2:
        return None, None
    v1, v2 = s1 * s1 / n1, s2 * s2 / n2
    if v1 + v2 == 0:
        return None, None
    t = (m1 - m2) / math.sqrt(v1 + v2)
    df = (v1 + v2) ** 2 / (v1 * v1 / (n1 - 1) + v2 * v2 / (n2 - 1))
    try:
        from scipy import stats
        p = float(2 * stats.t.sf(abs(t), df))
    except ImportError:
        p = None
    return t, p


def remeasure_kit(kit_out, kres, p):
    """The kit's runs measured by postprocess.measures (same code as LIGGGHTS')."""
    per = {}
    for seed in kit_seed_list(kit_out):
        for s1 in p["sigma1"]:
            got = kit_curves.kit_series(kit_out, seed, s1, p["area"])
            if got is None:
                continue
            res, curves = pp.measures(got[0], got[1], p, s1)
            per[(seed, s1)] = (res, curves)
    return per


def stats_by_level(per, sigma1, seeds, field):
    vals = [per[(s, sigma1)][0].get(field) for s in seeds if (s, sigma1) in per]
    vals = [v for v in vals if v is not None]
    m, sd = pp.mean_sd(vals)
    return m, sd, len(vals), vals


def liggghts_per(lres):
    per = {}
    for s in lres["seeds"]:
        for e in s["flow_function"]:
            per[(int(s["seed"]), float(e["sigma1"]))] = (e, None)
    return per


def verdict_table(p, lper, lseeds, kper, kseeds):
    rows = []
    for s1 in p["sigma1"]:
        mL, sL, nL, vL = stats_by_level(lper, s1, lseeds, "sigma_u")
        mK, sK, nK, vK = stats_by_level(kper, s1, kseeds, "sigma_u")
        row = dict(sigma1=s1, liggghts=dict(mean=mL, sd=sL, n=nL, per_seed=vL),
                   kit=dict(mean=mK, sd=sK, n=nK, per_seed=vK))
        if mL is not None and mK is not None:
            comb = math.sqrt((sL or 0) ** 2 + (sK or 0) ** 2)
            d = mL - mK
            t, pv = welch(mL, sL, nL, mK, sK, nK)
            row.update(delta=d, combined_sd=comb, ratio=mL / mK if mK else None,
                       agree=bool(abs(d) < comb), welch_t=t, welch_p=pv)
        row["measures"] = {
            "liggghts": {f: stats_by_level(lper, s1, lseeds, f)[0] for f in FIELDS},
            "kit": {f: stats_by_level(kper, s1, kseeds, f)[0] for f in FIELDS}}
        rows.append(row)
    return rows


def fmt(x, f="%.4g"):
    return "—" if x is None else f % x


def plots(outdir, p, lig_curves_dir, kper, kseeds, lseeds, table, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    made = []
    # flow function
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for key, lab, mk in (("kit", "demkit", "o-"), ("liggghts", "LIGGGHTS 3.8", "s--")):
        xs = [r["sigma1"] / 1e3 for r in table if r[key]["mean"] is not None]
        ys = [r[key]["mean"] / 1e3 for r in table if r[key]["mean"] is not None]
        es = [(r[key]["sd"] or 0) / 1e3 for r in table if r[key]["mean"] is not None]
        if xs:
            ax.errorbar(xs, ys, yerr=es, fmt=mk, capsize=3, label=lab)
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
    # sigma_a - eps_a, both codes on the same axes, per level (confined and unconfined)
    for stage in ("confined", "unconfined"):
        fig, axes = plt.subplots(1, len(p["sigma1"]), figsize=(4.5 * len(p["sigma1"]), 3.8),
                                 squeeze=False)
        for ax, s1 in zip(axes[0], p["sigma1"]):
            for seed in kseeds:
                if (seed, s1) in kper:
                    c = kper[(seed, s1)][1][stage]
                    ax.plot(c["eps_a"], c["sigma_a"] / 1e3, "C0-", lw=1,
                            label="demkit" if seed == kseeds[0] else None)
            for seed in lseeds:
                path = os.path.join(lig_curves_dir, "seed%d-%gkPa-%s.csv" % (seed, s1 / 1e3, stage))
                if os.path.exists(path):
                    a = np.genfromtxt(path, delimiter=",", names=True)
                    ax.plot(a["eps_a"], a["sigma_a"] / 1e3, "C3--", lw=1,
                            label="LIGGGHTS" if seed == lseeds[0] else None)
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
    ap.add_argument("--case", required=True)
    ap.add_argument("--kit", required=True, help="kit output dir of the matched case")
    ap.add_argument("--liggghts", required=True, help="run_uniaxial.py output dir (matched)")
    ap.add_argument("--kit-defaults", help="kit output dir with SPEC defaults")
    ap.add_argument("--race")
    ap.add_argument("--report", required=True)
    ap.add_argument("--json")
    ap.add_argument("--title", default="")
    a = ap.parse_args(argv)

    p = protocol.protocol(json.load(open(a.case)))
    lres = load(a.liggghts)
    p["sigma1"] = [float(e["sigma1"]) for e in lres["flow_function"]]
    kres = load(a.kit)
    kper = remeasure_kit(a.kit, kres, p)
    kseeds = sorted({k[0] for k in kper})
    lper = liggghts_per(lres)
    lseeds = sorted({k[0] for k in lper})
    table = verdict_table(p, lper, lseeds, kper, kseeds)
    out = dict(case=a.case, test="agreement when |mean_L - mean_K| < sqrt(sd_L^2 + sd_K^2)",
               levels=table, candidates=CANDIDATES)
    # the kit's own numbers against the re-measured ones (same post-processing check)
    check = []
    for e in (kres or {}).get("flow_function", []):
        s1 = float(e["sigma1"])
        for seed_i, seed in enumerate([int(s["seed"]) for s in kres["seeds"]]):
            if (seed, s1) not in kper:
                continue
            own = e["sigma_u"]["per_seed"][seed_i]
            re = kper[(seed, s1)][0]["sigma_u"]
            check.append(dict(seed=seed, sigma1=s1, kit=own, remeasured=re))
    out["remeasure_check"] = check
    if a.kit_defaults and os.path.isdir(a.kit_defaults):
        dper = remeasure_kit(a.kit_defaults, None, p)
        dseeds = sorted({k[0] for k in dper})
        out["defaults_levels"] = verdict_table(p, lper, lseeds, dper, dseeds)
    if a.race and os.path.exists(a.race):
        out["race"] = json.load(open(a.race))
    rdir = os.path.dirname(os.path.abspath(a.report))
    os.makedirs(rdir, exist_ok=True)
    out["plots"] = plots(rdir, p, os.path.join(a.liggghts, "curves"), kper, kseeds, lseeds,
                         table, a.title or os.path.basename(a.case))
    if a.json:
        with open(a.json + ".tmp", "w") as f:
            json.dump(out, f, indent=1)
        os.replace(a.json + ".tmp", a.json)
    write_report(a.report, out, p, lres, kres)
    for r in table:
        print("sigma1 %6.0f Pa: sigma_u LIGGGHTS %s ± %s, kit %s ± %s -> %s"
              % (r["sigma1"], fmt(r["liggghts"]["mean"]), fmt(r["liggghts"]["sd"]),
                 fmt(r["kit"]["mean"]), fmt(r["kit"]["sd"]),
                 {True: "agree", False: "DEVIATION", None: "?"}[r.get("agree")]))
    return 0


def write_report(path, out, p, lres, kres):
    L = []
    L.append("## Verdict (generated by compare.py)\n")
    L.append("Test: " + out["test"] + " (sample SDs over the seeds; Welch's t-test alongside).\n")
    for f in lres.get("seeds_failed") or []:
        L.append("LIGGGHTS stopped on seed %s (left out of its statistics): `%s`\n"
                 % (f["seed"], f["error"]))
    L.append("| σ1 (kPa) | σu LIGGGHTS (Pa) | σu demkit (Pa) | Δ (Pa) | combined SD (Pa) | L/K | "
             "Welch p | verdict |")
    L.append("|---|---|---|---|---|---|---|---|")
    for r in out["levels"]:
        L.append("| %g | %s ± %s (n=%d) | %s ± %s (n=%d) | %s | %s | %s | %s | %s |" % (
            r["sigma1"] / 1e3, fmt(r["liggghts"]["mean"], "%.0f"), fmt(r["liggghts"]["sd"], "%.0f"),
            r["liggghts"]["n"], fmt(r["kit"]["mean"], "%.0f"), fmt(r["kit"]["sd"], "%.0f"),
            r["kit"]["n"], fmt(r.get("delta"), "%.0f"), fmt(r.get("combined_sd"), "%.0f"),
            fmt(r.get("ratio"), "%.3f"), fmt(r.get("welch_p"), "%.3f"),
            {True: "agree", False: "**deviation**", None: "—"}[r.get("agree")]))
    L.append("")
    if "defaults_levels" in out:
        L.append("LIGGGHTS (as run) against the kit in SPEC defaults (friction limit eq13, "
                 "kt = 2/7 k1):\n")
        L.append("| σ1 (kPa) | σu LIGGGHTS (Pa) | σu demkit SPEC defaults (Pa) | L/K | verdict |")
        L.append("|---|---|---|---|---|")
        for r in out["defaults_levels"]:
            L.append("| %g | %s ± %s | %s ± %s | %s | %s |" % (
                r["sigma1"] / 1e3, fmt(r["liggghts"]["mean"], "%.0f"),
                fmt(r["liggghts"]["sd"], "%.0f"), fmt(r["kit"]["mean"], "%.0f"),
                fmt(r["kit"]["sd"], "%.0f"), fmt(r.get("ratio"), "%.3f"),
                {True: "agree", False: "**deviation**", None: "—"}[r.get("agree")]))
        L.append("")
    L.append("Other measures (mean over seeds, same post-processing for both codes):\n")
    L.append("| σ1 (kPa) | code | εa at peak | ηc | Z at peak | f_atp (mN) | λb | I max | ηf |")
    L.append("|---|---|---|---|---|---|---|---|---|")
    for r in out["levels"]:
        for code in ("liggghts", "kit"):
            m = r["measures"][code]
            L.append("| %g | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                r["sigma1"] / 1e3, {"liggghts": "LIGGGHTS", "kit": "demkit"}[code],
                fmt(m["strain_at_peak"], "%.4f"), fmt(m["porosity_c"], "%.4f"),
                fmt(m["Z_peak"], "%.3f"), fmt(m["f_atp"] and m["f_atp"] * 1e3, "%.3f"),
                fmt(m["bulk_plasticity"], "%.3f"), fmt(m["inertial_number_max"], "%.2e"),
                fmt(m["fill_porosity"], "%.4f")))
    L.append("")
    if out.get("remeasure_check"):
        worst = max(abs(c["remeasured"] - c["kit"]) / abs(c["kit"]) for c in out["remeasure_check"]
                    if c["kit"])
        L.append("Same post-processing check: σu re-measured from the kit's curves by postprocess.py "
                 "against the kit's own result.json: largest relative difference %.2g over %d runs "
                 "(the kit takes its peak every step, the curves hold one row per 1e-4 s).\n"
                 % (worst, len(out["remeasure_check"])))
    if any(r.get("agree") is False for r in out["levels"]):
        L.append("Candidate causes of the deviation (LIGGGHTS' EEPA law itself is SPEC §1 to "
                 "rounding for n = 1, fixKc on, limitForce off: cases/peers/liggghts FINDINGS A1):\n")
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
