#!/usr/bin/env python3
"""Writes the cases/assembly/*.json case files (not their goldens: `./kit goldens --regenerate`).

The case files are the data; this script only records how their derived numbers were obtained
(Hertz stiffnesses of the Chung & Ooi materials, start positions at a static overlap, impact
velocities of a sweep). Run it from anywhere: python3 cases/assembly/generate.py
"""
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
PI = math.pi
sys.path.insert(0, HERE)
from case_blocks import (abs_tol, dt_study, hertz_pair_law, hertz_tc, hm_block, linear_law, q,  # noqa: E402
                         rel_tol, sphere_mass, write, zero)

GAP = 1e-9  # initial surface gap (m): the contact starts within the first steps

# ---------------------------------------------------------------------------------------------
# (a) two-body collisions through the full solver against oracles::collide
# ---------------------------------------------------------------------------------------------
R, RHO = 5e-4, 1e4


def collision_measures(a, b, contacts=None, outputs=("restitution", "contact_time", "max_overlap", "max_force")):
    m = {}
    probe_of = {"restitution": "restitution", "contact_time": "contact_time", "max_overlap": "max_overlap",
                "max_force": "max_normal_force"}
    for o in outputs:
        t = {"between": [a, b], "output": o}
        if contacts:
            t["contacts"] = contacts
        m[o] = q({probe_of[o]: {"between": [a, b]}}, {"oracle_collision": t}, dt_study())
    return m


def two_spheres(name, law, v0, description):
    half = 0.5 * v0
    scene = {
        "dt_factor": 0.002,
        "duration": 4e-4,
        "materials": {"default": law},
        "bodies": [
            {"name": "a", "sphere": {"radius": R}, "density": RHO, "position": [-(R + GAP / 2), 0, 0], "velocity": [half, 0, 0]},
            {"name": "b", "sphere": {"radius": R}, "density": RHO, "position": [R + GAP / 2, 0, 0], "velocity": [-half, 0, 0]},
        ],
    }
    write(name, description, scene, collision_measures("a", "b"))


two_spheres("two-spheres-linear-e0.4", linear_law(1000, 0.4), 0.1,
            "Head-on collision of two free spheres (d = 1 mm, rho = 1e4 kg/m^3) through the full solver (neighbour list, "
            "pair kernel, velocity Verlet), linear spring-dashpot k = 1 kN/m, e = 0.4, v0 = 0.1 m/s, against oracles::collide.")
ESKAL = {"k1": 1000, "k2": 3500, "f0": -0.003, "kadh": 0, "e": 0.9}
two_spheres("two-spheres-eskal-adhesive", ESKAL, 1.0,
            "Head-on collision of two free spheres with the adhesive elasto-plastic ESKAL set (k1 = 1 kN/m, k2 = 3.5 kN/m, "
            "f0 = -3 mN, e = 0.9) at v0 = 1 m/s (2.2 x the capture velocity 0.446 m/s): plastic loading, unloading along "
            "k2, adhesive pull-off, separation; against oracles::collide.")

# paired particles: d = 1 mm, centres 0.5 mm apart, long axis along the input z axis
D, C = 1e-3, 5e-4
PAIR = {"paired_particle": {"diameter": D, "centre_distance": C}}
END_ON = {"axis": [0, 1, 0], "angle": PI / 2}  # input z -> world x


def paired(name, law, v0, end_on, description):
    half = 0.5 * v0
    if end_on:
        x = 0.5 * C + 0.5 * D + GAP / 2
        orient = END_ON
    else:
        x = 0.5 * D + GAP / 2
        orient = None
    bodies = []
    for nm, sgn in (("a", -1), ("b", 1)):
        body = {"name": nm, "clump": "pair", "density": RHO, "position": [sgn * x, 0, 0], "velocity": [-sgn * half, 0, 0]}
        if orient:
            body["orientation"] = orient
        bodies.append(body)
    scene = {"dt_factor": 0.002, "duration": 4e-4, "materials": {"default": law}, "templates": {"pair": PAIR}, "bodies": bodies}
    write(name, description, scene, collision_measures("a", "b", None if end_on else 2))


paired("paired-end-on-linear-e0.4", linear_law(1000, 0.4), 0.1, True,
       "Two paired particles (SPEC §5: d = 1 mm, centres 0.5 mm apart, rho = 1e4) collide end-on: the contact normal "
       "lies along both long axes, one sphere pair touches, no torque. m* from the exact union mass; against "
       "oracles::collide.")
paired("paired-side-on-linear-e0.4", linear_law(1000, 0.4), 0.1, False,
       "Two paired particles collide side-on: long axes parallel (z), approach along x, two sphere pairs touch at "
       "once. Each contact is its own spring-dashpot with the body pair's m*, so the motion is one contact with m*/2 "
       "and the e whose dashpot equals that of m* (oracle_collision contacts = 2); the total force is twice the "
       "oracle's.")
paired("paired-end-on-eskal-adhesive", ESKAL, 1.0, True,
       "Paired particles end-on with the adhesive ESKAL set (e = 0.9) at 1 m/s: one adhesive elasto-plastic contact "
       "between two clumps; against oracles::collide.")

# ---------------------------------------------------------------------------------------------
# (b) Chung & Ooi (2011) tests 1-8
# ---------------------------------------------------------------------------------------------
CO = "Chung & Ooi (2011), Granular Matter 13:643-656"

# Test 1: elastic normal impact of two identical spheres (glass), through an EEPA pair law with
# n = 1.5 and k1 = k2 = (4/3) E* sqrt(R*): Hertz's force. v = 10 m/s each (20 m/s relative).
E, NU, RHO_G, RG, V = 4.8e10, 0.20, 2800.0, 0.010, 10.0
law, Es, Rs = hertz_pair_law(E, NU, RG, RG, 1.0)
m = sphere_mass(RG, RHO_G)
tc = hertz_tc(Es, Rs, m / 2, 2 * V)
scene = {"dt": tc / 4000, "duration": 1.5 * tc + 2 * GAP / V, "materials": {"default": law},
         "bodies": [
             {"name": "a", "sphere": {"radius": RG}, "density": RHO_G, "position": [-(RG + GAP / 2), 0, 0], "velocity": [V, 0, 0]},
             {"name": "b", "sphere": {"radius": RG}, "density": RHO_G, "position": [RG + GAP / 2, 0, 0], "velocity": [-V, 0, 0]}]}
