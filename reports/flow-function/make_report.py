#!/usr/bin/env python3
"""Writes reports/flow-function.md and its PNG plots from the outputs of uniaxial runs
(`demkit run cases/uniaxial/<name>.json --out RUNS/<name>`: RUNS/<name>/result.json and the
per-seed CSV curves; RUNS/<name>/meta.json from run_case.sh: command, machine, load).

    /usr/bin/python3 reports/flow-function/make_report.py [--runs DIR] [--out FILE]

Defaults: --runs reports/flow-function/runs, --out reports/flow-function.md (plots next to this
script). Every number of the report is read from those files; a run that is missing is reported
as missing. Called by `./kit run`. Debian's /usr/bin/python3 (matplotlib, numpy)."""
import argparse
import csv
import glob
import json
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
PAPER_SIZE = ["eskal-flow-function", "repeatability", "no-adhesion", "elastic",
              "fig22-case1-eq13", "fig22-case1-total-normal", "fig22-case2-eq13",
              "fig22-case2-total-normal", "k2-scan-1.25kN", "k2-scan-2kN", "k2-scan-5kN",
              "k2-scan-10kN", "k2-scan-100kN"]
CURVE_RUNS = ["eskal-flow-function", "elastic", "no-adhesion", "repeatability", "dt-0.1", "dt-0.2",
              "elastic-reduced", "repeatability-reduced", "fill-f0-0"]
DT_POINTS = ["dt-0.3", "dt-0.2", "dt-0.1", "dt-0.05", "dt-2e-6s", "half-speed"]
TOL = 0.15  # a paper comparison differing by more than this needs its cause (issue 8 item 8)


# ---------------------------------------------------------------- reading
def load_runs(runs):
    out = {}
    for res in sorted(glob.glob(os.path.join(runs, "*", "result.json"))):
        d = os.path.dirname(res)
        name = os.path.basename(d)
        with open(res) as f:
            r = json.load(f)
        meta = {}
        if os.path.exists(os.path.join(d, "meta.json")):
            with open(os.path.join(d, "meta.json")) as f:
                meta = json.load(f)
        r["_dir"], r["_meta"] = d, meta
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
        meta = {}
        if os.path.exists(os.path.join(d, "meta.json")):
            with open(os.path.join(d, "meta.json")) as f:
                meta = json.load(f)
        mat, reduced = None, None
        if meta.get("case_file") and os.path.exists(os.path.join(TOP, meta["case_file"])):
            with open(os.path.join(TOP, meta["case_file"])) as f:
                cj = json.load(f)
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


def partial_lines(partial):
    if not partial:
        return []
    L = ["Runs stopped before the end (no result.json; numbers from the files they had written):",
         ""]
    for name, p in partial.items():
        L.append(f"- **{name}** ({'reduced' if p['reduced'] else 'paper'} size; "
                 f"{p['meta'].get('note', 'stopped at the session end')}): loading reached "
                 f"{', '.join(p['reached_kpa'])}; fill porosity ηf(0.5 kPa) = {fmt(p['eta_f'])}, "
                 f"ηf(0.3 kPa) = {fmt(p['eta_f_alt'])} (from confined.csv)"
                 + "".join(f"; σ1 = {kpa(lv['sigma1'])} kPa: σu = {lv['sigma_u']:.0f} Pa, ηc = "
                           f"{lv['porosity_c']:.3f}, Z at peak {lv['Z_peak']:.2f}, "
                           f"{lv['wall_seconds']:.0f} s of wall time" for lv in p["levels"]))
    return L + [""]


def read_csv(path):
    if not os.path.exists(path):
        return None
    cols = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            for k, v in row.items():
                cols.setdefault(k, []).append(float(v))
    return {k: np.array(v) for k, v in cols.items()}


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


# ---------------------------------------------------------------- plots
def savefig(fig, name, outdir):
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, name), dpi=90)
    plt.close(fig)
    return name


def plot_flow_functions(runs, outdir):
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    shown = 0
    for name, r in runs.items():
        if len(r["flow_function"]) < 2:
            continue
        s1, su, sd = flow(r)
        ax.errorbar(s1 / 1e3, su / 1e3, yerr=sd / 1e3, marker="o", capsize=3,
                    label=label(name, r))
        shown += 1
    if not shown:
        plt.close(fig)
        return None
    ax.set_xlabel("consolidation stress σ1 (kPa)")
    ax.set_ylabel("unconfined strength σu (kPa)")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.legend(fontsize=7)
    ax.set_title("flow functions (error bars: sample sd over seeds)")
    return savefig(fig, "flow-functions.png", outdir)


