"""What reports/flow-function.md is made of, read and computed (no plotting, no writing): the
report's data (the "flow_function_report" key of studies/paper/figures.json and the paper's
numbers of its "figures"), the runs (result.json, meta.json, the CSV curves) and the runs stopped
before their result.json, and the derived series (fill scan, Δt study, Rumpf points)."""
import csv
import glob
import json
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
DATA = os.path.join(TOP, "studies", "paper", "figures.json")
ROWS = ("repeatability", "fill_no_adhesion", "fill_scan", "ratio", "fig22")

sys.path.insert(0, os.path.join(TOP, "studies"))
import study_lib  # noqa: E402


# ---------------------------------------------------------------- the report's data
def _bad(path, field, rule):
    raise SystemExit(f"{path}: flow_function_report.{field}: {rule}")


def load_data(path=DATA):
    """The report's section of the data file, checked: every case list a list of distinct names,
    every comparison of a known row kind naming a figure of the file (and, for a paper number, a
    key of that figure's numbers), every cause keyed by a run of its row. Adds "_numbers" (figure
    id -> numbers) and "_figures" (figure id -> figure). Refuses (SystemExit, one line naming the
    field) anything else; study_lib.load refuses a file a case reader would take for a case."""
    d = study_lib.load(path)
    ff = d.get("flow_function_report")
    if not isinstance(ff, dict):
        raise SystemExit(f"{path}: flow_function_report: missing (the report's data)")
    figs = {f["id"]: f for f in d["figures"]}
    for k in ("paper_size", "curves", "dt_points"):
        v = ff.get(k)
        if not isinstance(v, list) or not all(isinstance(x, str) for x in v) or \
                len(set(v)) != len(v):
            _bad(path, k, "must be a list of distinct run names")
    if ff.get("dt_reference") not in ff["dt_points"]:
        _bad(path, "dt_reference", "must be one of dt_points")
    if not (isinstance(ff.get("tolerance"), (int, float)) and ff["tolerance"] > 0):
        _bad(path, "tolerance", "must be a number > 0")
    for i, p in enumerate(ff.get("fig22_pairs", [])):
        if not all(isinstance(p.get(k), str) for k in ("case", "eq13", "total_normal")):
            _bad(path, f"fig22_pairs[{i}]", "needs case, eq13 and total_normal (run names)")
    for k in ("notes", "dt_findings"):
        if not isinstance(ff.get(k, []), list) or not all(isinstance(x, str) for x in ff.get(k, [])):
            _bad(path, k, "must be a list of paragraphs (strings)")
    for i, row in enumerate(ff.get("comparisons", [])):
        where = f"comparisons[{i}]"
        if row.get("row") not in ROWS:
            _bad(path, where + ".row", f"must be one of {', '.join(ROWS)}")
        if row.get("figure") not in figs:
            _bad(path, where + ".figure", "must be the id of a figure of the file")
        numbers = figs[row["figure"]].get("numbers", {})
        for k in ("paper", "mean", "cov"):
            ref = row.get(k)
            if isinstance(ref, dict) and "number" in ref and ref["number"] not in numbers:
                _bad(path, f"{where}.{k}.number",
                     f"figure {row['figure']} has no number {ref['number']!r}")
        causes = row.get("causes", {})
        if isinstance(causes, dict) and row["row"] == "fill_no_adhesion":
            for n in causes:
                if n not in row.get("runs", []):
                    _bad(path, f"{where}.causes.{n}", "names no run of the row's runs")
    ff["_numbers"] = {k: f.get("numbers", {}) for k, f in figs.items()}
    ff["_figures"] = figs
    ff["_file"] = os.path.relpath(os.path.abspath(path), TOP)
    return ff


def paper_number(data, row, ref):
    """The paper's number a comparison row compares with, in the row's unit: the figure's number
    times the reference's scale (6 600 Pa x 0.001 = 6.6 kPa)."""
    return data["_numbers"][row["figure"]][ref["number"]] * ref.get("scale", 1)


def comparison(data, kind):
    """The comparison rows of one kind, in the data file's order."""
    return [r for r in data.get("comparisons", []) if r["row"] == kind]


