#!/usr/bin/python3
"""Peers side by side on the shared settled bed (../shared/scenes/README.md), same run, same scene,
same law and dt (1e-6 s), 1 and 2 cores, runs interleaved so that a slow phase of the machine
hits every code alike:

  Hooke (k = 1000 N/m, kt = 2/7 k, damping for e = 0.4, mu = 0.5, the same law on the floor and
  the cylinder):
    demkit  `demkit bench bed --law hooke`               1 and 2 OpenMP threads
    LAMMPS  pair_style gran/hooke/history + fix wall/gran hooke/history     1 and 2 MPI ranks
    LIGGGHTS 3.8  pair_style gran model hooke/stiffness tangential history
                  + fix wall/gran (same model)                              1 and 2 MPI ranks
  EEPA, ESKAL set n = 1 (k1 = 1 kN/m, k2 = 3.5 kN/m, f0 = -3 mN, kadh = 0, e = 0.4, mu = 0.5;
  kt = k1 and |ft| <= mu |fn| because that is what LIGGGHTS' model does; walls: the same model
  with k2 = k1, f0 = 0, i.e. linear k = 1000 N/m):
    demkit  `demkit bench bed --law eskal`               1 and 2 threads
    LIGGGHTS 3.8  pair_style gran model edinburgh/stiffness tangential history fixKc on
                  limitForce off                                            1 and 2 MPI ranks

Prints a table and the ratios (per core) and writes OUT/peers.json. A peer whose binary is
missing is reported as missing (its rows absent, its ratios null); exit 0 either way.

usage: peers.py DEMKIT SCENE.csv [--steps 20000] [--repeat 3] [--out DIR] [--only hooke|eskal]
       peers.py DEMKIT SCENE.csv --callgrind-steps 100 --perf-counts BUILD/bench/perf_counts [--out DIR]
The second form counts instructions instead of time (load-independent): every code's stepping
loop under valgrind --tool=callgrind, one core (LAMMPS and LIGGGHTS: only inside
LAMMPS_NS::Verlet::run, i.e. without reading and set-up; demkit: perf_counts' bed workload,
the same scene, between its toggles), written to OUT/peers_callgrind.json."""
import argparse
import json
import math
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile
import time

from common import LIGGGHTS_HEADER, edinburgh_properties, write_json  # bench/common.py

K, E, MU, DT = 1000.0, 0.4, 0.5, 1e-6
KT = 2.0 / 7.0 * K
RADIUS = 7.5e-3
MPI_ENV = {"OMP_NUM_THREADS": "1", "OMPI_MCA_btl": "self,vader", "OMPI_MCA_plm": "isolated",
           "OMPI_MCA_rmaps_base_oversubscribe": "1", "OMPI_MCA_ess_singleton_isolated": "1",
           "OMPI_MCA_pml": "ob1"}


def gamma(k, m_eff, e=E):
    """Hooke damping -m_eff * gamma * v (LAMMPS, LIGGGHTS hooke/stiffness); SPEC §1's dashpot is
    beta = sqrt(4 m* k / (1 + (pi/ln e)^2)), so gamma = beta / m_eff."""
    r = math.pi / math.log(e)
    return math.sqrt(4.0 * k / (m_eff * (1.0 + r * r)))


def read_bed(scene):
    rows = []
    with open(scene) as f:
        next(f)
        for line in f:
            i, x, y, z, d, rho = line.strip().split(",")
            rows.append((int(i), float(x), float(y), float(z), float(d), float(rho)))
    return rows


def write_data(rows, path, types):
    zmax = max(r[3] for r in rows) + 2e-3
    h = RADIUS + 0.5e-3
    with open(path, "w") as f:
        f.write("settled bed\n\n%d atoms\n%d atom types\n\n" % (len(rows), types))
        f.write("%g %g xlo xhi\n%g %g ylo yhi\n-1e-3 %.6e zlo zhi\n\nAtoms\n\n" % (-h, h, -h, h, zmax))
        for i, x, y, z, d, rho in rows:
            f.write("%d 1 %.17g %.17g %.17g %.17g %.17g\n" % (i, d, rho, x, y, z))


def common_tail(steps):
    return f"""timestep {DT}
fix integ all nve/sphere
fix grav all gravity 9.81 vector 0 0 -1
"""


