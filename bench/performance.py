#!/usr/bin/python3
"""`./kit bench`: runs the performance sections of issue 9 (items 3-7) in one run and writes
reports/performance.md with its plots and data (reports/performance/*.png, *.json).

  peers    bench/peers.py    demkit, LAMMPS, LIGGGHTS on the shared bed, 1 and 2 cores
  peers_ir bench/peers.py --callgrind-steps: the same codes' instructions per sphere-step
  scaling  bench/scaling.py  rainfall beds of 1e3, 1e4, 1e5 spheres, 1 and 2 threads, peak RSS
  fronts   bench/fronts.py   speed against error of single collisions (+ LIGGGHTS), bed features
  perf     bench/perf_check.py  callgrind instruction counts against the committed baseline
  limit    bench/limit.py    bytes and flops per sphere-step against the machine's bandwidth/peak

usage: performance.py --build BUILD --out REPORTS [--only SECTION]... [--repeat 3] [--peer-steps 20000]
                      [--quick]
--quick: short runs to check the machinery (numbers not for the report's conclusions).
Exit 0 when every section ran, 1 otherwise (the report says which failed and why)."""
import argparse
import json
import os
import platform
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(HERE)
SECTIONS = ["peers", "peers_ir", "scaling", "fronts", "perf", "limit"]


def sh(cmd, **kw):
    print("+ " + " ".join(cmd), flush=True)
    return subprocess.run(cmd, check=True, **kw)


def cache_value(build, key):
    for line in open(os.path.join(build, "CMakeCache.txt")):
        if line.startswith(key + ":") or line.startswith(key + "="):
            return line.split("=", 1)[1].strip()
    return None


def round_trip_ns(build):
    """The cross-core cache-line round trip now (bench_stream), or None: on this project's VM it
    says where the host has placed the two vCPUs, which the two-thread rows depend on."""
    try:
        out = subprocess.run([os.path.join(build, "bench", "bench_stream")], capture_output=True,
                             text=True, check=True).stdout.strip().splitlines()
        return json.loads(out[-1]).get("round_trip_ns")
    except (OSError, subprocess.CalledProcessError, ValueError, IndexError):
        return None


def machine():
    cpu = "?"
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name"):
            cpu = line.split(":", 1)[1].strip()
            break
    mem = 0
    for line in open("/proc/meminfo"):
        if line.startswith("MemTotal"):
            mem = int(line.split()[1]) * 1024
    try:
        virt = subprocess.run(["systemd-detect-virt"], capture_output=True, text=True).stdout.strip()
    except OSError:
        virt = "?"
    gcc = subprocess.run(["g++", "--version"], capture_output=True, text=True).stdout.splitlines()[0]
    return {"node": platform.node(), "cpu": cpu, "cpus": os.cpu_count(), "memory_GB": mem / 1e9,
            "virtualisation": virt or "none", "kernel": platform.release(), "compiler": gcc,
            "os": open("/etc/debian_version").read().strip() if os.path.exists("/etc/debian_version") else "?"}


