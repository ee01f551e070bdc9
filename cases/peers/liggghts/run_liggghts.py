#!/usr/bin/python3
"""Run LIGGGHTS 3.8's EEPA ("pair_style gran model edinburgh/stiffness") on demkit's standard
single-contact paths and turn its output into demkit traces.

    /usr/bin/python3 cases/peers/liggghts/run_liggghts.py --out OUT [--only SUBSTR] [--keep-raw]

For every variant it writes
    OUT/<variant>.trace.csv   t,delta,delta_dot,f_n[,f_hys],delta_p  (SI, SPEC sign conventions)
    OUT/<variant>.params.json the equivalent demkit contact-law block (SPEC §9 keys + mass_star)
and OUT/summary.json (LIGGGHTS settings per variant, restitution of the collisions).
Exit 0 when it ran, 77 (ctest's skip code) when no LIGGGHTS binary is found, 1 on a failure.

The parameter mapping and the evidence for it are in README.md next to this file.
"""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.append(os.path.join(HERE, "..", "..", "..", "bench"))
from common import run_main  # noqa: E402 (bench/common.py)

# ---------------------------------------------------------------------------------------------
# The standard paths and the variant matrix
# ---------------------------------------------------------------------------------------------
DIAM = 1.0e-3          # m, both spheres
RHO = 10000.0          # kg/m^3  -> m = 5.236e-6 kg, m* = 2.618e-6 kg
K1, K2, KADH = 1000.0, 3500.0, 500.0   # N/m for n = 1
F0 = -0.003            # N
DELTA_REF = 1.0e-5     # m: for n != 1 the stiffnesses are k[N/m^n] = k[N/m] * DELTA_REF^(1-n),
                       # so k1 delta^n equals the n = 1 force at delta = DELTA_REF
MU = 0.5               # coefficientFriction (irrelevant head-on, recorded for completeness)

# (a) prescribed overlap schedule, in m: load, partial unload, reload past the old maximum,
# deep unload into the adhesive branch, reload from it past every earlier maximum, separation,
# then a fresh contact (history must be gone: virgin k1 loading again) and a final separation.
PATH_DELTAS = [-1e-6, 20e-6, 16e-6, 24e-6, 5e-6, 30e-6, -2e-6, 10e-6, -1e-6]
PATH_RATE = 0.02       # m/s, |d delta/dt| on every stage
PATH_DT = 1e-7         # s  -> 2e-9 m of overlap per step
PATH_EVERY = 10        # dump every 10 steps -> 2e-8 m per trace row (all stage ends are rows)

# (b) free head-on collision
V0 = 0.1               # m/s relative approach speed
COLL_GAP = 0.5e-6      # m initial gap
COLL_DT = 1e-7         # s (contact time ~1.6e-4 s -> ~1600 steps in contact)
COLL_STEPS = 8000      # 0.8 ms: enough for every rebound; a captured pair is still in contact


def law_for(n, f0, adh, e, chi=None):
    chi = n if chi is None else chi
    k1 = K1 * DELTA_REF ** (1.0 - n)
    kadh = KADH * DELTA_REF ** (1.0 - chi) if adh else 0.0   # N/m^chi
    return dict(n=n, chi=chi, k1=k1, k2_over_k1=K2 / K1, kadh_over_k1=kadh / k1, f0=f0, e=e)


def variants():
    """name -> dict(kind, law, fixKc, limitForce)."""
    out = {}
    for kind in ("path", "coll"):
        for n in (1.0, 1.5):
            for f0 in (0.0, F0):
                for adh in (False, True):
                    for e in (1.0, 0.4):
                        name = "%s-n%s-f0%s-kadh%s-e%s" % (
                            kind, "1" if n == 1.0 else "1.5", "0" if f0 == 0 else "m3",
                            "0" if not adh else "500", "1" if e == 1.0 else "0.4")
                        out[name] = dict(kind=kind, law=law_for(n, f0, adh, e),
                                         fixKc="on", limitForce="off")
    # a separate adhesive exponent chi != n (SPEC's optional extension; LIGGGHTS' adhesionExponent)
    out["path-n1-chi1.5-f0m3-kadh500-e1"] = dict(kind="path", law=law_for(1.0, F0, True, 1.0, chi=1.5),
                                                fixKc="on", limitForce="off")
    # LIGGGHTS' defaults, to document them: limitForce on (default) ...
    for kind in ("path", "coll"):
        for adh in (False, True):
            name = "%s-n1-f00-kadh%s-e0.4-limitForce" % (kind, "500" if adh else "0")
            out[name] = dict(kind=kind, law=law_for(1.0, 0.0, adh, 0.4), fixKc="on", limitForce="on")
    # ... and fixKc off (default; k_adh then comes from surfaceEnergy = 0, i.e. kadh = 0)
    for kind in ("path", "coll"):
        for n in (1.0, 1.5):
            for f0 in (0.0, F0):
                name = "%s-n%s-f0%s-kadh0-e0.4-fixKcOff" % (kind, "1" if n == 1.0 else "1.5",
                                                           "0" if f0 == 0 else "m3")
                out[name] = dict(kind=kind, law=law_for(n, f0, False, 0.4), fixKc="off",
                                 limitForce="off")
    return out


