"""SPEC §6 protocol parameters, read from a kit uniaxial case (kind "uniaxial") with SPEC's
defaults, and the exact mass properties of the paired particle.

protocol(case) -> a flat dict of SI numbers that the LIGGGHTS input writer (adapter.py), the
interchange writer (interchange.py) and the reduced check (test_reduced.py) use. The case is
read leniently: the kit's case format was being written while this adapter was, so every field
it does not find takes SPEC §6's default and the dict records which fields came from the case
(`from_case`).
"""
import math

# SPEC §6 defaults (SI)
DEFAULTS = dict(
    n_bodies=2200, rho=10000.0, d=1.0e-3, centre_distance=0.5e-3,
    k1=1000.0, k2=3500.0, f0=-0.003, kadh=0.0, n=1.0, e=0.4, kt=None, mu=0.5, mu_r=0.001,
    friction_limit="eq13", limit_force=False,
    g=9.81,
    mould_radius=7.5e-3, rain_margin=0.75e-3, rain_z0=0.75e-3, rain_solid_fraction=0.15,
    mould_extra=1.0e-3, platen_radius=10.0e-3, platen_gap=0.5e-3,
    G_wall=1.0e10, nu_wall=0.25, G_particle=1.0e7, nu_particle=0.3, e_wall=0.4,
    mu_platen=0.1, mu_mould=0.0, clamp_tension=False,
    v_consolidate=5.0e-3, v_unconfined=2.0e-3, relax_time=0.1,
    sigma1=[16e3, 36e3, 56e3, 76e3, 96e3], seeds=[1, 2, 3],
    settle_ke_pe=1.0e-5, settle_dz=0.01, settle_window=0.01, settle_max_time=3.0,
    fill_stress=0.5e3, fill_stress_alt=0.3e3, inertial_min_stress=1.0e3,
    arm_strain=0.005, unconfined_drop=0.5, strain_after_peak=0.05, strain_max=0.25,
    dt=None, dt_factor=0.1,
)


def paired_particle(d, c):
    """Volume and principal moments (per unit density) of the union of two spheres of diameter d
    whose centres are c apart, about its centre of mass (the midpoint). Axis x along the pair.
    Exact: the union is a solid of revolution with profile rho^2(x) = r^2 - (|x| - c/2)^2 for
    |x| <= c/2 + r, integrated as polynomials."""
    import numpy as np
    from numpy.polynomial import polynomial as P
    r, h = d / 2.0, c / 2.0
    # on x >= 0: rho^2 = r^2 - (x - h)^2 = (r^2 - h^2) + 2 h x - x^2
    rho2 = np.array([r * r - h * h, 2 * h, -1.0])
    rho4 = P.polymul(rho2, rho2)
    x2 = np.array([0.0, 0.0, 1.0])
    a, b = 0.0, h + r

    def integ(p):
        q = P.polyint(p)
        return 2.0 * (P.polyval(b, q) - P.polyval(a, q))  # both halves
    vol = math.pi * integ(rho2)
    i_axial = 0.5 * math.pi * integ(rho4)
    i_trans = math.pi * integ(P.polymul(rho2, x2)) + 0.25 * math.pi * integ(rho4)
    return vol, i_axial, i_trans


def _get(case, *names):
    """First of several possible locations of a field in the case (dotted paths)."""
    for name in names:
        cur = case
        ok = True
        for part in name.split("."):
            if isinstance(cur, dict) and part in cur:
                cur = cur[part]
            else:
                ok = False
                break
        if ok:
            return cur
    return None


