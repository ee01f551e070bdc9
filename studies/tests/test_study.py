#!/usr/bin/python3
"""Tests of the study workflow (studies/Snakefile through studies/run_study.sh, as ./kit study
runs it). The truth for every result is `demkit run` of the same case file: the kit's own case
runner, deterministic per seed (tests/uniaxial_contract.cmake), with which the engine's result
must agree except in its wall-clock fields (keys with "second" in their name, and "jobs").

    test_study.py small   DEMKIT WORK    the small study through the engine == demkit run, every
                                         CSV the same bytes, tables and meta written
    test_study.py killed  DEMKIT WORK REF  the small study killed (SIGKILL to Snakemake and its
                                         tasks) right after its first path task, its case files
                                         touched, then run again: the same result.json files as
                                         REF's (a finished small study) and the same curves, a
                                         path killed after its fill resumed from its checkpoint
    test_study.py slurm   DEMKIT WORK    a tiny study through studies/profiles/slurm with a fake
                                         sbatch/sacct on PATH: one batch job per path and level
                                         task, with the profile's options; result == demkit run
    test_study.py dry-run DEMKIT WORK    ./kit study paper --dry-run lists every job of the DAG
                                         (counts from the case files)
    test_study.py data    DEMKIT WORK    the committed cases/paper/ are what the data file gives;
                                         the data file is refused as a case and refuses to be one
"""
import glob
import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "cases", "uniaxial"))
from run_fields import without_wall_clock  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
STUDIES = os.path.dirname(HERE)
TOP = os.path.dirname(STUDIES)
RUN = os.path.join(STUDIES, "run_study.sh")
SMALL = os.path.join(STUDIES, "small", "figures.json")
PAPER = os.path.join(STUDIES, "paper", "figures.json")
# The paper's particle (SPEC §5, the case reader's default "particle"): two spheres of d = 1 mm,
# centres c = 0.5 mm apart, rho = 1e4 kg/m^3; the exact union's mass in closed form (two spheres
# minus the lens pi (4r + c)(2r - c)^2 / 12 counted twice): 8.8357e-6 kg.
BODY_MASS = 1e4 * (2 * 4 / 3 * math.pi * 0.5e-3 ** 3
                   - math.pi * (4 * 0.5e-3 + 0.5e-3) * (2 * 0.5e-3 - 0.5e-3) ** 2 / 12)
failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL " + msg, flush=True)


def ok(msg):
    print("ok   " + msg, flush=True)


def load(p):
    with open(p) as f:
        return json.load(f)


def csvs(root):
    out = {}
    for p in glob.glob(os.path.join(root, "seed*", "**", "*.csv"), recursive=True):
        with open(p, "rb") as f:
            out[os.path.relpath(p, root)] = f.read()
    return out


def study(demkit, data, work, *extra, **kw):
    return subprocess.run([RUN, data, work, demkit, *extra], capture_output=True, text=True, **kw)


def cases_of(work, group):
    return sorted(glob.glob(os.path.join(work, "cases", group, "*.json")))


def direct_runs(demkit, work, case_files):
    """The truth: demkit run of each case file, into WORK/direct/<name>."""
    out = {}
    for cf in case_files:
        name = os.path.basename(cf)[:-5]
        d = os.path.join(work, "direct", name)
        r = subprocess.run([demkit, "run", cf, "--out", d, "--quiet", "--jobs", "2"],
                           capture_output=True, text=True)
        if r.returncode != 0:
            fail(f"demkit run {name}: exit {r.returncode}: {r.stderr.strip()[-300:]}")
        out[name] = d
    return out