# ---------------------------------------------------------------------------------------------
# Running LIGGGHTS
# ---------------------------------------------------------------------------------------------
def find_liggghts(explicit=None):
    if explicit is not None:
        return explicit if os.path.isfile(explicit) and os.access(explicit, os.X_OK) else None
    env = os.environ.get("LIGGGHTS_BIN")
    cands = [env] if env else []
    for name in ("liggghts", "lmp_liggghts", "lmp_auto", "lmp_ubuntu"):
        p = shutil.which(name)
        if p:
            cands.append(p)
    cands += ["/usr/bin/liggghts", "/usr/bin/lmp_liggghts", "/usr/local/bin/liggghts"]
    for c in cands:
        if c and os.path.isfile(c) and os.access(c, os.X_OK):
            return c
    return None


def fmt(x):
    return repr(float(x))


def liggghts_vars(v):
    law = v["law"]
    var = dict(e=fmt(law["e"]), mu=fmt(MU), k1=fmt(law["k1"]), k2_over_k1=fmt(law["k2_over_k1"]),
               kadh_over_k1=fmt(law["kadh_over_k1"]), f0=fmt(law["f0"]), n=fmt(law["n"]),
               chi=fmt(law["chi"]), gamma_surf="0.0", fixKc=v["fixKc"], limitForce=v["limitForce"],
               diam=fmt(DIAM), rho=fmt(RHO), tdir=HERE)
    if v["kind"] == "path":
        var.update(dt=fmt(PATH_DT), every=str(PATH_EVERY), x2=fmt(DIAM - PATH_DELTAS[0]))
        per_step = PATH_RATE * PATH_DT
        for i in range(1, len(PATH_DELTAS)):
            dd = PATH_DELTAS[i] - PATH_DELTAS[i - 1]
            nst = int(round(abs(dd) / per_step))
            assert nst % PATH_EVERY == 0 and abs(nst * per_step - abs(dd)) < 1e-15
            var["n%d" % i] = str(nst)
            var["u%d" % i] = fmt(-math.copysign(PATH_RATE, dd))  # atom 2 moves -x to approach
    else:
        var.update(dt=fmt(COLL_DT), every="1", x2=fmt(DIAM + COLL_GAP), v0=fmt(V0),
                   nsteps=str(COLL_STEPS))
    return var


def run_one(exe, name, v, rawdir):
    wd = os.path.join(rawdir, name)
    os.makedirs(wd, exist_ok=True)
    for f in ("atoms.dump", "pair.dump"):
        if os.path.exists(os.path.join(wd, f)):
            os.remove(os.path.join(wd, f))
    inp = os.path.join(HERE, "path.in" if v["kind"] == "path" else "collision.in")
    cmd = [exe, "-in", inp, "-log", "log.liggghts", "-screen", "none", "-echo", "none"]
    for k, val in liggghts_vars(v).items():
        cmd += ["-var", k, val]
    with open(os.path.join(wd, "command.txt"), "w") as fh:
        fh.write(" ".join(cmd) + "\n")
    env = dict(os.environ)
    # a serial run: keep Open MPI's singleton start-up cheap (no orted, no network transports);
    # this takes LIGGGHTS' start from ~0.9 s to ~0.3 s. A user's own settings win.
    for k, val in (("OMPI_MCA_ess_singleton_isolated", "1"), ("OMPI_MCA_btl", "self"),
                   ("OMPI_MCA_pml", "ob1")):
        env.setdefault(k, val)
    r = subprocess.run(cmd, cwd=wd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                       timeout=120, env=env)
    if r.returncode != 0 or not os.path.exists(os.path.join(wd, "pair.dump")):
        log = open(os.path.join(wd, "log.liggghts")).read() if os.path.exists(
            os.path.join(wd, "log.liggghts")) else ""
        errs = [l for l in (log + r.stdout).splitlines() if "ERROR" in l]
        raise RuntimeError("%s: liggghts failed (rc %d): %s" % (name, r.returncode,
                                                                 "; ".join(errs) or r.stdout[-500:]))
    return wd


