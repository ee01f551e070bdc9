#!/usr/bin/python3
"""A uniaxial run killed at any moment and resumed (`demkit run CASE --out DIR --resume`) gives
the uninterrupted run's result.json and curves bit for bit (issue 10 item 6).

The truth is the same binary run once without interruption (the run is deterministic per seed:
tests/uniaxial_contract.cmake). Each scenario starts the run, kills its whole process group
with SIGKILL at a chosen moment (when a given checkpoint or result appears, or after a fraction
of the uninterrupted run's wall time), then checks:
  - killed: no result.json; every output file under its own name is complete, i.e. equal byte
    for byte to the uninterrupted run's (a partial file would differ); only AtomicFile
    temporaries ("<file>.tmp.<pid>") may be unfinished;
  - resumed: exit 0; result.json equal to the uninterrupted one except wall-clock fields (keys
    with "second" in their name, and "jobs"); every CSV identical; no work directory and no
    temporaries left.
Then the refusals: resuming with other parameters, and with a truncated or a foreign checkpoint,
exits 2 with a message that names the field or the file, and prints nothing on stdout.

    resume_uniaxial.py DEMKIT WORKDIR
"""
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "uniaxial"))
from run_fields import without_wall_clock  # noqa: E402

DEMKIT, WORK = sys.argv[1], sys.argv[2]
BODY = {
    "kind": "uniaxial", "particles": 60, "sigma1": [4000, 8000], "seeds": [3, 4],
    "geometry": {"mould_radius": 2.5e-3, "platen_radius": 3e-3}, "dt_factor": 0.2, "vtk": False,
    "stages": {"consolidation_speed": 0.02, "unconfined_speed": 0.02, "relax_time": 0.01,
               "settle_ke_pe": 1e-4, "inertial_limit": 1e9, "balance_rel_tol": 1e9,
               "post_peak_strain": 0.02},
}
TEMP = re.compile(r"\.tmp\.\d+$")
failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL " + msg, flush=True)


def write_case(name, branching, **override):
    d = dict(BODY, case="tiny/" + name, branching=branching)
    d.update(override)
    path = os.path.join(WORK, "tiny", name + ".json")
    with open(path, "w") as f:
        json.dump(d, f)
    return path


def run(case, out, *extra):
    return subprocess.run([DEMKIT, "run", case, "--out", out, "--quiet", *extra],
                          capture_output=True, text=True)


def files(root):
    out = {}
    for d, _, names in os.walk(root):
        for n in names:
            p = os.path.join(d, n)
            out[os.path.relpath(p, root)] = p
    return out


def same_bytes(a, b):
    with open(a, "rb") as f, open(b, "rb") as g:
        return f.read() == g.read()


