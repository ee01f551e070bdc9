#!/usr/bin/env python3
"""reports/paper.md: every figure of a study with the paper's claim, the kit's numbers, a plot in
the paper's axes, a verdict and its cost (issue 22 item 3), from what is committed.

    /usr/bin/python3 studies/paper_report.py [DATA [TABLES [RUNS [OUT.md]]]]
defaults: studies/paper/figures.json reports/paper/tables reports/paper/runs reports/paper.md;
plots go to OUT without .md + /figures/ (reports/paper/figures/). Run studies/tables.py first
(./kit study does: its last rule)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import study_lib  # noqa: E402
from report import checks, load, plot, write  # noqa: E402


def cpu_hours(d, names):
    rate = d["cost_model"]["sphere_steps_per_second"]
    est = {}
    for c in d["cases"]:
        if c["name"] in names:
            cj = study_lib.case_json(d, c)
            e = study_lib.cost(d, cj)
            est[c["name"]] = (e["path"] + sum(e["levels"])) * len(cj["seeds"]) / rate / 3600
    return est


def main():
    a = sys.argv[1:] + [None] * 4
    top = study_lib.TOP
    data = a[0] or os.path.join(top, "studies/paper/figures.json")
    tables = a[1] or os.path.join(top, "reports/paper/tables")
    runs = a[2] or os.path.join(top, "reports/paper/runs")
    out = a[3] or os.path.join(top, "reports/paper.md")
    d = study_lib.load(data)
    d["_file"] = os.path.relpath(os.path.abspath(data), top)
    index = load.index(tables)
    by_id = {f["id"]: f for f in d["figures"]}
    names = [c["name"] for c in d["cases"]]
    est = cpu_hours(d, names)
    measured = {n: load.meta(runs, n).get("cpu_seconds", 0) / 3600 for n in names}
    fig_dir = os.path.join(os.path.splitext(os.path.abspath(out))[0], "figures")
    sections, body = [], []
    for fi in index["figures"]:
        fig = dict(by_id[fi["id"]], missing=fi["missing"], table=fi["table"])
        rows = load.table(tables, fig)
        overall, vs = checks.figure(fig, rows)
        png = plot.figure(fig, rows, runs, fig_dir)
        rel = os.path.relpath(png, os.path.dirname(os.path.abspath(out))) if png else None
        run = [n for n in fig["cases"] if n not in fi["missing"]]
        cost = {"estimated": sum(est[n] for n in fig["cases"]),
                "measured": sum(measured[n] for n in run), "run": len(run)}
        sections.append((fig, overall))
        body += write.section(fig, rows, overall, vs, rel, cost)
    done = [n for n in names if os.path.exists(os.path.join(runs, n, "result.json"))]
    totals = {"cases": len(names), "run": len(done), "measured": sum(measured.values()),
              "estimated": sum(est.values()),
              "remaining": sum(est[n] for n in names if n not in done)}
    hosts = sorted({t.get("machine", "?") for n in done for t in load.meta(runs, n).get("tasks", [])})
    machine = "on " + ", ".join(hosts) if hosts else "no run yet"
    write.write(out, write.report(d, index, sections, totals, machine) + body)
    print(f"wrote {out}: {len(sections)} figures, " + ", ".join(
        f"{sum(o.status == s for _, o in sections)} {s}" for s in
        (checks.REPRODUCED, checks.DIFFERS, checks.INCOMPLETE, checks.UNDECIDED, checks.NOT_RUN)))


if __name__ == "__main__":
    main()