def git_state():
    try:
        head = subprocess.run(["git", "-C", TOP, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", TOP, "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True).stdout.strip() != ""
        return head + ("+dirty" if dirty else "")
    except OSError:
        return "?"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", required=True)
    ap.add_argument("--out", required=True, help="reports directory: writes performance.md and performance/")
    ap.add_argument("--only", action="append", choices=SECTIONS)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--peer-steps", type=int, default=20000, help="steps of the peer runs (default 20000)")
    ap.add_argument("--scaling-sphere-steps", default="2e7", help="sphere-steps per scaling run (default 2e7)")
    a = ap.parse_args()
    build = os.path.abspath(a.build)
    data = os.path.join(os.path.abspath(a.out), "performance")
    os.makedirs(data, exist_ok=True)
    py = sys.executable
    bed = cache_value(build, "DEMKIT_BED_CSV_PATH")
    todo = a.only or SECTIONS
    status, load = {}, {}
    t_start = time.time()
    run_info = {"started": time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime()), "commit": git_state(),
                "machine": machine(), "quick": a.quick, "repeat": a.repeat, "peer_steps": a.peer_steps,
                "scaling_sphere_steps": a.scaling_sphere_steps}
    for sec in todo:
        l0 = os.getloadavg()
        rt0 = round_trip_ns(build) if sec == "peers" and not a.quick else None
        t0 = time.time()
        try:
            if sec == "peers":
                sh([py, os.path.join(HERE, "peers.py"), os.path.join(build, "demkit"), bed, "--steps",
                    "2000" if a.quick else str(a.peer_steps), "--repeat", "1" if a.quick else str(a.repeat), "--out", data])
            elif sec == "peers_ir":
                sh([py, os.path.join(HERE, "peers.py"), os.path.join(build, "demkit"), bed, "--callgrind-steps",
                    "20" if a.quick else "50", "--perf-counts", os.path.join(build, "bench", "perf_counts"), "--out", data])
            elif sec == "scaling":
                sh([py, os.path.join(HERE, "scaling.py"), "--build", build, "--out", data] +
                   (["--sizes", "1e3,1e4", "--sphere-steps", "2e6"] if a.quick else ["--sphere-steps", a.scaling_sphere_steps]))
            elif sec == "fronts":
                sh([py, os.path.join(HERE, "fronts.py"), "--build", build, "--out", data] +
                   (["--factors", "0.03,0.1,0.3"] if a.quick else []))
            elif sec == "perf":
                r = subprocess.run([py, os.path.join(HERE, "perf_check.py"), "--binary",
                                    os.path.join(build, "bench", "perf_counts"), "--baseline",
                                    os.path.join(HERE, "baselines", "callgrind.json"), "--json",
                                    os.path.join(data, "callgrind_counts.json")])
                if r.returncode not in (0, 1):
                    raise RuntimeError("perf_check exit %d" % r.returncode)
                status["perf_verdict"] = "pass" if r.returncode == 0 else "regression"
            elif sec == "limit":
                sh([py, os.path.join(HERE, "limit.py"), "--build", build, "--out", data])
            status[sec] = "ok"
        except (subprocess.CalledProcessError, RuntimeError, OSError) as e:
            status[sec] = "failed: %s" % e
            print("performance: section %s failed: %s" % (sec, e), file=sys.stderr)
        load[sec] = {"load_before": l0, "load_after": os.getloadavg(), "seconds": time.time() - t0}
        if rt0 is not None:
            load[sec].update(round_trip_ns_before=rt0, round_trip_ns_after=round_trip_ns(build))
    if a.only and os.path.exists(os.path.join(data, "run.json")):
        # a partial rerun: keep the other sections' record, say which sections were rerun when
        old = json.load(open(os.path.join(data, "run.json")))
        old.setdefault("reruns", []).append({"sections": todo, "started": run_info["started"], "commit": run_info["commit"]})
        old["status"].update(status)
        old["load"].update(load)
        with open(os.path.join(data, "run.json"), "w") as f:
            json.dump(old, f, indent=1)
        sh([py, os.path.join(HERE, "report_performance.py"), data, os.path.join(os.path.abspath(a.out), "performance.md")])
        failed = [s for s in todo if status.get(s) != "ok"]
        return 1 if failed else 0
    run_info.update(status=status, load=load, finished=time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime()),
                    seconds=time.time() - t_start)
    with open(os.path.join(data, "run.json"), "w") as f:
        json.dump(run_info, f, indent=1)
    sh([py, os.path.join(HERE, "report_performance.py"), data, os.path.join(os.path.abspath(a.out), "performance.md")])
    failed = [s for s in todo if status.get(s) != "ok"]
    print("performance: report in %s/performance.md%s" % (a.out, "; failed: " + ", ".join(failed) if failed else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