meas = {"restitution": q({"restitution": {"between": ["a", "b"]}}, {"oracle_collision": {"between": ["a", "b"], "output": "restitution"}}, dt_study())}
for o, p in (("max_force", "max_normal_force"), ("max_overlap", "max_overlap"), ("contact_time", "contact_time")):
    meas[o] = q({p: {"between": ["a", "b"]}}, {"hertz_impact": {"between": ["a", "b"], "output": o}}, dt_study())
write("chung-ooi-1-two-glass-spheres",
      CO + " test 1: elastic normal impact of two identical glass spheres (E = 48 GPa, nu = 0.2, rho = 2800 kg/m^3, "
      "R = 10 mm) at 10 m/s each. Sphere-sphere contacts use EEPA; with n = 1.5, k1 = k2 = (4/3) E* sqrt(R*) = "
      "%.6g N/m^1.5 and e = 1 it is exactly Hertz's force, so the Hertz closed form is the truth." % law["k1"],
      scene, meas)

# Test 2: elastic normal impact of a sphere with a rigid plane, Al alloy and Mg alloy, R = 0.1 m, 0.2 m/s.
mats2 = [("al", 7.0e10, 0.33, 2699.0), ("mg", 4.0e10, 0.35, 1800.0)]
R2, V2 = 0.10, 0.2
bodies, walls, meas = [], [], {}
tcs = []
for i, (nm, E, nu, rho) in enumerate(mats2):
    x = 0.5 * i
    bodies.append({"name": nm, "sphere": {"radius": R2}, "density": rho, "position": [x, 0, R2 + GAP], "velocity": [0, 0, -V2]})
    walls.append({"name": "plate-" + nm, "disk": {"centre": [x, 0, 0], "normal": [0, 0, 1], "radius": 0.05},
                  "law": {"hertz_mindlin": hm_block(E, nu, 1.0)}})
    Es = 1 / ((1 - nu * nu) / E)
    tcs.append(hertz_tc(Es, R2, sphere_mass(R2, rho), V2))
    w = "wall:plate-" + nm
    meas[nm + ".restitution"] = q({"restitution": {"between": [nm, w]}}, {"oracle_collision": {"between": [nm, w], "output": "restitution"}}, dt_study())
    for o, p in (("max_force", "max_normal_force"), ("max_overlap", "max_overlap"), ("contact_time", "contact_time")):
        meas[nm + "." + o] = q({p: {"between": [nm, w]}}, {"hertz_impact": {"between": [nm, w], "output": o}}, dt_study())
scene = {"dt": min(tcs) / 2000, "duration": 1.3 * max(tcs), "bodies": bodies, "walls": walls}
write("chung-ooi-2-sphere-plane-al-mg",
      CO + " test 2: elastic normal impact of a sphere (R = 0.1 m, 0.2 m/s) on a rigid plane, aluminium alloy "
      "(E = 70 GPa, nu = 0.33, rho = 2699) and magnesium alloy (E = 40 GPa, nu = 0.35, rho = 1800), each on its own "
      "rigid platen (Hertz–Mindlin wall, G_wall = 1e20 Pa). Truth: the Hertz closed form.", scene, meas)

# Test 3: normal impact with different coefficients of restitution (Al oxide, cast iron), R = 2.5 mm, 3.9 m/s.
mats3 = [("alox", 3.8e11, 0.23, 4000.0), ("iron", 1.0e11, 0.25, 7000.0)]
R3, V3 = 2.5e-3, 3.9
bodies, walls, meas = [], [], {}
tcs = []
for i, (nm, E, nu, rho) in enumerate(mats3):
    for j, e in enumerate((0.2, 0.4, 0.6, 0.8, 1.0)):
        b = "%s-e%.1f" % (nm, e)
        x, y = 0.02 * j, 0.02 * i
        bodies.append({"name": b, "sphere": {"radius": R3}, "density": rho, "position": [x, y, R3 + GAP], "velocity": [0, 0, -V3]})
        walls.append({"name": "plate-" + b, "disk": {"centre": [x, y, 0], "normal": [0, 0, 1], "radius": 0.005},
                      "law": {"hertz_mindlin": hm_block(E, nu, e)}})
        w = "wall:plate-" + b
        meas[b + ".restitution"] = q({"restitution": {"between": [b, w]}}, {"oracle_collision": {"between": [b, w], "output": "restitution"}}, dt_study())
        meas[b + ".restitution_vs_input"] = q(
            {"restitution": {"between": [b, w]}}, {"published": {"value": e, "source": CO + " test 3: the rebound restitution of the damped Hertz model equals the input coefficient of restitution"}},
            abs_tol(2e-3, "the published trend (rebound restitution = input e); with the Hertz–Mindlin dashpot 2 sqrt(5/6) |beta| sqrt(Sn m*) the damped Hertz contact's restitution is exactly e (the oracle gives e to 1e-12), so this is the .restitution check against the paper's statement, with a tolerance above the reference's dt error (< 4e-4)"))
    Es = 1 / ((1 - nu * nu) / E)
    tcs.append(hertz_tc(Es, R3, sphere_mass(R3, rho), V3))
