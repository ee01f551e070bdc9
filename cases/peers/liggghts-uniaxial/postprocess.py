"""SPEC §6 measures from a run's time series and contact frames, whichever code produced them.

Inputs (SI): a series of rows (t, stage, H, F) with stage 1 = confined loading, 2 = unloading,
3 = relaxation (mould removed, platen held), 4 = unconfined compression, H the top platen's height
above the bottom platen, F the force on it (positive when the sample pushes it up); and contact
frames (step -> Z, f_at) for the micromechanics. measures() returns the kit's flow-function entry
{sigma1, sigma_u, strain_at_peak, porosity_c, Z_peak, f_atp, bulk_plasticity,
inertial_number_max} plus the fill porosity and the curves.
"""
import math

import numpy as np


def read_liggghts_series(path):
    """fix ave/time file: TimeStep t stage zp fz nt ke ref_z fbottom."""
    a = np.loadtxt(path, comments="#", ndmin=2)
    s = dict(step=a[:, 0].astype(np.int64), t=a[:, 1], stage=a[:, 2].astype(int), H=a[:, 3],
             F=a[:, 4], touching=a[:, 5], ke=a[:, 6], ref_z=a[:, 7])
    if a.shape[1] > 8:
        s["F_bottom"] = a[:, 8]
    return s


def iter_local_dump(path):
    """Yield (step, array[n, ncols]) for every frame of a LIGGGHTS `dump local` file."""
    with open(path) as f:
        while True:
            line = f.readline()
            if not line:
                return
            if not line.startswith("ITEM: TIMESTEP"):
                continue
            step = int(f.readline())
            f.readline()
            n = int(f.readline())
            for _ in range(4):  # BOX BOUNDS + 3 lines
                f.readline()
            f.readline()  # ITEM: ENTRIES ...
            rows = [f.readline() for _ in range(n)]
            a = np.array([r.split() for r in rows], dtype=float) if n else np.zeros((0, 15))
            yield step, a


def contact_frame_measures(a, n_bodies):
    """Z (distinct body pairs in contact, walls excluded) and f_at (mean magnitude of the tensile
    normal sphere-contact forces; SPEC sign: positive = repulsive) of one pair/gran/local frame
    with columns pos(6) id(3) force_normal(3) delta(1) ms_id(2)."""
    if a.shape[0] == 0:
        return 0.0, 0.0, 0
    a = a[a[:, 12] > 0.0]  # geometric overlap only
    b1 = a[:, 13].astype(np.int64)
    b2 = a[:, 14].astype(np.int64)
    lo, hi = np.minimum(b1, b2), np.maximum(b1, b2)
    keys = np.unique(lo * (n_bodies + 10) + hi)
    z = 2.0 * keys.size / n_bodies
    d = a[:, 3:6] - a[:, 0:3]  # x2 - x1
    d /= np.linalg.norm(d, axis=1)[:, None]
    # force_normal is the normal part of the force on atom 1; repulsion points along -(x2 - x1)
    fn = -np.einsum("ij,ij->i", a[:, 9:12], d)
    tens = fn[fn < 0]
    fat = float(-tens.mean()) if tens.size else 0.0
    return z, fat, int(tens.size)


