#!/usr/bin/env python3
"""Writes the case files of the uniaxial studies that are not ctest cases (no golden, not in
cases/): the time-step / platen-speed study (issue 8 item 7) and the reduced-size stand-ins used
by reports/flow-function.md where a paper-size run did not fit the session.

    /usr/bin/python3 reports/flow-function/make_study_cases.py OUTDIR

Every case uses the reduced geometry of cases/uniaxial/reduced.json (300 paired particles, mould
radius 3 mm, platen radius 4 mm); each one is labelled "reduced" in its description and id."""
import json
import os
import sys

REDUCED = {"particles": 300, "geometry": {"mould_radius": 3e-3, "platen_radius": 4e-3},
           "vtk": False}
CAL = {"k1": 1000, "k2": 3500, "f0": -0.003, "kadh": 0, "e": 0.4, "mu": 0.5, "mu_r": 0.001}


def case(name, desc, material, sigma1, seeds, **extra):
    c = {"case": "uniaxial-study/" + name, "description": desc + " [reduced size: 300 particles, "
         "3 mm mould]", "labels": ["study"], "kind": "uniaxial", "material": material,
         "sigma1": sigma1, "seeds": seeds}
    c.update(REDUCED)
    c.update(extra)
    return name, c


def studies():
    out = []
    # Time-step study: 16 and 96 kPa, 3 seeds, dt in sqrt(m/k2) units and Table 1's 2e-6 s.
    # Inertial-number limit 2e-3: I_max is reached at sigma_a = 1 kPa, where it is
    # (v/H) d / sqrt(1 kPa/rho) = 1.58e-5 m / H: above the default 1e-3 whenever the reduced
    # sample is shorter than 15.8 mm there (dt-0.3 seed 1 stopped at 1.11e-3 with the default;
    # dt-0.2 ran with the default and passed at 8.6e-4 ... 9.9e-4).
    lim = {"inertial_limit": 2e-3}
    for f in (0.3, 0.2, 0.1, 0.05):
        out.append(case(f"dt-{f:g}", f"calibrated set, dt = {f:g} sqrt(m/k2)", CAL,
                        [16000, 96000], [1, 2, 3], dt_factor=f,
                        **({} if f == 0.2 else {"stages": lim})))
    out.append(case("dt-2e-6s", "calibrated set, dt = 2e-6 s (paper Table 1)", CAL,
                    [16000, 96000], [1, 2, 3], dt=2e-6, stages=lim))
    out.append(case("half-speed", "calibrated set, dt = 0.1 sqrt(m/k2), consolidation speed "
                    "halved (2.5 mm/s)", CAL, [16000, 96000], [1, 2, 3], dt_factor=0.1,
                    stages=dict(lim, consolidation_speed=2.5e-3)))
    # Stand-ins for paper-size sets that may not fit the session.
    out.append(case("repeatability-reduced", "repeatability set (f0 = -0.002 N, k2 = 100 kN/m), "
                    "sigma1 = 100 kPa, dt = 0.2 sqrt(m/k2), inertial-number limit 2e-3 (see the Fig. 22 "
                    "stand-ins)",
                    dict(CAL, k2=100000, f0=-0.002), [100000], [1, 2, 3], dt_factor=0.2,
                    stages={"inertial_limit": 2e-3}))
    for f0 in (0.0, -0.001, -0.002, -0.003, -0.005, -0.01):
        out.append(case(f"fill-f0-{abs(f0):g}", f"fill porosity against f0: f0 = {f0:g} N, "
                        "kadh = 0, k2 = 10 kN/m (paper Fig. 16), sigma1 = 16 kPa, dt = 0.2 sqrt(m/k2), one seed; unconfined stage cut at 10 % strain "
                        "(a weak sample never arms the peak rules; only the fill is the target)",
                        dict(CAL, f0=f0, k2=10000), [16000], [1], dt_factor=0.2,
                        stages={"max_strain": 0.1, "inertial_limit": 2e-3}))
    out.append(case("elastic-reduced", "elastic contacts k2 = k1 = 1 kN/m, f0 = -0.003 N, "
                    "sigma1 = 16 and 96 kPa, dt = 0.2 sqrt(m/k2); inertial-number limit 2e-3 "
                    "(the default 1e-3 stopped seed 1 at 1.07e-3 in the loading: the elastic "
                    "reduced sample is short, and I = (v/H) d / sqrt(sigma_a/rho) at 1 kPa grows "
                    "as 1/H)", dict(CAL, k2=1000), [16000, 96000], [1, 2], dt_factor=0.2,
                    stages={"inertial_limit": 2e-3}))
    for c, mat in (("case1", dict(CAL, f0=-0.002, k2=10000, kadh=100.0)),
                   ("case2", dict(CAL, f0=-0.007, k2=10000, kadh=0))):
        for lim in ("eq13", "total-normal"):
            out.append(case(f"fig22-{c}-{lim}-reduced", f"paper Fig. 22 {c} with the friction "
                            f"limit {lim}, sigma1 = 96 kPa [choice], dt = 0.2 sqrt(m/k2), inertial-number "
                            "limit 2e-3 (case I eq13 stopped at 1.01e-3 with the default 1e-3: the "
                            "short reduced sample)",
                            dict(mat, friction_limit=lim), [96000], [1], dt_factor=0.2,
                            stages={"inertial_limit": 2e-3}))
    # Paper size, fill only (the loading stops at 2 kPa, the unconfined stage at 2 % strain).
    fill_paper = case("no-adhesion-fill-paper", "no adhesion (f0 = kadh = 0), k2 = 3.5 kN/m, "
                      "fill porosity at paper size; sigma1 = 2 kPa, unconfined stage cut at 2 % "
                      "strain (only the fill is the target), dt = 0.2 sqrt(m/k2)",
                      dict(CAL, f0=0.0), [2000], [1], dt_factor=0.2,
                      stages={"max_strain": 0.02, "inertial_limit": 2e-3})
    c = fill_paper[1]
    c["description"] = c["description"].replace("[reduced size: 300 particles, 3 mm mould]",
                                                 "[paper size: 2 200 particles, 7.5 mm mould]")
    c["particles"] = 2200
    del c["geometry"]
    out.append(fill_paper)
    return out


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: make_study_cases.py OUTDIR")
    os.makedirs(sys.argv[1], exist_ok=True)
    for name, c in studies():
        with open(os.path.join(sys.argv[1], name + ".json"), "w") as f:
            json.dump(c, f, indent=1)
            f.write("\n")
        print(name)


if __name__ == "__main__":
    main()
