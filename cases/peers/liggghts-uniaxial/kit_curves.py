"""Read the kit's per-run curves (demkit run CASE --out DIR: DIR/seed<S>/sigma<K>kPa/{confined,
unloading,unconfined}.csv) into postprocess.py's series/frames, so that the kit's runs and
LIGGGHTS' runs are measured by the same code (postprocess.measures)."""
import os

import numpy as np


def _read(path):
    with open(path) as f:
        head = f.readline().strip().split(",")
    a = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {k: a[:, i] for i, k in enumerate(head)}


def level_dir(out, seed, sigma1):
    return os.path.join(out, "seed%d" % seed, "sigma%gkPa" % (sigma1 / 1000))


def kit_series(out, seed, sigma1, area):
    """series + frames of one kit run; None when the files are missing."""
    d = level_dir(out, seed, sigma1)
    parts = []
    for name in ("confined", "unloading", "unconfined"):
        p = os.path.join(d, name + ".csv")
        if not os.path.exists(p):
            return None
        parts.append(_read(p))
    cols = {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}
    st = cols["stage"].astype(int)
    keep = st > 0  # loading 1, unloading 2, relax 3, unconfined 4
    cols = {k: v[keep] for k, v in cols.items()}
    st = st[keep]
    # the kit ends its unloading when no sphere touches the platen: its last unloading row
    touching = np.ones(st.size)
    unl = np.where(st == 2)[0]
    if unl.size:
        touching[unl[-1]] = 0
    series = dict(step=cols["step"].astype(np.int64), t=cols["t"], stage=st, H=cols["H"],
                  F=cols["sigma_a"] * area, touching=touching)
    frames = list(zip(cols["step"].astype(np.int64), cols["Z"], cols["f_at"]))
    return series, frames
