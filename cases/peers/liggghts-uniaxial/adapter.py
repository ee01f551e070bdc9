"""Turn SPEC §6 protocol parameters (protocol.py) into LIGGGHTS 3.8 runs of fill.in / level.in.

The .in files take every number as a `-var`; liggghts_vars() is the whole mapping. Variants:
  matched   LIGGGHTS set up as close to the kit's run as it can be (limitForce off, fixKc on,
            exact mass and inertia of the paired particle, rolling_friction cdt with mu_r)
  defaults  what a LIGGGHTS user gets by default (limitForce on for particles, mass and inertia
            from the template's Monte Carlo integration)
"""
import math
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "liggghts"))
from run_liggghts import find_liggghts  # noqa: E402  (the peer's binary lookup)

# insertion seeds must be primes > 10000 (fix insert/pack refuses others)
PRIMES = [10007, 10009, 10037, 10039, 10061, 10067, 10069, 10079, 10091, 10093, 10099, 10103]


def insertion_seed(kit_seed):
    return PRIMES[(int(kit_seed) - 1) % len(PRIMES)]


def fmt(x):
    return repr(float(x))


def liggghts_vars(p, variant="matched"):
    """Every -var of fill.in/level.in/model.in/box.in from the protocol dict."""
    k1 = p["k1"]
    # wide enough that bodies rolling off the free-standing sample stay on the bottom platen
    # (the kit's floor is an infinite plane; LIGGGHTS deletes atoms that leave its box)
    box = p["platen_radius"] + 10.0e-3
    rs = p["d"] / 2.0
    v = dict(
        xlo=fmt(-box), xhi=fmt(box), zlo=fmt(-1.0e-3), zhi=fmt(p["mould_top"] + 2.0e-3),
        skin=fmt(0.1 * p["d"]),
        e=fmt(p["e"]), ew=fmt(p["e_wall"]), mu=fmt(p["mu"]), mu_w=fmt(p["mu_platen"]),
        mu_r=fmt(p["mu_r"]), k1=fmt(k1), k2r=fmt(p["k2"] / k1), kcr=fmt(p["kadh"] / k1),
        f0=fmt(p["f0"]), n=fmt(p["n"]),
        Ep=fmt(p["E_particle"]), Ew=fmt(p["E_wall"]), nup=fmt(p["nu_particle"]),
        nuw=fmt(p["nu_wall"]),
        rolling="cdt" if p["mu_r"] > 0 else "off",
        limitForce="off" if variant == "matched" else "on",
        clampWall="on" if p["clamp_tension"] else "off",
        dt=fmt(p["dt"]), g=fmt(p["g"]), rho=fmt(p["rho"]),
        hc=fmt(p["centre_distance"] / 2.0), rs=fmt(rs),
        Rm=fmt(p["mould_radius"]), Rrain=fmt(p["rain_radius"]),
        zrain_lo=fmt(p["rain_z0"]), zrain_hi=fmt(p["rain_z1"]),
        nbodies=str(int(p["n_bodies"])), mbody=fmt(p["body_mass"]),
        Rd=fmt(p["platen_radius"]), gap=fmt(p["platen_gap"]), area=fmt(p["area"]),
        v1=fmt(p["v_consolidate"]), v2=fmt(p["v_unconfined"]),
        ke_pe=fmt(p["settle_ke_pe"]), dz_rel=fmt(p["settle_dz"]),
        de_after_peak=fmt(p["strain_after_peak"]), ea_max=fmt(p["strain_max"]),
        arm_strain=fmt(p["arm_strain"]), drop=fmt(p["unconfined_drop"]),
    )
    win = max(1, int(round(p["settle_window"] / p["dt"])))
    v["win_steps"] = str(win)
    v["max_windows"] = str(int(math.ceil(p["settle_max_time"] / (win * p["dt"]))))
    v["relax_steps"] = str(int(round(p["relax_time"] / p["dt"])))
    # stop rules are checked every `chunk` steps (<= 1 um of platen travel at v1)
    v["chunk"] = str(max(1, int(1.0e-6 / (p["v_consolidate"] * p["dt"]))))
    v["max_chunks"] = str(10 ** 7)
    v["print_every"] = str(p.get("print_every", 20))
    v["thermo_every"] = str(100000)
    v["dump_every_c"] = str(p.get("dump_every_c", 2000))
    v["dump_every_u"] = str(p.get("dump_every_u", 200))
    if variant == "matched":
        m, ia, it = p["body_mass"], p["inertia_axial"], p["inertia_trans"]
        v["massprops"] = ("mass %s inertia_tensor %s 0.0 0.0 %s 0.0 %s use_density"
                          % (fmt(m), fmt(ia), fmt(it), fmt(it)))
    else:
        v["massprops"] = ""
    return v