def compare_with(label, work, truth_dirs, pub):
    """work: the study's work folder; truth_dirs: name -> a run folder with result.json and
    every seed's CSVs; pub: the study's publish folder."""
    for name, d in truth_dirs.items():
        mine = os.path.join(pub, "runs", name, "result.json")
        if not os.path.exists(mine):
            fail(f"{label}: {name}: no published result.json")
            continue
        if without_wall_clock(load(mine)) != without_wall_clock(load(os.path.join(d, "result.json"))):
            fail(f"{label}: {name}: the study's result.json differs from the truth's")
        else:
            ok(f"{label}: {name}: result.json equal to the truth's (wall-clock fields aside)")
        a, b = csvs(os.path.join(work, "runs", name)), csvs(d)
        if a != b or not a:
            fail(f"{label}: {name}: curves differ ({sorted(set(a) ^ set(b))[:3]} "
                 f"{[k for k in a if k in b and a[k] != b[k]][:3]})")
        else:
            ok(f"{label}: {name}: {len(a)} curves the same bytes")


def check_published(pub, names):
    for n in names:
        d = os.path.join(pub, "runs", n)
        meta = load(os.path.join(d, "meta.json"))
        r = load(os.path.join(d, "result.json"))
        want = {f"seed{s['seed']}-path" for s in r["seeds"]} | {
            f"seed{s['seed']}-level{i}" for s in r["seeds"] for i in range(len(r["flow_function"]))}
        got = {t["task"] for t in meta["tasks"]}
        if got != want or not all(t["host"] and t["cpu_seconds"] >= 0 for t in meta["tasks"]):
            fail(f"{n}: meta.json tasks {sorted(got)} are not the run's {sorted(want)}")
        seeds = sorted(s["seed"] for s in r["seeds"])
        kept = {os.path.basename(p) for p in glob.glob(os.path.join(d, "seed*"))}
        if kept != {f"seed{seeds[0]}"} or glob.glob(os.path.join(d, "**", "*.vtk"), recursive=True):
            fail(f"{n}: published curves are not the lowest seed's alone: {sorted(kept)}")
    idx = load(os.path.join(pub, "tables", "index.json"))
    if idx["stale"]:
        fail(f"tables: runs not of their case files: {idx['stale']}")
    if not all(f["complete"] and f["rows"] > 0 for f in idx["figures"]):
        fail(f"tables: incomplete figures {[f['id'] for f in idx['figures'] if not f['complete']]}")
    else:
        ok(f"published runs with meta and thinned curves; {len(idx['figures'])} figure table(s)")


def small(demkit, work):
    shutil.rmtree(work, ignore_errors=True)
    t0 = time.monotonic()
    r = study(demkit, SMALL, work, "--cores", "2", "--quiet")
    if r.returncode != 0:
        fail(f"small study: exit {r.returncode}: {r.stderr[-2000:]}")
        return
    ok(f"small study finished in {time.monotonic() - t0:.1f} s")
    files = cases_of(work, "study-small")
    truth = direct_runs(demkit, work, files)
    compare_with("small", work, truth, os.path.join(work, "reports"))
    check_published(os.path.join(work, "reports"), list(truth))
    left = glob.glob(os.path.join(work, "runs", "*", "work"))
    if left:
        fail(f"work folders left behind: {left}")
    r = study(demkit, SMALL, work, "--cores", "2")
    if r.returncode != 0 or "Nothing to be done" not in r.stdout + r.stderr:
        fail(f"a finished study run again did something: {(r.stdout + r.stderr)[-500:]}")
    else:
        ok("a finished study run again: nothing to be done")


