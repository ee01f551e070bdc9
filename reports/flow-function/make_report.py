#!/usr/bin/env python3
"""Writes reports/flow-function.md and its PNG plots from the outputs of uniaxial runs
(`demkit run cases/uniaxial/<name>.json --out RUNS/<name>`: RUNS/<name>/result.json and the
per-seed CSV curves; RUNS/<name>/meta.json from run_case.sh: command, machine, load) and the
report's data: the case lists, the comparisons with the paper (each naming its figure's number or
claim) and the causes found, the "flow_function_report" key of studies/paper/figures.json (the
paper's numbers are that file's "figures").

    /usr/bin/python3 reports/flow-function/make_report.py [--runs DIR] [--out FILE] [--data FILE]

Defaults: --runs reports/flow-function/runs, --out reports/flow-function.md, --data
studies/paper/figures.json, --plots reports/flow-function (the folder the report's links name). Every number of the report is read from those files;
a run that is missing is reported as missing. Called by `./kit run`. Debian's /usr/bin/python3
(matplotlib, numpy). The parts: report_load.py (reading, derived series), report_plot.py (the
plots), report_write.py (the text)."""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from report_load import DATA, HERE, TOP, load_data, load_partial, load_runs  # noqa: E402
from report_write import report_lines, write_report  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", default=os.path.join(HERE, "runs"))
    ap.add_argument("--out", default=os.path.join(TOP, "reports", "flow-function.md"))
    ap.add_argument("--data", default=DATA)
    ap.add_argument("--plots", default=HERE, help="folder of the PNGs (default: next to this "
                    "script, where the report's links point)")
    a = ap.parse_args()
    data = load_data(a.data)
    os.makedirs(a.plots, exist_ok=True)
    runs = load_runs(a.runs)
    partial = load_partial(a.runs)
    write_report(a.out, report_lines(runs, partial, data, a.runs, a.plots))
    print(f"flow-function report: {a.out} ({len(runs)} runs)")


if __name__ == "__main__":
    main()
