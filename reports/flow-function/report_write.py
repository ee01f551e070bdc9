"""The text of reports/flow-function.md: the tables and paragraphs from what report_load reads,
the plots drawn by report_plot in the report's order (write_report)."""
import math
import os

from report_load import (TOP, comparison, cpu_seconds, dt_study, fill_scan, fmt, kpa, label,
                         machine, mean, paper_number, pick)
from report_plot import (plot_curves, plot_dt_front, plot_fig22, plot_fill_scan,
                         plot_flow_functions, plot_rumpf)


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


def cmp_row(what, ours, paper, src, cause, tol):
    if ours is None or not math.isfinite(ours):
        return f"| {what} | not run | {paper} | – | {src} |"
    if isinstance(paper, (int, float)):
        diff = (ours - paper) / paper
        flag = f" **> {tol * 100:g} %**" if abs(diff) > tol else ""
        return (f"| {what} | {ours:.3g} | {paper:g} | {diff * 100:+.0f} %{flag} | {src}"
                f"{'; ' + cause if cause else ''} |")
    return f"| {what} | {ours:.3g} | {paper} | – | {src}{'; ' + cause if cause else ''} |"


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


def comparisons(runs, partial, data):
    """The paper side by side: one table row (or a few) per comparison of the data file, in its
    order; each compares with the paper's number (the figure's, named in the data) or claim."""
    tol = data["tolerance"]
    lines = [f"| quantity | this kit | paper | difference | run (and cause where > {tol * 100:g} %) |",
             "|---|---|---|---|---|"]
    for row in data.get("comparisons", []):
        lines += ROW_WRITERS[row["row"]](runs, partial, data, row, tol)
    return lines


def repeatability_rows(runs, partial, data, row, tol):
    pm, pc = paper_number(data, row, row["mean"]), paper_number(data, row, row["cov"])
    causes = row.get("causes", {})
    n, r = pick(runs, *row["runs"])
    if not r:
        return [f"| repeatability σu, COV | not run | {pm:g} {row['mean']['unit']}, {pc:g} "
                f"{row['cov']['unit']} | – | – |"]
    e = r["flow_function"][0]
    cov = e["sigma_u"].get("cov")
    return [cmp_row("repeatability: mean σu at 100 kPa (kPa)", mean(e["sigma_u"]) / 1e3, pm,
                    label(n, r), causes.get("mean", ""), tol),
            cmp_row("repeatability: COV of σu over 3 packings (%)",
                    cov * 100 if cov is not None else None, pc, label(n, r),
                    causes.get("cov", ""), tol)]


def fill_no_adhesion_rows(runs, partial, data, row, tol):
    paper = paper_number(data, row, row["paper"])
    causes = row.get("causes", {})
    lines = []
    for n in row["runs"]:
        r = runs.get(n)
        if not r and n in partial:
            p = partial[n]
            what = f"{n} [{'reduced' if p['reduced'] else 'paper'} size; stopped early]"
            lines.append(cmp_row("fill porosity without adhesion, ηf at 0.3 kPa (%)",
                                 p["eta_f_alt"] * 100, paper, what, causes.get(n, ""), tol))
            lines.append(cmp_row("fill porosity without adhesion, ηf at 0.5 kPa (%)",
                                 p["eta_f"] * 100, paper, what, "", tol))
        if r:
            lines.append(cmp_row("fill porosity without adhesion, ηf at 0.3 kPa (%)",
                                 mean(r["fill_porosity_0.3kPa"]) * 100, paper, label(n, r),
                                 causes.get(n, ""), tol))
            lines.append(cmp_row("fill porosity without adhesion, ηf at 0.5 kPa (%)",
                                 mean(r["fill_porosity"]) * 100, paper, label(n, r), "", tol))
    return lines


def fill_scan_rows(runs, partial, data, row, tol):
    claim = row["paper"]["text"].format(f"{paper_number(data, row, row['paper']):g}")
    rise_tol = row["rise_tolerance"]
    lines = []
    groups = sorted({(p[5], p[3]) for p in fill_scan(runs, partial)})
    for red, k2 in groups:
        scan = [p for p in fill_scan(runs, partial) if p[5] == red and p[3] == k2]
        if len({p[0] for p in scan}) < 2:
            continue
        etas = [p[1] for p in scan]
        rising = all(b2 >= b1 - rise_tol for b1, b2 in zip(etas, etas[1:]))
        size = "reduced" if red else "paper"
        cause = next((c["cause"] for c in row.get("causes", [])
                      if c["size"] == size and c["k2"] == k2), "")
        lines.append(f"| fill porosity ηf(0.3 kPa) rising with \\|f0\\| (Fig. 16), k2 = {k2 / 1e3:g} kN/m | "
                     + ", ".join(f"{p[1] * 100:.1f} % at {p[0] * 1e3:g} mN (k2 {p[3] / 1e3:g})"
                                 for p in scan)
                     + f": {'rises' if rising else 'does NOT rise monotonically'} | {claim} | – | "
                     f"{', '.join(p[4] for p in scan)} [{size} size]"
                     + (f"; {cause}" if cause else "") + " |")
    return lines


