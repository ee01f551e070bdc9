#!/usr/bin/python3
"""Scaling (issue 9 item 4): time per sphere-step and memory per sphere for beds of 1e3, 1e4 and
1e5 spheres made by the kit's own rainfall, 1 and 2 threads.

The beds: bench/scenes/rain-<N>.json (a `generate` block: random sequential addition of N spheres
d = 1 mm in a cylinder whose radius keeps the settled bed about 10 mm tall, at solid fraction
~0.2 in a 30 mm tall region, thrown down at 0.5 m/s; 0.08 s of fall and settling with the
throughput scene's Hooke law at dt_factor 0.2), run once by build/bench/bench_fill and cached as
BUILD/bench-beds/rain-<N>.csv (not in git; delete it to refill).
The runs: `demkit bench bed --scene rain-<N>.csv --radius R --law hooke` (dt = 1e-6 s), steps =
max(100, 2e7 / N); peak RSS of each run from wait4(2) (ru_maxrss, the whole process: CSV table,
solver, neighbour list). Memory per sphere: the RSS slope between the 1e4 and 1e5 beds (and
RSS / N as printed).

usage: scaling.py --build BUILD --out DIR [--sizes 1e3,1e4,1e5] [--threads 1,2]
writes DIR/scaling.json."""
import json
import os
import subprocess
import sys
import time

from common import section_parser, write_json  # bench/common.py

HERE = os.path.dirname(os.path.abspath(__file__))


def ensure_bed(build, tag):
    scene = os.path.join(HERE, "scenes", "rain-%s.json" % tag)
    beds = os.path.join(build, "bench-beds")
    os.makedirs(beds, exist_ok=True)
    csv = os.path.join(beds, "rain-%s.csv" % tag)
    meta = csv[:-4] + ".fill.json"
    radius = json.load(open(scene))["walls"][1]["cylinder_inside"]["radius"]
    # a bed from before bench_fill wrote the spheres in Morton order is filled again
    fresh = os.path.exists(csv) and os.path.exists(meta) and json.load(open(meta)).get("order") == "morton"
    if not fresh:
        print("  filling %s (once; cached in %s)" % (tag, beds), flush=True)
        out = subprocess.run([os.path.join(build, "bench", "bench_fill"), scene, csv], check=True,
                             capture_output=True, text=True).stdout
        with open(meta, "w") as f:
            f.write(out)
    return csv, radius, json.loads(open(meta).read())


def run(cmd):
    """Run cmd, return (stdout, peak RSS in bytes) via wait4."""
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, text=True)
    out = p.stdout.read()
    _, status, ru = os.wait4(p.pid, 0)
    p.returncode = os.waitstatus_to_exitcode(status)
    if p.returncode != 0:
        raise RuntimeError("%s failed (rc %d)" % (" ".join(cmd), p.returncode))
    return out, ru.ru_maxrss * 1024


def main():
    ap = section_parser()
    ap.add_argument("--sizes", default="1e3,1e4,1e5")
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--sphere-steps", type=float, default=2e7)
    a = ap.parse_args()
    demkit = os.path.join(a.build, "demkit")
    rows = []
    for tag in a.sizes.split(","):
        csv, radius, fill = ensure_bed(a.build, tag)
        n = fill["spheres"]
        steps = max(100, int(a.sphere_steps / n))
        for t in (int(x) for x in a.threads.split(",")):
            out, rss = run([demkit, "bench", "bed", "--scene", csv, "--radius", repr(radius), "--law", "hooke",
                            "--steps", str(steps), "--threads", str(t)])
            j = json.loads(out)
            row = {"size": tag, "spheres": n, "threads": t, "steps": steps, "radius": radius,
                   "ns_per_sphere_step": 1e9 / j["sphere_steps_per_second"], "sphere_steps_per_s": j["sphere_steps_per_second"],
                   "peak_rss_bytes": rss, "rss_per_sphere": rss / n, "contacts_per_sphere": j["contacts_per_sphere"],
                   "neighbor_builds": j["neighbor_builds"], "listed_pairs": j["listed_pairs"], "fill": fill}
            rows.append(row)
            print("  N = %7d  %d thread(s)  %7.1f ns/sphere-step  peak RSS %7.1f MB (%5.0f B/sphere)  Z = %.2f"
                  % (n, t, row["ns_per_sphere_step"], rss / 1e6, rss / n, j["contacts_per_sphere"]), flush=True)
    res = {"rows": rows, "when": time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime())}
    one = {r["spheres"]: r for r in rows if r["threads"] == 1}
    ns = sorted(one)
    if len(ns) >= 2:
        a_, b_ = one[ns[-2]], one[ns[-1]]
        res["rss_slope_bytes_per_sphere"] = (b_["peak_rss_bytes"] - a_["peak_rss_bytes"]) / (b_["spheres"] - a_["spheres"])
        res["time_ratio_largest_over_smallest_per_sphere_step"] = one[ns[-1]]["ns_per_sphere_step"] / one[ns[0]]["ns_per_sphere_step"]
        print("  memory slope (1 thread, last two sizes): %.0f B/sphere; ns/sphere-step largest/smallest: %.2f"
              % (res["rss_slope_bytes_per_sphere"], res["time_ratio_largest_over_smallest_per_sphere_step"]))
    speedup = {}
    for r in rows:
        if r["threads"] == 2 and r["spheres"] in one:
            speedup[str(r["spheres"])] = one[r["spheres"]]["ns_per_sphere_step"] / r["ns_per_sphere_step"]
    res["speedup_2_over_1"] = speedup
    write_json(a.out, "scaling.json", res)
    return 0


if __name__ == "__main__":
    sys.exit(main())