scene = {"dt": min(tcs) / 2000, "duration": 1.6 * max(tcs), "bodies": bodies, "walls": walls}
write("chung-ooi-3-restitution",
      CO + " test 3: normal impact of a sphere (R = 2.5 mm, 3.9 m/s) on a rigid plane with e = 0.2 ... 1.0, aluminium "
      "oxide (E = 380 GPa, nu = 0.23, rho = 4000) and cast iron (E = 100 GPa, nu = 0.25, rho = 7000); each sphere on its "
      "own platen (its own Hertz–Mindlin block). Truth: oracles::hertz_mindlin_collision, and the published trend.",
      scene, meas)

# Test 4: oblique impact with a plane at constant resultant speed 3.9 m/s, 5 ... 85 degrees, Al oxide,
# mu = 0.092, e = 0.98. Paper values (sticking regime) as digitised in Kratos' DEMApplication
# (tests/DEM3D_chung_ooi_tests/test4_data/paper_data/benchmark4_graph{1,2,3}_ref.dat).
E, nu, rho, R4, V4, MU4, E4 = 3.8e11, 0.23, 4000.0, 2.5e-3, 3.9, 0.092, 0.98
published4 = {5: (0.9481, -19.27, 3.761), 10: (0.6870, -213.0, -1.556), 15: (0.6244, -377.8, -5.544),
              20: (0.6161, -510.6, -7.538), 25: (0.6343, -599.4, -7.538), 30: (0.6837, -616.5, -3.550)}
bodies, meas = [], {}
for k, deg in enumerate(range(5, 90, 5)):
    th = math.radians(deg)
    b = "deg%02d" % deg
    bodies.append({"name": b, "sphere": {"radius": R4}, "density": rho, "position": [0, 0.02 * k, R4 + GAP],
                   "velocity": [V4 * math.sin(th), 0, -V4 * math.cos(th)]})
    sliding = math.tan(th) > 3.5 * MU4 * (1 + E4) * 1.001
    probes = {
        "tangential_restitution": {"final_ratio": {"body": b, "of": "velocity", "along": [1, 0, 0]}},
        "omega": {"final": {"body": b, "of": "omega", "along": [0, -1, 0]}},
        "rebound_angle": {"rebound_angle": {"body": b, "normal": [0, 0, 1], "tangent": [1, 0, 0]}},
    }
    if sliding:
        truths = {
            "tangential_restitution": {"sliding_impact": {"body": b, "against": "wall:plane", "of": "tangential_restitution", "along": [1, 0, 0]}},
            "omega": {"sliding_impact": {"body": b, "against": "wall:plane", "of": "omega", "along": [0, -1, 0]}},
            "rebound_angle": {"sliding_impact": {"body": b, "against": "wall:plane", "of": "rebound_angle", "normal": [0, 0, 1], "tangent": [1, 0, 0]}},
        }
        for key in probes:
            meas[b + "." + key] = q(probes[key], truths[key], dt_study())
    else:
        # Sticking regime: the oblique-impact oracle (same SPEC §4 law, stick-slip events, spin);
        # the paper's digitised value is reported next to it, not compared.
        truths = {
            "tangential_restitution": {"oblique_impact": {"body": b, "against": "wall:plane", "of": "tangential_restitution", "along": [1, 0, 0]}},
            "omega": {"oblique_impact": {"body": b, "against": "wall:plane", "of": "omega", "along": [0, -1, 0]}},
            "rebound_angle": {"oblique_impact": {"body": b, "against": "wall:plane", "of": "rebound_angle", "normal": [0, 0, 1], "tangent": [1, 0, 0]}},
        }
        pv = published4.get(deg)
        for idx, key in enumerate(("tangential_restitution", "omega", "rebound_angle")):
            note = None
            if pv:
                note = ("published (digitised, %s test 4, as in Kratos DEMApplication's paper_data): %.4g; reported side by side, "
                        "not a pass criterion (the paper's codes use other tangential dashpots and caps)" % (CO, pv[idx]))
            meas[b + "." + key] = q(probes[key], truths[key], dt_study(), note)
scene = {"dt": 2e-9, "duration": 3e-5, "bodies": bodies,
         "walls": [{"name": "plane", "plane": {"point": [0, 0, 0], "normal": [0, 0, 1]}, "law": {"hertz_mindlin": hm_block(E, nu, E4, MU4)}}]}
write("chung-ooi-4-oblique-constant-speed",
      CO + " test 4: oblique impact of an aluminium oxide sphere (R = 2.5 mm, E = 380 GPa, nu = 0.23, rho = 4000) on a "
      "rigid plane at a resultant speed of 3.9 m/s and incident angles 5 ... 85 degrees, mu = 0.092, e = 0.98; 17 spheres "
      "side by side on one plane. Gross sliding (tan(angle) > 3.5 mu (1 + e)): the rigid-body impulse closed form; "
      "sticking (5 ... 30 degrees): oracles::oblique_impact (the same law with stick-slip events), the paper's digitised "
      "values reported beside it. Omega is reported along -y (the paper's sign).", scene, meas)

# Test 5: oblique impact at constant normal velocity 5 m/s and varying tangential velocity; steel
# (E = 208 GPa, nu = 0.3, rho = 7850), R = 10 um, mu = 0.3, e = 1 (the Kratos benchmark's set).
E, nu, rho, R5, VN5, MU5 = 2.08e11, 0.30, 7850.0, 1e-5, 5.0, 0.3
bodies, meas = [], {}
for k, psi in enumerate((0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.5, 8.0, 9.0, 10.0, 12.0, 14.0)):
    b = "psi%04.1f" % psi
    vt = psi * MU5 * VN5
    truth = "sliding_impact" if psi > 7 else "oblique_impact"  # 7 = 3.5 (1 + e): gross sliding beyond
    bodies.append({"name": b, "sphere": {"radius": R5}, "density": rho, "position": [0, 1e-4 * k, R5 + 1e-12], "velocity": [vt, 0, -VN5]})
    for key, of, along in (("velocity", "velocity", [1, 0, 0]), ("omega", "omega", [0, 1, 0])):
        meas[b + "." + key] = q({"final": {"body": b, "of": of, "along": along}},
                                {truth: {"body": b, "against": "wall:plane", "of": of, "along": along}}, dt_study())
    meas[b + ".restitution"] = q({"restitution": {"between": [b, "wall:plane"]}}, {"oracle_collision": {"between": [b, "wall:plane"], "output": "restitution"}}, dt_study())
