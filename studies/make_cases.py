#!/usr/bin/env python3
"""Writes the case files of a study from its data file (one cases/<group>/<name>.json per entry
of "cases"), or checks that the written ones are up to date.

    /usr/bin/python3 studies/make_cases.py studies/paper/figures.json          # into its case_dir
    /usr/bin/python3 studies/make_cases.py DATA --out DIR                       # into DIR/<group>/
    /usr/bin/python3 studies/make_cases.py DATA --check                         # exit 1 if stale

Without --out a study whose data file has no case_dir (the small study) needs --out."""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import study_lib  # noqa: E402


def text(cj):
    return json.dumps(cj, indent=1, ensure_ascii=False) + "\n"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("data")
    ap.add_argument("--out", help="folder that receives <group>/<name>.json")
    ap.add_argument("--check", action="store_true")
    a = ap.parse_args()
    d = study_lib.load(a.data)
    d["_file"] = os.path.relpath(os.path.abspath(a.data), study_lib.TOP)
    if a.out:
        folder = os.path.join(a.out, d["group"])
    elif d.get("case_dir"):
        folder = study_lib.case_dir(d)
    else:
        sys.exit(f"make_cases.py: {a.data} has no case_dir: give --out")
    want = {c["name"] + ".json": text(study_lib.case_json(d, c)) for c in d["cases"]}
    if a.check:
        stale = []
        for n, t in sorted(want.items()):
            p = os.path.join(folder, n)
            if not os.path.exists(p) or open(p).read() != t:
                stale.append(n)
        extra = sorted(n for n in os.listdir(folder) if n.endswith(".json") and n not in want
                       and not n.endswith(".golden.json")) if os.path.isdir(folder) else []
        if stale or extra:
            sys.exit(f"make_cases.py: {folder} is not what {a.data} gives: "
                     f"stale or missing {stale}, not in the data {extra}; run "
                     f"/usr/bin/python3 studies/make_cases.py {a.data}")
        print(f"make_cases.py: {len(want)} case files in {folder} up to date")
        return
    os.makedirs(folder, exist_ok=True)
    n = 0
    for name, t in want.items():
        p = os.path.join(folder, name)
        if os.path.exists(p) and open(p).read() == t:
            continue  # unchanged: keep its mtime (the workflow reruns what is newer)
        with open(p + ".tmp", "w") as f:
            f.write(t)
        os.replace(p + ".tmp", p)
        n += 1
    print(f"make_cases.py: {len(want)} case files in {folder} ({n} written)")


if __name__ == "__main__":
    main()
