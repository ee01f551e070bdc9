"""The PNG plots of reports/flow-function.md (matplotlib, Agg): each plot_* draws what
report_load gives and returns the file name written into outdir (None when there is nothing
to draw)."""
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from report_load import (fill_scan, flow, kpa, label, level_dir, linear_fit, mean,  # noqa: E402
                         read_csv, rumpf_points)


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


def plot_rumpf(runs, outdir):
    """The Rumpf plot and its linear fit (None, None with fewer than 3 points)."""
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


def plot_fig22(runs, pairs, outdir):
    """σa–εa of the unconfined stage, eq13 (—) and total-normal (--), one panel per pair of the
    data's fig22_pairs that has a run."""
    have = [p for p in pairs if p["eq13"] in runs or p["total_normal"] in runs]
    if not have:
        return None
    fig, axs = plt.subplots(1, len(have), figsize=(6 * len(have), 4.2), squeeze=False)
    for ax, pair in zip(axs.flat, have):
        for name, ls in zip((pair["eq13"], pair["total_normal"]), ("-", "--")):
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
               title=pair["case"] + (" [reduced size]" if pair.get("reduced") else "")
               + ": eq13 (—) vs total-normal (--)")
        ax.set_ylim(bottom=0)
        ax.legend(fontsize=7)
    return savefig(fig, "fig22.png", outdir)


def plot_fill_scan(runs, partial, paper_eta, outdir):
    """ηf(0.3 kPa) against |f0|: one series per (k2, size), each with a legend entry naming its
    k2, its size and its runs (a line joins a series' points where it has two |f0| or more);
    paper_eta: the paper's no-adhesion fill porosity (%), a red dotted line."""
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
    ax.axhline(paper_eta, color="r", ls=":", label=f"paper, no adhesion: {paper_eta:g} %")
    ax.set(xlabel="|f0| (mN), kadh = 0", ylabel="fill porosity ηf at 0.3 kPa (%)",
           title=f"fill porosity against |f0|: {len(colours)} values of k2, "
                 f"{len({g[1] for g in groups})} sample size(s)\n(the paper's Fig. 16 is at k2 = 10 kN/m)")
    ax.legend(fontsize=6.5, loc="center right")
    return savefig(fig, "fill-porosity.png", outdir)


def log_ticks(ax, lo, hi):
    """Labelled x ticks at 1, 2 and 5 per decade between lo and hi (a log axis spanning about one
    decade otherwise shows one or two labels)."""
    from matplotlib.ticker import FixedLocator, NullLocator
    t = [m * 10.0 ** e for e in range(int(math.floor(math.log10(lo))), int(math.ceil(math.log10(hi))) + 1)
         for m in (1, 2, 5) if lo <= m * 10.0 ** e <= hi]
    ax.xaxis.set_major_locator(FixedLocator(t))
    ax.xaxis.set_minor_locator(NullLocator())
    ax.set_xticklabels([f"{x:.0e}".replace("e+0", "e") for x in t])


def plot_dt_front(rows, reference, outdir):
    """Error against the reference point (the data's dt_reference, else the smallest Δt run) per
    level, σu and ηc, against the cost."""
    ref = [r for r in rows if r["name"] == reference] or \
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