Es = 1 / ((1 - nu * nu) / E)
tc = hertz_tc(Es, R5, sphere_mass(R5, rho), VN5)
scene = {"dt": tc / 1000, "duration": 1.5 * tc, "bodies": bodies,
         "walls": [{"name": "plane", "plane": {"point": [0, 0, 0], "normal": [0, 0, 1]}, "law": {"hertz_mindlin": hm_block(E, nu, 1.0, MU5)}}]}
write("chung-ooi-5-oblique-constant-normal",
      CO + " test 5: oblique impact of a steel sphere (R = 10 um, E = 208 GPa, nu = 0.3, rho = 7850) on a rigid plane at a "
      "constant normal velocity of 5 m/s and tangential velocities psi = v_t/(mu v_n) = 0.5 ... 14, mu = 0.3, e = 1. At the "
      "gross-sliding points (psi > 7 = 3.5 (1 + e)) the rigid-body impulse closed form is exact; below, the outcome depends "
      "on the Mindlin stiffness and the truth is oracles::oblique_impact (the same law with stick-slip events). The paper's curves (Kratos DEMApplication "
      "paper_data_5_to_8/benchmark5_graph*.dat) use a normalisation of the incident angle and spin that does not map onto "
      "v_t/(mu v_n) and R omega/(mu v_n) (the plotted sliding plateau is reached near 5 instead of 7), so they are not "
      "reported here.", scene, meas)

# Tests 6-8 sweep the paper's incident angles 5 ... 85 degrees (tan = contact-point slip / normal
# speed, as in Kratos' DEMApplication benchmarks 6-8). beta = -(final contact-point slip) /
# (initial slip) against x = 3.5 mu (1 + e) v_n / v_t; for x < 1 the contact slides throughout and
# beta = x - 1 (rigid-body impulses), for x > 1 it sticks and beta depends on the Mindlin
# stiffness: the paper's values, digitised in Kratos' paper_data_5_to_8/benchmark8_graph1.dat
# (curves "Sphere vs rigid surface (Test 6)" and "Two spheres impact (case A/B)", which agree for
# x <= 5.8 and differ beyond).
ANGLES = list(range(5, 90, 5))
X_PUB = [0.18716577540106982, 0.35828877005347604, 0.550802139037434, 0.764705882352942, 0.97860962566845,
         1.213903743315508, 1.4919786096256695, 1.7700534759358293, 2.0909090909090917, 2.5187165775401077,
         2.9893048128342246, 3.6310160427807494, 4.508021390374331, 5.77005347593583, 7.844919786096257,
         11.90909090909091, 23.994652406417114]
BETA6 = [-0.8152230971128611, -0.6262467191601051, -0.43937007874015754, -0.23779527559055114, -0.017322834645669194,
         0.09606299212598435, 0.11076115485564308, 0.0897637795275591, 0.05826771653543317, 0.005774278215223139,
         -0.04881889763779523, -0.1034120734908136, -0.13910761154855644, -0.16220472440944878, -0.20419947506561686,
         -0.2587926509186351, -0.3385826771653543]
BETA8A = BETA6[:14] + [-0.20419947506561686, -0.2482939632545932, -0.3175853018372703]
BETA8B = BETA6[:14] + [-0.10551181102362195, -0.1076115485564304, -0.10551181102362195]
SRC68 = (CO + " tests 6 and 8, beta = -(rebound contact-point slip)/(incident slip) against 3.5 mu (1 + e) v_n / v_t, "
         "sticking regime (values digitised from the paper's figure, as in Kratos DEMApplication's paper_data_5_to_8/benchmark8_graph1.dat)")


# At 60 degrees (x = 1.21) the slip comes to rest late in the unloading, where the limit shrinks:
# the motion then stays on the stick-slip boundary (the dashpot switching on decelerates the slip
# back into sliding, and off again: a Filippov sliding motion, a step-to-step chatter in the
# solver). oracles::oblique_impact refuses that case, so this angle is not compared.
FILIPPOV_DEG = 60


def pub_note(beta, curve, xp):
    """The paper's digitised beta, reported beside the oracle's (not a pass criterion)."""
    return ("published (digitised): beta = %.4g at x = %.4g, %s, curve %s; reported side by side, not a pass criterion "
            "(it depends on the tangential stiffness ratio and the dashpot and cap details of the codes the paper compares)"
            % (beta, xp, SRC68, curve))


def published_beta(deg, table):
    i = ANGLES[::-1].index(deg)  # X_PUB runs from 85 degrees (x small) down to 5 degrees
    return X_PUB[i], table[i]


def hm_pair(E, nu, e, mu=0.0):
    """Hertz–Mindlin pair law block (SPEC §4 between two particles of one material)."""
    d = {"G": E / (2 * (1 + nu)), "nu": nu, "e": e}
    if mu > 0:
        d["mu"] = mu
    return d


