#!/usr/bin/env python3
"""Runs one task command of a study and records how it ran (the node, its load, the times) in
META, written only when the command succeeded (so a task's meta is there exactly when its result
is). On a cluster each task runs on its own node: the meta says which.

    /usr/bin/python3 studies/run_task.py META -- COMMAND..."""
import json
import os
import socket
import subprocess
import sys
import time


def stamp():
    return time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())


def load():
    with open("/proc/loadavg") as f:
        return float(f.read().split()[0])


def main():
    if len(sys.argv) < 4 or sys.argv[2] != "--":
        sys.exit("usage: run_task.py META -- COMMAND...")
    meta, cmd = sys.argv[1], sys.argv[3:]
    start, l0, t0 = stamp(), load(), time.monotonic()
    c0 = os.times()
    rc = subprocess.call(cmd)
    if rc != 0:
        sys.exit(rc)
    c1 = os.times()
    cpu = next((ln.split(":", 1)[1].strip() for ln in open("/proc/cpuinfo")
                if ln.startswith("model name")), "?")
    m = {"command": " ".join(cmd), "host": socket.gethostname(),
         "machine": f"{cpu}, {os.cpu_count()} cores", "start": start, "end": stamp(),
         "wall_seconds": round(time.monotonic() - t0, 3),
         "cpu_seconds": round((c1.children_user - c0.children_user) +
                              (c1.children_system - c0.children_system), 3),
         "load_start": l0, "load_end": load(),
         "slurm_job": os.environ.get("SLURM_JOB_ID")}
    os.makedirs(os.path.dirname(os.path.abspath(meta)), exist_ok=True)
    with open(meta + ".tmp", "w") as f:
        json.dump(m, f, indent=1)
    os.replace(meta + ".tmp", meta)


if __name__ == "__main__":
    main()
