#!/usr/bin/env python3
"""Writes the cases/hard/*.json scene cases (not their goldens: `./kit goldens --regenerate`).

Hard numerical cases (issue 10 item 4) that fit the scene-case format: extreme stiffness ratios
and restitution coefficients through the full solver against oracles::collide, and a grazing
impact against oracles::oblique_impact. The cases that need their own checks (long runs at rest,
the dt sweep across the stability limit, refusals) are in test_hard.cpp.
Run: python3 cases/hard/generate.py
"""
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
R, RHO, GAP = 5e-4, 1e4, 1e-9


def write(name, description, scene, measure):
    case = {"case": "hard/" + name, "description": description, "labels": ["hard"], "kind": "scene",
            "scene": scene, "measure": measure}
    with open(os.path.join(HERE, name + ".json"), "w") as f:
        json.dump(case, f, indent=2)
        f.write("\n")


def collision(name, law, v0, dt_factor, description, outputs=("restitution", "contact_time", "max_overlap", "max_force"), duration=1e-3):
    half = 0.5 * v0
    probe_of = {"restitution": "restitution", "contact_time": "contact_time", "max_overlap": "max_overlap", "max_force": "max_normal_force"}
    scene = {"dt_factor": dt_factor, "duration": duration, "materials": {"default": law},
             "bodies": [{"name": "a", "sphere": {"radius": R}, "density": RHO, "position": [-(R + GAP / 2), 0, 0], "velocity": [half, 0, 0]},
                        {"name": "b", "sphere": {"radius": R}, "density": RHO, "position": [R + GAP / 2, 0, 0], "velocity": [-half, 0, 0]}]}
    meas = {o: {"probe": {probe_of[o]: {"between": ["a", "b"]}}, "truth": {"oracle_collision": {"between": ["a", "b"], "output": o}},
                "tolerance": {"dt_study": {"scale": 2}}} for o in outputs}
    write(name, description, scene, meas)


# k2/k1 = 100 and 1e4: unloading 10x and 100x faster than loading; dt follows k2 (SPEC §5).
collision("k2-over-k1-100", {"k1": 1000, "k2": 1e5, "f0": 0, "kadh": 0, "e": 0.9}, 0.1, 0.01,
          "Head-on collision of two spheres (d = 1 mm, rho = 1e4) with k2/k1 = 100 (k1 = 1 kN/m, k2 = 100 kN/m, e = 0.9, "
          "v0 = 0.1 m/s): nearly all the energy is stored plastically, the unloading is 10x faster than the loading. "
          "Against oracles::collide (Walton-Braun sqrt(k1/k2) = 0.1 without damping).")
collision("k2-over-k1-1e4", {"k1": 1000, "k2": 1e7, "f0": 0, "kadh": 0, "e": 1}, 0.01, 0.02,
          "Head-on collision with k2/k1 = 1e4 (k1 = 1 kN/m, k2 = 10 MN/m, v0 = 0.01 m/s), no dashpot (with e = 0.9 the k1 "
          "dashpot holds the fast unloading back until the bodies stick, SPEC §1): the unloading branch lasts 1/100 of the "
          "loading; dt = 0.02 sqrt(m/k2) resolves it with ~160 steps and the loading with ~16 000. Against oracles::collide "
          "(Walton-Braun restitution sqrt(k1/k2) = 0.01). The bodies leave the contact slowly (at 1/100 of the impact speed "
          "from the plastic overlap), so the contact lasts 5.2 ms: the run is 8 ms.", duration=8e-3)
# e = 1e-6 (nearly critical damping: zeta = 0.975) and e = 1 (no dashpot).
collision("restitution-1e-6", {"k1": 1000, "k2": 1000, "f0": 0, "kadh": 0, "e": 1e-6}, 0.1, 0.002,
          "Linear spring-dashpot collision with e = 1e-6 (damping ratio 0.975, the rebound speed is 1e-6 of the impact "
          "speed, viscous tension allowed): against oracles::collide (exact piecewise solution).")
collision("restitution-1", {"k1": 1000, "k2": 1000, "f0": 0, "kadh": 0, "e": 1}, 0.1, 0.002,
          "Linear spring collision with e = 1 (no dashpot): restitution 1, contact time pi sqrt(m*/k); against oracles::collide.")

# Grazing impact: a sphere passes a fixed sphere with a normal approach speed 1e-3 of the
# tangential speed; the overlap stays ~1e-8 of the radius (Hertz–Mindlin pair law, mu = 0.3).
E, NU, RHO_S, RA, RB = 7.0e10, 0.33, 2700.0, 0.01, 0.01
VT, VN = 1.0, 1e-3
hm = {"G": E / (2 * (1 + NU)), "nu": NU, "e": 0.5, "mu": 0.3}
th = math.atan2(VN, VT)
# start exactly touching (centre line along -x from the target; velocity mostly along z): a start gap g
# would shift the first touch by v_t g / v_n along the surface and turn the normal there by
# v_t g / (v_n (R_a + R_b)), a dt-independent bias of 1.5e-4 in the friction impulse for g = 1e-12 m
# The contact ends by geometry: the normal turns by v_t t / (R_a + R_b) until the normal speed
# v_n - v_t^2 t / (R_a + R_b) changes sign, after about 2 v_n (R_a + R_b) / v_t^2 = 4e-5 s.
scene = {"dt": 2e-8, "duration": 1.2e-4,
         "materials": {"pairs": [{"types": [0, 0], "hertz_mindlin": hm}]},
         "bodies": [{"name": "s", "sphere": {"radius": RA}, "density": RHO_S, "position": [-(RA + RB), 0, 0], "velocity": [VN, 0, VT]},
                    {"name": "t", "fixed": True, "sphere": {"radius": RB}, "position": [0, 0, 0]}]}
meas = {}
for key, of, along in (("vz", "velocity", [0, 0, 1]), ("vx", "velocity", [1, 0, 0]), ("omega", "omega", [0, 1, 0])):
    meas[key] = {"probe": {"final": {"body": "s", "of": of, "along": along}},
                 "truth": {"oblique_impact": {"body": "s", "against": "t", "of": of, "along": along}},
                 "tolerance": {"dt_study": {"scale": 2}}}
write("grazing-impact",
      "Grazing impact: an aluminium sphere (R = 10 mm) passes a fixed one of the same size with a normal approach speed of "
      "1 mm/s and a tangential speed of 1 m/s (Hertz-Mindlin pair law, mu = 0.3, e = 0.5): the contact ends by geometry "
      "after about 40 us, when the turning normal has taken up the approach speed; the overlap stays below 1e-8 m. Against oracles::oblique_impact (the normal follows the "
      "sphere; stick-slip events).", scene, meas)
