#!/usr/bin/python3
"""The one command of issue 11: both flow functions, the verdict and the race, from one run.

    /usr/bin/python3 cases/peers/liggghts-uniaxial/run_all.py --case cases/uniaxial/reduced.json \
        --demkit build/demkit --out OUT [--seeds 1,2,3] [--levels 16000,96000] [--kit-spec DIR]
        [--no-race] [--race-levels 16000,...] [--reuse]

1. OUT/kit-matched.json: the case with the kit switched to LIGGGHTS' choices where it has the
   option (matched_case()); `demkit run` on it (OUT/kit-matched/) and on the case as given, SPEC
   defaults (OUT/kit-spec/) — or, with --kit-spec DIR, an existing SPEC-default kit run (a folder
   with its result.json, e.g. a committed paper-size run) instead of the second.
2. LIGGGHTS on the same case (run_uniaxial.py, variant matched: OUT/liggghts/, its curves in
   OUT/liggghts/interchange/).
3. The race (unless --no-race): fill + 5 levels (SPEC's 16 ... 96 kPa), one seed, LIGGGHTS on 1
   and 2 MPI ranks and demkit on 1 and 2 threads (one process each, levels in sequence), one
   after the other in this run; OUT/race.json with the machine's load average around each entry.
4. compare.py: `demkit verify uniaxial --run OUT/liggghts/interchange` against OUT/kit-matched and
   the SPEC-default run; OUT/report/report.md, OUT/report/verdict.json and the plots.
--seeds and --levels (sigma1 in Pa) replace the case's. Exit 0 ran (whatever the verdict),
77 LIGGGHTS missing, 1 a run failed, 2 bad input.
"""
import argparse
import copy
import json
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.append(os.path.join(HERE, "..", "..", "..", "bench"))
import adapter  # noqa: E402
from common import run_main  # noqa: E402 (bench/common.py)

SPEC_LEVELS = [16e3, 36e3, 56e3, 76e3, 96e3]


def matched_case(case):
    """The kit switched to LIGGGHTS' choice where it has the option: Coulomb limit mu |f_n| with
    the total normal force (LIGGGHTS' tangential history model) and kt = kn = k1 (edinburgh)."""
    c = copy.deepcopy(case)
    m = c.setdefault("material", {})
    k1 = m.get("k1", 1000.0)
    m["friction_limit"] = "total-normal"
    m["kt"] = k1
    m.setdefault("limit_force", False)   # LIGGGHTS run with limitForce off
    c["case"] = (case.get("case") or "uniaxial") + "-liggghts-matched"
    c["description"] = ("%s — with the kit's options set to LIGGGHTS 3.8's choices: "
                        "friction_limit total-normal, kt = k1" % case.get("description", ""))
    c["labels"] = ["peers-full"]
    return c


def check_kit_spec(folder, levels):
    """None when folder/result.json is a kit run holding every level; else the rule broken."""
    path = os.path.join(folder, "result.json")
    try:
        r = json.load(open(path))
        have = [float(e["sigma1"]) for e in r["flow_function"]]
    except (OSError, ValueError, KeyError, TypeError) as e:
        return "no readable kit result.json (%s: %s)" % (path, e)
    missing = [s for s in levels if not any(abs(s - h) <= 1e-9 * s for h in have)]
    if missing:
        return ("no level sigma1 = %s Pa in result.json (it has %s): the levels must be among "
                "its own" % (", ".join("%g" % s for s in missing),
                             ", ".join("%g" % h for h in have)))
    return None


def case_file(path, case):
    """Write a case where the kit accepts it: its "case" must be <parent dir>/<stem>."""
    c = dict(case)
    ap = os.path.abspath(path)
    c["case"] = os.path.basename(os.path.dirname(ap)) + "/" + os.path.splitext(os.path.basename(ap))[0]
    write_json(path, c)


def write_json(path, obj):
    with open(path + ".tmp", "w") as f:
        json.dump(obj, f, indent=1)
        f.write("\n")
    os.replace(path + ".tmp", path)


def loadavg():
    try:
        return open("/proc/loadavg").read().split()[0]
    except OSError:
        return "?"


def sh(cmd, log):
    sys.stderr.write("+ " + " ".join(cmd) + "\n")
    t0 = time.monotonic()
    with open(log, "w") as f:
        proc = subprocess.Popen(cmd, stdout=f, stderr=subprocess.STDOUT)
        _, status, ru = os.wait4(proc.pid, 0)
    code = os.waitstatus_to_exitcode(status)
    if code != 0:
        raise RuntimeError("%s failed (exit %d), see %s" % (cmd[0], code, log))
    CPU[0] = ru.ru_utime + ru.ru_stime  # user + system of the whole process tree
    return time.monotonic() - t0