def unloading_strain(conf, unl):
    """εa of the unloading rows, on the loading's reference height H0. unloading.csv has its own
    eps_a column (the same H0); older outputs without it get H0 from the first loading row whose
    εa is finite (the first rows, before the platen touches, have εa = nan)."""
    if "eps_a" in unl and np.isfinite(unl["eps_a"]).any():
        return unl["eps_a"]
    ok = np.nonzero(np.isfinite(conf["eps_a"]))[0]
    if not len(ok):
        return np.full(len(unl["H"]), float("nan"))
    i = ok[0]
    h0 = conf["H"][i] / (1 - conf["eps_a"][i])
    return (h0 - unl["H"]) / h0


def curves_legend(ax, levels, colours, styles, where="best"):
    """One legend per panel: a colour per σ1 level and a key of the line styles drawn there.
    where="above": the two side by side in head room added above the curves (covering none)."""
    from matplotlib.lines import Line2D
    h = [Line2D([], [], color=c, lw=2, label=f"σ1 = {kpa(s1)} kPa") for s1, c in zip(levels, colours)]
    k = [Line2D([], [], color=c, ls=ls, marker=mk, lw=lw, label=lab)
         for ls, mk, lw, c, lab in styles]
    if where != "above":
        ax.legend(handles=h + k, fontsize=6, loc=where)
        return
    lo, hi = ax.get_ylim()
    ax.set_ylim(lo, hi + 0.07 * (max(len(h), len(k)) + 1) * (hi - lo))
    ax.add_artist(ax.legend(handles=h, fontsize=6, loc="upper left"))
    ax.legend(handles=k, fontsize=6, loc="upper right")


