#!/usr/bin/env python3
"""Per-figure tables of a study, from its data file and the published runs (the report's input):
TABLES/fig-<id>.csv per figure (one row per case, or per case and sigma1 level; every quantity
as its seed mean with its sd and the number of seeds) and TABLES/index.json (each figure's
claim and numbers from the data file, its table, the cases it still lacks, its fit or sums).
Runs only what is published: a figure whose cases are not all run yet lists them as missing.

    /usr/bin/python3 studies/tables.py DATA RUNS TABLES [CASES]
e.g. studies/paper/figures.json reports/paper/runs reports/paper/tables (CASES: the study's
case files, default its case_dir). A published run whose parameters are no longer its case
file's is listed in index.json "stale" and warned about."""
import csv
import json
import math
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import study_lib  # noqa: E402

LEVEL_FIELDS = ("sigma_u", "strain_at_peak", "porosity_c", "Z_peak", "f_atp", "bulk_plasticity",
                "inertial_number_max", "rumpf", "rumpf_x", "sigma_cross", "H_c", "H_sigma1")
CASE_STATS = ("fill_porosity", "fill_porosity_0.3kPa", "fill_Z", "fill_time")


def stale(result, case_file):
    """What differs between a published run and its case file now ("" when it is the case's):
    a run is not redone by the workflow once published, so a case changed since is named here
    (delete reports/<study>/runs/<name>/ to run it again)."""
    with open(case_file) as f:
        c = json.load(f)
    par = result["parameters"]
    for k, v in c["material"].items():
        if par["material"].get(k, "eq13" if k == "friction_limit" else None) != v:
            return f"material.{k}"
    for k in ("sigma1", "seeds", "particles"):
        if par[k] != c[k]:
            return k
    if "dt" in c and abs(result["dt"] - c["dt"]) > 1e-12 * c["dt"]:
        return "dt"
    return ""


def mean_sd(values):
    v = [x for x in values if x is not None and not (isinstance(x, float) and math.isnan(x))]
    if not v:
        return None, None, 0
    return statistics.fmean(v), (statistics.stdev(v) if len(v) > 1 else None), len(v)


def pick(per_seed, seeds, want):
    """The values of the seeds in `want` (all when want is None)."""
    if want is None:
        return per_seed
    return [x for s, x in zip(seeds, per_seed) if s in want]


def fill_force_ratio(run_dir, result):
    """f_at / f_g at the end of the fill: the last row of the lowest seed's fill.csv, f_g = m g."""
    seeds = sorted(s["seed"] for s in result["seeds"])
    p = os.path.join(run_dir, f"seed{seeds[0]}", "fill.csv")
    if not os.path.exists(p):
        return None
    with open(p) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return None
    g = result["geometry"]
    m_g = g["weight"] / result["parameters"]["particles"]
    return abs(float(rows[-1]["f_at"])) / m_g


def case_values(name, run_dir, r, want_seeds):
    par = r["parameters"]
    mat = par["material"]
    seeds = [s["seed"] for s in r["seeds"]]
    v = {"case": name, "particles": par["particles"], "k2": mat["k2"], "f0": mat["f0"],
         "kadh": mat["kadh"], "lambda_p": 1 - mat["k1"] / mat["k2"],
         "friction_limit": mat.get("friction_limit", "eq13"), "dt": r["dt"]}
    for k in CASE_STATS:
        m, sd, n = mean_sd(pick(r[k]["per_seed"], seeds, want_seeds))
        v[k], v[k + "_sd"], v["n"] = m, sd, n
    v["f_at_fill_over_f_g"] = fill_force_ratio(run_dir, r)
    return v


def level_rows(name, run_dir, r, want_seeds, levels):
    base = case_values(name, run_dir, r, want_seeds)
    seeds = [s["seed"] for s in r["seeds"]]
    d = r["parameters"].get("particle", {}).get("diameter", 1e-3)
    rows = []
    for e in r["flow_function"]:
        if levels and e["sigma1"] not in levels:
            continue
        row = dict(base, sigma1=e["sigma1"])
        for k in LEVEL_FIELDS:
            if k in e:
                m, sd, n = mean_sd(pick(e[k]["per_seed"], seeds, want_seeds))
                row[k], row[k + "_sd"], row["n"] = m, sd, n
        f0 = abs(base["f0"])
        if f0 > 0:
            per = [x * d * d / f0 for x in pick(e["sigma_u"]["per_seed"], seeds, want_seeds)]
            row["sigma_u_d2_over_f0"], row["sigma_u_d2_over_f0_sd"], _ = mean_sd(per)
        row["peak_reached"] = " ".join(str(x).lower() for x in pick(e["peak_reached"], seeds,
                                                                    want_seeds))
        rows.append(row)
    return rows


