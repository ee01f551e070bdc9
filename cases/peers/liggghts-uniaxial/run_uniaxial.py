#!/usr/bin/python3
"""Run a kit uniaxial case (SPEC §6, kind "uniaxial") in LIGGGHTS 3.8 and write its curves in the
interchange format of `demkit verify uniaxial`.

    /usr/bin/python3 cases/peers/liggghts-uniaxial/run_uniaxial.py CASE.json --out DIR
        [--variant matched|defaults] [--ranks R] [--dt DT | --kit-result KIT/result.json]
        [--seeds 1,2] [--levels 16000,36000] [--jobs J] [--nice N] [--keep-raw] [--liggghts BIN]

Per seed: one fill (fill.in, written to a restart), then one LIGGGHTS process per sigma1 level
from that restart (level.in); each level's series (liggghts_output.py) goes into
DIR/interchange/seed<S>/sigma<K>kPa/{confined,unloading,unconfined}.csv and DIR/interchange/run.json
(interchange.py; rewritten after every seed, so a run cut short can be judged on the seeds done).
Nothing is measured here: `demkit verify uniaxial --run DIR/interchange --reference ...` measures
sigma_u, eps_a at the peak, eta_f, eta_c and lambda_b with the kit's own code (compare.py).
DIR/result.json holds the run's facts only: per seed the fill (settle time, KE/PE, insertion
seed, wall and CPU seconds) and per level the wall and CPU seconds, steps, sigma_a where the
loading's stop rule fired and eps_a where the unconfined one did (level.in's chunk values); dt,
ranks, variant, the protocol parameters, the seeds LIGGGHTS failed on. Exit 0 ran, 77 LIGGGHTS
missing, 1 a LIGGGHTS run failed, 2 bad input.
"""
import argparse
import json
import os
import shutil
import sys
import time
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.append(os.path.join(HERE, "..", "..", "..", "bench"))
import adapter  # noqa: E402
import interchange  # noqa: E402
from common import run_main  # noqa: E402 (bench/common.py)
import liggghts_output  # noqa: E402
import protocol  # noqa: E402


def die(msg):
    sys.stderr.write(msg + "\n")
    sys.exit(2)


def run_fill(binary, p, v, seed, wdir, ranks, nice):
    os.makedirs(wdir, exist_ok=True)
    vv = dict(v, tdir=HERE, seed=str(adapter.insertion_seed(seed)))
    wall, screen = adapter.run_liggghts(binary, os.path.join(HERE, "fill.in"), vv, wdir, ranks,
                                        "log.fill", nice)
    lines = adapter.demkit_lines(open(os.path.join(wdir, "log.fill"), errors="replace").read())
    settled = [ln for ln in lines if ln.startswith("demkit: settled")]
    if not settled:
        raise RuntimeError("fill did not settle (seed %s): %s" % (seed, lines[-1:] or "no output"))
    kv = dict(tok.split("=") for tok in settled[0].split()[2:])
    return dict(time=float(kv["t"]), ke_pe=float(kv["KE/PE"]), sphere_contacts=float(kv["ncont"]),
                wall_seconds=wall, cpu_seconds=adapter.CPU_SECONDS.get(wdir + "/log.fill"),
                insertion_seed=adapter.insertion_seed(seed))


def _kv(line):
    return dict(tok.split("=", 1) for tok in line.split()[2:] if "=" in tok)