# ---------------------------------------------------------------------------------------------
# Parsing the dumps
# ---------------------------------------------------------------------------------------------
def read_atoms(path):
    """dump custom: id mass x y z vx vy vz fx fy fz, 2 atoms, sorted by id."""
    with open(path) as fh:
        lines = fh.read().splitlines()
    blk = 9 + 2
    if len(lines) % blk:
        raise RuntimeError(path + ": unexpected layout")
    lines = np.array(lines, dtype=object).reshape(-1, blk)
    steps = lines[:, 1].astype(np.int64)
    a1 = np.array([l.split() for l in lines[:, 9]], dtype=float)
    a2 = np.array([l.split() for l in lines[:, 10]], dtype=float)
    assert np.all(a1[:, 0] == 1) and np.all(a2[:, 0] == 2)
    return steps, a1, a2


def read_pairs(path):
    """dump local of compute pair/gran/local id force history delta: 14 columns
    (id1 id2 periodic, fx fy fz, deltaMax|deltan_p_max, old_delta, kc, fo, shear x3, delta)."""
    rec = {}
    with open(path) as fh:
        it = iter(fh)
        for line in it:
            if line.startswith("ITEM: TIMESTEP"):
                step = int(next(it))
            elif line.startswith("ITEM: NUMBER OF ENTRIES"):
                nent = int(next(it))
            elif line.startswith("ITEM: ENTRIES"):
                for _ in range(nent):
                    vals = [float(x) for x in next(it).split()]
                    rec[step] = vals
    return rec


def build_trace(name, v, wd):
    steps, a1, a2 = read_atoms(os.path.join(wd, "atoms.dump"))
    pairs = read_pairs(os.path.join(wd, "pair.dump"))
    dt = PATH_DT if v["kind"] == "path" else COLL_DT
    m1, m2 = a1[:, 1], a2[:, 1]
    mass_star = float(m1[0] * m2[0] / (m1[0] + m2[0]))
    x1, x2 = a1[:, 2:5], a2[:, 2:5]
    v1, v2 = a1[:, 5:8], a2[:, 5:8]
    f1 = a1[:, 8:11]
    sep = x2 - x1
    dist = np.sqrt((sep ** 2).sum(axis=1))
    nhat = sep / dist[:, None]
    delta = DIAM - dist                                   # r1 + r2 - |x1 - x2|
    f_n = -(f1 * nhat).sum(axis=1)                        # force on atom 1 along -n: + = repulsive
    if v["kind"] == "path":
        # prescribed: the dumped velocities are the ones the dashpot used (fix move linear)
        delta_dot = -((v2 - v1) * nhat).sum(axis=1)
    else:
        # free (velocity Verlet): the dashpot at step k used the half-step velocity
        # v(k-1/2) = (x_k - x_{k-1})/dt, i.e. the backward difference of the overlap
        delta_dot = np.empty_like(delta)
        delta_dot[1:] = (delta[1:] - delta[:-1]) / dt
        delta_dot[0] = -((v2[0] - v1[0]) * nhat[0]).sum()
        # the dumped full-step velocity is kept for the restitution
    law = v["law"]
    k1 = law["k1"]
    k2 = k1 * law["k2_over_k1"]
    lam = 1.0 - k1 / k2
    delta_p = np.zeros_like(delta)
    lig_delta = np.full_like(delta, np.nan)
    kc = np.zeros_like(delta)
    for i, s in enumerate(steps):
        p = pairs.get(int(s))
        if p is None:
            continue
        lig_delta[i] = p[13]
        kc[i] = p[8]
        if v["fixKc"] == "on":
            delta_p[i] = (lam ** (1.0 / law["n"])) * p[6] if lam > 0 else 0.0  # history = deltaMax
        else:
            delta_p[i] = p[6]                                                   # history = delta_p
    in_contact = ~np.isnan(lig_delta)
    qa = dict(max_abs_delta_positions_vs_liggghts=float(np.nanmax(np.abs(lig_delta - delta)))
              if in_contact.any() else None,
              rows_in_contact=int(in_contact.sum()),
              contact_rows_with_positive_delta=bool(np.all(delta[in_contact] > 0)))
    beta = 0.0
    if law["e"] < 1.0:
        beta = math.sqrt(4.0 * mass_star * k1 / (1.0 + (math.pi / math.log(law["e"])) ** 2))
    cols = dict(t=steps * dt, delta=delta, delta_dot=delta_dot + 0.0, f_n=f_n + 0.0)  # no "-0"
    if v["limitForce"] == "off":
        # no clipping: LIGGGHTS' Fn = Fn_contact + f0 - gamman*vn exactly, so f_hys is recoverable
        cols["f_hys"] = np.where(in_contact, f_n - beta * delta_dot, 0.0)
    cols["delta_p"] = delta_p
    extra = dict(mass_star=mass_star, beta_n=beta, qa=qa)
    if v["kind"] == "coll":
        vrel_end = -((v2[-1] - v1[-1]) * nhat[-1]).sum()          # delta_dot at the end
        captured = bool(delta[-1] > 0)
        touched = np.nonzero(delta > 0)[0]
        extra["restitution"] = None if captured else float(-vrel_end / V0)
        extra["captured"] = captured
        if len(touched) and not captured:
            extra["contact_time"] = float((touched[-1] - touched[0] + 1) * dt)
        extra["delta_max"] = float(delta.max())
        extra["kc_history_max"] = float(kc.max())
    return cols, extra