def measures(series, frames, p, sigma1):
    """series: dict of arrays (t, stage, H, F); frames: list of (step, Z, f_at) with a matching
    series['step'] (or None); p: protocol dict; sigma1 in Pa."""
    A, vs, rho, d = p["area"], p["solid_volume"], p["rho"], p["d"]
    st, H = series["stage"], series["H"]
    sa = series["F"] / A
    eta = 1.0 - vs / (A * H)
    out = {"sigma1": sigma1}
    warn = []

    # ---- confined: loading (1) + unloading (2) ----
    conf = np.where((st == 1) | (st == 2))[0]
    load = np.where(st == 1)[0]
    unl = np.where(st == 2)[0]
    first = load[sa[load] > 0]
    h0c = H[first[0]] if first.size else H[load[0]]
    i05 = load[sa[load] >= p["fill_stress"]]
    i03 = load[sa[load] >= p["fill_stress_alt"]]
    out["fill_porosity"] = float(eta[i05[0]]) if i05.size else None
    out["fill_porosity_0.3kPa"] = float(eta[i03[0]]) if i03.size else None
    reached = load[sa[load] >= sigma1]
    is1 = reached[0] if reached.size else load[-1]
    out["sigma1_reached"] = float(sa[is1])
    # the platen has left the sample at the first unloading row with no geometric contact
    left = unl[series["touching"][unl] == 0] if "touching" in series else unl[-1:]
    ic = left[0] if left.size else unl[-1]
    out["porosity_c"] = float(eta[ic])
    if i05.size:
        h05, hs1, hc = H[i05[0]], H[is1], H[ic]
        eps = (h05 - hs1) / h05
        epsp = (h05 - hc) / h05
        out["bulk_plasticity"] = float(epsp / eps) if eps > 0 else None
    else:
        out["bulk_plasticity"] = None
        warn.append("sigma_a never reached %g Pa in loading" % p["fill_stress"])

    # ---- unconfined (4) ----
    unc = np.where(st == 4)[0]
    firstu = unc[sa[unc] > 0]
    h0u = H[firstu[0]] if firstu.size else H[unc[0]]
    ipk = unc[np.argmax(sa[unc])]
    out["sigma_u"] = float(sa[ipk])
    out["strain_at_peak"] = float((h0u - H[ipk]) / h0u)
    eau = (h0u - H[unc]) / h0u
    out["peak_reached"] = bool(eau[-1] < p["strain_max"] - 1e-9)
    out["porosity_at_peak"] = float(eta[ipk])

    # ---- micromechanics at the peak: the contact frame nearest to it ----
    out["Z_peak"] = out["f_atp"] = None
    if frames:
        steps = np.array([f[0] for f in frames])
        k = int(np.argmin(np.abs(steps - series["step"][ipk])))
        out["Z_peak"], out["f_atp"] = float(frames[k][1]), float(frames[k][2])
        out["peak_frame_offset_steps"] = int(steps[k] - series["step"][ipk])

    # ---- inertial number: I = (v/H) d / sqrt(sigma_a/rho), where sigma_a >= 1 kPa ----
    imax = 0.0
    for stage, v in ((1, p["v_consolidate"]), (2, p["v_consolidate"]), (4, p["v_unconfined"])):
        idx = np.where((st == stage) & (sa >= p["inertial_min_stress"]))[0]
        if idx.size:
            inum = (v / H[idx]) * d / np.sqrt(sa[idx] / rho)
            imax = max(imax, float(inum.max()))
    out["inertial_number_max"] = imax

    curves = dict(
        confined=dict(t=series["t"][conf], stage=st[conf], H=H[conf], eps_a=(h0c - H[conf]) / h0c,
                      sigma_a=sa[conf], porosity=eta[conf]),
        unconfined=dict(t=series["t"][unc], stage=st[unc], H=H[unc], eps_a=eau, sigma_a=sa[unc],
                        porosity=eta[unc]))
    if frames:
        step2row = {int(s): i for i, s in enumerate(series["step"])}
        rows = []
        for s, z, fat in frames:
            i = step2row.get(int(s))
            if i is None or st[i] not in (1, 2, 4):
                continue
            h0 = h0u if st[i] == 4 else h0c
            rows.append((series["t"][i], st[i], (h0 - H[i]) / h0, z, fat))
        curves["micro"] = dict(zip(("t", "stage", "eps_a", "Z", "f_at"),
                                   [np.array(c) for c in zip(*rows)] if rows else [[]] * 5))
    out["warnings"] = warn
    return out, curves


def write_csv(path, cols):
    keys = list(cols.keys())
    n = len(cols[keys[0]]) if keys else 0
    with open(path + ".tmp", "w") as f:
        f.write(",".join(keys) + "\n")
        for i in range(n):
            f.write(",".join("%.10g" % cols[k][i] for k in keys) + "\n")
    import os
    os.replace(path + ".tmp", path)


def mean_sd(values):
    v = [x for x in values if x is not None and not (isinstance(x, float) and math.isnan(x))]
    if not v:
        return None, None
    m = sum(v) / len(v)
    sd = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1)) if len(v) > 1 else 0.0
    return m, sd
