#!/usr/bin/python3
"""Writes reports/performance.md and its plots from the JSON that bench/performance.py's sections
left in DATA (peers.json, scaling.json, fronts.json, callgrind_counts.json, limit.json, run.json).

usage: report_performance.py DATA OUT.md

It runs nothing: every number comes from DATA's JSON. To re-render the committed report and its
plots (after a change to this script) from the committed data:
    /usr/bin/python3 bench/report_performance.py reports/performance reports/performance.md"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(data, name):
    p = os.path.join(data, name)
    return json.load(open(p)) if os.path.exists(p) else None


def fx(v, fmt="%.2f"):
    return fmt % v if v is not None else "n/a"


def section(lines):
    """A section of the report: its lines from its data, or "Not run." when the data file is
    missing."""
    def with_data(d, *args):
        return lines(d, *args) if d else ["Not run.", ""]
    return with_data


def figure(fig, out, rel, name, alt, layout=True):
    """Writes the plot to OUT/NAME.png (closing it) and returns the report's lines that show it.
    layout=False: the figure has laid itself out (e.g. kept room for a footnote)."""
    if layout:
        fig.tight_layout()
    fig.savefig(os.path.join(out, name + ".png"), dpi=110)
    plt.close(fig)
    return [f"![{alt}]({rel}/{name}.png)", ""]


def verdict(v, target, higher=True):
    if v is None:
        return "not measured"
    ok = v >= target if higher else v <= target
    return ("met" if ok else "**not met**")


@section
def peers_section(d, rel, out, load=None):
    L = []
    L.append(f"Shared settled bed ({d['spheres']} spheres, `{os.path.basename(d['scene'])}`), {d['steps']} steps, "
             f"Δt = {d['dt']} s, median of {d['repeat']} interleaved runs per row ({d['when']}).")
    L.append("")
    if load and "round_trip_ns_before" in load:
        after = load.get("round_trip_ns_after")
        L.append(f"Cross-core cache-line round trip (`bench_stream`) just before these runs "
                 f"{load['round_trip_ns_before']:.0f} ns, just after "
                 + (f"{after:.0f} ns" if after is not None else "not measured")
                 + ". On this project's VM it tells where the host has put the two vCPUs, which the two-thread "
                 "rows depend on: below about 200 ns (near) demkit's two threads have mostly given 1.8–1.9× one "
                 "thread, at 300–470 ns (far) 1.4–1.7×, while one thread and two independent processes run at the "
                 "same speed in both. Two samples do not show the whole run: two-thread runs minutes apart have "
                 "also scattered by ±7 % with the round trip near (reports/performance-notes.md).")
        L.append("")
    L.append("| code | law | cores | sphere-steps/s | per core | time (s) |")
    L.append("|---|---|---|---|---|---|")
    names = {"demkit": "demkit", "lammps": "LAMMPS gran/hooke/history", "liggghts": "LIGGGHTS 3.8"}
    lawn = {"hooke": "Hooke", "eskal": "EEPA ESKAL n = 1"}
    for r in d["rows"]:
        code = names[r["code"]]
        if r["code"] == "liggghts":
            code += " hooke/stiffness" if r["law"] == "hooke" else " edinburgh/stiffness"
        cores = "%d %s" % (r["cores"], "thread" + ("s" if r["cores"] > 1 else "") if r["code"] == "demkit" else "MPI rank" + ("s" if r["cores"] > 1 else ""))
        L.append(f"| {code} | {lawn[r['law']]} | {cores} | {r['sphere_steps_per_s']:.3g} | {r['per_core']:.3g} | {r['time_s']:.2f} |")
    for k, v in d.get("missing", {}).items():
        L.append(f"| {k} | — | — | missing: {v} | | |")
    L.append("")
    R = d["ratios"]
    L.append("| ratio (per core) | measured | target (issue 9) | |")
    L.append("|---|---|---|---|")
    rows = [("demkit / LAMMPS, Hooke, 1 core", R.get("demkit_over_lammps_hooke_1core"), 2.0, True),
            ("demkit / LAMMPS, Hooke, 2 cores", R.get("demkit_over_lammps_hooke_2core"), 2.0, True),
            ("demkit / LIGGGHTS, Hooke, 1 core", R.get("demkit_over_liggghts_hooke_1core"), None, True),
            ("demkit / LIGGGHTS, Hooke, 2 cores", R.get("demkit_over_liggghts_hooke_2core"), None, True),
            ("demkit / LIGGGHTS, EEPA, 1 core", R.get("demkit_over_liggghts_eskal_1core"), None, True),
            ("demkit / LIGGGHTS, EEPA, 2 cores", R.get("demkit_over_liggghts_eskal_2core"), None, True),
            ("demkit 2 threads / 1 thread, Hooke", R.get("demkit_hooke_2threads_over_1"), 1.8, True),
            ("demkit EEPA cost / Hooke cost, 1 thread", R.get("demkit_eskal_cost_over_hooke_1thread"), 1.2, False)]
    for name, v, t, hi in rows:
        L.append(f"| {name} | {fx(v)}× | {('≥ %g×' if hi else '≤ %g×') % t if t else '—'} | {verdict(v, t, hi) if t else ''} |")
    L.append("")
    # plot
    fig, ax = plt.subplots(figsize=(8, 3.6))
    labels = [("%s\n%s %dc" % (r["code"], r["law"], r["cores"])) for r in d["rows"]]
    colors = ["tab:blue" if r["code"] == "demkit" else "tab:orange" if r["code"] == "lammps" else "tab:green" for r in d["rows"]]
    ax.bar(range(len(labels)), [r["per_core"] for r in d["rows"]], color=colors)
    ax.set_xticks(range(len(labels)), labels, fontsize=7)
    ax.set_ylabel("sphere-steps / s per core")
    ax.set_title("shared bed, same run (c: cores; demkit threads, the peers MPI ranks)", fontsize=9)
    from matplotlib.patches import Patch
    ax.legend(handles=[Patch(color=c, label=n) for c, n in (("tab:blue", "demkit"), ("tab:orange", "LAMMPS"),
                                                            ("tab:green", "LIGGGHTS 3.8"))
                       if any(x == c for x in colors)], fontsize=7)
    L += figure(fig, out, rel, "peers", "peers")
    L.append("Set-up (bench/peers.py): every code reads the same CSV positions at rest and runs the same law on "
             "the pairs, the floor and the cylinder, Δt = 1e-6 s; the times are the stepping loop only (LAMMPS' and "
             "LIGGGHTS' `Loop time`, demkit's timer around its steps). LIGGGHTS' Hooke is `model hooke/stiffness "
             "tangential history` (kn, kt, relative damping γ = β/m*, per type pair with the walls as type 2): its "
             "plain `model hooke` derives kn from Young's modulus and a characteristic velocity, so k = 1000 N/m "
             "cannot be given. The EEPA comparison uses kt = k1 and |ft| ≤ μ|fn| in demkit because that is what "
             "`edinburgh/stiffness` does; LIGGGHTS' walls must use the pair model, so they run edinburgh/stiffness "
             "with k2 = k1 and f0 = 0 (the linear law demkit's walls run). Two cores: demkit with 2 OpenMP threads, "
             "the peers with `mpirun -np 2` (Debian's Open MPI 4.1.4, which both Debian packages link).")
    L.append("")
    return L


def peers_ir_section(d, peers):
    if not d or not d.get("rows"):
        return []
    L = [f"Instructions per sphere-step of the same runs' stepping loops, one core, {d['steps']} steps from rest "
         "(callgrind; LAMMPS and LIGGGHTS counted inside `Verlet::run` only, demkit inside perf_counts' toggles "
         "around its steps; independent of the machine's load):", "",
         "| code | law | instructions / sphere-step |", "|---|---|---|"]
    names = {"demkit": "demkit", "lammps": "LAMMPS gran/hooke/history", "liggghts": "LIGGGHTS 3.8"}
    for r in d["rows"]:
        L.append(f"| {names[r['code']]} | {'Hooke' if r['law'] == 'hooke' else 'EEPA ESKAL n = 1'} | {r['per_sphere_step']:.0f} |")
    for k, v in d.get("missing", {}).items():
        L.append(f"| {k} | — | missing: {v} |")
    L.append("")
    return L


@section
def scaling_section(d, rel, out):
    L = ["| spheres | threads | steps | ns / sphere-step | 2 threads / 1 | peak RSS (MB) | RSS / sphere (B) | contacts / sphere | neighbour builds |",
         "|---|---|---|---|---|---|---|---|---|"]
    sp = d.get("speedup_2_over_1", {})
    for r in d["rows"]:
        s2 = fx(sp.get(str(r["spheres"]))) + "×" if r["threads"] == 2 else ""
        L.append(f"| {r['spheres']} | {r['threads']} | {r['steps']} | {r['ns_per_sphere_step']:.1f} | {s2} | "
                 f"{r['peak_rss_bytes'] / 1e6:.1f} | {r['rss_per_sphere']:.0f} | {r['contacts_per_sphere']:.2f} | {r['neighbor_builds']} |")
    L.append("")
    if "rss_slope_bytes_per_sphere" in d:
        L.append(f"Memory per sphere (slope of peak RSS between the two largest beds, 1 thread): "
                 f"**{d['rss_slope_bytes_per_sphere']:.0f} B**. Time per sphere-step, largest bed over smallest: "
                 f"{d['time_ratio_largest_over_smallest_per_sphere_step']:.2f} (1.0 = exactly O(N)).")
        L.append("")
    fills = {r["spheres"]: r["fill"] for r in d["rows"]}
    L.append("Beds (made once by `build/bench/bench_fill bench/scenes/rain-<N>.json`, cached in "
             "`build/bench-beds/`): " + "; ".join(
                 f"{n}: {f['steps']} steps of Δt = {f['dt']:.3g} s, {f['seconds']:.0f} s wall, top at z = {1e3 * f['max_z']:.1f} mm, "
                 f"KE left {f['kinetic_energy']:.2g} J" for n, f in sorted(fills.items())) + ".")
    L.append("")
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9.5, 3.6))
    rss = []
    for t, m in ((1, "o-"), (2, "s--")):
        rs = sorted((r for r in d["rows"] if r["threads"] == t), key=lambda r: r["spheres"])
        a1.plot([r["spheres"] for r in rs], [r["ns_per_sphere_step"] for r in rs], m,
                label=f"{t} thread{'s' if t > 1 else ''}")
        a2.plot([r["spheres"] for r in rs], [r["rss_per_sphere"] for r in rs], m,
                label=f"{t} thread{'s' if t > 1 else ''}")
        rss += [r["rss_per_sphere"] for r in rs]
    if "rss_slope_bytes_per_sphere" in d:
        a2.axhline(d["rss_slope_bytes_per_sphere"], color="0.5", ls=":", lw=1,
                   label=f"slope between the two largest beds: {d['rss_slope_bytes_per_sphere']:.0f} B")
        rss.append(d["rss_slope_bytes_per_sphere"])
    spheres = sorted({r["spheres"] for r in d["rows"]})
    for ax in (a1, a2):
        ax.set_xscale("log")
        ax.set_xticks(spheres, ["%g" % n for n in spheres])
        ax.xaxis.set_minor_locator(plt.NullLocator())
        ax.set_xlabel("spheres N")
        ax.legend(fontsize=8)
    a1.set_ylabel("ns per sphere-step")
    a1.set_ylim(bottom=0)
    a2.set_ylabel("peak RSS / N (bytes)")
    a2.set_yscale("log")
    if rss:
        lo, hi = min(rss) / 1.3, max(rss) * 1.3
        a2.set_ylim(lo, hi)
        log_ticks(a2.yaxis, lo, hi)
    a1.set_title("time per sphere-step (flat = O(N))", fontsize=9)
    a2.set_title("memory per sphere: peak RSS / N (fixed costs weigh on small N)", fontsize=9)
    return L + figure(fig, out, rel, "scaling", "scaling")


def pareto(pts):
    """The points no other point beats on both cost and error (sorted by cost): the front."""
    front, best = [], float("inf")
    for p in sorted(pts, key=lambda p: (p[0], p[1])):
        if p[1] < best:
            front.append(p)
            best = p[1]
    return front


def log_ticks(axis, lo, hi):
    """Labelled ticks at 1, 2 and 5 per decade between lo and hi on a log axis."""
    from matplotlib.ticker import FixedLocator, NullLocator
    t = [m * 10.0 ** e for e in range(int(math.floor(math.log10(lo))), int(math.ceil(math.log10(hi))) + 1)
         for m in (1, 2, 5) if lo <= m * 10.0 ** e <= hi]
    axis.set_major_locator(FixedLocator(t))
    axis.set_minor_locator(NullLocator())
    axis.set_ticklabels(["%g" % x for x in t])


FRONT_CODES = (("demkit", "tab:blue", "demkit's cost: ns per collision of its reference/single two-body driver"),
               ("liggghts", "tab:green", "LIGGGHTS' cost: whole code, loop time of 1000 pairs / 1000 (ns)"))
QUANTITIES = (("err_restitution", "restitution", "o", "-"), ("err_max_force", "peak force", "^", "--"))


def fronts_figure(d):
    """Per law: errors of both codes at the same dt (left), then each code's error against its own
    cost with its Pareto front (non-dominated points joined, the others as open markers), each run's
    dt factor on the top axis. The two codes' costs measure different things (a two-body driver, a
    whole code), so they get separate panels and are not drawn on one axis."""
    f0 = d["default_dt_factor"]
    laws = list(d["collisions"])
    fig, axes = plt.subplots(len(laws), 3, figsize=(15, 4.2 * len(laws)), squeeze=False)
    for i, law in enumerate(laws):
        rows = d["collisions"][law]["rows"]
        ax = axes[i][0]
        fs = sorted({r["dt_factor"] for r in rows})
        for code, color, _ in FRONT_CODES:
            for key, name, mk, ls in QUANTITIES:
                pts = sorted((r["dt_factor"], r[code][key]) for r in rows
                             if code in r and r[code].get(key) is not None)
                if pts:
                    ax.plot([p[0] for p in pts], [max(p[1], 1e-12) for p in pts], marker=mk, ls=ls,
                            color=color, ms=5, label=f"{code}, {name}")
        ax.axvline(f0, color="0.6", lw=0.8, ls=":", label=f"default f = {f0:g}")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xticks(fs, ["%g" % f for f in fs])
        ax.xaxis.set_minor_locator(plt.NullLocator())
        ax.set_xlabel("dt factor f (dt = f √(m/k2)), the same for both codes", fontsize=8)
        ax.set_ylabel("relative error against the oracle")
        ax.set_title(f"{law}: both codes' errors at the same dt", fontsize=9)
        ax.legend(fontsize=6.5)
        for j, (code, color, what) in enumerate(FRONT_CODES):
            ax = axes[i][1 + j]
            runs = {}
            for key, name, mk, ls in QUANTITIES:
                pts = [(r[code]["ns_per_collision"], max(r[code][key], 1e-12), r["dt_factor"]) for r in rows
                       if code in r and r[code].get(key) is not None and r[code].get("ns_per_collision")]
                if not pts:
                    continue
                runs.update({p[0]: p[2] for p in pts})
                front = pareto(pts)
                ax.plot([p[0] for p in front], [p[1] for p in front], marker=mk, ls=ls, color=color,
                        ms=6, label=f"{name}: front")
                rest = [p for p in pts if p not in front]
                if rest:
                    ax.plot([p[0] for p in rest], [p[1] for p in rest], marker=mk, color=color, mfc="none",
                            ms=6, ls="none", label=f"{name}: beaten")
                for x, y, f in pts:
                    if abs(f - f0) < 1e-12:
                        ax.plot([x], [y], "*", color=color if (x, y, f) in front else "white", ms=14,
                                mec="k", zorder=5)
            ax.set_xscale("log")
            ax.set_yscale("log")
            if runs:
                lo, hi = min(runs) / 1.25, max(runs) * 1.25
                ax.set_xlim(lo, hi)
                log_ticks(ax.xaxis, lo, hi)
                top = ax.secondary_xaxis("top")
                top.set_xticks(sorted(runs), ["%g" % runs[x] for x in sorted(runs)], fontsize=7)
                top.xaxis.set_minor_locator(plt.NullLocator())
                top.set_xlabel("dt factor f of each run", fontsize=7)
            ax.set_xlabel(what, fontsize=8)
            ax.set_ylabel("relative error against the oracle")
            ax.set_title(f"{law}: {code} error against its own cost (★ default f)", fontsize=9)
            ax.legend(fontsize=6.5)
    fig.text(0.5, 0.003, "front: the runs no other run of the same code beats on both cost and error, "
             "joined; beaten runs are open markers (filled ★: the default on the front, white ★: "
             "beaten). The two codes' costs are of different things and are not compared.",
             ha="center", va="bottom", fontsize=8)
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    return fig


@section
def fronts_section(d, rel, out):
    L = []
    f0 = d["default_dt_factor"]
    L.append(f"Single head-on collisions (two spheres d = 1 mm, ρ = 1e4 kg/m³), dt = f √(m/k2) with the kit's default "
             f"f = {f0} marked (★); truth: `demkit oracle collision`. demkit: the reference two-body driver "
             "(reference/single, event-corrected velocity Verlet), cost = ns per collision of that driver. "
             f"LIGGGHTS ({d['liggghts']}): edinburgh/stiffness at the same dt, errors from a traced two-sphere run, cost = "
             "loop time of 1000 separated pairs colliding at once (no dumps) / 1000. The two costs are of "
             "different things — a driver that integrates one pair and nothing else, against a whole code "
             "stepping 1000 pairs through its neighbour lists, fixes and bookkeeping — so the plot does not put "
             "them on one axis: its left panels compare the two codes' errors at the same dt, the other two show "
             "each code's error against its own cost, with its front (the runs no cheaper run of the same code "
             "beats in error, joined; the others as open markers).")
    L.append("")
    for law, c in d["collisions"].items():
        t = c["truth"]
        L.append(f"**{law}** (v0 = {c['v0']} m/s; oracle restitution {t['restitution']:.6g}, peak force {t['max_force']:.6g} N)")
        L.append("")
        L.append("| f | dt (s) | demkit steps | demkit e err | demkit F err | demkit ns | LIGGGHTS e err | LIGGGHTS F err | LIGGGHTS ns |")
        L.append("|---|---|---|---|---|---|---|---|---|")
        for r in c["rows"]:
            dk, lg = r["demkit"], r.get("liggghts", {})
            mark = " ★" if abs(r["dt_factor"] - f0) < 1e-12 else ""
            L.append(f"| {r['dt_factor']:g}{mark} | {r['dt']:.3g} | {dk['steps']} | {fx(dk['err_restitution'], '%.2e')} | "
                     f"{fx(dk['err_max_force'], '%.2e')} | {dk['ns_per_collision']:.0f} | {fx(lg.get('err_restitution'), '%.2e')} | "
                     f"{fx(lg.get('err_max_force'), '%.2e')} | {fx(lg.get('ns_per_collision'), '%.0f')} |")
        L.append("")
    fig = fronts_figure(d)
    L += figure(fig, out, rel, "fronts_collision", "collision fronts", layout=False)
    if d.get("bed_features"):
        L.append("Cost of each law feature on the bed (`build/bench/bench_solver`, Google Benchmark; the shared bed for the "
                 "sphere variants, 1 000 paired-particle clumps for the clump variant; default = the throughput scene, "
                 "spheres + tangential):")
        L.append("")
        L.append("| variant | kernel | ns / sphere-step | contacts / sphere |")
        L.append("|---|---|---|---|")
        for r in d["bed_features"]:
            L.append(f"| {r['variant']}{' (default)' if r['default'] else ''} | {r['label']} | {r['ns_per_sphere_step']:.1f} | "
                     f"{fx(r.get('contacts_per_sphere'))} |")
        L.append("")
        fig, ax = plt.subplots(figsize=(8, 3.2))
        rs = d["bed_features"]
        other = [r["variant"].startswith("clumps") for r in rs]
        ax.barh(range(len(rs)), [r["ns_per_sphere_step"] for r in rs],
                color=["tab:red" if r["default"] else "white" if o else "tab:blue" for r, o in zip(rs, other)],
                edgecolor=["tab:blue" if o else "none" for o in other], hatch=["//" if o else "" for o in other])
        ax.set_yticks(range(len(rs)), [r["variant"] + (" (other scene)" if o else "") for r, o in zip(rs, other)],
                      fontsize=7)
        ax.invert_yaxis()
        ax.set_xlabel("ns per sphere-step (1 thread)")
        ax.set_title("cost of each law feature on the bed (red: the default; hatched: another scene)",
                     fontsize=9)
        L += figure(fig, out, rel, "fronts_bed", "bed features")
        L.append("The clump variant is a different scene (bench_solver's 1 000 paired particles after 3 000 steps, "
                 "contacts as listed), so its cost per sphere-step is not a feature cost on the same packing.")
        L.append("")
    return L


@section
def perf_section(d, status):
    L = [f"`ctest -L perf` (bench/perf_check.py): callgrind instructions inside each workload's measured region "
         f"against `bench/baselines/callgrind.json` (fails above +3 %). This run: **{status or '?'}**. "
         f"Tools: {d.get('compiler', '?')}; {d.get('valgrind', '?')}.", "",
         "| workload | baseline Ir | this run Ir | change |", "|---|---|---|---|"]
    for n, v in sorted(d["counts"].items()):
        b = d["baseline"].get(n)
        ch = "%+.2f %%" % (100 * (v / b - 1)) if b else "new"
        L.append(f"| {n} | {b if b else '—'} | {v} | {ch} |")
    L.append("")
    return L


def limit_section(d, peers):
    if not d or "counted" not in d:
        return ["Not run." if not d else "Not counted: %s" % d.get("error"), ""]
    c, m, a = d["counted"], d["machine"], d["achieved"]
    L = [f"Workload `{d['workload']}` (200 steps of the shared bed, Hooke, 1 thread: the whole step; the pair "
         f"kernel is most of it). Counted per sphere-step from the executed machine code (callgrind "
         f"`--dump-instr=yes --cache-sim=yes` × objdump; cache simulation {c['cache_config']}, the VM exposes no cache "
         f"sizes so Zen 5's nominal ones are used):", "",
         "| per sphere-step | value |", "|---|---|",
         f"| instructions | {c['instructions_per_sphere_step']:.0f} |",
         f"| floating-point operations | {c['flops_per_sphere_step']:.0f} (in {c['fp_arith_instructions_per_sphere_step']:.0f} FP arithmetic instructions) |",
         f"| bytes loaded + stored (L1 traffic) | {c['bytes_loaded_per_sphere_step']:.0f} + {c['bytes_stored_per_sphere_step']:.0f} |",
         f"| data accesses | {c['data_accesses_per_sphere_step']:.0f} |",
         f"| bytes from beyond L1 (D1 misses × 64 B) | {c['d1_miss_bytes_per_sphere_step']:.0f} |",
         f"| bytes from DRAM (LL misses × 64 B) | {c['ll_miss_bytes_per_sphere_step']:.2f} |",
         f"| compulsory bytes from the data layout | {d['compulsory_bytes_per_sphere_step']:.0f} "
         f"({d['layout']['listed_pairs_per_sphere']:.1f} listed and {d['layout']['touching_pairs_per_sphere']:.2f} touching pairs per sphere) |",
         ] + ([f"| cachegrind cross-check (60 − 20 steps, whole process): instructions / data accesses / bytes beyond L1 | "
               f"{d['cachegrind']['instructions_per_sphere_step']:.0f} / {d['cachegrind']['data_accesses_per_sphere_step']:.0f} / "
               f"{d['cachegrind']['d1_miss_bytes_per_sphere_step']:.0f} |"] if d.get("cachegrind") else []) + [
         "", f"Machine (`build/bench/bench_stream`, same run): triad {m['triad_GBps']['1']:.1f} GB/s on 1 thread, "
         f"{m['triad_GBps']['2']:.1f} GB/s on 2; floating-point peak of the portable (SSE2) build "
         f"{m['peak_GFlops']['1']:.1f} GFlop/s on 1 thread, {m['peak_GFlops']['2']:.1f} on 2"
         + (f"; a cache line's round trip between the two threads {m['round_trip_ns']:.0f} ns (what a two-thread "
            "step pays, in part overlapped, for each line the other thread wrote last)" if "round_trip_ns" in m else "")
         + ".", "",
         f"At the measured {d['sphere_steps_per_s']:.3g} sphere-steps/s (1 thread, same run): "
         f"{a['GFlops']:.2f} GFlop/s = **{100 * a['fraction_of_peak_flops']:.0f} % of the FP peak**; DRAM traffic "
         f"{a['dram_GBps']:.3f} GB/s = **{100 * a['fraction_of_triad_dram']:.1f} % of the triad bandwidth** (the bed's working "
         f"set stays in the caches); traffic from beyond L1 {a['beyond_l1_GBps']:.2f} GB/s; L1 load/store traffic "
         f"{a['l1_traffic_GBps']:.1f} GB/s. "
         + ("The step is bound neither by DRAM bandwidth nor by arithmetic: it executes "
            f"{c['instructions_per_sphere_step']:.0f} instructions for {c['flops_per_sphere_step']:.0f} flops "
            f"({c['flops_per_sphere_step'] / c['instructions_per_sphere_step']:.2f} flops per instruction) and moves "
            f"{(c['bytes_loaded_per_sphere_step'] + c['bytes_stored_per_sphere_step']) / d['compulsory_bytes_per_sphere_step']:.1f}× "
            "the compulsory bytes through L1, so its cost is instruction count, dependent indexed loads of each "
            "pair's two spheres and branches. Caveats: the peak is that of `bench_stream`'s SSE2 loop, while "
            "the batched pair and wall kernels pick AVX-512 at run time on this CPU (8 lanes: up to 4× that "
            "peak), and the counts are of the AVX2 path, which callgrind runs because valgrind hides AVX-512; "
            "so the fraction of the peak the AVX-512 step reaches is lower than the figure above."
            if a["fraction_of_peak_flops"] < 0.5 and a["fraction_of_triad_dram"] < 0.5 else
            "The step is close to a machine limit (see the fractions above)."), ""]
    return L


def main():
    data, md = sys.argv[1], sys.argv[2]
    rel = os.path.relpath(data, os.path.dirname(os.path.abspath(md)))
    run = load(data, "run.json") or {}
    peers, scal, fronts = load(data, "peers.json"), load(data, "scaling.json"), load(data, "fronts.json")
    perf, lim = load(data, "callgrind_counts.json"), load(data, "limit.json")
    m = run.get("machine", {})
    L = ["# demkit performance report", "",
         "Written by `./kit bench` (bench/performance.py → bench/report_performance.py); every number below comes "
         "from the one run described here. Data: `%s/*.json`." % rel, "",
         f"- **Run**: {run.get('started', '?')} → {run.get('finished', '?')} ({run.get('seconds', 0) / 60:.0f} min), commit "
         f"`{run.get('commit', '?')}`{' — **quick mode: short runs, machinery check only**' if run.get('quick') else ''}.",
         f"- **Machine**: {m.get('node', '?')}, {m.get('cpu', '?')}, {m.get('cpus', '?')} CPUs, "
         f"{m.get('memory_GB', 0):.0f} GB, virtualisation {m.get('virtualisation', '?')}, Debian {m.get('os', '?')}, "
         f"Linux {m.get('kernel', '?')}, {m.get('compiler', '?')} (Release, portable flags).",
         "- **Conditions**: load average (1 min) before → after each section: " + "; ".join(
             f"{s} {v['load_before'][0]:.1f} → {v['load_after'][0]:.1f} ({v['seconds']:.0f} s)" for s, v in run.get("load", {}).items())
         + ". A load above 2 on this 2-CPU machine means other processes shared it: wall-clock rows are then "
           "lower bounds of the code's speed and ratios between codes run interleaved are the meaningful numbers; "
           "instruction counts (perf, limit) do not depend on load.",
         "- **Sections**: " + ", ".join(f"{k} {v}" for k, v in run.get("status", {}).items())
         + "".join(f"; rerun {', '.join(r['sections'])} at {r['started']} (commit `{r['commit']}`)" for r in run.get("reruns", [])),
         f"- **Run lengths**: peers {run.get('peer_steps', '?')} steps × {run.get('repeat', '?')} repeat(s); scaling "
         f"{run.get('scaling_sphere_steps', '?')} sphere-steps per row (at least 100 steps).", ""]
    loads = [v["load_before"][0] for v in run.get("load", {}).values()] + [v["load_after"][0] for v in run.get("load", {}).values()]
    if loads and max(loads) > 4:
        L += [f"> **This run was taken on a heavily shared machine (load average up to {max(loads):.0f} on 2 CPUs).** Its "
              "wall-clock numbers, and even the ratios of codes run interleaved with one repeat, are samples of the "
              "machine's contention, not of the codes: they are recorded, not evidence for or against the targets. The "
              "instruction counts (peers_ir, perf, limit) are exact and load-independent. Rerun `./kit bench` on an "
              "idle machine for wall-clock conclusions.", ""]
    L += ["## 1. Peers side by side (item 3)", ""] + peers_section(peers, rel, data, run.get("load", {}).get("peers")) + \
        peers_ir_section(load(data, "peers_callgrind.json"), peers)
    L += ["## 2. Scaling (item 4)", ""] + scaling_section(scal, rel, data)
    L += ["## 3. Speed against error (item 5)", ""] + fronts_section(fronts, rel, data)
    L += ["## 4. Instruction-count regression tracking (item 6)", ""] + perf_section(perf, run.get("status", {}).get("perf_verdict"))
    L += ["Accept a new baseline (prints the diff, then writes the file): `./kit bench --accept-baseline`.", ""]
    L += ["## 5. The limit (item 7)", ""] + limit_section(lim, peers)
    notes = os.path.join(os.path.dirname(os.path.abspath(md)), "performance-notes.md")
    if os.path.exists(notes):
        # hand-written performance notes of other work (e.g. issue 11's uniaxial race), kept by
        # every regeneration of this file
        text = open(notes).read().strip().splitlines()
        if text and text[0].startswith("# "):
            text = text[1:]
        L += ["## Appendix: hand-written performance notes (`reports/performance-notes.md`, not generated)", ""]
        L += [("#" + l if l.startswith("## ") else l) for l in text] + [""]
    tmp = md + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(L) + "\n")
    os.replace(tmp, md)
    print("wrote " + md)


if __name__ == "__main__":
    main()