# Test 6: constant normal velocity 0.2 m/s, spin only (no centre tangential velocity), Al alloy,
# R = 0.1 m, mu = 0.4, e = 0.5, on a rigid plane (Hertz–Mindlin wall).
E, nu, rho, R6, VN6, MU6, E6 = 7.0e10, 0.33, 2700.0, 0.1, 0.2, 0.4, 0.5
bodies, meas = [], {}
for k, deg in enumerate(ANGLES):
    b = "deg%02d" % deg
    ratio = math.tan(math.radians(deg))  # contact-point slip / normal speed
    wy = -ratio * VN6 / R6  # contact point velocity omega x (-R z) = -R omega_y x = +ratio vn x
    bodies.append({"name": b, "sphere": {"radius": R6}, "density": rho, "position": [0.5 * k, 0, R6 + GAP], "velocity": [0, 0, -VN6], "omega": [0, wy, 0]})
    x = 3.5 * MU6 * (1 + E6) / ratio
    if x < 1 / 1.2:  # slides throughout, with a margin for the Mindlin compliance at the start
        for key, of, along in (("velocity", "velocity", [1, 0, 0]), ("omega", "omega", [0, 1, 0])):
            meas[b + "." + key] = q({"final": {"body": b, "of": of, "along": along}},
                                    {"sliding_impact": {"body": b, "against": "wall:plane", "of": of, "along": along}}, dt_study())
    elif deg != FILIPPOV_DEG:  # sticking: the oblique-impact oracle; the paper's digitised beta reported beside it
        xp, beta = published_beta(deg, BETA6)
        assert abs(xp - x) < 0.02 * x, (deg, xp, x)
        meas[b + ".beta"] = q({"slip_beta": {"body": b, "normal": [0, 0, 1], "tangent": [1, 0, 0]}},
                              {"oblique_impact": {"body": b, "against": "wall:plane", "of": "slip_beta", "normal": [0, 0, 1], "tangent": [1, 0, 0]}},
                              dt_study(), pub_note(beta, "'Sphere vs rigid surface (Test 6)'", xp))
        meas[b + ".omega"] = q({"final": {"body": b, "of": "omega", "along": [0, 1, 0]}},
                               {"oblique_impact": {"body": b, "against": "wall:plane", "of": "omega", "along": [0, 1, 0]}}, dt_study())
Es = 1 / ((1 - nu * nu) / E)
tc = hertz_tc(Es, R6, sphere_mass(R6, rho), VN6)
scene = {"dt": tc / 2000, "duration": 1.6 * tc, "bodies": bodies,
         "walls": [{"name": "plane", "plane": {"point": [0, 0, 0], "normal": [0, 0, 1]}, "law": {"hertz_mindlin": hm_block(E, nu, E6, MU6)}}]}
write("chung-ooi-6-spin-plane",
      CO + " test 6: impact of a spinning aluminium alloy sphere (R = 0.1 m, E = 70 GPa, nu = 0.33, rho = 2700) on a "
      "rigid plane at a constant normal velocity of 0.2 m/s, no centre tangential velocity, spins giving a contact-point slip "
      "of tan(5 ... 85 degrees) v_n, mu = 0.4, e = 0.5. Gross sliding (x = 3.5 mu (1 + e) v_n / v_t < 1/1.2): rigid-body "
      "impulse closed form; sticking (x > 0.83): beta = -(rebound slip)/(incident slip) and the spin against "
      "oracles::oblique_impact (the same law with stick-slip events); the paper's digitised beta is reported beside it. Not compared at 60 degrees: the slip stops on the "
      "stick-slip boundary (a Filippov sliding motion the oracle does not model).", scene, meas)

# Test 7: two identical spheres, constant normal velocity, equal and opposite spins (Al alloy,
# R = 0.1 m, 0.2 m/s each, mu = 0.4, e = 0.5, the paper's set): the contact points move together,
# so no tangential force arises and the spins and tangential velocities must not change. Spins
# (0.2 / 0.1) tan(5 ... 85 degrees) rad/s, as in Kratos' benchmark 7.
E, nu, rho, R7, V7, MU7, E7 = 7.0e10, 0.33, 2700.0, 0.1, 0.2, 0.4, 0.5
HM7 = hm_pair(E, nu, E7, MU7)
bodies, meas = [], {}
for k, deg in enumerate(ANGLES):
    w = V7 / R7 * math.tan(math.radians(deg))
    a, b = "a%02d" % deg, "b%02d" % deg
    y = 1.0 * k
    bodies.append({"name": a, "sphere": {"radius": R7}, "density": rho, "position": [-(R7 + GAP / 2), y, 0], "velocity": [V7, 0, 0], "omega": [0, w, 0]})
    bodies.append({"name": b, "sphere": {"radius": R7}, "density": rho, "position": [R7 + GAP / 2, y, 0], "velocity": [-V7, 0, 0], "omega": [0, -w, 0]})
    meas[a + ".restitution"] = q({"restitution": {"between": [a, b]}}, {"oracle_collision": {"between": [a, b], "output": "restitution"}}, dt_study())
    meas[a + ".tangential_velocity"] = q({"final": {"body": a, "of": "velocity", "along": [0, 0, 1]}}, {"initial": {"body": a, "of": "velocity", "along": [0, 0, 1]}},
                                         abs_tol(1e-12, "the contact points of the two spheres move together (omega_a x R n = omega_b x (-R n)): no slip, no tangential force; round-off only"))
    meas[a + ".omega"] = q({"final": {"body": a, "of": "omega", "along": [0, 1, 0]}}, {"initial": {"body": a, "of": "omega", "along": [0, 1, 0]}},
                           rel_tol(1e-12, "no tangential force, so no torque; round-off only"))
Es = 1 / (2 * (1 - nu * nu) / E)
m = sphere_mass(R7, rho)
tc = hertz_tc(Es, R7 / 2, m / 2, 2 * V7)
scene = {"dt": tc / 2000, "duration": 1.6 * tc, "materials": {"pairs": [{"types": [0, 0], "hertz_mindlin": HM7}]}, "bodies": bodies}
write("chung-ooi-7-two-spheres-spin",
      CO + " test 7: impact of two identical aluminium alloy spheres (R = 0.1 m, E = 70 GPa, nu = 0.33, rho = 2700) at "
      "0.2 m/s each with equal and opposite spins (0.2/0.1) tan(5 ... 85 degrees) = 0.17 ... 22.9 rad/s, mu = 0.4, e = 0.5, "
      "through the Hertz–Mindlin pair law (SPEC §4 between particles, E* = E/(2 (1 - nu^2)), R* = R/2, m* = m/2): the "
      "contact points move together, the paper's result is that the spins and tangential velocities are unchanged; "
      "the normal restitution against oracles::hertz_mindlin_collision.", scene, meas)