def killed(demkit, work, ref):
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    p = subprocess.Popen([RUN, SMALL, work, demkit, "--cores", "2", "--quiet"],
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                         start_new_session=True)
    first = None
    deadline = time.monotonic() + 300
    while p.poll() is None and time.monotonic() < deadline:
        done = glob.glob(os.path.join(work, "runs", "*", "tasks", "*-path.json"))
        if done:
            first = done[0]
            break
        time.sleep(0.01)
    if p.poll() is not None:
        fail(f"the study ended (exit {p.returncode}) before its first path task finished")
        return
    os.killpg(p.pid, signal.SIGKILL)
    p.wait()
    time.sleep(0.2)
    try:
        os.killpg(p.pid, signal.SIGKILL)  # tasks of the group still exiting
    except ProcessLookupError:
        pass
    running = [os.path.relpath(c, work) for c in
               glob.glob(os.path.join(work, "runs", "*", "work", "seed*", "*.ckpt"))]
    if os.path.exists(os.path.join(work, "reports", "tables", "index.json")):
        fail("killed: the tables exist after the kill")
    ok(f"killed after {os.path.relpath(first, work)}; checkpoints left: {sorted(running)}")
    # A path killed after its fill resumes from the fill's checkpoint: its fill.csv (written
    # only by a path that fills) keeps its bytes and its mtime.
    fills = {}
    for ck in glob.glob(os.path.join(work, "runs", "*", "work", "seed*", "fill.ckpt")):
        seed = os.path.basename(os.path.dirname(ck))
        done = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(ck))), "tasks",
                            seed + "-path.json")
        csv = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(ck))), seed,
                           "fill.csv")
        if not os.path.exists(done) and os.path.exists(csv):
            fills[csv] = os.stat(csv).st_mtime_ns
    # A case file touched in between (a checkout) must not restart its case: the stamp is
    # compared by content and the tasks take the case file as ancient().
    for cf in cases_of(work, "study-small"):
        os.utime(cf)
    t0 = time.monotonic()
    r = study(demkit, SMALL, work, "--cores", "2", "--quiet")
    if r.returncode != 0:
        fail(f"restarted study: exit {r.returncode}: {r.stderr[-2000:]}")
        return
    ok(f"restarted study finished in {time.monotonic() - t0:.1f} s")
    redone = [os.path.relpath(c, work) for c, t in fills.items() if os.stat(c).st_mtime_ns != t]
    if redone:
        fail(f"killed: a path killed after its fill filled again: {redone}")
    elif fills:
        ok(f"{len(fills)} path(s) killed after the fill resumed from its checkpoint "
           "(fill.csv not rewritten)")
    else:
        print("note killed: no path was between its fill and its end at the kill", flush=True)
    names = [os.path.basename(c)[:-5] for c in cases_of(work, "study-small")]
    truth = {n: os.path.join(ref, "runs", n) for n in names}
    # the reference's curves are in its work folder's runs/<name>/ (every seed)
    compare_with("killed", work, truth, os.path.join(work, "reports"))
    for n in names:
        a = load(os.path.join(work, "reports", "runs", n, "result.json"))
        b = load(os.path.join(ref, "reports", "runs", n, "result.json"))
        if without_wall_clock(a) != without_wall_clock(b):
            fail(f"killed: {n}: published result.json differs from the uninterrupted study's")
    if glob.glob(os.path.join(work, "**", "*.tmp.*"), recursive=True):
        fail("killed: temporaries left after the restart")


FAKE_SBATCH = r"""#!/bin/bash
# fake sbatch: records its arguments, runs the job script in the background, prints a job id
d="$FAKE_SLURM"
id=$(( $(cat "$d/next" 2>/dev/null || echo 1000) + 1 )); echo "$id" > "$d/next"
printf '%s\n' "$*" >> "$d/calls.txt"
script="${@: -1}"
( bash "$script" > "$d/$id.out" 2>&1; echo $? > "$d/$id.rc" ) > /dev/null 2>&1 &
echo "$id"
"""
FAKE_SACCT = r"""#!/bin/bash
# fake sacct -j ID ...: COMPLETED / FAILED once the fake job's exit code is there, else RUNNING
id="$2"
if [ -f "$FAKE_SLURM/$id.rc" ]; then
  [ "$(cat "$FAKE_SLURM/$id.rc")" = 0 ] && echo COMPLETED || echo FAILED
else
  echo RUNNING
fi
"""
TINY = {
    "about": "A tiny study for the Slurm profile's test (studies/tests/test_study.py slurm); not "
             "a case.",
    "group": "study-tiny", "case_dir": None, "publish": None, "labels": ["study"],
    "base": {"material": {"k1": 1000, "e": 0.4, "mu": 0.5, "mu_r": 0.001, "k2": 3500,
                          "f0": -0.003, "kadh": 0},
             "particles": 60, "geometry": {"mould_radius": 2.5e-3, "platen_radius": 3e-3},
             "dt_factor": 0.2, "vtk": False,
             "stages": {"consolidation_speed": 0.02, "unconfined_speed": 0.02,
                        "relax_time": 0.01, "settle_ke_pe": 1e-4, "inertial_limit": 1e9,
                        "balance_rel_tol": 1e9, "post_peak_strain": 0.02},
             "why": {"all": "60 particles and fast stages: a test of the batch submissions, "
                            "not of the physics (as cases/hard/resume_uniaxial.py)"}},
    "cases": [{"name": "a", "figures": ["t"], "what": "tiny", "material": {},
               "sigma1": [4000, 8000], "seeds": [3, 4], "why": {}}],
    "figures": [{"id": "t", "title": "tiny", "set": "tiny", "claim": "none", "numbers": {},
                 "cases": ["a"], "table": "levels", "columns": ["case", "sigma1", "sigma_u"],
                 "causes": []}],
}


