#!/usr/bin/python3
"""Speed against error (issue 9 item 5).

Single collisions: for each dt factor f (dt = f sqrt(m/k2), m the mass of one of the two equal
spheres; the kit's default f = 0.1, SPEC §5) the restitution and peak-force errors of
  - the kit's reference two-body driver (build/bench/bench_collision: reference/single), cost =
    ns per collision of that driver, and
  - LIGGGHTS 3.8 edinburgh/stiffness at the same dt (errors from one traced two-sphere run, as in
    cases/peers/liggghts; cost = loop time of 1000 identical, well separated pairs colliding at
    once, without dumps, divided by 1000),
against the oracle (`demkit oracle collision`, the truth). Laws: linear e = 0.4 at 0.1 m/s and the
adhesive elasto-plastic k2 = 3.5 k1, f0 = -3 mN, e = 0.9 at 0.5 m/s (ESKAL's f0 with e = 0.4
captures at every speed, so it has no restitution).

Bed: the cost of each law feature on the shared bed from build/bench/bench_solver (Google
Benchmark JSON; sphere-steps/s -> ns per sphere-step), default (spheres+tangential, the
throughput scene) marked.

usage: fronts.py --build BUILD --out DIR [--factors 0.01,0.03,0.1,0.2,0.3] [--no-liggghts] [--no-bed]
writes DIR/fronts.json."""
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "cases", "peers", "liggghts"))
from common import LIGGGHTS_HEADER, edinburgh_properties, section_parser, write_json  # noqa: E402 (bench/common.py)

LAWS = {"linear": 0.1, "eskal-e0.9": 0.5}   # law -> v0 (m/s)
DEFAULT_FACTOR = 0.1


def oracle(demkit, params, v0, work):
    p = os.path.join(work, "p.json")
    with open(p, "w") as f:
        json.dump(params, f)
    out = subprocess.run([demkit, "oracle", "collision", "--params", p, "--v0", repr(v0)], check=True,
                         capture_output=True, text=True).stdout
    return json.loads(out)


def rel(a, b):
    return abs(a - b) / abs(b) if a is not None and b else None


def liggghts_collision(rl, exe, law, v0, dt, contact_time, work):
    """Errors from one traced run; cost from 1000 simultaneous pairs."""
    name = "coll-%s" % law
    lig = rl.law_for(1.0, law_params(law)["f0"], False, law_params(law)["e"])
    lig["k2_over_k1"] = law_params(law)["k2"] / law_params(law)["k1"]
    v = dict(kind="coll", law=lig, fixKc="on", limitForce="off")
    steps = int(math.ceil((rl.COLL_GAP / v0 + 1.6 * contact_time) / dt)) + 10
    rl.COLL_DT, rl.COLL_STEPS, rl.V0 = dt, steps, v0
    wd = rl.run_one(exe, name, v, work)
    cols, extra = rl.build_trace(name, v, wd)
    shutil.rmtree(wd)
    out = {"restitution": extra.get("restitution"), "max_force": float(max(cols["f_n"])),
           "captured": extra.get("captured"), "steps": steps}
    out["ns_per_collision"] = liggghts_many_pairs(exe, law, v0, dt, steps, work)
    return out


def law_params(law):
    if law == "linear":
        return {"k1": 1000.0, "k2": 1000.0, "f0": 0.0, "kadh": 0.0, "e": 0.4}
    return {"k1": 1000.0, "k2": 3500.0, "f0": -0.003, "kadh": 0.0, "e": 0.9}