# Test 8: a small sphere (R = 0.1 m) spinning against a large one (R = 0.5 m) at constant normal
# velocity 0.2 m/s, Al alloy, mu = 0.4, e = 0.5; the large sphere is fixed (infinite mass) and of
# the same material (Hertz–Mindlin pair law: E* = E/(2 (1 - nu^2)), R* = R1 R2 / (R1 + R2), m* = m1).
E, nu, rho, R8a, R8b, V8, MU8, E8 = 7.0e10, 0.33, 2700.0, 0.1, 0.5, 0.2, 0.4, 0.5
HM8 = hm_pair(E, nu, E8, MU8)
NOTE8 = ("The error here does not shrink with dt: the closed forms keep the contact normal of t = 0, while the small sphere "
         "slides about v_t t_c ~ 1e-4 m along the big one during the contact, turning the normal by ~ v_t t_c / (R1 + R2) "
         "~ 1e-4 rad; the dt study measures that bias and the tolerance is 10x it")
bodies, meas = [], {}
for k, deg in enumerate(ANGLES):
    a, b = "small%02d" % deg, "big%02d" % deg
    y = 2.0 * k
    ratio = math.tan(math.radians(deg))
    wy = ratio * V8 / R8a  # contact point of a at +R x: omega_y y x R x = -R omega_y z (slip along -z)
    bodies.append({"name": a, "sphere": {"radius": R8a}, "density": rho, "position": [-(R8a + GAP), y, 0], "velocity": [V8, 0, 0], "omega": [0, wy, 0]})
    bodies.append({"name": b, "fixed": True, "sphere": {"radius": R8b}, "position": [R8b, y, 0]})
    meas[a + ".restitution"] = q({"restitution": {"between": [a, b]}}, {"oracle_collision": {"between": [a, b], "output": "restitution"}}, dt_study(), NOTE8)
    x = 3.5 * MU8 * (1 + E8) / ratio
    if x < 1 / 1.2:
        for key, of, along in (("velocity", "velocity", [0, 0, 1]), ("omega", "omega", [0, 1, 0])):
            meas[a + "." + key] = q({"final": {"body": a, "of": of, "along": along}},
                                    {"sliding_impact": {"body": a, "against": b, "of": of, "along": along}}, dt_study(), NOTE8)
    elif deg != FILIPPOV_DEG:  # sticking: the oblique-impact oracle (the normal turns with the sphere); the paper's beta beside it
        xp, beta = published_beta(deg, BETA8A)
        assert abs(xp - x) < 0.02 * x, (deg, xp, x)
        meas[a + ".beta"] = q({"slip_beta": {"body": a, "normal": [-1, 0, 0], "tangent": [0, 0, -1]}},
                              {"oblique_impact": {"body": a, "against": b, "of": "slip_beta", "normal": [-1, 0, 0], "tangent": [0, 0, -1]}},
                              dt_study(), pub_note(beta, "'Two spheres impact (case A)'", xp))
        meas[a + ".omega"] = q({"final": {"body": a, "of": "omega", "along": [0, 1, 0]}},
                               {"oblique_impact": {"body": a, "against": b, "of": "omega", "along": [0, 1, 0]}}, dt_study())
Es = 1 / (2 * (1 - nu * nu) / E)
Rs = R8a * R8b / (R8a + R8b)
m = sphere_mass(R8a, rho)
tc = hertz_tc(Es, Rs, m, V8)
scene = {"dt": tc / 2000, "duration": 1.6 * tc, "materials": {"pairs": [{"types": [0, 0], "hertz_mindlin": HM8}]}, "bodies": bodies}
write("chung-ooi-8-two-sizes-spin",
      CO + " test 8: a spinning aluminium alloy sphere (R = 0.1 m, 0.2 m/s) hits a larger fixed sphere (R = 0.5 m) of the "
      "same material (E = 70 GPa, nu = 0.33) through the Hertz–Mindlin pair law; contact-point slip tan(5 ... 85 degrees) v_n, "
      "mu = 0.4, e = 0.5. Normal restitution against oracles::hertz_mindlin_collision at every angle; gross sliding "
      "(x = 3.5 mu (1 + e) v_n / v_t < 1/1.2): rigid-body impulse closed form; sticking (x > 0.83): beta and the spin against "
      "oracles::oblique_impact (the normal turns with the small sphere), the paper's digitised beta reported beside it. Not compared at 60 degrees (the slip stops on the "
      "stick-slip boundary: a Filippov sliding motion the oracle does not model).", scene, meas)

# ---------------------------------------------------------------------------------------------
# (c) torque-free asymmetric clump
# ---------------------------------------------------------------------------------------------
clump = {"spheres": [{"centre": [0, 0, 0], "radius": 5e-4}, {"centre": [6e-4, 0, 0], "radius": 3.5e-4},
                     {"centre": [0, 4.5e-4, 2e-4], "radius": 3e-4}]}
scene = {"dt": 1e-6, "duration": 0.063, "bodies": [{"name": "c", "clump": clump, "density": 1e4, "position": [0, 0, 0], "velocity": [1e-3, 0, 0], "omega": [300, 2000, 150]}]}
meas = {
    "energy_drift": zero("energy_drift", dt_study(expected_order=2),
                         "NO_SQUISH is symplectic: the energy error is O(dt^2) and bounded (no secular drift)"),
    "angular_momentum_drift": zero("angular_momentum_drift", abs_tol(1e-12, "every NO_SQUISH sub-step is an exact rotation about a body axis, which leaves the world angular momentum invariant; round-off only (63 000 steps)")),
    "quaternion_norm_drift": zero("quaternion_norm_drift", abs_tol(1e-12, "q changes by unit quaternion factors only; round-off")),
}
write("torque-free-asymmetric-clump",
      "A free asymmetric clump of three unequal overlapping spheres (exact union mass properties) spinning about a "
      "generic axis (about 20 turns, no gravity, no contacts): kinetic energy and world angular momentum must be "
      "conserved (SPEC §5).", scene, meas)