def slurm(demkit, work):
    shutil.rmtree(work, ignore_errors=True)
    fake = os.path.join(work, "fake-slurm")
    os.makedirs(fake)
    for n, t in (("sbatch", FAKE_SBATCH), ("sacct", FAKE_SACCT), ("scancel", "#!/bin/sh\n")):
        with open(os.path.join(fake, n), "w") as f:
            f.write(t)
        os.chmod(os.path.join(fake, n), 0o755)
    data = os.path.join(work, "tiny", "figures.json")
    os.makedirs(os.path.dirname(data))
    with open(data, "w") as f:
        json.dump(dict(TINY, cost_model=load(SMALL)["cost_model"]), f)
    env = dict(os.environ, PATH=fake + os.pathsep + os.environ["PATH"], FAKE_SLURM=fake)
    sw = os.path.join(work, "study")
    r = study(demkit, data, sw, "--cores", "1", "--profile",
              os.path.join(STUDIES, "profiles", "slurm"), "--latency-wait", "5",
              "--max-status-checks-per-second", "10", env=env)
    if r.returncode != 0:
        fail(f"slurm study: exit {r.returncode}: {r.stderr[-2000:]}")
        return
    with open(os.path.join(fake, "calls.txt")) as f:
        calls = f.read().splitlines()
    want = {("path", s) for s in (3, 4)} | {("level", s) for s in (3, 4) for _ in (0, 1)}
    jobs = []
    for c in calls:
        m = re.search(r"--job-name=demkit-(\w+)-a .*--cpus-per-task=1 --mem=(\d+) --time=(\d+) "
                      r"--output=runs/slurm/%j\.log .*snakejob\.(\w+)\.\d+\.sh$", c)
        if not m or m.group(1) != m.group(4) or int(m.group(3)) < 10:
            fail(f"slurm: submission without the profile's options: {c}")
            continue
        jobs.append(m.group(1))
    if sorted(jobs) != sorted(["path"] * 2 + ["level"] * 4):
        fail(f"slurm: submitted {sorted(jobs)}, want 2 path and 4 level jobs "
             "(stamp, assemble, publish, tables run on the submit host)")
    else:
        ok(f"slurm: {len(calls)} sbatch submissions (2 path, 4 level) with --cpus-per-task, "
           "--mem, --time and --output from the profile")
    del want
    truth = direct_runs(demkit, sw, cases_of(sw, "study-tiny"))
    compare_with("slurm", sw, truth, os.path.join(sw, "reports"))