def killed_run(case, out, jobs, when):
    """Starts the run, kills its process group when `when(out, elapsed)` is true."""
    shutil.rmtree(out, ignore_errors=True)
    p = subprocess.Popen([DEMKIT, "run", case, "--out", out, "--quiet", "--jobs", str(jobs)],
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                         start_new_session=True)
    t0 = time.monotonic()
    while p.poll() is None and not when(out, time.monotonic() - t0):
        time.sleep(0.002)
    finished = p.poll() is not None
    if not finished:
        os.killpg(p.pid, signal.SIGKILL)
    p.wait()
    try:  # children of the group may still be exiting
        os.killpg(p.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    time.sleep(0.05)
    return not finished


def check_scenario(name, case, ref, jobs, when, resume_jobs):
    out = os.path.join(WORK, name)
    if not killed_run(case, out, jobs, when):
        # only a kill at a wall-time fraction can miss (a machine faster than the reference run)
        print(f"note {name}: the run ended before the kill; scenario not exercised", flush=True)
        return
    have = files(out)
    if "result.json" in have:
        fail(f"{name}: result.json exists after the kill")
    ref_files = files(ref)
    temps = [k for k in have if TEMP.search(k)]
    for k, p in have.items():
        if k.startswith("work" + os.sep) or TEMP.search(k):
            continue
        if k not in ref_files or not same_bytes(p, ref_files[k]):
            fail(f"{name}: {k} after the kill is not the uninterrupted run's file (partial?)")
    r = run(case, out, "--resume", "--jobs", str(resume_jobs))
    if r.returncode != 0:
        fail(f"{name}: --resume exited {r.returncode}: {r.stderr.strip()}")
        return
    with open(os.path.join(out, "result.json")) as f, open(os.path.join(ref, "result.json")) as g:
        a, b = without_wall_clock(json.load(f)), without_wall_clock(json.load(g))
    if a != b:
        fail(f"{name}: resumed result.json differs from the uninterrupted run's")
    now = files(out)
    for k, p in ref_files.items():
        if k.endswith(".csv") and (k not in now or not same_bytes(now[k], p)):
            fail(f"{name}: {k} differs after the resume")
    left = [k for k in now if k.startswith("work" + os.sep) or TEMP.search(k)]
    if left:
        fail(f"{name}: left behind after the resume: {left[:3]}")
    print(f"ok  {name}: killed with {len([k for k in have if k.endswith('.csv')])} curves "
          f"complete and {len(temps)} temporaries, resumed to the same bits", flush=True)


def appears(rel):
    return lambda out, _t: os.path.exists(os.path.join(out, rel))


def after(seconds):
    return lambda _out, t: t >= seconds


def main():
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(os.path.join(WORK, "tiny"))
    branched = write_case("resume", True)
    plain = write_case("resume-plain", False)

    refs = {}
    for case, tag in ((branched, "branched"), (plain, "plain")):
        ref = os.path.join(WORK, "ref-" + tag)
        t0 = time.monotonic()
        r = run(case, ref, "--jobs", "1")
        refs[tag] = (ref, time.monotonic() - t0)
        if r.returncode != 0:
            fail(f"uninterrupted {tag} run exited {r.returncode}: {r.stderr.strip()}")
            return
    ref_b, wall_b = refs["branched"]
    ref_p, wall_p = refs["plain"]

    # Kill moments: at the first checkpoints (fill, crossing), between the path's end and its
    # levels, and at fractions of the run's wall time (wherever they land).
    check_scenario("kill-at-fill", branched, ref_b, 1, appears("work/seed3/fill.ckpt"), 2)
    check_scenario("kill-at-crossing", branched, ref_b, 1, appears("work/seed3/level0.ckpt"), 1)
    check_scenario("kill-at-second-path", branched, ref_b, 2, appears("work/seed4/level1.ckpt"), 2)
    for frac in (0.35, 0.7):
        check_scenario(f"kill-at-{int(frac * 100)}pct", branched, ref_b, 2, after(frac * wall_b), 2)
    check_scenario("kill-plain-after-level", plain, ref_p, 1, appears("work/seed3/level0.json"), 2)

    # Refusals, from a run killed at its first crossing.
    out = os.path.join(WORK, "refusals")
    killed_run(branched, out, 1, appears("work/seed3/level0.ckpt"))
    other = write_case("resume", True, sigma1=[4000, 9000])
    r = run(other, out, "--resume")
    if r.returncode != 2 or "parameters.sigma1" not in r.stderr or r.stdout:
        fail(f"other parameters: exit {r.returncode}, stderr {r.stderr.strip()!r}")
    else:
        print("ok  other parameters refused, naming parameters.sigma1", flush=True)
    write_case("resume", True)  # back to the run's own case

    ck = os.path.join(out, "work", "seed3", "level0.ckpt")
    with open(ck, "rb") as f:
        data = f.read()
    with open(ck, "wb") as f:
        f.write(data[: len(data) // 2])
    r = run(branched, out, "--resume", "--jobs", "1")
    if r.returncode != 2 or "level0.ckpt" not in r.stderr or "truncated" not in r.stderr \
            or r.stdout:
        fail(f"truncated checkpoint: exit {r.returncode}, stderr {r.stderr.strip()!r}")
    else:
        print("ok  truncated checkpoint refused, naming the file", flush=True)

    # A foreign checkpoint: the fill of a case with another time step (same counts) in place of
    # this run's fill.
    out2, out3 = os.path.join(WORK, "foreign"), os.path.join(WORK, "foreign-source")
    killed_run(branched, out2, 1, appears("work/seed3/fill.ckpt"))
    other = write_case("resume-other-dt", True, dt_factor=0.19)
    killed_run(other, out3, 1, appears("work/seed3/fill.ckpt"))
    shutil.copy(os.path.join(out3, "work", "seed3", "fill.ckpt"),
                os.path.join(out2, "work", "seed3", "fill.ckpt"))
    r = run(branched, out2, "--resume", "--jobs", "1")
    if r.returncode != 2 or "fill.ckpt" not in r.stderr or "foreign" not in r.stderr or r.stdout:
        fail(f"foreign checkpoint: exit {r.returncode}, stderr {r.stderr.strip()!r}")
    else:
        print("ok  foreign checkpoint refused: " + r.stderr.strip().splitlines()[-1][:200],
              flush=True)

    r = subprocess.run([DEMKIT, "run", branched, "--resume", "--quiet"], capture_output=True,
                       text=True)
    if r.returncode != 2 or "--resume: needs --out" not in r.stderr or r.stdout:
        fail(f"--resume without --out: exit {r.returncode}, stderr {r.stderr.strip()!r}")
    else:
        print("ok  --resume without --out refused", flush=True)

    never = os.path.join(WORK, "never-ran")
    r = run(branched, never, "--resume")
    if r.returncode != 0 or not os.path.exists(os.path.join(never, "result.json")):
        fail(f"--resume with nothing to resume: exit {r.returncode}")
    else:
        print("ok  --resume with nothing to resume runs from the beginning", flush=True)


main()
if failures:
    print(f"{len(failures)} failure(s)")
    sys.exit(1)