def plot_curves(name, r, outdir):
    """σa–εa confined and unconfined, η–σa, Z and f_at against εa for every level of seed 1.

    With branching (every run here) the levels share one loading path: each level's confined.csv
    is that path up to its σ1. It is drawn once (black), each level's branch point marked and its
    unloading drawn over it in the level's colour (dashed), so no level hides another."""
    seed = r["seeds"][0]["seed"]
    levels = [e["sigma1"] for e in r["flow_function"]]
    branching = bool(r.get("parameters", {}).get("branching", r.get("branching")))
    fig, axs = plt.subplots(2, 3, figsize=(15, 8.5))
    cmap = plt.get_cmap("viridis")
    # from blue to yellow-green: no level as dark as the black loading path it branches from
    colours = [cmap(0.25 + 0.65 * i / max(1, len(levels) - 1)) for i in range(len(levels))]
    data = []
    for s1 in levels:
        d = level_dir(r, seed, s1)
        data.append(tuple(read_csv(os.path.join(d, f)) for f in
                          ("confined.csv", "unloading.csv", "unconfined.csv")))
    if not any(x is not None for t in data for x in t):
        plt.close(fig)
        return None
    a_se, a_unc, a_eta, a_z, a_fat, a_fig15 = axs.flat
    # loading: with branching the path of the highest level holds every lower level's
    loads = [(c, conf) for c, (conf, _, _) in zip(colours, data) if conf is not None]
    if branching and loads:
        # the one path, from every level's rows (each file is thinned on its own; together they
        # resolve the path at every branch point)
        rows = {}
        for _, conf in loads:
            for i, st in enumerate(conf["step"]):
                rows.setdefault(st, (conf, i))
        order = sorted(rows)
        loads = [("k", {q: np.array([rows[st][0][q][rows[st][1]] for st in order])
                        for q in ("eps_a", "sigma_a", "eta", "Z", "f_at")})]
    for c, conf in loads:
        a_se.plot(conf["eps_a"], conf["sigma_a"] / 1e3, color=c, lw=1.2, zorder=2)
        a_eta.plot(conf["sigma_a"] / 1e3, conf["eta"], color=c, lw=1.2, zorder=2)
        a_z.plot(conf["eps_a"], conf["Z"], color=c, lw=1.2, zorder=2)
        a_fat.plot(conf["eps_a"], conf["f_at"] * 1e3, color=c, lw=1.2, zorder=2)
    f0 = abs(r["parameters"]["material"]["f0"]) or float("nan")
    for c, (conf, unl, unc) in zip(colours, data):
        if unl is not None and conf is not None:
            e_unl = unloading_strain(conf, unl)
            for ax, x, y in ((a_se, e_unl, unl["sigma_a"] / 1e3),
                             (a_eta, unl["sigma_a"] / 1e3, unl["eta"]),
                             (a_z, e_unl, unl["Z"]), (a_fat, e_unl, unl["f_at"] * 1e3)):
                ax.plot(x, y, color=c, ls="--", lw=1.8, zorder=4)
                ax.plot(x[:1], y[:1], "o", color=c, ms=6, mec="k", mew=0.6, zorder=5)
        if unc is not None:
            m = unc["stage"] == 4
            a_unc.plot(unc["eps_a"][m], unc["sigma_a"][m] / 1e3, color=c)
            a_z.plot(unc["eps_a"][m], unc["Z"][m], color=c, ls=":", lw=1.5, zorder=3)
            a_fat.plot(unc["eps_a"][m], unc["f_at"][m] * 1e3, color=c, ls=":", lw=1.5, zorder=3)
            a_fig15.plot(unc["Z"][m], unc["sigma_a"][m] * 1e-6 / f0, color=c)
    load_key = ("-", None, 1.2, "k" if branching else "0.4",
                "confined loading (one path; the levels branch off it)" if branching and len(levels) > 1
                else "confined loading")
    unl_key = ("--", "o", 1.8, "0.4", "unloading from σ1 (● its start)")
    unc_key = (":", None, 1.5, "0.4", "unconfined (its own εa, from 0)")
    a_se.set(xlabel="εa (confined)", ylabel="σa (kPa)", title="confined: loading and unloading")
    a_unc.set(xlabel="εa (unconfined)", ylabel="σa (kPa)", title="unconfined compression")
    a_eta.set(xlabel="σa (kPa)", ylabel="porosity η", title="η against σa (confined)")
    a_z.set(xlabel="εa", ylabel="Z", title="coordination number Z")
    a_fat.set(xlabel="εa", ylabel="f_at (mN)", title="mean tensile contact force f_at")
    a_fig15.set(xlabel="Z (unconfined)", ylabel="σa d² / |f0|  (d = 1 mm)",
                title="unconfined σa against Z (paper Fig. 15)")
    a_unc.set_ylim(bottom=0)
    curves_legend(a_se, levels, colours, [load_key, unl_key], "upper left")
    curves_legend(a_unc, levels, colours, [], "lower right")
    curves_legend(a_eta, levels, colours, [load_key, unl_key], "upper right")
    curves_legend(a_z, levels, colours, [load_key, unl_key, unc_key], "above")
    curves_legend(a_fat, levels, colours, [load_key, unl_key, unc_key], "above")
    curves_legend(a_fig15, levels, colours, [], "upper left")
    fig.suptitle(f"{label(name, r)}, seed {seed}: every σ1 level")
    return savefig(fig, f"curves-{name}.png", outdir)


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


def plot_rumpf(runs, outdir):
    x, y, who = rumpf_points(runs)
    fit = linear_fit(x, y)
    if fit is None:
        return None, None
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for name in sorted(set(who)):
        m = np.array([w == name for w in who])
        ax.plot(x[m], y[m], "o", label=label(name, runs[name]))
    xx = np.linspace(x.min(), x.max(), 10)
    ax.plot(xx, fit[0] * xx + fit[1], "k-",
            label=f"fit: {fit[0]:.3g} x {fit[1]:+.3g}, R² = {fit[2]:.3f}")
    ax.set_xlabel("(1 − ηc) Z")
    ax.set_ylabel("σu d² / f_atp")
    ax.set_title("Rumpf plot (paper eq. 20, Fig. 21); d = 1 mm")
    ax.legend(fontsize=7)
    return savefig(fig, "rumpf.png", outdir), fit