def write_disk_stl(path, radius, nseg=72):
    """A flat disk in the plane z = 0 (triangle fan, normals +z), ASCII STL."""
    with open(path + ".tmp", "w") as f:
        f.write("solid platen\n")
        for i in range(nseg):
            a0, a1 = 2 * math.pi * i / nseg, 2 * math.pi * (i + 1) / nseg
            pts = [(0.0, 0.0), (radius * math.cos(a0), radius * math.sin(a0)),
                   (radius * math.cos(a1), radius * math.sin(a1))]
            f.write(" facet normal 0 0 1\n  outer loop\n")
            for x, y in pts:
                f.write("   vertex %.12e %.12e 0\n" % (x, y))
            f.write("  endloop\n endfacet\n")
        f.write("endsolid platen\n")
    os.replace(path + ".tmp", path)


def mpi_env():
    env = dict(os.environ)
    env.setdefault("OMPI_MCA_ess_singleton_isolated", "1")
    env.setdefault("OMPI_MCA_btl", "self,vader")
    env.setdefault("OMPI_MCA_pml", "ob1")
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    env.setdefault("OMPI_MCA_rmaps_base_oversubscribe", "1")
    env.setdefault("OMPI_MCA_mpi_yield_when_idle", "1")  # ranks share cores with other work
    return env


CPU_SECONDS = {}  # user + system seconds of each LIGGGHTS run (children included), by run


def run_liggghts(binary, infile, vars_, cwd, ranks=1, log="log.liggghts", nice=0):
    """Run one LIGGGHTS input in cwd; returns (wall seconds, screen text). Raises on failure."""
    cmd = []
    if nice:
        cmd += ["nice", "-n", str(nice)]
    if ranks > 1:
        cmd += ["mpirun", "-np", str(ranks), "--bind-to", "none"]
    cmd += [binary, "-in", infile, "-log", log, "-echo", "none"]
    for k, val in vars_.items():
        cmd += ["-var", k, val if val != "" else " "]
    with open(os.path.join(cwd, "command.txt"), "a") as f:
        f.write(" ".join("'%s'" % c if (" " in c or c == "") else c for c in cmd) + "\n")
    t0 = time.monotonic()
    screen_path = os.path.join(cwd, "screen.txt")
    with open(screen_path, "w") as scr:
        proc = subprocess.Popen(cmd, cwd=cwd, env=mpi_env(), stdout=scr, stderr=subprocess.STDOUT)
        _, status, ru = os.wait4(proc.pid, 0)
        proc.returncode = os.waitstatus_to_exitcode(status)
    wall = time.monotonic() - t0
    CPU_SECONDS[cwd + "/" + log] = ru.ru_utime + ru.ru_stime  # this process tree (mpirun: all ranks)
    stdout = open(screen_path, errors="replace").read()
    os.remove(screen_path)
    r = subprocess.CompletedProcess(cmd, proc.returncode, stdout)
    if r.returncode != 0 or "ERROR" in r.stdout:
        lines = r.stdout.splitlines()
        errs = [ln for ln in lines if "ERROR" in ln]
        tail = "\n".join((errs or lines[-15:])[:5])
        raise RuntimeError("LIGGGHTS failed (%s in %s):\n%s" % (infile, cwd, tail))
    return wall, r.stdout


def demkit_lines(screen):
    return [ln for ln in screen.splitlines() if ln.startswith("demkit:")]