def params_block(v, mass_star):
    law = v["law"]
    k1 = law["k1"]
    return {
        "k1": k1,
        "k2": k1 * law["k2_over_k1"],          # LIGGGHTS: k2 = kn * kn2k1
        "f0": law["f0"],
        "kadh": k1 * law["kadh_over_k1"],      # fixKc on: k_adh = kn2kc * kn
        "n": law["n"],
        "chi": law["chi"],
        "e": law["e"],
        "kt": k1,                              # LIGGGHTS: kt = kn (not 2/7 k1)
        "mu": MU,
        "mu_r": 0.0,                           # no rolling model
        "friction_limit": "total-normal",      # tangential history: |Ft| <= mu |Fn|
        "limit_force": v["limitForce"] == "on",
        "mass_star": mass_star,
    }


def write_csv(path, cols):
    names = list(cols)
    arr = np.column_stack([np.asarray(cols[k], dtype=float) for k in names])
    with open(path, "w") as fh:
        fh.write(",".join(names) + "\n")
        for row in arr:
            fh.write(",".join("%.17g" % x for x in row) + "\n")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--out", default="liggghts-out", help="output directory (default ./liggghts-out)")
    ap.add_argument("--only", action="append", default=[], help="run only variants containing SUBSTR")
    ap.add_argument("--keep-raw", action="store_true", help="keep OUT/raw/<variant>/ dumps and logs")
    ap.add_argument("--list", action="store_true", help="list the variants and exit")
    ap.add_argument("--liggghts", help="the LIGGGHTS binary (default: $LIGGGHTS_BIN, liggghts or "
                    "lmp_liggghts on PATH, /usr/bin/liggghts)")
    a = ap.parse_args(argv)
    vs = variants()
    if a.only:
        vs = {k: v for k, v in vs.items() if any(s in k for s in a.only)}
    if a.list:
        for k, v in vs.items():
            print(k, json.dumps(v["law"]), "fixKc", v["fixKc"], "limitForce", v["limitForce"])
        return 0
    exe = find_liggghts(a.liggghts)
    if exe is None:
        print("liggghts not installed: skipped")
        return 77
    os.makedirs(a.out, exist_ok=True)
    rawdir = os.path.join(a.out, "raw")
    summary = dict(liggghts=exe, model="edinburgh/stiffness", variants={})
    t0 = time.time()
    for name, v in vs.items():
        wd = run_one(exe, name, v, rawdir)
        cols, extra = build_trace(name, v, wd)
        write_csv(os.path.join(a.out, name + ".trace.csv"), cols)
        with open(os.path.join(a.out, name + ".params.json"), "w") as fh:
            json.dump(params_block(v, extra["mass_star"]), fh, indent=2)
            fh.write("\n")
        summary["variants"][name] = dict(kind=v["kind"], liggghts_settings=dict(
            fixKc=v["fixKc"], limitForce=v["limitForce"], tangential_damping="on",
            **{k: v["law"][k] for k in ("k1", "k2_over_k1", "kadh_over_k1", "f0", "n", "chi", "e")}),
            **extra)
        if not a.keep_raw:
            shutil.rmtree(wd)
        msg = "%-42s rows %6d" % (name, len(cols["t"]))
        if v["kind"] == "coll":
            msg += "  e_out = %s" % ("captured" if extra["captured"] else "%.6f" % extra["restitution"])
        print(msg, flush=True)
    if not a.keep_raw and os.path.isdir(rawdir) and not os.listdir(rawdir):
        os.rmdir(rawdir)
    summary["path"] = dict(deltas_m=PATH_DELTAS, rate_m_per_s=PATH_RATE, dt=PATH_DT, every=PATH_EVERY)
    summary["collision"] = dict(v0=V0, gap=COLL_GAP, dt=COLL_DT, steps=COLL_STEPS)
    with open(os.path.join(a.out, "summary.json"), "w") as fh:
        json.dump(summary, fh, indent=2)
        fh.write("\n")
    print("%d variants in %.1f s -> %s" % (len(vs), time.time() - t0, a.out))
    return 0


if __name__ == "__main__":
    run_main(main, "run_liggghts", 1)