def lammps_input(rows, steps, work):
    data = os.path.join(work, "lammps.data")
    write_data(rows, data, 1)
    m = rows[0][5] * math.pi / 6 * rows[0][4] ** 3
    gp, gw, gtp, gtw = gamma(K, m / 2), gamma(K, m), gamma(KT, m / 2), gamma(KT, m)
    inp = os.path.join(work, "lammps.in")
    with open(inp, "w") as f:
        f.write(f"""units si
atom_style sphere
boundary f f f
newton off
comm_modify vel yes
read_data {data}
pair_style gran/hooke/history {K} {KT} {gp} {gtp} {MU} 1
pair_coeff * *
neighbor 1e-4 bin
neigh_modify every 1 delay 0 check yes
{common_tail(steps)}fix floor all wall/gran hooke/history {K} {KT} {gw} {gtw} {MU} 1 zplane 0.0 NULL
fix side all wall/gran hooke/history {K} {KT} {gw} {gtw} {MU} 1 zcylinder {RADIUS}
thermo {steps}
run {steps}
""")
    return inp


def liggghts_input(rows, steps, work, law):
    """Type 1 = the spheres, type 2 = the walls (primitive walls take a material type)."""
    data = os.path.join(work, "liggghts-%s.data" % law)
    write_data(rows, data, 2)
    m = rows[0][5] * math.pi / 6 * rows[0][4] ** 3
    pair2 = lambda a, b: "%r %r %r %r" % (a, b, b, b)   # 1-1 pairs, 1-2 / 2-1 / 2-2 walls
    if law == "hooke":
        # relative damping (absolute_damping off): gamman = meff * gamma, meff = m/2 or m (wall)
        props = f"""fix pKn all property/global kn peratomtypepair 2 {pair2(K, K)}
fix pKt all property/global kt peratomtypepair 2 {pair2(KT, KT)}
fix pGn all property/global gamman peratomtypepair 2 {pair2(gamma(K, m / 2), gamma(K, m))}
fix pGt all property/global gammat peratomtypepair 2 {pair2(gamma(KT, m / 2), gamma(KT, m))}
fix pMu all property/global coefficientFriction peratomtypepair 2 {pair2(MU, MU)}
"""
        model = "model hooke/stiffness tangential history"
        settings = "tangential_damping on"
    else:
        props = edinburgh_properties(2, pair2(E, E), pair2(MU, MU), pair2(K, K), pair2(3.5, 1.0), pair2(0.0, 0.0),
                                     pair2(-0.003, 0.0), pair2(0.0, 0.0))
        model = "model edinburgh/stiffness tangential history"
        settings = "fixKc on limitForce off tangential_damping on"
    inp = os.path.join(work, "liggghts-%s.in" % law)
    with open(inp, "w") as f:
        f.write(f"""{LIGGGHTS_HEADER}read_data {data}
neighbor 1e-4 bin
neigh_modify delay 0 every 1 check yes
{props}pair_style gran {model} {settings}
pair_coeff * *
{common_tail(steps)}fix floor all wall/gran {model} primitive type 2 zplane 0.0 {settings}
fix side all wall/gran {model} primitive type 2 zcylinder {RADIUS} 0.0 0.0 {settings}
thermo {steps}
run {steps}
""")
    return inp


