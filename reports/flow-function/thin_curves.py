#!/usr/bin/env python3
"""Thins the CSV curves of a uniaxial run directory in place, for committing them next to the
report: each file keeps at most MAX data rows (every k-th row, always the first and the last),
and only the lowest seed's curves are kept (the report plots that seed; every seed's numbers are
in result.json, which is not touched). The rows kept are unchanged (same text).

    /usr/bin/python3 reports/flow-function/thin_curves.py RUNDIR [MAX=400]"""
import re
import shutil
import glob
import os
import sys


def thin(path, most):
    with open(path) as f:
        lines = f.readlines()
    head, rows = lines[:1], lines[1:]
    if len(rows) <= most:
        return False
    k = -(-len(rows) // most)
    keep = rows[::k]
    if keep[-1] is not rows[-1]:
        keep.append(rows[-1])
    with open(path + ".tmp", "w") as f:
        f.writelines(head + keep)
    os.replace(path + ".tmp", path)
    return True


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit("usage: thin_curves.py RUNDIR [MAX]")
    most = int(sys.argv[2]) if len(sys.argv) == 3 else 400
    seeds = sorted((d for d in os.listdir(sys.argv[1]) if re.fullmatch(r"seed\d+", d)),
                   key=lambda d: int(d[4:]))
    for d in seeds[1:]:
        shutil.rmtree(os.path.join(sys.argv[1], d))
    n = sum(thin(p, most) for p in glob.glob(os.path.join(sys.argv[1], "**", "*.csv"),
                                               recursive=True))
    print(f"thin_curves: {n} file(s) thinned to <= {most} rows in {sys.argv[1]}")


if __name__ == "__main__":
    main()
