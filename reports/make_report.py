#!/usr/bin/env python3
"""Turns `demkit report` output (OUT/summary.json and OUT/data/*.csv) into OUT/report.md with
PNG plots: force-overlap loops of the single-contact cases over their oracle curves, achieved
restitution against e for both limit_force settings, and the dt convergence of every
time-stepped case. Run with Debian's /usr/bin/python3 (matplotlib, numpy)."""
import csv
import json
import math
import os
import platform
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_loop(path):
    ref, orc = ([], []), ([], [])
    with open(path) as f:
        for row in csv.DictReader(f):
            tgt = ref if row["source"] == "reference" else orc
            tgt[0].append(float(row["x"]))
            tgt[1].append(float(row["y"]))
    return ref, orc


AXES = {
    "collision": ("overlap delta (um)", "normal force f_n (mN)", 1e6, 1e3),
    "capture": ("overlap delta (um)", "normal force f_n (mN)", 1e6, 1e3),
    "hertz_impact": ("overlap delta (um)", "normal force f_n (mN)", 1e6, 1e3),
    "path": ("overlap delta (um)", "hysteretic force f_hys (mN)", 1e6, 1e3),
    "tangential": ("tangential displacement (um)", "|f_t| (mN)", 1e6, 1e3),
    "rolling": ("time (ms)", "spin (rad/s)", 1e3, 1.0),
}


def plot_loops(out, cases):
    shown = [c for c in cases if c["kind"] != "capture"]
    cols = 4
    per_page = 16
    pages = []
    for p in range(0, len(shown), per_page):
        chunk = shown[p:p + per_page]
        rows = math.ceil(len(chunk) / cols)
        fig, axs = plt.subplots(rows, cols, figsize=(4 * cols, 3.2 * rows), squeeze=False)
        for ax in axs.flat:
            ax.axis("off")
        for ax, c in zip(axs.flat, chunk):
            ax.axis("on")
            (rx, ry), (ox, oy) = read_loop(os.path.join(out, c["loop_csv"]))
            xl, yl, sx, sy = AXES[c["kind"]]
            ax.plot([x * sx for x in ox], [y * sy for y in oy], "-", color="0.6", lw=3, label="oracle")
            ax.plot([x * sx for x in rx], [y * sy for y in ry], "-", color="C3", lw=0.9, label="reference")
            ax.set_title(c["id"].split("/")[1], fontsize=8)
            ax.set_xlabel(xl, fontsize=7)
            ax.set_ylabel(yl, fontsize=7)
            ax.tick_params(labelsize=6)
            ax.axhline(0, color="k", lw=0.3)
        axs.flat[0].legend(fontsize=7)
        fig.tight_layout()
        name = f"loops-{len(pages) + 1}.png"
        fig.savefig(os.path.join(out, name), dpi=80)
        plt.close(fig)
        pages.append(name)
    return pages


def plot_restitution(out, rows):
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for k2, style in ((1000.0, "-"), (3500.0, "--")):
        for lf, color in ((False, "C0"), (True, "C1")):
            sel = [r for r in rows if r["k2"] == k2 and r["limit_force"] == lf]
            es = [r["e"] for r in sel]
            ax.plot(es, [r["oracle"] for r in sel], style, color=color,
                    label=f"oracle k2/k1 = {k2 / 1000:g}, limit_force = {str(lf).lower()}")
            ax.plot(es, [r["reference"] for r in sel], "o", color=color, ms=3)
    ax.plot([], [], "o", color="0.3", ms=3, label="reference solver (dots, in each line's colour)")
    ax.plot([0, 1], [0, 1], ":", color="0.5", lw=0.8, label="restitution = e")
    ax.set_xlabel("restitution parameter e")
    ax.set_ylabel("achieved restitution")
    ax.set_title("k1 = 1 kN/m, f0 = kadh = 0, v0 = 0.1 m/s (dots: reference, dt = 0.01 sqrt(m*/k2))", fontsize=8)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "restitution-vs-e.png"), dpi=90)
    plt.close(fig)