def plot_fig22(runs, outdir):
    pairs = [(f"fig22-{c}-eq13{x}", f"fig22-{c}-total-normal{x}")
             for c in ("case1", "case2") for x in ("", "-reduced")]
    have = [p for p in pairs if p[0] in runs or p[1] in runs]
    if not have:
        return None
    fig, axs = plt.subplots(1, len(have), figsize=(6 * len(have), 4.2), squeeze=False)
    for ax, pair in zip(axs.flat, have):
        for name, ls in zip(pair, ("-", "--")):
            if name not in runs:
                continue
            r = runs[name]
            s1 = r["flow_function"][0]["sigma1"]
            seed = r["seeds"][0]["seed"]
            unc = read_csv(os.path.join(level_dir(r, seed, s1), "unconfined.csv"))
            if unc is None:
                continue
            m = unc["stage"] == 4
            ax.plot(unc["eps_a"][m], unc["sigma_a"][m] / 1e3, ls=ls,
                    label=f"{name}: σu = {mean(r['flow_function'][0]['sigma_u']) / 1e3:.2f} kPa")
        ax.set(xlabel="εa (unconfined)", ylabel="σa (kPa)",
               title=pair[0].split("-")[1] + (" [reduced size]" if "reduced" in pair[0] else "")
               + ": eq13 (—) vs total-normal (--)")
        ax.set_ylim(bottom=0)
        ax.legend(fontsize=7)
    return savefig(fig, "fig22.png", outdir)


def stats(v):
    v = [x for x in v if x is not None and math.isfinite(x)]
    m = sum(v) / len(v) if v else None
    sd = (sum((x - m) ** 2 for x in v) / (len(v) - 1)) ** 0.5 if len(v) > 1 else None
    return {"mean": m, "sd": sd, "per_seed": v}


def dt_study(runs, partial=None):
    """Rows per study point: name, dt, dt in sqrt(m/k2) units, CPU-s per seed, per level stats.
    A point stopped early contributes the levels whose task results were kept ("partial")."""
    rows = []
    for name in DT_POINTS:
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


def log_ticks(ax, lo, hi):
    """Labelled x ticks at 1, 2 and 5 per decade between lo and hi (a log axis spanning about one
    decade otherwise shows one or two labels)."""
    from matplotlib.ticker import FixedLocator, NullLocator
    t = [m * 10.0 ** e for e in range(int(math.floor(math.log10(lo))), int(math.ceil(math.log10(hi))) + 1)
         for m in (1, 2, 5) if lo <= m * 10.0 ** e <= hi]
    ax.xaxis.set_major_locator(FixedLocator(t))
    ax.xaxis.set_minor_locator(NullLocator())
    ax.set_xticklabels([f"{x:.0e}".replace("e+0", "e") for x in t])


def plot_dt_front(rows, outdir):
    ref = [r for r in rows if r["name"] == "dt-2e-6s"] or \
        [min(rows, key=lambda r: r["dt"])] if rows else []
    if not rows or not ref:
        return None, None
    ref = ref[0]
    levels = sorted(ref["levels"])
    fig, axs = plt.subplots(2, len(levels), figsize=(6 * len(levels), 8), squeeze=False)
    for j, s1 in enumerate(levels):
        for i, (q, qname) in enumerate((("sigma_u", "σu"), ("porosity_c", "ηc"))):
            ax = axs[i, j]
            rv = ref["levels"][s1][q]
            band = rv["sd"] / rv["mean"] if rv["sd"] else 0
            xs = [r["sphere_steps_per_seed"] for r in rows if r["sphere_steps_per_seed"]]
            ax.axhspan(0, band * 100, color="0.85",
                       label=f"seed scatter: sd/mean of the reference ({band * 100:.2g} %)")
            for r in rows:
                v = r["levels"].get(s1, {}).get(q)
                if not v or v["mean"] is None or r["sphere_steps_per_seed"] is None:
                    continue
                err = abs(v["mean"] - rv["mean"]) / rv["mean"] * 100
                sd = (v["sd"] or 0) / rv["mean"] * 100
                mk = "s" if r["name"] == "half-speed" else "o"
                n = len(v.get("per_seed", [])) if "seeds" in r["levels"][s1] else None
                ax.errorbar(r["sphere_steps_per_seed"], err, yerr=sd, marker=mk, capsize=3, ls="none",
                            label=f"{r['name']} (Δt = {r['dt_units']:.3g} √(m/k2))"
                            + (f", {n} seed(s)" if n else "")
                            + (": the reference" if r is ref else ""))
            ax.set_xscale("log")
            ax.set_xlim(min(xs) / 1.5, max(xs) * 1.5)
            log_ticks(ax, min(xs) / 1.5, max(xs) * 1.5)
            ax.set_ylim(bottom=0)
            ax.set(xlabel="cost: sphere-steps per seed (fill + path + both levels)",
                   ylabel=f"|{qname} − {qname}(ref)| / {qname}(ref) (%)",
                   title=f"{qname} at σ1 = {kpa(s1)} kPa; ref = {ref['name']}")
            ax.legend(fontsize=6)
    return savefig(fig, "dt-front.png", outdir), ref