# ---------------------------------------------------------------------------------------------
# (d) sphere resting on a platen (Hertz and linear) and rolling down an incline with rolling friction
# ---------------------------------------------------------------------------------------------
HM_PAPER = {"G": 1e7, "nu": 0.3, "G_wall": 1e10, "nu_wall": 0.25, "mu_wall": 0.1, "e": 0.4}
scene = {"dt_factor": 0.05, "duration": 0.02, "gravity": [0, 0, -9.81],
         "bodies": [{"name": "hertz", "sphere": {"radius": R}, "density": RHO, "position": [0, 0, R + 1e-12]},
                    {"name": "linear", "sphere": {"radius": R}, "density": RHO, "position": [5e-3, 0, R + 1e-12]}],
         "walls": [{"name": "platen-hertz", "disk": {"centre": [0, 0, 0], "normal": [0, 0, 1], "radius": 1e-3}, "law": {"hertz_mindlin": HM_PAPER}},
                   {"name": "platen-linear", "disk": {"centre": [5e-3, 0, 0], "normal": [0, 0, 1], "radius": 1e-3}, "law": {"linear": linear_law(1000, 0.4)}}]}
meas = {}
for b in ("hertz", "linear"):
    meas[b + ".overlap"] = q({"overlap": {"body": b, "wall": "platen-" + b}}, {"static_overlap": {"body": b, "wall": "platen-" + b}},
                             rel_tol(1e-9, "static equilibrium is a fixed point of velocity Verlet (F(delta) = m g holds exactly); "
                                           "the damped settling oscillation has decayed below 1e-10 by the end (exp(-zeta omega t), zeta omega ~ 3e3 1/s, t = 20 ms)"))
write("sphere-on-platen",
      "A sphere (d = 1 mm, rho = 1e4) set on a platen settles under gravity: static overlap against the closed forms, "
      "Hertz (3 m g/(4 E* sqrt(R)))^(2/3) with the paper's wall values (G = 10 MPa, nu = 0.3, G_wall = 10 GPa, "
      "nu_wall = 0.25, e = 0.4) and linear m g / k (k = 1 kN/m).", scene, meas)

TH = math.radians(20.0)
n = [-math.sin(TH), 0, math.cos(TH)]
down = [-math.cos(TH), 0, -math.sin(TH)]
G_, NU_ = HM_PAPER["G"], HM_PAPER["nu"]
Ep, Ew = 2 * G_ * (1 + NU_), 2 * HM_PAPER["G_wall"] * (1 + HM_PAPER["nu_wall"])
Es = 1 / ((1 - NU_ ** 2) / Ep + (1 - HM_PAPER["nu_wall"] ** 2) / Ew)
mass = sphere_mass(R, RHO)
delta = (3 * mass * 9.81 * math.cos(TH) / (4 * Es * math.sqrt(R))) ** (2.0 / 3.0)
start = [(R - delta) * c for c in n]
incline = dict(HM_PAPER)
incline["mu_wall"] = 0.5
scene = {"dt_factor": 0.05, "duration": 0.012, "gravity": [0, 0, -9.81],
         "bodies": [{"name": "ball", "sphere": {"radius": R}, "density": RHO, "position": start}],
         "walls": [{"name": "incline", "plane": {"point": [0, 0, 0], "normal": n}, "law": {"hertz_mindlin": incline}, "mu_r": 0.05}]}
meas = {"acceleration": q({"acceleration": {"body": "ball", "along": down, "from": 0.002, "to": 0.012}},
                          {"rolling_incline": {"body": "ball", "wall": "incline", "along": down}}, dt_study(expected_order=2, floor_rel=1e-7),
                          "The start transient of the Mindlin spring has decayed by t = 2 ms (exp(-zeta omega t) ~ 4e-3)"),
        "overlap": q({"overlap": {"body": "ball", "wall": "incline"}}, {"static_overlap": {"body": "ball", "wall": "incline"}},
                     rel_tol(1e-6, "the normal force balances m g cos(20 deg) while the sphere rolls; the start is at the static overlap"))}
write("sphere-rolling-incline",
      "A sphere (d = 1 mm, rho = 1e4) rolls from rest down a 20 degree Hertz–Mindlin incline (mu_wall = 0.5, no slip) with "
      "the wall's rolling friction mu_r = 0.05 (SPEC §3's constant resisting torque mu_r |F_n| R): acceleration against "
      "the closed form a = (g sin - mu_r g cos) / (1 + I/(m rho^2)), rho = R - delta.", scene, meas)

# ---------------------------------------------------------------------------------------------
# (e) small adhesive cluster formed under gravity, pulled apart by a platen of glued spheres
# ---------------------------------------------------------------------------------------------
ESKAL_FULL = {"k1": 1000, "k2": 3500, "f0": -0.003, "kadh": 0, "e": 0.4, "mu": 0.5, "mu_r": 0.001}


def plate(z, radius, pitch=1e-3, r=5e-4):
    s = []
    n = int(radius / pitch) + 1
    for i in range(-n, n + 1):
        for j in range(-n, n + 1):
            x, y = i * pitch, j * pitch
            if math.hypot(x, y) <= radius:
                s.append({"centre": [x, y, 0], "radius": r})
    return {"spheres": s}


