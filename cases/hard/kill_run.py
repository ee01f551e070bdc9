#!/usr/bin/env python3
"""A `demkit run` killed at any moment leaves its outputs complete or absent (issue 10 item 6).

Runs a scene with a CSV series and VTK snapshots once to the end, then again several times,
killed (SIGKILL: no destructor, no cleanup) at spread-out moments. Every output file that exists
under its final name after a kill must be byte-identical to the uninterrupted run's file of that
name (the run is deterministic); anything else may only be an uncommitted temporary
("<name>.tmp.<pid>", which a kill cannot remove). Exit 0 pass, 1 fail.

    kill_run.py --demkit build/demkit --work DIR
"""
import argparse
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time

TMP = re.compile(r"\.tmp\.\d+$")


def case(path):
    law = {"k1": 1000, "k2": 3500, "f0": 0, "kadh": 0, "e": 0.4, "mu": 0.5}
    hm = {"G": 1e7, "nu": 0.3, "G_wall": 1e10, "nu_wall": 0.25, "mu_wall": 0.1, "e": 0.4}
    scene = {"dt_factor": 0.1, "duration": 0.06, "gravity": [0, 0, -9.81], "seed": 3, "materials": {"default": law},
             "bodies": [{"generate": {"count": 150, "sphere": {"radius": 5e-4}, "density": 1e4,
                                      "region": {"box": {"min": [-4e-3, -4e-3, 0], "max": [4e-3, 4e-3, 2e-2]}}}}],
             "walls": [{"name": "floor", "plane": {"point": [0, 0, 0], "normal": [0, 0, 1]}, "law": {"hertz_mindlin": hm}}],
             "outputs": {"csv": {"file": "series.csv", "every": 20, "columns": ["t", "kinetic_energy", "wall:floor.load"]},
                         "vtk": {"prefix": "vtk/snap", "every": 500}}}
    c = {"case": "hard/kill-run", "description": "outputs of a killed run", "labels": ["hard"], "kind": "scene", "scene": scene,
         "measure": {"ke": {"probe": {"kinetic_to_potential": {}}, "truth": {"zero": {}},
                            "tolerance": {"abs_tol": 1e9, "why": "not checked here: this case only produces outputs"}}}}
    os.makedirs(os.path.dirname(path), exist_ok=True)
    json.dump(c, open(path, "w"))


# Wall-clock timings are the one thing two runs of the same case legitimately differ in: the run's
# summary JSON carries them ("seconds", "wall_seconds"). They are dropped before comparing; every
# other byte of every output must match.
TIMING_KEYS = ("seconds", "wall_seconds")


def without_timings(v):
    if isinstance(v, dict):
        return {k: without_timings(x) for k, x in v.items() if k not in TIMING_KEYS}
    if isinstance(v, list):
        return [without_timings(x) for x in v]
    return v


def content(name, data):
    if name.endswith(".json"):
        try:
            return json.dumps(without_timings(json.loads(data)), sort_keys=True).encode()
        except ValueError:
            return data  # a truncated JSON stays different from the complete one
    return data


def files(d):
    out = {}
    for root, _, names in os.walk(d):
        for n in names:
            p = os.path.join(root, n)
            name = os.path.relpath(p, d)
            out[name] = content(name, open(p, "rb").read())
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--demkit", required=True)
    ap.add_argument("--work", required=True)
    a = ap.parse_args()
    shutil.rmtree(a.work, ignore_errors=True)
    cf = os.path.join(a.work, "cases", "hard", "kill-run.json")
    case(cf)
    t0 = time.time()
    full_dir = os.path.join(a.work, "full")
    subprocess.run([a.demkit, "run", cf, "--out", full_dir], check=True, stdout=subprocess.DEVNULL)
    wall = time.time() - t0
    full = files(full_dir)
    if not any(k.endswith(".csv") for k in full) or not any(k.endswith(".vtk") for k in full):
        print("the uninterrupted run wrote no CSV/VTK outputs: %s" % sorted(full))
        return 1
    bad, complete, temps = [], 0, 0
    for i, frac in enumerate((0.1, 0.3, 0.5, 0.7, 0.9, 0.97)):
        d = os.path.join(a.work, "kill%d" % i)
        p = subprocess.Popen([a.demkit, "run", cf, "--out", d], stdout=subprocess.DEVNULL)
        time.sleep(frac * wall)
        p.send_signal(signal.SIGKILL)
        p.wait()
        for name, data in files(d).items():
            if TMP.search(name):
                temps += 1
            elif full.get(name) != data:
                bad.append("kill at %.0f %%: %s is %s" % (100 * frac, name, "not an output of the full run" if name not in full else "partial/different"))
            else:
                complete += 1
    print("uninterrupted run %.1f s, %d files; after 6 kills: %d complete outputs, %d leftover temporaries, %d bad"
          % (wall, len(full), complete, temps, len(bad)))
    for b in bad:
        print("  " + b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