def fit(rows, x, y):
    pts = [(r[x], r[y]) for r in rows if r.get(x) is not None and r.get(y) is not None]
    if len(pts) < 3:
        return {"x": x, "y": y, "points": len(pts)}
    mx = statistics.fmean(p[0] for p in pts)
    my = statistics.fmean(p[1] for p in pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    sxy = sum((p[0] - mx) * (p[1] - my) for p in pts)
    syy = sum((p[1] - my) ** 2 for p in pts)
    slope = sxy / sxx
    return {"x": x, "y": y, "points": len(pts), "slope": slope, "intercept": my - slope * mx,
            "r2": sxy * sxy / (sxx * syy) if syy > 0 else None}


def sums(rows, spec):
    by = {(r["case"], r["sigma1"]): r.get("sigma_u") for r in rows}
    out = []
    for s in spec:
        for (c, s1), both in sorted(by.items()):
            if c != s["both"]:
                continue
            parts = [by.get((p, s1)) for p in s["parts"]]
            if both is None or None in parts:
                continue
            out.append({"sigma1": s1, "both": s["both"], "parts": s["parts"], "sigma_u_both": both,
                        "sigma_u_sum_of_parts": sum(parts), "ratio": both / sum(parts)})
    return out


def fmt(x):
    if x is None:
        return ""
    if isinstance(x, float):
        return f"{x:.6g}"
    return str(x)


def main():
    if len(sys.argv) not in (4, 5):
        sys.exit("usage: tables.py DATA RUNS TABLES [CASES]")
    data, runs, out = sys.argv[1:4]
    d = study_lib.load(data)
    os.makedirs(out, exist_ok=True)
    loaded = {}
    for c in d["cases"]:
        p = os.path.join(runs, c["name"], "result.json")
        if os.path.exists(p):
            with open(p) as f:
                loaded[c["name"]] = json.load(f)
    cases_dir = sys.argv[4] if len(sys.argv) == 5 else study_lib.case_dir(d)
    stale_runs = {}
    for n, r in loaded.items():
        cf = os.path.join(cases_dir, n + ".json")
        why = stale(r, cf) if os.path.exists(cf) else ""
        if why:
            stale_runs[n] = why
    index = {"study": d["group"], "data": os.path.relpath(os.path.abspath(data), study_lib.TOP),
             "runs": os.path.relpath(os.path.abspath(runs), study_lib.TOP),
             "stale": stale_runs, "figures": []}
    for f in d["figures"]:
        rows, missing = [], []
        want = set(f["seeds"]) if "seeds" in f else None
        for name in f["cases"]:
            if name not in loaded:
                missing.append(name)
                continue
            run_dir = os.path.join(runs, name)
            if f["table"] == "cases":
                rows.append(case_values(name, run_dir, loaded[name], want))
            else:
                rows += level_rows(name, run_dir, loaded[name], want, f.get("levels"))
        cols = []
        for c in f["columns"]:
            cols.append(c)
            if rows and any(c + "_sd" in r for r in rows):
                cols.append(c + "_sd")
        cols.append("n")
        if f["table"] == "levels":
            cols.append("peak_reached")
        table = f"fig-{f['id']}.csv"
        with open(os.path.join(out, table + ".tmp"), "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(cols)
            for r in rows:
                w.writerow([fmt(r.get(c)) for c in cols])
        os.replace(os.path.join(out, table + ".tmp"), os.path.join(out, table))
        e = {k: f[k] for k in ("id", "title", "set", "claim", "numbers", "cases", "causes")}
        e.update(table=table, rows=len(rows), missing=missing, complete=not missing,
                 curves=f.get("curves", []))
        if "fit" in f:
            e["fit"] = fit(rows, *f["fit"])
        if "sums" in f:
            e["sums"] = sums(rows, f["sums"])
        index["figures"].append(e)
    with open(os.path.join(out, "index.json.tmp"), "w") as fh:
        json.dump(index, fh, indent=1)
        fh.write("\n")
    os.replace(os.path.join(out, "index.json.tmp"), os.path.join(out, "index.json"))
    done = sum(e["complete"] for e in index["figures"])
    print(f"tables.py: {len(index['figures'])} figure tables in {out} ({done} complete, "
          f"{len(loaded)} of {len(d['cases'])} cases run)")
    for n, why in sorted(stale_runs.items()):
        print(f"tables.py: WARNING: the published run of {n} is not its case file's ({why} "
              f"differs): delete {os.path.join(runs, n)} and run the study again", file=sys.stderr)


if __name__ == "__main__":
    main()