RC = 3e-3  # mould radius
T_FILL = 0.12
scene = {
    "dt_factor": 0.1, "duration": 0.63, "gravity": [0, 0, -9.81], "seed": 1,
    "materials": {"types": 2, "default": ESKAL_FULL},
    "templates": {"pair": PAIR},
    "bodies": [
        {"name": "bottom", "fixed": True, "type": 1, "clump": plate(0, RC), "position": [0, 0, 0]},
        {"name": "top", "fixed": True, "type": 1, "clump": plate(0, RC), "position": [0, 0, 16e-3],
         "program": [{"hold": T_FILL}, {"move": [0, 0, -0.2], "for": 0.04}, {"move": [0, 0, -0.02], "for": 0.2},
                     {"hold": 0.02}, {"move": [0, 0, 0.02], "for": 0.25}]},
        {"generate": {"count": 48, "clump": "pair", "density": 1e4,
                      "region": {"cylinder": {"base": [0, 0, 6e-4], "axis": [0, 0, 1], "radius": RC, "height": 14e-3}}}},
    ],
    "walls": [{"name": "mould", "cylinder_inside": {"point": [0, 0, 0], "axis": [0, 0, 1], "radius": RC + 5e-4, "zmin": -1e-3, "zmax": 30e-3},
               "law": {"hertz_mindlin": {"G": 1e7, "nu": 0.3, "G_wall": 1e10, "nu_wall": 0.25, "mu_wall": 0, "e": 0.4}},
               "program": [{"hold": T_FILL}, "remove"]}],
    "outputs": {"csv": {"file": "series.csv", "every": 200,
                        "columns": ["t", "coordination", "body:top.z", "body:top.fz", "kinetic_energy", "tensile_contacts"]},
                "vtk": {"prefix": "vtk/cluster", "every": 4000}},
}
seeds = [1, 2, 3, 4, 5]
ens = {"ensemble": {"seeds": seeds}}
meas = {
    "coordination_formed": q({"coordination": {"at": T_FILL}}, ens, {"ensemble": {"k": 3}}),
    "coordination_pressed": q({"coordination": {"at": T_FILL + 0.25}}, ens, {"ensemble": {"k": 3}}),
    "coordination_pulled": q({"coordination": {}}, ens, {"ensemble": {"k": 3}}),
    "pull_off_force": q({"max_force_on": {"body": "top", "along": [0, 0, -1]}}, ens, {"ensemble": {"k": 3}},
                        "The largest tensile force of the cluster on the rising platen"),
    "pull_off_time": q({"time_of_max_force_on": {"body": "top", "along": [0, 0, -1]}}, ens, {"ensemble": {"k": 3}}),
}
write("adhesive-cluster-pull-off",
      "48 paired particles with the ESKAL adhesive set (f0 = -3 mN, k2 = 3.5 kN/m, e = 0.4, mu = 0.5, mu_r = 0.001) "
      "fall into a mould onto a fixed plate of spheres and stick into a cluster (0.12 s); the mould is removed, a "
      "second plate of spheres comes down (0.2 m/s, then 20 mm/s onto the cluster), holds 20 ms, and rises at 20 mm/s, "
      "pulling the cluster apart. "
      "Reported: coordination Z (free bodies) after forming, after pressing and at the end, the pull-off force and "
      "its time. No closed form: regression values from 5 seeds with their scatter. Outputs: series.csv (Z and the "
      "platen force against time) and VTK snapshots.", scene, meas)

# ---------------------------------------------------------------------------------------------
# (f) settled bed: floor force equals the weight
# ---------------------------------------------------------------------------------------------
RB = 5e-3
NOADH = {"k1": 1000, "k2": 3500, "f0": 0, "kadh": 0, "e": 0.4, "mu": 0.5, "mu_r": 0.001}
scene = {
    "dt_factor": 0.1, "duration": 0.3, "gravity": [0, 0, -9.81], "seed": 3,
    "materials": {"default": NOADH}, "templates": {"pair": PAIR},
    "bodies": [{"generate": {"count": 300, "clump": "pair", "density": 1e4,
                             "region": {"cylinder": {"base": [0, 0, 0], "axis": [0, 0, 1], "radius": RB, "height": 0.04}}}}],
    "walls": [{"name": "floor", "plane": {"point": [0, 0, 0], "normal": [0, 0, 1]},
               "law": {"hertz_mindlin": {"G": 1e7, "nu": 0.3, "G_wall": 1e10, "nu_wall": 0.25, "mu_wall": 0.1, "e": 0.4}}},
              {"name": "side", "cylinder_inside": {"point": [0, 0, 0], "axis": [0, 0, 1], "radius": RB},
               "law": {"hertz_mindlin": {"G": 1e7, "nu": 0.3, "G_wall": 1e10, "nu_wall": 0.25, "mu_wall": 0, "e": 0.4}}}],
    "outputs": {"csv": {"file": "series.csv", "every": 500, "columns": ["t", "kinetic_energy", "potential_energy", "wall:floor.load", "coordination"]},
                "vtk": {"prefix": "vtk/bed", "every": 20000}},
}
meas = {
    "floor_load": q({"mean_wall_load": {"wall": "floor", "from": 0.25, "to": 0.30}}, {"weight": {}},
                    rel_tol(1e-6, "momentum balance: the mean floor load over a window is the weight plus the change of the bed's vertical momentum over the window (the frictionless side wall carries no vertical load); settled, that change is below 1e-7 of the weight")),
    "floor_load_final": q({"wall_load": {"wall": "floor"}}, {"weight": {}},
                          rel_tol(1e-6, "static equilibrium; the instantaneous load also carries the step-to-step chatter of the rolling-friction torque at zero spin (SPEC §3 no-reversal cap), about 2e-7 of the weight")),
    "kinetic_to_potential": zero("kinetic_to_potential", abs_tol(1e-5, "SPEC §6 settling criterion KE/PE < 1e-5")),
}
write("settled-bed-floor-load",
      "300 paired particles (non-adhesive: k1 = 1 kN/m, k2 = 3.5 kN/m, e = 0.4, mu = 0.5, mu_r = 0.001) rain into a "
      "frictionless cylinder (R = 5 mm) onto a Hertz–Mindlin floor and settle (0.3 s): the floor load (mean over the "
      "last 50 ms, and at the end) equals the weight to 1e-6.", scene, meas)