def run_level(binary, p, v, seed, sigma1, fill_dir, wdir, ranks, nice, keep_raw, ich_dir):
    """One level from the fill's restart; its curves into ich_dir; returns the level's facts."""
    os.makedirs(wdir, exist_ok=True)
    vv = dict(v, tdir=HERE, tdir_out=fill_dir, fillrestart=os.path.join(fill_dir, "fill.restart"),
              sigma1=adapter.fmt(sigma1))
    wall, _ = adapter.run_liggghts(binary, os.path.join(HERE, "level.in"), vv, wdir, ranks,
                                   "log.level", nice)
    series = liggghts_output.read_liggghts_series(os.path.join(wdir, "level_series.txt"))
    lines = adapter.demkit_lines(open(os.path.join(wdir, "log.level"), errors="replace").read())
    interchange.write_level(ich_dir, series, interchange.events(lines), p, sigma1)
    res = dict(sigma1=sigma1, wall_seconds=wall,
               cpu_seconds=adapter.CPU_SECONDS.get(wdir + "/log.level"),
               steps=int(series["step"][-1] - series["step"][0]))
    # where level.in's stop rules fired (the chunk's last step, between two series rows)
    for ln in lines:
        if ln.startswith("demkit: loaded"):
            res["sigma_cross"] = float(_kv(ln)["sigma_a"])
        if ln.startswith("demkit: unconfined done"):
            res["unconfined_stop_strain"] = float(_kv(ln)["ea"])
    if not keep_raw:
        for fn in ("contacts.txt", "log.level"):
            try:
                os.remove(os.path.join(wdir, fn))
            except OSError:
                pass
    return res


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("case")
    ap.add_argument("--out", required=True)
    ap.add_argument("--variant", default="matched", choices=("matched", "defaults"))
    ap.add_argument("--ranks", type=int, default=1)
    ap.add_argument("--dt", type=float)
    ap.add_argument("--kit-result", help="take dt from the kit's result.json of the same case")
    ap.add_argument("--seeds")
    ap.add_argument("--levels")
    ap.add_argument("--jobs", type=int, default=1, help="level processes at a time")
    ap.add_argument("--nice", type=int, default=0)
    ap.add_argument("--keep-raw", action="store_true")
    ap.add_argument("--liggghts")
    ap.add_argument("--quiet", action="store_true")
    a = ap.parse_args(argv)

    try:
        case = json.load(open(a.case))
    except (OSError, ValueError) as e:
        die("%s: cannot read the case: %s" % (a.case, e))
    if case.get("kind") != "uniaxial":
        die("%s: kind: must be \"uniaxial\" (got %r)" % (a.case, case.get("kind")))
    p = protocol.protocol(case)
    if a.kit_result:
        p["dt"] = float(json.load(open(a.kit_result))["dt"])
        protocol.derive(p)
    if a.dt:
        p["dt"] = a.dt
        protocol.derive(p)
    if a.seeds:
        p["seeds"] = [int(s) for s in a.seeds.split(",")]
    if a.levels:
        p["sigma1"] = [float(s) for s in a.levels.split(",")]
    binary = adapter.find_liggghts(a.liggghts)
    if binary is None:
        print("liggghts not installed: skipped")
        return 77

    out = os.path.abspath(a.out)
    os.makedirs(out, exist_ok=True)
    # the interchange files are this run's only (run.json lists the seeds done)
    shutil.rmtree(os.path.join(out, "interchange"), ignore_errors=True)
    raw = os.path.join(out, "raw")
    v = adapter.liggghts_vars(p, a.variant)
    t0 = time.monotonic()
    seeds, failed = [], []
    log = (lambda *x: None) if a.quiet else (lambda *x: sys.stderr.write(" ".join(map(str, x)) + "\n"))
    for seed in p["seeds"]:
        fdir = os.path.join(raw, "seed%d" % seed, "fill")
        log("liggghts-uniaxial: seed %d fill (%d bodies, dt %.4g s, %d rank(s))"
            % (seed, p["n_bodies"], p["dt"], a.ranks))
        # A LIGGGHTS error in one seed (e.g. "Lost atoms" from fix multisphere) is an outcome of
        # the peer code, not of the adapter: the seed is recorded as failed with LIGGGHTS' last
        # lines and the study goes on with the others (the verdict states n per level).
        try:
            fill = run_fill(binary, p, v, seed, fdir, a.ranks, a.nice)
            adapter.write_disk_stl(os.path.join(fdir, "disk.stl"), p["platen_radius"])
            log("  settled at t = %.4f s in %.1f s wall" % (fill["time"], fill["wall_seconds"]))

            def one(s1, seed=seed, fdir=fdir):
                wdir = os.path.join(raw, "seed%d" % seed, "%gkPa" % (s1 / 1000))
                ich = os.path.join(out, "interchange", "seed%d" % seed, "sigma%gkPa" % (s1 / 1000))
                return run_level(binary, p, v, seed, s1, fdir, wdir, a.ranks, a.nice, a.keep_raw,
                                 ich)
            with ThreadPoolExecutor(max_workers=max(1, a.jobs)) as ex:
                results = list(ex.map(one, p["sigma1"]))
        except RuntimeError as e:
            msg = str(e).strip().splitlines()
            failed.append(dict(seed=seed, error=msg[-1] if msg else "LIGGGHTS failed",
                               where=msg[0] if msg else ""))
            log("  seed %d FAILED in LIGGGHTS: %s" % (seed, failed[-1]["error"]))
            # its levels done so far are not a run of the seed: not in the interchange files
            shutil.rmtree(os.path.join(out, "interchange", "seed%d" % seed), ignore_errors=True)
            if not a.keep_raw:
                shutil.rmtree(os.path.join(raw, "seed%d" % seed), ignore_errors=True)
            write_result(out, case, binary, a, p, seeds, t0, failed)
            continue
        for res in results:
            log("  sigma1 %g kPa: loading stopped at sigma_a = %.1f Pa, unconfined at eps_a = %.4f,"
                " %.1f s wall" % (res["sigma1"] / 1000, res.get("sigma_cross", float("nan")),
                                  res.get("unconfined_stop_strain", float("nan")),
                                  res["wall_seconds"]))
        seeds.append(dict(seed=seed, fill=fill, levels=results))
        if not a.keep_raw:
            shutil.rmtree(os.path.join(raw, "seed%d" % seed), ignore_errors=True)
        write_result(out, case, binary, a, p, seeds, t0, failed)
        interchange.write_run_json(os.path.join(out, "interchange", "run.json"), p, case,
                                   a.variant, "LIGGGHTS-PUBLIC", [s["seed"] for s in seeds],
                                   p["sigma1"])
    result = write_result(out, case, binary, a, p, seeds, t0, failed)
    log("liggghts-uniaxial: wrote %s (%.1f s)" % (os.path.join(out, "result.json"),
                                                 result["wall_seconds"]))
    if not seeds:
        raise RuntimeError("LIGGGHTS failed on every seed: %s" % failed)
    return 0