def dry_run(demkit, work):
    shutil.rmtree(work, ignore_errors=True)
    r = study(demkit, PAPER, work, "--dry-run")
    if r.returncode != 0:
        fail(f"paper --dry-run: exit {r.returncode}: {r.stderr[-1000:]}")
        return
    out = r.stdout + r.stderr
    stats = dict(re.findall(r"^(\w+)\s+(\d+)\s+\d+\s+\d+$", out, re.M))
    d = load(PAPER)
    todo = [c for c in d["cases"] if not os.path.exists(
        os.path.join(TOP, d["publish"], "runs", c["name"], "result.json"))]
    want = {"stamp": len(todo), "assemble": len(todo), "publish": len(todo),
            "path": sum(len(c["seeds"]) for c in todo),
            "level": sum(len(c["seeds"]) * len(c["sigma1"]) for c in todo), "tables": 1,
            "report": 1}
    want = {k: v for k, v in want.items() if v}
    got = {k: int(v) for k, v in stats.items() if k in want}
    if got != want:
        fail(f"paper --dry-run: jobs {got}, want {want}")
    else:
        ok(f"paper --dry-run lists {sum(want.values())} jobs: {want}")
    listed = set(re.findall(r"wildcards: name=([^,\s]+)", out))
    if listed != {c["name"] for c in todo}:
        fail(f"paper --dry-run: cases listed {sorted(listed)[:5]}...")
    if os.path.exists(os.path.join(work, "runs")):
        fail("paper --dry-run wrote runs/")


def data(demkit, work):
    r = subprocess.run([sys.executable, os.path.join(STUDIES, "make_cases.py"), PAPER,
                        "--check"], capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"cases/paper is not what the data file gives: {r.stderr.strip()}")
    else:
        ok(r.stdout.strip())
    for df in (PAPER, SMALL):
        r = subprocess.run([demkit, "check", df], capture_output=True, text=True)
        if r.returncode != 2 or r.stdout or "case" not in r.stderr:
            fail(f"demkit check {df}: exit {r.returncode}, want 2 (not a case): {r.stderr}")
    ok("demkit refuses the data files as cases (exit 2)")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    bad = os.path.join(work, "figures.json")
    with open(bad, "w") as f:
        json.dump(dict(load(PAPER), kind="uniaxial"), f)
    r = subprocess.run([sys.executable, os.path.join(STUDIES, "cost.py"), bad],
                       capture_output=True, text=True)
    if r.returncode == 0 or "kind" not in r.stderr:
        fail(f"a data file with a 'kind' key was read: {r.stderr}")
    else:
        ok("a data file with a case's key is refused")
    kadh_dt = []
    for c in load(PAPER)["cases"]:
        cf = load(os.path.join(TOP, "cases", "paper", c["name"] + ".json"))
        if cf["case"] != "paper/" + c["name"] or "Fig" not in cf["description"]:
            fail(f"cases/paper/{c['name']}.json: case id or description")
        m = cf["material"]
        if m["kadh"] > m["k2"] and "dt" in cf and "particle" not in cf:
            # The case reader's rule (reference/protocol/uniaxial_setup.hpp) is dt_factor
            # sqrt(m/max(k2, kadh)); a case that sets dt where kadh > k2 sets that rule's value
            # at dt_factor 0.1, written to 4 significant digits (relative 5e-4).
            want = 0.1 * math.sqrt(BODY_MASS / max(m["k2"], m["kadh"]))
            if abs(cf["dt"] / want - 1) > 5e-4:
                fail(f"{c['name']}: dt {cf['dt']} is not the stiffest-branch rule's {want:.4g} s")
            else:
                kadh_dt.append(c["name"])
    if not kadh_dt:
        fail("no paper case with kadh > k2 and an explicit dt (fill-kadh-30kN, fill-kadh-100kN)")
    ok("case ids, descriptions; the explicit dt of " + ", ".join(kadh_dt) +
       " is the reader's stiffest-branch rule 0.1 sqrt(m/max(k2, kadh))")


def main():
    mode, demkit, work = sys.argv[1], os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3])
    if mode != "data" and not shutil.which("snakemake"):
        print("snakemake is not installed (Debian package snakemake; ./kit installs it): skipped")
        sys.exit(77)
    {"small": lambda: small(demkit, work),
     "killed": lambda: killed(demkit, work, os.path.abspath(sys.argv[4])),
     "slurm": lambda: slurm(demkit, work),
     "dry-run": lambda: dry_run(demkit, work),
     "data": lambda: data(demkit, work)}[mode]()
    print(f"{0 if failures else 1} passed, {len(failures)} failed")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