# kit field name(s) -> protocol key. Several spellings are accepted until the case format settles.
FIELD_MAP = {
    "n_bodies": ("particles",),
    "rho": ("particle.density",),
    "d": ("particle.diameter",),
    "centre_distance": ("particle.centre_distance",),
    "g": ("gravity",),
    "sigma1": ("sigma1",),
    "seeds": ("seeds",),
    "mould_radius": ("geometry.mould_radius",),
    "rain_margin": ("geometry.rain_margin",),
    "rain_solid_fraction": ("geometry.rain_solid_fraction",),
    "platen_radius": ("geometry.platen_radius",),
    "platen_gap": ("geometry.platen_gap",),
    "mould_extra": ("geometry.mould_above_rain",),
    "v_consolidate": ("stages.consolidation_speed",),
    "v_unconfined": ("stages.unconfined_speed",),
    "relax_time": ("stages.relax_time",),
    "settle_ke_pe": ("stages.settle_ke_pe",),
    "settle_dz": ("stages.settle_z_change",),
    "settle_window": ("stages.settle_window",),
    "settle_max_time": ("stages.fill_max_time",),
    "unconfined_drop": ("stages.drop_fraction",),
    "strain_after_peak": ("stages.post_peak_strain",),
    "strain_max": ("stages.max_strain",),
    "arm_strain": ("stages.arm_strain",),
    "fill_stress": ("stages.eta_f_stress",),
    "fill_stress_alt": ("stages.eta_f_stress_alt",),
    "inertial_min_stress": ("stages.inertial_min_stress",),
    "dt": ("dt",),
    "dt_factor": ("dt_factor",),
    # walls: the kit has one Hertz-Mindlin block per wall; LIGGGHTS' materials are per atom type
    # (particle G, nu shared), so the platens must agree with each other (checked in protocol())
    "G_wall": ("walls.bottom.G_wall",),
    "nu_wall": ("walls.bottom.nu_wall",),
    "G_particle": ("walls.bottom.G",),
    "nu_particle": ("walls.bottom.nu",),
    "e_wall": ("walls.bottom.e",),
    "mu_platen": ("walls.top.mu_wall",),
    "mu_mould": ("walls.mould.mu_wall",),
}
LAW_KEYS = ("k1", "k2", "f0", "kadh", "n", "e", "kt", "mu", "mu_r", "friction_limit",
            "limit_force")


def json_num(x):
    return None if x is None else float(x)


def protocol(case):
    p = dict(DEFAULTS)
    p["from_case"] = []
    for key, names in FIELD_MAP.items():
        v = _get(case, *names)
        if v is not None:
            p[key] = v
            p["from_case"].append(key)
    law = _get(case, "material", "law") or {}
    for k in LAW_KEYS:
        if k in law:
            p[k] = law[k]
            p["from_case"].append("law." + k)
    walls = case.get("walls", {})
    for key in ("G", "nu", "G_wall", "nu_wall", "e"):
        vals = {json_num(walls.get(w, {}).get(key)) for w in ("bottom", "mould", "top")} - {None}
        if len(vals) > 1:
            raise ValueError("walls.*.%s: LIGGGHTS runs one particle material and one wall "
                             "material (%s differ)" % (key, sorted(vals)))
    bmu = walls.get("bottom", {}).get("mu_wall")
    if bmu is not None and bmu != p["mu_platen"]:
        raise ValueError("walls.bottom.mu_wall: must equal walls.top.mu_wall here (one platen "
                         "material)")
    if not isinstance(p["sigma1"], list):
        p["sigma1"] = [p["sigma1"]]
    p["sigma1"] = [float(s) for s in p["sigma1"]]
    if isinstance(p["seeds"], int):
        p["seeds"] = list(range(1, p["seeds"] + 1))
    if p["kt"] is None:
        p["kt"] = 2.0 / 7.0 * p["k1"]
    derive(p)
    return p


def derive(p):
    """Geometry, mass and time step that follow from the parameters (SPEC §5, §6)."""
    vol, ia, it = paired_particle(p["d"], p["centre_distance"])
    p["body_volume"] = vol
    p["body_mass"] = p["rho"] * vol
    p["inertia_axial"] = p["rho"] * ia
    p["inertia_trans"] = p["rho"] * it
    p["area"] = math.pi * p["mould_radius"] ** 2
    p["rain_radius"] = p["mould_radius"] - p["rain_margin"]
    p["solid_volume"] = p["n_bodies"] * vol
    rain_area = math.pi * p["rain_radius"] ** 2
    p["rain_z1"] = p["rain_z0"] + p["solid_volume"] / (p["rain_solid_fraction"] * rain_area)
    p["mould_top"] = p["rain_z1"] + p["mould_extra"]
    if p["dt"] is None:
        p["dt"] = p["dt_factor"] * math.sqrt(p["body_mass"] / p["k2"])
    p["dt"] = float(p["dt"])
    # Young's moduli for LIGGGHTS (E = 2 G (1 + nu))
    p["E_particle"] = 2.0 * p["G_particle"] * (1.0 + p["nu_particle"])
    p["E_wall"] = 2.0 * p["G_wall"] * (1.0 + p["nu_wall"])
    return p
