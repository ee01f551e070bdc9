"""Building blocks of cases/assembly/generate.py: the case-file writer, law and wall blocks from
material constants (Hertz, Hertz–Mindlin), and the measure/tolerance records of a scene case."""
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
PI = math.pi


def write(name, description, scene, measure, labels=("assembly",)):
    case = {"case": "assembly/" + name, "description": description, "labels": list(labels), "kind": "scene",
            "scene": scene, "measure": measure}
    with open(os.path.join(HERE, name + ".json"), "w") as f:
        json.dump(case, f, indent=2)
        f.write("\n")


def sphere_mass(r, rho):
    return 4.0 / 3.0 * PI * r ** 3 * rho


def linear_law(k, e, **kw):
    d = {"k1": k, "k2": k, "f0": 0, "kadh": 0, "e": e}
    d.update(kw)
    return d


def hertz_pair_law(E, nu, R1, R2, e, mu=0.0, E2=None, nu2=None):
    """EEPA with n = 1.5, k1 = k2 = (4/3) E* sqrt(R*): Hertz's normal force between two spheres."""
    if E2 is None:
        inv = 2 * (1 - nu * nu) / E
    elif math.isinf(E2):
        inv = (1 - nu * nu) / E
    else:
        inv = (1 - nu * nu) / E + (1 - nu2 * nu2) / E2
    Es = 1 / inv
    Rs = R1 * R2 / (R1 + R2)
    k = 4.0 / 3.0 * Es * math.sqrt(Rs)
    law = {"k1": k, "k2": k, "f0": 0, "kadh": 0, "n": 1.5, "e": e}
    if mu > 0:
        law["mu"] = mu
    return law, Es, Rs


def hm_block(E, nu, e, mu_wall=0.0):
    """Hertz–Mindlin wall block for a particle of (E, nu) on a rigid wall (G_wall = 1e20 Pa)."""
    return {"G": E / (2 * (1 + nu)), "nu": nu, "G_wall": 1e20, "nu_wall": 0.25, "mu_wall": mu_wall, "e": e}


def hertz_tc(Es, Rs, ms, v):
    return 2.8683 * (ms * ms / (Rs * Es * Es * v)) ** 0.2


def dt_study(scale=2, **kw):
    d = {"scale": scale}
    d.update(kw)
    return {"dt_study": d}


def q(probe, truth, tolerance, note=None):
    m = {"probe": probe, "truth": truth, "tolerance": tolerance}
    if note:
        m["note"] = note
    return m


def zero(quantity, tolerance, note=None):
    """The measure of a quantity whose truth is zero (a drift, a ratio that must vanish), probed
    under its own name."""
    return q({quantity: {}}, {"zero": {}}, tolerance, note)


def abs_tol(value, why):
    """|measured - truth| <= value; why: where the value comes from."""
    return {"abs_tol": value, "why": why}


def rel_tol(value, why):
    """|measured - truth| <= value |truth|; why: where the value comes from."""
    return {"rel_tol": value, "why": why}
