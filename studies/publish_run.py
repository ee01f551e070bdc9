#!/usr/bin/env python3
"""Copies a finished run's compact outputs from the study's work folder to where they are
committed (reports/<study>/runs/<name>/): result.json, the lowest seed's CSV curves thinned by
reports/flow-function/thin_curves.py (every seed's numbers are in result.json), and meta.json
(the study, the source's git describe, each task's node, times and load, from studies/run_task.py).
No VTK, no checkpoints. result.json is written last, so a copy that has it is complete.

    /usr/bin/python3 studies/publish_run.py RUNDIR DEST --study NAME"""
import argparse
import glob
import json
import os
import re
import shutil
import subprocess
import sys
import time

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def git_describe():
    r = subprocess.run(["git", "-C", TOP, "describe", "--always", "--dirty"], capture_output=True,
                       text=True)
    return r.stdout.strip() or None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("run")
    ap.add_argument("dest")
    ap.add_argument("--study", required=True)
    a = ap.parse_args()
    with open(os.path.join(a.run, "result.json")) as f:
        result = json.load(f)
    tmp = a.dest + ".tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp)
    seeds = sorted((d for d in os.listdir(a.run) if re.fullmatch(r"seed\d+", d)),
                   key=lambda d: int(d[4:]))
    if seeds:
        src = os.path.join(a.run, seeds[0])
        for p in glob.glob(os.path.join(src, "**", "*.csv"), recursive=True):
            q = os.path.join(tmp, seeds[0], os.path.relpath(p, src))
            os.makedirs(os.path.dirname(q), exist_ok=True)
            shutil.copyfile(p, q)
    subprocess.run([sys.executable, os.path.join(TOP, "reports", "flow-function", "thin_curves.py"),
                    tmp], check=True, stdout=subprocess.DEVNULL)
    tasks = []
    for p in sorted(glob.glob(os.path.join(a.run, "tasks", "*.json"))):
        with open(p) as f:
            tasks.append(dict(json.load(f), task=os.path.basename(p)[:-5]))
    meta = {"study": a.study, "case": result["case"],
            "command": f"./kit study {a.study} (studies/Snakefile)",
            "source": git_describe(),
            "start": min((t["start"] for t in tasks), default=None),
            "end": max((t["end"] for t in tasks), default=None),
            "published": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
            "hosts": sorted({t["host"] for t in tasks}),
            "cpu_seconds": round(sum(t["cpu_seconds"] for t in tasks), 3),
            "tasks": tasks}
    with open(os.path.join(tmp, "meta.json"), "w") as f:
        json.dump(meta, f, indent=1)
    shutil.copyfile(os.path.join(a.run, "result.json"), os.path.join(tmp, "result.json.part"))
    # into place: everything but result.json, then result.json
    os.makedirs(a.dest, exist_ok=True)
    if os.path.exists(os.path.join(a.dest, "result.json")):
        os.remove(os.path.join(a.dest, "result.json"))
    for d in os.listdir(a.dest):
        p = os.path.join(a.dest, d)
        shutil.rmtree(p) if os.path.isdir(p) else os.remove(p)
    for d in os.listdir(tmp):
        if d != "result.json.part":
            shutil.move(os.path.join(tmp, d), os.path.join(a.dest, d))
    os.replace(os.path.join(tmp, "result.json.part"), os.path.join(a.dest, "result.json"))
    os.rmdir(tmp)
    print(f"publish_run.py: {result['case']} -> {a.dest}")


if __name__ == "__main__":
    main()