def liggghts_many_pairs(exe, law, v0, dt, steps, work, pairs=1000):
    p = law_params(law)
    d, gap, pitch = 1e-3, 0.5e-6, 3e-3
    side = int(math.ceil(math.sqrt(pairs)))
    data = os.path.join(work, "pairs.data")
    with open(data, "w") as f:
        f.write("pairs\n\n%d atoms\n1 atom types\n\n" % (2 * pairs))
        f.write("-2e-3 4e-3 xlo xhi\n-2e-3 %g ylo yhi\n-2e-3 %g zlo zhi\n\nAtoms\n\n" % (side * pitch, side * pitch))
        for k in range(pairs):
            y, z = (k % side) * pitch, (k // side) * pitch
            f.write("%d 1 %r 10000 0 %r %r\n" % (2 * k + 1, d, y, z))
            f.write("%d 1 %r 10000 %r %r %r\n" % (2 * k + 2, d, d + gap, y, z))
        f.write("\nVelocities\n\n")
        for k in range(pairs):
            f.write("%d %r 0 0 0 0 0\n%d %r 0 0 0 0 0\n" % (2 * k + 1, 0.5 * v0, 2 * k + 2, -0.5 * v0))
    props = edinburgh_properties(1, p["e"], 0.5, p["k1"], p["k2"] / p["k1"], 0.0, p["f0"], 0.0)
    inp = os.path.join(work, "pairs.in")
    with open(inp, "w") as f:
        f.write(f"""{LIGGGHTS_HEADER}processors 1 1 1
read_data {data}
neighbor 2e-4 bin
neigh_modify delay 0 every 1 check yes
{props}pair_style gran model edinburgh/stiffness tangential history fixKc on limitForce off tangential_damping on
pair_coeff * *
timestep {dt!r}
fix integ all nve/sphere
thermo {steps}
run {steps}
""")
    log = os.path.join(work, "log.pairs")
    env = dict(os.environ, OMPI_MCA_ess_singleton_isolated="1", OMPI_MCA_btl="self", OMPI_MCA_pml="ob1")
    subprocess.run([exe, "-in", inp, "-log", log, "-screen", "none"], check=True, env=env, cwd=work,
                   capture_output=True)
    m = re.search(r"Loop time of ([0-9.eE+-]+) on", open(log).read())
    return float(m.group(1)) / pairs * 1e9


def bed_features(build):
    exe = os.path.join(build, "bench", "bench_solver")
    out = subprocess.run([exe, "--benchmark_format=json", "--benchmark_min_time=0.3"], check=True,
                         capture_output=True, text=True).stdout
    rows = []
    for b in json.loads(out)["benchmarks"]:
        name = b["name"].split("/")[0].replace("run/", "")
        rows.append({"variant": b["name"].replace("run/", ""), "label": b.get("label", ""),
                     "ns_per_sphere_step": 1e9 / b["items_per_second"],
                     "contacts_per_sphere": b.get("contacts_per_sphere"),
                     "default": b["name"].replace("run/", "").split("/")[0] == "spheres_friction"})
    return rows


def main():
    ap = section_parser()
    ap.add_argument("--factors", default="0.01,0.02,0.05,0.1,0.2,0.3")
    ap.add_argument("--no-liggghts", action="store_true")
    ap.add_argument("--no-bed", action="store_true")
    a = ap.parse_args()
    demkit = os.path.join(a.build, "demkit")
    factors = [float(x) for x in a.factors.split(",")]
    rl, exe = None, None
    if not a.no_liggghts:
        import run_liggghts as rl  # cases/peers/liggghts
        exe = rl.find_liggghts()
    res = {"default_dt_factor": DEFAULT_FACTOR, "collisions": {}, "liggghts": exe or "missing"}
    with tempfile.TemporaryDirectory() as work:
        for law, v0 in LAWS.items():
            j = json.loads(subprocess.run([os.path.join(a.build, "bench", "bench_collision"), law, repr(v0)] +
                                          [repr(f) for f in factors], check=True, capture_output=True,
                                          text=True).stdout)
            truth = oracle(demkit, j["params"], v0, work)
            rows = []
            for r in j["rows"]:
                row = {"dt_factor": r["dt_factor"], "dt": r["dt"],
                       "demkit": {"restitution": r["restitution"], "max_force": r["max_force"],
                                  "ns_per_collision": r["ns_per_collision"], "steps": r["steps"],
                                  "err_restitution": rel(r["restitution"], truth["restitution"]),
                                  "err_max_force": rel(r["max_force"], truth["max_force"])}}
                if exe:
                    try:
                        lg = liggghts_collision(rl, exe, law, v0, r["dt"], truth["contact_time"], work)
                        lg["err_restitution"] = rel(lg["restitution"], truth["restitution"])
                        lg["err_max_force"] = rel(lg["max_force"], truth["max_force"])
                        row["liggghts"] = lg
                    except (RuntimeError, subprocess.CalledProcessError) as e:
                        row["liggghts"] = {"error": str(e)[:300]}
                rows.append(row)
                d = row["demkit"]
                lg = row.get("liggghts", {})
                print("  %-10s f = %-5g demkit: e err %.2e, F err %.2e, %8.0f ns | LIGGGHTS: e err %s, F err %s, %s ns"
                      % (law, r["dt_factor"], d["err_restitution"], d["err_max_force"], d["ns_per_collision"],
                         "%.2e" % lg["err_restitution"] if lg.get("err_restitution") is not None else "-",
                         "%.2e" % lg["err_max_force"] if lg.get("err_max_force") is not None else "-",
                         "%.0f" % lg["ns_per_collision"] if lg.get("ns_per_collision") else "-"), flush=True)
            res["collisions"][law] = {"v0": v0, "params": j["params"], "truth": truth, "rows": rows}
    if not a.no_bed:
        res["bed_features"] = bed_features(a.build)
        for r in res["bed_features"]:
            print("  bed %-40s %6.1f ns/sphere-step%s" % (r["variant"], r["ns_per_sphere_step"], "  (default)" if r["default"] else ""))
    write_json(a.out, "fronts.json", res)
    return 0


if __name__ == "__main__":
    sys.exit(main())