# ---------------------------------------------------------------- the runs
def read_meta(d):
    p = os.path.join(d, "meta.json")
    if not os.path.exists(p):
        return {}
    with open(p) as f:
        return json.load(f)


def load_runs(runs):
    out = {}
    for res in sorted(glob.glob(os.path.join(runs, "*", "result.json"))):
        d = os.path.dirname(res)
        name = os.path.basename(d)
        with open(res) as f:
            r = json.load(f)
        r["_dir"], r["_meta"] = d, read_meta(d)
        r["_reduced"] = r["parameters"]["particles"] < 2200
        out[name] = r
    return out


def load_partial(runs):
    """Runs stopped before their result.json (the session ended): what their files hold. The fill
    porosity from the first confined.csv (first row with σa >= 0.5 and 0.3 kPa), and the levels
    whose task result (work/seed*/level*.json) was written."""
    out = {}
    for d in sorted(glob.glob(os.path.join(runs, "*"))):
        if os.path.exists(os.path.join(d, "result.json")) or not os.path.isdir(d):
            continue
        name = os.path.basename(d)
        confs = sorted(glob.glob(os.path.join(d, "seed*", "sigma*kPa", "confined.csv")),
                       key=lambda p: float(p.split("sigma")[-1].split("kPa")[0]))
        if not confs:
            continue
        c = read_csv(confs[0])
        e = {}
        for thr in (500, 300):
            i = np.nonzero(c["sigma_a"] >= thr)[0]
            e[thr] = float(c["eta"][i[0]]) if len(i) else float("nan")
        levels, paths = [], []
        for lp in sorted(glob.glob(os.path.join(d, "work", "seed*", "level*.json"))):
            with open(lp) as f:
                levels.append(json.load(f))
        for lp in sorted(glob.glob(os.path.join(d, "work", "seed*", "path.json"))):
            with open(lp) as f:
                paths.append(json.load(f))
        meta = read_meta(d)
        mat, reduced = None, None
        if meta.get("case_file") and os.path.exists(os.path.join(TOP, meta["case_file"])):
            with open(os.path.join(TOP, meta["case_file"])) as f:
                cj = json.load(f)
            # the uniaxial case reader's defaults (SPEC §6) for the keys the case leaves out
            mat = dict({"f0": -0.003, "k2": 3500, "kadh": 0}, **cj.get("material", {}))
            reduced = cj.get("particles", 2200) < 2200
        if meta.get("material"):
            mat, reduced = meta["material"], meta.get("particles", 2200) < 2200
        out[name] = {"eta_f": e[500], "eta_f_alt": e[300], "levels": levels, "meta": meta,
                     "paths": paths, "dt": meta.get("dt"), "dt_units": meta.get("dt_units"),
                     "speed": meta.get("consolidation_speed", 5e-3),
                     "material": mat, "reduced": reduced,
                     "reached_kpa": [os.path.basename(os.path.dirname(p)) for p in confs]}
    return out


def read_csv(path):
    if not os.path.exists(path):
        return None
    cols = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            for k, v in row.items():
                cols.setdefault(k, []).append(float(v))
    return {k: np.array(v) for k, v in cols.items()}


# ---------------------------------------------------------------- small helpers
def kpa(s):
    return f"{s / 1000:g}"


def level_dir(r, seed, sigma1):
    return os.path.join(r["_dir"], f"seed{seed}", f"sigma{kpa(sigma1)}kPa")


def mean(st):
    return st["mean"] if st and st.get("mean") is not None else float("nan")


def fmt(x, p=3):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "–"
    return f"{x:.{p}g}"


def label(name, r):
    return name + (" [reduced size]" if r["_reduced"] else "")


def flow(r):
    s1 = np.array([e["sigma1"] for e in r["flow_function"]])
    su = np.array([mean(e["sigma_u"]) for e in r["flow_function"]])
    sd = np.array([e["sigma_u"]["sd"] if e["sigma_u"]["sd"] is not None else 0.0
                   for e in r["flow_function"]])
    return s1, su, sd


def cpu_seconds(r):
    return r["timing"]["task_seconds"]


