#!/usr/bin/env python3
"""The cost estimate of a study, from its data file's cost_model (see its "about"): a markdown
table per case (dt, sphere-steps per seed, seeds, CPU-hours), per figure, and the total, with
the wall time on a machine of C cores that runs C tasks at a time.

    /usr/bin/python3 studies/cost.py studies/paper/figures.json [--cores 2]"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import study_lib  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("data")
    ap.add_argument("--cores", type=int, default=2)
    a = ap.parse_args()
    d = study_lib.load(a.data)
    d["_file"] = a.data
    rate = d["cost_model"]["sphere_steps_per_second"]
    per_case, longest = {}, {}
    print("| case | figures | k2, f0, kadh | dt (s) | levels | seeds | sphere-steps per seed "
          "| CPU-h |")
    print("|---|---|---|---|---|---|---|---|")
    for c in d["cases"]:
        cj = study_lib.case_json(d, c)
        est = study_lib.cost(d, cj)
        ss = est["path"] + sum(est["levels"])
        n = len(cj["seeds"])
        h = ss * n / rate / 3600
        per_case[c["name"]] = h
        # a seed's critical path: its path task, then its longest level
        longest[c["name"]] = (est["path"] + max(est["levels"])) / rate / 3600
        m = cj["material"]
        dt = cj.get("dt")
        dt_txt = f"{dt:.3g}" if dt else f"{0.1 * (d['cost_model']['body_mass'] / m['k2']) ** 0.5:.3g}"
        print(f"| {c['name']} | {', '.join(c['figures'])} | {m['k2'] / 1000:g} kN/m, "
              f"{m['f0'] * 1000:g} mN, {m['kadh'] / 1000:g} kN/m | {dt_txt} | {len(cj['sigma1'])} "
              f"| {n} | {ss:.3g} | {h:.2f} |")
    total = sum(per_case.values())
    print()
    print(f"| figure | cases | CPU-h of its cases (shared cases counted in each figure) | wall h "
          f"alone on {a.cores} cores |")
    print("|---|---|---|---|")
    for f in d["figures"]:
        cpu = sum(per_case[n] for n in f["cases"])
        w = max(cpu / a.cores, max(longest[n] for n in f["cases"]))
        print(f"| {f['id']} | {len(f['cases'])} | {cpu:.2f} | {w:.1f} |")
    crit = max(longest.values())
    wall = max(total / a.cores, crit)
    print()
    print(f"Whole study: {total:.1f} CPU-hours ({total * 3600 * rate:.3g} sphere-steps at "
          f"{rate:.3g} sphere-steps/s per process); on {a.cores} cores running {a.cores} tasks at "
          f"a time about {wall:.1f} h of wall time (the longest chain, a path then its longest "
          f"level, is {crit:.2f} h).")


if __name__ == "__main__":
    main()
