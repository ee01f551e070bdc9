#!/usr/bin/env python3
"""ctest report:flow-function. reports/flow-function.md is what make_report.py makes of the
committed runs and the data file (studies/paper/figures.json, key flow_function_report), and the
paper's numbers come from that file:

1. regenerated from the committed runs (plots into a temporary folder), the report is the
   committed text, line for line, but for the line naming the machine it was generated on;
2. with the paper's repeatability mean changed in the data file's figure 5-6 (6 600 -> 6 000 Pa),
   the comparison row shows 6 and the difference recomputed from the run's result.json;
3. a data file without the report's key, or whose comparison names a number its figure lacks, is
   refused: exit != 0, one line naming the field, no report written.

    /usr/bin/python3 reports/flow-function/test_report.py WORK
Exit 77 (skipped) without matplotlib."""
import json
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
DATA = os.path.join(TOP, "studies", "paper", "figures.json")
RUNS = os.path.join(HERE, "runs")
failures = []


def check(ok, msg):
    print(("ok    " if ok else "FAIL  ") + msg)
    if not ok:
        failures.append(msg)


def make(work, data, name):
    out = os.path.join(work, name + ".md")
    plots = os.path.join(work, name + "-plots")
    os.makedirs(plots, exist_ok=True)
    r = subprocess.run([sys.executable, os.path.join(HERE, "make_report.py"), "--runs", RUNS,
                        "--out", out, "--data", data, "--plots", plots],
                       capture_output=True, text=True)
    return r, out


def rows(text, start):
    return [ln for ln in text.splitlines() if ln.startswith(start)]


def main():
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        print("matplotlib is not installed (Debian python3-matplotlib): skipped")
        sys.exit(77)
    work = os.path.abspath(sys.argv[1])
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)

    # 1. the committed report from the committed runs and data
    r, out = make(work, DATA, "same")
    check(r.returncode == 0, f"make_report.py exit {r.returncode} {r.stderr.strip()[-300:]}")
    with open(os.path.join(TOP, "reports", "flow-function.md")) as f:
        want = f.read().splitlines()
    with open(out) as f:
        got = f.read().splitlines()
    machine = "Machine of this report generation:"
    diff = [(a, b) for a, b in zip(want, got) if a != b and not
            (a.startswith(machine) and b.startswith(machine))]
    check(len(want) == len(got) and not diff,
          f"the regenerated report is the committed one ({len(got)} lines"
          + (f"; first difference: {diff[0]}" if diff else "") + ")")

    # 2. the paper's number is the data file's
    with open(DATA) as f:
        d = json.load(f)
    fig = next(f for f in d["figures"] if f["id"] == "5-6")
    fig["numbers"]["sigma_u_mean_Pa"] = 6000
    changed = os.path.join(work, "changed.json")
    with open(changed, "w") as f:
        json.dump(d, f)
    r, out = make(work, changed, "changed")
    with open(os.path.join(RUNS, "repeatability", "result.json")) as f:
        ours = json.load(f)["flow_function"][0]["sigma_u"]["mean"] / 1e3
    row = rows(open(out).read(), "| repeatability: mean σu at 100 kPa (kPa) |")
    want_row = f"| repeatability: mean σu at 100 kPa (kPa) | {ours:.3g} | 6 | " \
               f"{(ours - 6) / 6 * 100:+.0f} % |"
    check(r.returncode == 0 and len(row) == 1 and row[0].startswith(want_row),
          f"paper mean 6 000 Pa in the data: the row reads {want_row} ({row})")

    # 3. refusals
    with open(DATA) as f:
        d = json.load(f)
    del d["flow_function_report"]
    bad = os.path.join(work, "no-key.json")
    with open(bad, "w") as f:
        json.dump(d, f)
    r, out = make(work, bad, "no-key")
    check(r.returncode != 0 and "flow_function_report" in r.stderr and
          len(r.stderr.strip().splitlines()) == 1 and not os.path.exists(out),
          f"a data file without flow_function_report is refused: {r.stderr.strip()}")
    with open(DATA) as f:
        d = json.load(f)
    d["flow_function_report"]["comparisons"][0]["mean"]["number"] = "sigma_u_median_Pa"
    bad = os.path.join(work, "bad-number.json")
    with open(bad, "w") as f:
        json.dump(d, f)
    r, out = make(work, bad, "bad-number")
    check(r.returncode != 0 and "comparisons[0].mean.number" in r.stderr and
          len(r.stderr.strip().splitlines()) == 1 and not os.path.exists(out),
          f"a comparison naming a number its figure lacks is refused: {r.stderr.strip()}")
    print(f"{0 if failures else 1} passed, {len(failures)} failed")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