CPU = [0.0]


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--case", required=True)
    ap.add_argument("--demkit", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--seeds")
    ap.add_argument("--levels", help="sigma1 levels in Pa, comma-separated (replace the case's)")
    ap.add_argument("--kit-spec", help="an existing SPEC-default kit run of the case (a folder "
                    "with its result.json) instead of running one")
    ap.add_argument("--no-race", action="store_true")
    ap.add_argument("--race-levels")
    ap.add_argument("--reuse", action="store_true", help="keep steps 1-2 where OUT already holds "
                    "their result.json (e.g. to re-run only the race)")
    ap.add_argument("--nice", type=int, default=10)
    ap.add_argument("--jobs", type=int, default=1)
    a = ap.parse_args(argv)
    if adapter.find_liggghts() is None:
        print("liggghts not installed: skipped")
        return 77
    try:
        case = json.load(open(a.case))
    except (OSError, ValueError) as e:
        sys.stderr.write("%s: cannot read: %s\n" % (a.case, e))
        return 2
    try:
        if a.seeds:
            case["seeds"] = [int(s) for s in a.seeds.split(",")]
        if a.levels:
            case["sigma1"] = [float(s) for s in a.levels.split(",")]
    except ValueError as e:
        sys.stderr.write("--seeds/--levels: must be comma-separated numbers (%s)\n" % e)
        return 2
    kit_spec = None
    if a.kit_spec:
        kit_spec = os.path.abspath(a.kit_spec)
        err = check_kit_spec(kit_spec, case.get("sigma1") or SPEC_LEVELS)
        if err:
            sys.stderr.write("--kit-spec %s: %s\n" % (a.kit_spec, err))
            return 2
    out = os.path.abspath(a.out)
    os.makedirs(out, exist_ok=True)
    spec = copy.deepcopy(case)
    case_file(os.path.join(out, "kit-spec.json"), spec)
    mc = matched_case(case)
    case_file(os.path.join(out, "kit-matched.json"), mc)
    nice = ["nice", "-n", str(a.nice)] if a.nice else []
    jobs = ["--jobs", str(a.jobs)]
    # 1. the kit, matched and SPEC defaults
    def done(name):
        return a.reuse and os.path.exists(os.path.join(out, name, "result.json"))
    for name, path in (("kit-matched", "kit-matched.json"), ("kit-spec", "kit-spec.json")):
        if done(name) or (name == "kit-spec" and kit_spec):
            continue
        sh(nice + [a.demkit, "run", os.path.join(out, path), "--out", os.path.join(out, name),
                   "--quiet"] + jobs, os.path.join(out, name + ".log"))
    # 2. LIGGGHTS (same case; the kit's dt)
    if not done("liggghts"):
        sh(nice + ["/usr/bin/python3", os.path.join(HERE, "run_uniaxial.py"),
                   os.path.join(out, "kit-matched.json"), "--out", os.path.join(out, "liggghts"),
                   "--kit-result", os.path.join(out, "kit-matched", "result.json"),
                   "--jobs", str(a.jobs)], os.path.join(out, "liggghts.log"))
    # 3. the race
    race_path = os.path.join(out, "race.json")
    if not a.no_race:
        levels = ([float(x) for x in a.race_levels.split(",")] if a.race_levels else SPEC_LEVELS)
        rc = copy.deepcopy(mc)
        rc["seeds"] = [rc.get("seeds", [1])[0]]
        rc["sigma1"] = levels
        rc["vtk"] = False
        # The race times the protocol; levels above the case's own can exceed its quasi-static
        # limit in a small mould (reduced case at 96 kPa: I = 1.16e-3 > 1e-3, the kit refuses),
        # so the race allows 2e-3 there and says so in race.json.
        stages = rc.setdefault("stages", {})
        if max(levels) > max(case.get("sigma1", [0])):
            stages["inertial_limit"] = max(stages.get("inertial_limit", 1e-3), 2e-3)
        entries = []
        for threads in (1, 2):
            rc["threads"] = threads
            rp = os.path.join(out, "race-kit-%dt.json" % threads)
            case_file(rp, rc)
            la0 = loadavg()
            w = sh([a.demkit, "run", rp, "--out", os.path.join(out, "race-kit-%dt" % threads),
                    "--quiet", "--jobs", "1"], os.path.join(out, "race-kit-%dt.log" % threads))
            entries.append(dict(code="demkit", parallel="%d thread(s)" % threads, wall_seconds=w,
                                cpu_seconds=CPU[0],
                                conditions="load average %s before, %s after" % (la0, loadavg())))
        case_file(os.path.join(out, "race-case.json"), dict(rc, threads=1))
        for ranks in (1, 2):
            la0 = loadavg()
            w = sh(["/usr/bin/python3", os.path.join(HERE, "run_uniaxial.py"),
                    os.path.join(out, "race-case.json"), "--out",
                    os.path.join(out, "race-liggghts-%dr" % ranks), "--ranks", str(ranks),
                    "--kit-result", os.path.join(out, "kit-matched", "result.json"), "--quiet"],
                   os.path.join(out, "race-liggghts-%dr.log" % ranks))
            entries.append(dict(code="LIGGGHTS 3.8", parallel="%d MPI rank(s)" % ranks,
                                wall_seconds=w, cpu_seconds=CPU[0],
                                conditions="load average %s before, %s after" % (la0, loadavg())))
        write_json(race_path, dict(what="fill + %d levels, one seed, %s bodies, levels in sequence"
                                   % (len(levels), rc.get("particles", 2200)),
                                   inertial_limit=stages.get("inertial_limit", 1e-3),
                                   machine_cores=os.cpu_count(), entries=entries,
                                   date=time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())))
    # 4. verdict and report
    cmd = ["/usr/bin/python3", os.path.join(HERE, "compare.py"), "--demkit", a.demkit, "--case",
           os.path.join(out, "kit-matched.json"), "--kit", os.path.join(out, "kit-matched"),
           "--kit-defaults", kit_spec or os.path.join(out, "kit-spec"), "--liggghts",
           os.path.join(out, "liggghts"), "--report", os.path.join(out, "report", "report.md"),
           "--json", os.path.join(out, "report", "verdict.json")]
    if os.path.exists(race_path):
        cmd += ["--race", race_path]
    r = subprocess.run(cmd)
    return 0 if r.returncode == 0 else 1


if __name__ == "__main__":
    run_main(main, "run_all", 1)