def ratio_rows(runs, partial, data, row, tol):
    n, r = pick(runs, *row["runs"])
    if not (r and len(r["flow_function"]) > 1):
        return []
    return [cmp_row(row["what"], r["sigma_u_ratio_last_first"], row["paper"]["text"], label(n, r),
                    row.get("cause", ""), tol)]


def fig22_rows(runs, partial, data, row, tol):
    lines = []
    for case in dict.fromkeys(p["case"] for p in data.get("fig22_pairs", [])):
        for pair in (p for p in data["fig22_pairs"] if p["case"] == case):
            a, b = runs.get(pair["eq13"]), runs.get(pair["total_normal"])
            if a and b:
                ra = mean(b["flow_function"][0]["sigma_u"]) / mean(a["flow_function"][0]["sigma_u"])
                red = pair.get("reduced")
                lines.append(cmp_row(f"Fig. 22 {case}: σu(total-normal)/σu(eq13)", ra,
                                     row["paper"]["text"],
                                     f"fig22-{case}-*{'-reduced' if red else ''}"
                                     + (" [reduced size]" if red else ""),
                                     row.get("cause", ""), tol))
                break
    return lines


ROW_WRITERS = {"repeatability": repeatability_rows, "fill_no_adhesion": fill_no_adhesion_rows,
               "fill_scan": fill_scan_rows, "ratio": ratio_rows, "fig22": fig22_rows}


def report_lines(runs, partial, data, runs_dir, outdir):
    """Every line of the report, in order; draws the plots into outdir on the way."""
    cpu, cores = machine()
    L = ["# Uniaxial flow function: results against the paper", "",
         "Generated by `reports/flow-function/make_report.py` (called by `./kit run`) from the "
         f"run outputs in `{os.path.relpath(runs_dir, TOP)}/` (each `result.json`, the CSV curves "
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
    L += partial_lines(partial)
    missing = [n for n in data["paper_size"] if n not in runs and n not in partial]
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
    L += comparisons(runs, partial, data)
    if data.get("notes"):
        L += [""] + data["notes"]
    L += ["", "## Flow functions", ""]
    p = plot_flow_functions(runs, outdir)
    if p:
        L += [f"![flow functions](flow-function/{p})", ""]
    for name, r in runs.items():
        L += level_table(name, r) + [""]
    shown = [n for n in data["curves"] if n in runs]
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
    p = plot_fig22(runs, data.get("fig22_pairs", []), outdir)
    L += [f"![fig22](flow-function/{p})", ""] if p else ["Fig. 22 cases not run.", ""]
    L += ["## Fill porosity against adhesion", ""]
    fill = comparison(data, "fill_no_adhesion")
    paper_eta = paper_number(data, fill[0], fill[0]["paper"]) if fill else float("nan")
    p = plot_fill_scan(runs, partial, paper_eta, outdir)
    if p:
        L += [f"![fill porosity](flow-function/{p})", "",
              "One series per (k2, sample size), the runs of each named in its legend entry; "
              "filled squares: paper size (2 200 particles), open circles: the reduced stand-in "
              "(300); a line joins a series' points where it has more than one |f0|. Only the "
              "reduced k2 = 10 kN/m series has the k2 of the paper's Fig. 16; the others are "
              "runs of other studies (every point here has kadh = 0), shown for their fill.", ""]
    L += ["## σu against Δt and consolidation speed", ""]
    rows = dt_study(runs, partial, data["dt_points"])
    if rows:
        p, ref = plot_dt_front(rows, data["dt_reference"], outdir)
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
        if data.get("dt_findings"):
            L += [""] + data["dt_findings"]
    else:
        L += ["Δt study not run."]
    L.append("")
    return L


def write_report(path, lines):
    """The report, atomically (a .tmp renamed into place)."""
    with open(path + ".tmp", "w") as f:
        f.write("\n".join(lines))
    os.replace(path + ".tmp", path)