def plot_convergence(out, cases, quantity):
    """|reference - oracle| of one quantity against the dt factor, one line per case, each named in
    the legend (beside the axes: 10 colours x 3 line styles tell up to 30 cases apart)."""
    fig, ax = plt.subplots(figsize=(10, 5))
    styles = ["-", "--", ":"]
    n = 0
    for c in cases:
        conv = c.get("convergence")
        if not conv:
            continue
        pts = [(p["dt_factor"], p["abs_error"].get(quantity)) for p in conv]
        pts = [(f, e) for f, e in pts if e is not None and e > 0]
        if len(pts) < 2:
            continue
        ax.loglog([p[0] for p in pts], [p[1] for p in pts], marker="o", ms=3, lw=0.9,
                  color=f"C{n % 10}", ls=styles[(n // 10) % 3], label=c["id"].split("/")[-1])
        n += 1
    ax.loglog([0.01, 0.3], [1e-5, 1e-5 * 900], "k--", lw=2, zorder=5, label="slope of order 2")
    facs = sorted({p["dt_factor"] for c in cases for p in c.get("convergence") or []})
    if facs:
        ax.set_xticks(facs, [f"{f:g}" for f in facs])
        ax.xaxis.set_minor_locator(plt.NullLocator())
    ax.set_xlabel("dt / sqrt(m*/k2_eff)")
    ax.set_ylabel(f"|reference - oracle| of {quantity}")
    ax.set_title(f"{quantity}: {n} time-stepped cases, one line each", fontsize=9)
    ax.legend(fontsize=5.5, loc="upper left", bbox_to_anchor=(1.01, 1.0), ncol=1 + (n + 1) // 36,
              borderaxespad=0)
    fig.tight_layout()
    name = f"convergence-{quantity}.png"
    fig.savefig(os.path.join(out, name), dpi=90)
    plt.close(fig)
    return name


def fmt(x):
    if isinstance(x, bool) or x is None:
        return str(x).lower()
    if isinstance(x, float):
        return f"{x:.6g}"
    return str(x)


def main(out):
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    cases = s["cases"]
    pages = plot_loops(out, cases)
    plot_restitution(out, s["restitution_vs_e"])
    conv_png = [plot_convergence(out, cases, q) for q in ("restitution", "max_overlap")]
    npass = sum(1 for c in cases if c["pass"])
    L = []
    L.append("# demkit verification report")
    L.append("")
    L.append(f"Generated by `./kit run` on {platform.node()} ({platform.machine()}, "
             f"{os.cpu_count()} cores). Every number below comes from that command.")
    L.append("")
    L.append(f"**Single-contact cases: {npass}/{len(cases)} pass** against their goldens "
             "(reference solver within the stated tolerance of the oracle, and the live oracle "
             "within 1e-9 of the golden).")
    L.append("")
    L.append("Variants: friction limit `eq13` unless a case says `total-normal`; viscous tension "
             "allowed unless a case says `limit-force` (SPEC §1). Each case file names its law.")
    L.append("")
    L.append("## Cases")
    L.append("")
    L.append("| case | kind | pass | quantity | reference | oracle | |error| | order (dt 0.03 to 0.01) |")
    L.append("|---|---|---|---|---|---|---|---|")
    main_q = {"collision": "restitution", "capture": "capture_velocity", "hertz_impact": "restitution",
              "path": "max_abs_error", "tangential": "slip_onset_displacement", "rolling": "time_to_rest"}
    for c in cases:
        q = main_q[c["kind"]]
        qs = c["quantities"]
        if q not in qs:
            q = "stuck" if "stuck" in qs else next(iter(qs))
        r, o = qs[q]["reference"], qs[q]["oracle"]
        err = abs(r - o) if isinstance(r, (int, float)) and isinstance(o, (int, float)) and not isinstance(r, bool) else None
        order = ""
        if c.get("convergence"):
            last = c["convergence"][-1].get("order_from_previous", {})
            if q in last:
                order = f"{last[q]:.2f}"
        L.append(f"| {c['id']} | {c['kind']} | {'yes' if c['pass'] else '**NO**'} | {q} | {fmt(r)} | {fmt(o)} | "
                 f"{fmt(err) if err is not None else ''} | {order} |")
    L.append("")
    L.append("## Error against time step")
    L.append("")
    L.append("dt = factor x sqrt(m*/k2_eff) (k2_eff = n k2 delta_e^(n-1); Hertz: 2 E* sqrt(R delta_max)). "
             "Restitution error per case and factor:")
    L.append("")
    facs = s["dt_factors"]
    L.append("| case | " + " | ".join(f"{f:g}" for f in facs) + " | order 0.03 to 0.01 |")
    L.append("|---|" + "---|" * (len(facs) + 1))
    for c in cases:
        if not c.get("convergence"):
            continue
        q = "restitution" if "restitution" in c["convergence"][0]["abs_error"] else (
            "capture_velocity" if "capture_velocity" in c["convergence"][0]["abs_error"] else "max_overlap")
        errs = [p["abs_error"].get(q) for p in c["convergence"]]
        order = c["convergence"][-1].get("order_from_previous", {}).get(q)
        L.append(f"| {c['id']} ({q}) | " + " | ".join(fmt(e) if e is not None else "" for e in errs) +
                 f" | {order:.2f} |" if order is not None else
                 f"| {c['id']} ({q}) | " + " | ".join(fmt(e) if e is not None else "" for e in errs) + " | |")
    L.append("")
    for p in conv_png:
        L.append(f"![{p}]({p})")
    L.append("")
    L.append("## Restitution against e, both limit_force settings")
    L.append("")
    L.append("![restitution](restitution-vs-e.png)")
    L.append("")
    L.append("| k2/k1 | e | limit_force | oracle | reference |")
    L.append("|---|---|---|---|---|")
    for r in s["restitution_vs_e"]:
        if round(r["e"] * 20) % 4 == 0 or r["e"] in (0.05, 0.4):
            L.append(f"| {r['k2'] / 1000:g} | {r['e']:g} | {str(r['limit_force']).lower()} | {r['oracle']:.6g} | {r['reference']:.6g} |")
    L.append("")
    scenes = s.get("scene_cases", [])
    if scenes:
        sp = sum(1 for c in scenes if c["pass"])
        L.append(f"## Multi-body cases through the full solver: {sp}/{len(scenes)} pass")
        L.append("")
        L.append("Each quantity against its truth (oracle, closed form, conservation law or seed "
                 "ensemble); the tolerance and its reason are in the case's golden.")
        L.append("")
        L.append("| case | pass | steps | seconds | quantities (reference / truth) |")
        L.append("|---|---|---|---|---|")
        for c in scenes:
            qs = []
            for k, v in list(c["quantities"].items())[:4]:
                qs.append(f"{k}: {fmt(v['reference'])} / {fmt(v['oracle'])}")
            L.append(f"| {c['id']} | {'yes' if c['pass'] else '**NO**'} | {c.get('steps', '')} | "
                     f"{fmt(c.get('seconds', ''))} | {'; '.join(qs)} |")
        L.append("")
    peer = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "cases", "peers", "liggghts", "report.md")
    if os.path.exists(peer):
        L.append("## A real external code: LIGGGHTS 3.8 edinburgh/stiffness")
        L.append("")
        L.append("Judged by `demkit verify` in ctest `peers:liggghts`; the full table with every "
                 "agreement and deviation and its cause: `cases/peers/liggghts/report.md` "
                 "(sources: FINDINGS.md).")
        L.append("")
        with open(peer) as f:
            for line in f:
                if line.startswith("**"):
                    L.append(line.rstrip())
                    L.append("")
                    break
    L.append("## Force-overlap loops (grey: oracle, red: reference)")
    L.append("")
    for p in pages:
        L.append(f"![{p}]({p})")
    L.append("")
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write("\n".join(L))
    print(f"wrote {os.path.join(out, 'report.md')} ({npass}/{len(cases)} pass)")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "out"))