def pick(runs, *names):
    for n in names:
        if n in runs:
            return n, runs[n]
    return None, None


def stats(v):
    v = [x for x in v if x is not None and math.isfinite(x)]
    m = sum(v) / len(v) if v else None
    sd = (sum((x - m) ** 2 for x in v) / (len(v) - 1)) ** 0.5 if len(v) > 1 else None
    return {"mean": m, "sd": sd, "per_seed": v}


# ---------------------------------------------------------------- derived series
def rumpf_points(runs):
    xs, ys, who = [], [], []
    for name, r in runs.items():
        for e in r["flow_function"]:
            for x, y in zip(e["rumpf_x"]["per_seed"], e["rumpf"]["per_seed"]):
                if x is not None and y is not None:
                    xs.append(x)
                    ys.append(y)
                    who.append(name)
    return np.array(xs), np.array(ys), who


def linear_fit(x, y):
    if len(x) < 3:
        return None
    a, b = np.polyfit(x, y, 1)
    res = y - (a * x + b)
    r2 = 1 - np.sum(res ** 2) / np.sum((y - y.mean()) ** 2)
    return a, b, r2


def fill_scan(runs, partial=None):
    """(|f0|, ηf 0.3 kPa, ηf 0.5 kPa, k2, name, reduced) of every run with kadh = 0 and the
    calibrated friction limit, from result.json or, for runs stopped early, confined.csv."""
    pts = []
    for name, r in runs.items():
        m = r["parameters"]["material"]
        if m.get("kadh", 0) == 0 and m.get("friction_limit", "eq13") == "eq13":
            pts.append((abs(m["f0"]), mean(r["fill_porosity_0.3kPa"]), mean(r["fill_porosity"]),
                        m["k2"], name, r["_reduced"]))
    for name, p in (partial or {}).items():
        if p.get("material") and p["material"].get("kadh", 0) == 0:
            pts.append((abs(p["material"]["f0"]), p["eta_f_alt"], p["eta_f"], p["material"]["k2"],
                        name, p["reduced"]))
    return sorted(pts)


def dt_study(runs, partial, points):
    """Rows per study point of `points` (the data's dt_points): name, dt, dt in sqrt(m/k2) units,
    CPU-s per seed, per level stats. A point stopped early contributes the levels whose task
    results were kept ("partial")."""
    rows = []
    for name in points:
        p = (partial or {}).get(name)
        if name not in runs and p and p["levels"]:
            lv = {}
            for x in p["levels"]:
                lv.setdefault(x["sigma1"], []).append(x)
            paths = [x for x in p.get("paths", [])]
            per_seed = (sum(x["sphere_steps"] for x in paths) / len(paths)) if paths else None
            if per_seed is not None:
                per_seed += sum(x["sphere_steps"] for x in p["levels"]) / max(
                    1, len({x["seed"] for x in p["levels"]}))
            rows.append({"name": name + " (partial)", "dt": p["dt"], "dt_units": p["dt_units"],
                         "speed": p["speed"], "cpu_per_seed": float("nan"),
                         "sphere_steps_per_seed": per_seed, "levels": {
                             s1: {"sigma_u": stats([x["sigma_u"] for x in v]),
                                  "porosity_c": stats([x["porosity_c"] for x in v]),
                                  "seeds": [x["seed"] for x in v]}
                             for s1, v in lv.items()}})
            continue
        if name not in runs:
            continue
        r = runs[name]
        n = len(r["seeds"])
        row = {"name": name, "dt": r["dt"],
               "dt_units": r["dt"] / r["dt_report"]["pair_scale_sqrt_m_over_k2"],
               "speed": r["parameters"]["stages"]["consolidation_speed"],
               "cpu_per_seed": cpu_seconds(r) / n,
               "sphere_steps_per_seed": r["timing"]["sphere_steps"] / n, "levels": {}}
        for e in r["flow_function"]:
            row["levels"][e["sigma1"]] = {k: e[k] for k in ("sigma_u", "porosity_c")}
        rows.append(row)
    return rows


def machine():
    cpu = "?"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return cpu, os.cpu_count()