def write_result(out, case, binary, a, p, seeds, t0, failed):
    """result.json: the run's facts from the seeds done so far (written after every seed);
    `failed` lists the seeds LIGGGHTS stopped on, with its message. No measures: those are
    `demkit verify uniaxial`'s, from OUT/interchange."""
    result = dict(case=case.get("case"), code="LIGGGHTS-PUBLIC 3.8.0 (Debian %s)" % binary,
                  variant=a.variant, ranks=a.ranks, dt=p["dt"], sigma1=p["sigma1"],
                  interchange="interchange",
                  measured_by="demkit verify uniaxial --run %s" % os.path.join(out, "interchange"),
                  parameters={k: p[k] for k in sorted(p) if k != "from_case"},
                  from_case=p["from_case"], seeds=seeds)
    result["fill_time"] = {"per_seed": [s["fill"]["time"] for s in seeds]}
    result["seeds_done"] = len(seeds)
    result["seeds_failed"] = failed
    result["cpu_seconds"] = sum((s["fill"].get("cpu_seconds") or 0) +
                                sum(e.get("cpu_seconds") or 0 for e in s["levels"])
                                for s in seeds)
    result["wall_seconds"] = time.monotonic() - t0
    tmp = os.path.join(out, "result.json.tmp")
    with open(tmp, "w") as f:
        json.dump(result, f, indent=1)
        f.write("\n")
    os.replace(tmp, os.path.join(out, "result.json"))
    return result


if __name__ == "__main__":
    run_main(main, "liggghts-uniaxial", 1)