# ---------------------------------------------------------------- report
def run_table(runs):
    lines = ["| run | size | seeds | σ1 levels (kPa) | Δt (s) | wall (s) | task-seconds "
             "| sphere-steps per task-second | load at start → end | command |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for name, r in runs.items():
        m = r["_meta"]
        p = r["parameters"]
        lines.append(
            f"| {name} | {'reduced (' if r['_reduced'] else 'paper ('}{p['particles']}) "
            f"| {len(r['seeds'])} | {', '.join(kpa(s) for s in p['sigma1'])} | {r['dt']:.3g} "
            f"| {r['wall_seconds']:.0f} | {cpu_seconds(r):.0f} "
            f"| {r['timing']['sphere_steps_per_second_per_process']:.3g} "
            f"| {m.get('load_start', '?')} → {m.get('load_end', '?')} "
            f"| `{m.get('command', '?')}` |")
    return lines


def cmp_row(what, ours, paper, src, cause):
    if ours is None or not math.isfinite(ours):
        return f"| {what} | not run | {paper} | – | {src} |"
    if isinstance(paper, (int, float)):
        diff = (ours - paper) / paper
        flag = " **> 15 %**" if abs(diff) > TOL else ""
        return (f"| {what} | {ours:.3g} | {paper:g} | {diff * 100:+.0f} %{flag} | {src}"
                f"{'; ' + cause if cause else ''} |")
    return f"| {what} | {ours:.3g} | {paper} | – | {src}{'; ' + cause if cause else ''} |"


def pick(runs, *names):
    for n in names:
        if n in runs:
            return n, runs[n]
    return None, None


def comparisons(runs, partial, causes):
    lines = ["| quantity | this kit | paper | difference | run (and cause where > 15 %) |",
             "|---|---|---|---|---|"]
    n, r = pick(runs, "repeatability", "repeatability-reduced")
    if r:
        e = r["flow_function"][0]
        lines.append(cmp_row("repeatability: mean σu at 100 kPa (kPa)", mean(e["sigma_u"]) / 1e3,
                             6.6, label(n, r), causes.get("repeat_mean", "")))
        cov = e["sigma_u"].get("cov")
        lines.append(cmp_row("repeatability: COV of σu over 3 packings (%)",
                             cov * 100 if cov is not None else None, 3.4, label(n, r),
                             causes.get("repeat_cov", "")))
    else:
        lines.append("| repeatability σu, COV | not run | 6.6 kPa, 3.4 % | – | – |")
    for n in ("no-adhesion", "no-adhesion-fill-paper", "fill-f0-0"):
        r = runs.get(n)
        if not r and n in partial:
            p = partial[n]
            what = f"{n} [{'reduced' if p['reduced'] else 'paper'} size; stopped early]"
            lines.append(cmp_row("fill porosity without adhesion, ηf at 0.3 kPa (%)",
                                 p["eta_f_alt"] * 100, 41, what, causes.get("fill-" + n, "")))
            lines.append(cmp_row("fill porosity without adhesion, ηf at 0.5 kPa (%)",
                                 p["eta_f"] * 100, 41, what, ""))
        if r:
            lines.append(cmp_row("fill porosity without adhesion, ηf at 0.3 kPa (%)",
                                 mean(r["fill_porosity_0.3kPa"]) * 100, 41, label(n, r),
                                 causes.get("fill-" + n, "")))
            lines.append(cmp_row("fill porosity without adhesion, ηf at 0.5 kPa (%)",
                                 mean(r["fill_porosity"]) * 100, 41, label(n, r), ""))
    groups = sorted({(p[5], p[3]) for p in fill_scan(runs, partial)})
    for red, k2 in groups:
        scan = [p for p in fill_scan(runs, partial) if p[5] == red and p[3] == k2]
        if len({p[0] for p in scan}) < 2:
            continue
        etas = [p[1] for p in scan]
        rising = all(b2 >= b1 - 0.005 for b1, b2 in zip(etas, etas[1:]))
        lines.append(f"| fill porosity ηf(0.3 kPa) rising with \\|f0\\| (Fig. 16), k2 = {k2 / 1e3:g} kN/m | "
                     + ", ".join(f"{p[1] * 100:.1f} % at {p[0] * 1e3:g} mN (k2 {p[3] / 1e3:g})"
                                 for p in scan)
                     + f": {'rises' if rising else 'does NOT rise monotonically'} | rises "
                     f"(41 % → plateau) | – | {', '.join(p[4] for p in scan)} "
                     f"[{'reduced' if red else 'paper'} size]"
                     + (f"; {cause}" if (cause := causes.get(
                         f"scan-{'reduced' if red else 'paper'}-k2-{k2 / 1e3:g}")) else "")
                     + " |")
    n, r = pick(runs, "elastic", "elastic-reduced")
    if r and len(r["flow_function"]) > 1:
        lines.append(cmp_row("elastic k2 = k1: σu(96)/σu(16)", r["sigma_u_ratio_last_first"],
                             "≈ 1 (almost flat, Fig. 10)", label(n, r), causes.get("elastic", "")))
    n, r = pick(runs, "eskal-flow-function", "dt-0.1", "dt-0.2")
    if r and len(r["flow_function"]) > 1:
        lines.append(cmp_row("calibrated set: σu(96)/σu(16)", r["sigma_u_ratio_last_first"],
                             "rises (Fig. 8; values only in the figure)", label(n, r),
                             causes.get("ratio", "")))
    for case in ("case1", "case2"):
        for sfx in ("", "-reduced"):
            a, b = runs.get(f"fig22-{case}-eq13{sfx}"), runs.get(f"fig22-{case}-total-normal{sfx}")
            if a and b:
                ra = mean(b["flow_function"][0]["sigma_u"]) / mean(a["flow_function"][0]["sigma_u"])
                lines.append(cmp_row(f"Fig. 22 {case}: σu(total-normal)/σu(eq13)", ra,
                                     "≪ 1 (\"huge reduction\")",
                                     f"fig22-{case}-*{sfx}" + (" [reduced size]" if sfx else ""),
                                     causes.get("fig22", "")))
                break
    return lines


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


def plot_fill_scan(runs, partial, outdir):
    """ηf(0.3 kPa) against |f0|: one series per (k2, size), each with a legend entry naming its
    k2, its size and its runs (a line joins a series' points where it has two |f0| or more)."""
    pts = fill_scan(runs, partial)
    if not pts:
        return None
    fig, ax = plt.subplots(figsize=(8, 5))
    groups = sorted({(p[3], p[5]) for p in pts}, key=lambda g: (g[1], g[0]))
    colours = {k2: f"C{i}" for i, k2 in enumerate(sorted({g[0] for g in groups}))}
    for k2, red in groups:
        q = sorted((p for p in pts if p[3] == k2 and p[5] == red), key=lambda p: (p[0], p[4]))
        names = ", ".join(p[4] + (" (stopped early)" if p[4] in (partial or {}) else "") for p in q)
        ax.plot([p[0] * 1e3 for p in q], [p[1] * 100 for p in q],
                ("o" if red else "s") + ("-" if len({p[0] for p in q}) > 1 else ""),
                color=colours[k2], ms=10 if red else 6, mfc="none" if red else colours[k2],
                mew=1.5, zorder=3 if red else 2, label=f"{'reduced (300)' if red else 'paper size (2 200)'}, "
                f"k2 = {k2 / 1e3:g} kN/m: {names}")
    ax.axhline(41, color="r", ls=":", label="paper, no adhesion: 41 %")
    ax.set(xlabel="|f0| (mN), kadh = 0", ylabel="fill porosity ηf at 0.3 kPa (%)",
           title=f"fill porosity against |f0|: {len(colours)} values of k2, "
                 f"{len({g[1] for g in groups})} sample size(s)\n(the paper's Fig. 16 is at k2 = 10 kN/m)")
    ax.legend(fontsize=6.5, loc="center right")
    return savefig(fig, "fill-porosity.png", outdir)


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


def level_table(name, r):
    lines = [f"**{label(name, r)}** (seeds {', '.join(str(s['seed']) for s in r['seeds'])}; "
             f"fill porosity ηf(0.5 kPa) {fmt(mean(r['fill_porosity']))}, "
             f"ηf(0.3 kPa) {fmt(mean(r['fill_porosity_0.3kPa']))}, fill time "
             f"{fmt(mean(r['fill_time']))} s, Z after the fill {fmt(mean(r['fill_Z']))})", "",
             "| σ1 (kPa) | σu (Pa) | sd | εa at peak | ηc | Z at peak | f_atp (mN) | λb "
             "| I max | peak reached |", "|---|---|---|---|---|---|---|---|---|---|"]
    for e in r["flow_function"]:
        sd = e["sigma_u"]["sd"]
        lines.append(
            f"| {kpa(e['sigma1'])} | {fmt(mean(e['sigma_u']), 4)} | {fmt(sd, 2)} "
            f"| {fmt(mean(e['strain_at_peak']))} | {fmt(mean(e['porosity_c']))} "
            f"| {fmt(mean(e['Z_peak']))} | {fmt(mean(e['f_atp']) * 1e3)} "
            f"| {fmt(mean(e['bulk_plasticity']))} | {fmt(mean(e['inertial_number_max']), 2)} "
            f"| {', '.join(str(x) for x in e['peak_reached'])} |")
    return lines


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", default=os.path.join(HERE, "runs"))
    ap.add_argument("--out", default=os.path.join(TOP, "reports", "flow-function.md"))
    a = ap.parse_args()
    outdir = HERE
    runs = load_runs(a.runs)
    causes = {}
    cpath = os.path.join(HERE, "causes.json")
    if os.path.exists(cpath):
        with open(cpath) as f:
            causes = json.load(f)
    cpu, cores = machine()
    L = ["# Uniaxial flow function: results against the paper", "",
         "Generated by `reports/flow-function/make_report.py` (called by `./kit run`) from the "
         f"run outputs in `{os.path.relpath(a.runs, TOP)}/` (each `result.json`, the CSV curves "
         "and `meta.json`); every number below is read from those files. Regenerate a run with "
         "`reports/flow-function/run_case.sh CASE` (it records the command, the machine and the "
         "load around `demkit run`).", "",
         f"Machine of this report generation: {cpu}, {cores} cores. Runs:", ""]
    L += run_table(runs)
    L += ["", "wall = `result.json` `wall_seconds` (the whole `demkit run`); task-seconds = the sum "
          "of its processes' wall times (`timing.task_seconds`; each task is one process with one "
          "thread, so on a quiet machine this is CPU time). Both as measured on the machine and load in the table (the "
          "load average is that of the whole machine, shared with other sessions; runs were "
          "under `nice -n 19`). `[reduced size]` marks stand-ins: 300 particles in a 3 mm mould "
          "(cases/uniaxial/reduced.json's geometry), not the paper's 2 200 in 7.5 mm.", ""]
    partial = load_partial(a.runs)
    L += partial_lines(partial)
    missing = [n for n in PAPER_SIZE if n not in runs and n not in partial]
    if missing:
        L += ["Paper-size cases not run for this report: " + ", ".join(missing) + ".", ""]
    L += ["To regenerate with the paper-size runs (each `run_case.sh` writes "
          "`reports/flow-function/runs/<name>/` with its result.json, thinned curves and "
          "meta.json; the wall time the report shows is that result.json's `wall_seconds`):", "",
          "```",
          "reports/flow-function/run_case.sh cases/uniaxial/eskal-flow-function.json",
          "reports/flow-function/run_case.sh cases/uniaxial/no-adhesion.json     # and repeatability,",
          "                                   # elastic, fig22-case{1,2}-{eq13,total-normal}, k2-scan-*",
          "build/demkit goldens --regenerate uniaxial/eskal-flow-function \\",
          "    --from-result reports/flow-function/runs/eskal-flow-function/result.json",
          "/usr/bin/python3 reports/flow-function/make_report.py      # or ./kit run",
          "```", ""]
    L += ["## The paper side by side", ""]
    L += comparisons(runs, partial, causes)
    if causes.get("notes"):
        L += [""] + causes["notes"]
    L += ["", "## Flow functions", ""]
    p = plot_flow_functions(runs, outdir)
    if p:
        L += [f"![flow functions](flow-function/{p})", ""]
    for name, r in runs.items():
        L += level_table(name, r) + [""]
    shown = [n for n in CURVE_RUNS if n in runs]
    L += ["## Curves (seed 1 of each run, every level)", ""]
    if shown and all(runs[n]["parameters"].get("branching") for n in shown):
        L += ["Every run here branches its levels from one loading path (`branching`), so each "
              "level's confined.csv is that path up to its σ1: the path is drawn once (black), each "
              "level's unloading from its σ1 dashed in the level's colour from the dot where it leaves "
              "the path, and its unconfined compression dotted (Z and f_at panels) against the "
              "unconfined stage's own εa, which starts from 0 at the relaxed sample (so on those two "
              "panels the dotted curves share the εa axis with the confined ones only for "
              "compactness).", ""]
    for name in shown:
        p = plot_curves(name, runs[name], outdir)
        if p:
            L += [f"![curves {name}](flow-function/{p})", ""]
    L += ["## Rumpf plot", ""]
    p, fit = plot_rumpf({k: v for k, v in runs.items() if not v["_reduced"]} or runs, outdir)
    if p:
        L += [f"![rumpf](flow-function/{p})", "",
              f"Linear fit σu d²/f_atp = {fit[0]:.3g} (1 − ηc) Z {fit[1]:+.3g}, R² = "
              f"{fit[2]:.3f} over every level and seed of the "
              f"{'paper-size' if any(not v['_reduced'] for v in runs.values()) else 'reduced'}"
              " runs (paper Fig. 21: one line for all adhesion parameters).", ""]
    L += ["## Fig. 22: the friction limit", ""]
    p = plot_fig22(runs, outdir)
    L += [f"![fig22](flow-function/{p})", ""] if p else ["Fig. 22 cases not run.", ""]
    L += ["## Fill porosity against adhesion", ""]
    p = plot_fill_scan(runs, partial, outdir)
    if p:
        L += [f"![fill porosity](flow-function/{p})", "",
              "One series per (k2, sample size), the runs of each named in its legend entry; "
              "filled squares: paper size (2 200 particles), open circles: the reduced stand-in "
              "(300); a line joins a series' points where it has more than one |f0|. Only the "
              "reduced k2 = 10 kN/m series has the k2 of the paper's Fig. 16; the others are "
              "runs of other studies (every point here has kadh = 0), shown for their fill.", ""]
    L += ["## σu against Δt and consolidation speed", ""]
    rows = dt_study(runs, partial)
    if rows:
        p, ref = plot_dt_front(rows, outdir)
        L += [f"![dt front](flow-function/{p})", "",
              "| point | Δt (s) | Δt / √(m/k2) | consolidation speed (mm/s) | task-s per seed "
              "| σ1 (kPa) | σu mean ± sd (Pa) | ηc mean ± sd |", "|---|---|---|---|---|---|---|---|"]
        for r in rows:
            for s1, v in sorted(r["levels"].items()):
                su, ec = v["sigma_u"], v["porosity_c"]
                L.append(f"| {r['name']} | {r['dt']:.3g} | {r['dt_units']:.3g} "
                         f"| {r['speed'] * 1e3:g} | {fmt(r['cpu_per_seed'], 4)} | {kpa(s1)} "
                         f"| {fmt(mean(su), 4)} ± {fmt(su['sd'], 2)} "
                         f"(per seed {', '.join(f'{x:.0f}' for x in su['per_seed'] if x)}) "
                         f"| {fmt(mean(ec), 4)} ± {fmt(ec['sd'], 2)} |")
        L += ["", f"Error = |mean over seeds − mean of the reference point ({ref['name']})| / "
              "reference; the grey band is the reference point's seed scatter (sd/mean); error "
              "bars are each point's own sd. Cost on the plot = sphere-steps per seed (independent of "
              "the load; on a quiet core the kernel does ~5e6 per second); the table's "
              "task-seconds per seed = the tasks' wall seconds "
              "(each task one process, one thread) summed and divided by the seeds, on the "
              "loaded machine."]
        if causes.get("dt"):
            L += [""] + causes["dt"]
    else:
        L += ["Δt study not run."]
    L.append("")
    with open(a.out + ".tmp", "w") as f:
        f.write("\n".join(L))
    os.replace(a.out + ".tmp", a.out)
    print(f"flow-function report: {a.out} ({len(runs)} runs)")


if __name__ == "__main__":
    main()