def run_mpi_code(exe, inp, procs, work, tag):
    log = os.path.join(work, "log.%s.%d" % (tag, procs))
    cmd = [exe, "-in", inp, "-log", log, "-screen", "none"]
    if procs > 1:
        mpirun = shutil.which("mpirun")
        if not mpirun:
            return None, "mpirun not installed"
        cmd = [mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(procs)] + cmd
    r = subprocess.run(cmd, env=dict(os.environ, **MPI_ENV), cwd=work, capture_output=True, text=True)
    text = open(log).read() if os.path.exists(log) else ""
    m = re.search(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", text)
    if r.returncode != 0 or not m:
        errs = [l for l in (text + r.stdout + r.stderr).splitlines() if "ERROR" in l]
        return None, "; ".join(errs)[:300] or ("rc %d" % r.returncode)
    return float(m.group(1)), None


def run_demkit(demkit, scene, steps, threads, law):
    out = subprocess.run([demkit, "bench", "bed", "--scene", scene, "--steps", str(steps), "--threads",
                          str(threads), "--law", law], check=True, capture_output=True, text=True).stdout
    j = json.loads(out)
    return j["wall_time_s"], j


def callgrind_mode(a, rows, peers):
    n = len(rows)
    out = {"steps": a.callgrind_steps, "spheres": n, "rows": [], "missing": {}}
    vg = shutil.which("valgrind")
    if not vg:
        out["missing"]["valgrind"] = "not installed"
        return out

    def total(path):
        m = re.search(r"^totals:\s+(\d+)", open(path).read(), re.M)
        return int(m.group(1))

    with tempfile.TemporaryDirectory() as work:
        for law in ("hooke", "eskal"):
            cg = os.path.join(work, "cg.demkit." + law)
            subprocess.run([vg, "--tool=callgrind", "--collect-atstart=no", "--callgrind-out-file=" + cg,
                            a.perf_counts, "bed:%s:%d" % (law, a.callgrind_steps)], check=True, capture_output=True,
                           env=dict(os.environ, OMP_NUM_THREADS="1"))
            out["rows"].append({"code": "demkit", "law": law, "instructions": total(cg)})
            for code in ("lammps", "liggghts"):
                if code == "lammps" and law != "hooke":
                    continue
                if not peers[code]:
                    out["missing"][code] = "binary not found on PATH"
                    continue
                inp = lammps_input(rows, a.callgrind_steps, work) if code == "lammps" else \
                    liggghts_input(rows, a.callgrind_steps, work, law)
                cg = os.path.join(work, "cg.%s.%s" % (code, law))
                subprocess.run([vg, "--tool=callgrind", "--toggle-collect=LAMMPS_NS::Verlet::run(int)",
                                "--callgrind-out-file=" + cg, peers[code], "-in", inp, "-log", "none", "-screen", "none"],
                               check=True, capture_output=True, cwd=work, env=dict(os.environ, **MPI_ENV))
                out["rows"].append({"code": code, "law": law, "instructions": total(cg)})
    for r in out["rows"]:
        r["per_sphere_step"] = r["instructions"] / (n * a.callgrind_steps)
        print("  %-8s %-5s %8.0f instructions per sphere-step" % (r["code"], r["law"], r["per_sphere_step"]), flush=True)
    return out


def median(xs):
    xs = sorted(xs)
    return xs[len(xs) // 2]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("demkit")
    ap.add_argument("scene")
    ap.add_argument("--steps", type=int, default=20000)
    ap.add_argument("--repeat", type=int, default=3, help="runs per row; the median is reported")
    ap.add_argument("--out", default=None)
    ap.add_argument("--only", choices=["hooke", "eskal"], default=None)
    ap.add_argument("--callgrind-steps", type=int, default=0)
    ap.add_argument("--perf-counts", default=None)
    a = ap.parse_args()
    rows = read_bed(a.scene)
    n = len(rows)
    peers = {"lammps": shutil.which("lmp"), "liggghts": shutil.which("liggghts")}
    if a.callgrind_steps:
        res = callgrind_mode(a, rows, peers)
        if a.out:
            write_json(a.out, "peers_callgrind.json", res)
        return 0
    mpirun = shutil.which("mpirun")
    laws = [a.only] if a.only else ["hooke", "eskal"]
    samples, notes, missing = {}, {}, {}
    for p, exe in peers.items():
        if not exe:
            missing[p] = "binary not found on PATH"
    with tempfile.TemporaryDirectory() as work:
        jobs = []  # (code, law, cores, callable)
        for law in laws:
            for cores in (1, 2):
                jobs.append(("demkit", law, cores, lambda law=law, c=cores: run_demkit(a.demkit, a.scene, a.steps, c, law)))
            if law == "hooke" and peers["lammps"]:
                inp = lammps_input(rows, a.steps, work)
                for cores in (1, 2):
                    jobs.append(("lammps", law, cores, lambda inp=inp, c=cores: run_mpi_code(peers["lammps"], inp, c, work, "lammps")))
            if peers["liggghts"]:
                inp = liggghts_input(rows, a.steps, work, law)
                for cores in (1, 2):
                    jobs.append(("liggghts", law, cores, lambda inp=inp, c=cores, law=law: run_mpi_code(peers["liggghts"], inp, c, work, "liggghts-" + law)))
        for rep in range(a.repeat):
            for code, law, cores, fn in jobs:
                key = (code, law, cores)
                if key in notes:
                    continue
                t, extra = fn()
                if t is None:
                    notes[key] = extra
                    print("  %s %s %d core(s): failed: %s" % (code, law, cores, extra), flush=True)
                    continue
                samples.setdefault(key, []).append((t, extra if isinstance(extra, dict) else None))
                print("  run %d: %-8s %-5s %d core(s) %8.3f s" % (rep + 1, code, law, cores, t), flush=True)
    table = []
    for (code, law, cores), runs in samples.items():
        t = median([r[0] for r in runs])
        sps = n * a.steps / t
        row = {"code": code, "law": law, "cores": cores, "time_s": t, "times_s": [r[0] for r in runs],
               "sphere_steps_per_s": sps, "per_core": sps / cores}
        if runs[0][1]:
            row["contacts_per_sphere"] = runs[0][1]["contacts_per_sphere"]
            row["kernel"] = runs[0][1]["kernel"]
        table.append(row)
    order = {"demkit": 0, "lammps": 1, "liggghts": 2}
    table.sort(key=lambda r: (r["law"] != "hooke", order[r["code"]], r["cores"]))

    def get(code, law, cores):
        for r in table:
            if (r["code"], r["law"], r["cores"]) == (code, law, cores):
                return r
        return None

    def ratio(num, den):
        return num["per_core"] / den["per_core"] if num and den else None

    ratios = {}
    for cores in (1, 2):
        ratios[f"demkit_over_lammps_hooke_{cores}core"] = ratio(get("demkit", "hooke", cores), get("lammps", "hooke", cores))
        ratios[f"demkit_over_liggghts_hooke_{cores}core"] = ratio(get("demkit", "hooke", cores), get("liggghts", "hooke", cores))
        ratios[f"demkit_over_liggghts_eskal_{cores}core"] = ratio(get("demkit", "eskal", cores), get("liggghts", "eskal", cores))
        d_h, d_e = get("demkit", "hooke", cores), get("demkit", "eskal", cores)
        ratios[f"demkit_eskal_cost_over_hooke_{cores}thread"] = d_h["sphere_steps_per_s"] / d_e["sphere_steps_per_s"] if d_h and d_e else None
    for law in laws:
        d1, d2 = get("demkit", law, 1), get("demkit", law, 2)
        ratios[f"demkit_{law}_2threads_over_1"] = d2["sphere_steps_per_s"] / d1["sphere_steps_per_s"] if d1 and d2 else None
    if not mpirun:
        missing["mpirun"] = "not installed: no 2-rank peer rows"
    print(f"shared settled bed ({n} spheres), {a.steps} steps, dt = {DT} s; machine {platform.node()}, "
          f"{os.cpu_count()} CPUs; median of {a.repeat} interleaved runs per row")
    print(f"{'code':9} {'law':6} {'cores':>5} {'sphere-steps/s':>15} {'per core':>12} {'time (s)':>9}")
    for r in table:
        print(f"{r['code']:9} {r['law']:6} {r['cores']:>5} {r['sphere_steps_per_s']:>15.4g} {r['per_core']:>12.4g} {r['time_s']:>9.3f}")
    for k, v in missing.items():
        print(f"{k}: missing ({v})")
    for k, v in notes.items():
        print("%s %s %d core(s): no result (%s)" % (k[0], k[1], k[2], v))
    for k, v in ratios.items():
        print(f"{k}: " + ("%.2fx" % v if v is not None else "n/a"))
    summary = {"scene": os.path.abspath(a.scene), "spheres": n, "steps": a.steps, "dt": DT, "repeat": a.repeat,
               "machine": {"node": platform.node(), "cpus": os.cpu_count(), "cpu": cpu_model()},
               "when": time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime()),
               "rows": table, "ratios": ratios, "missing": missing,
               "failed": {"%s/%s/%d" % k: v for k, v in notes.items()},
               "peers": {k: v for k, v in peers.items() if v}}
    print(json.dumps({"ratios": ratios, "missing": missing}))
    if a.out:
        write_json(a.out, "peers.json", summary)
    return 0


def cpu_model():
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor()


if __name__ == "__main__":
    sys.exit(main())
