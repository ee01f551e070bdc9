"""Readers of the files LIGGGHTS writes for level.in, and a CSV writer. No measurement here:
every SPEC §6 quantity of a LIGGGHTS run is measured by `demkit verify uniaxial` from the
interchange files (interchange.py), with the C++ code that measures the kit's own runs.
"""
import os

import numpy as np


def read_liggghts_series(path):
    """level.in's fix ave/time file (a row every print_every steps, printed by LIGGGHTS with %g,
    6 significant digits): TimeStep t stage zp fz nt ke ref_z [fbottom]. stage 1 loading,
    2 unloading, 3 relaxation, 4 unconfined; H = zp the platen height the script tracks, F = fz
    the force on it, touching = nt the geometric touches, ref_z the mesh's moved reference point
    (f_top[9])."""
    a = np.loadtxt(path, comments="#", ndmin=2)
    s = dict(step=a[:, 0].astype(np.int64), t=a[:, 1], stage=a[:, 2].astype(int), H=a[:, 3],
             F=a[:, 4], touching=a[:, 5], ke=a[:, 6], ref_z=a[:, 7])
    if a.shape[1] > 8:
        s["F_bottom"] = a[:, 8]
    return s


def iter_local_dump(path):
    """Yield (step, array[n, ncols]) for every frame of a LIGGGHTS `dump local` file (level.in's
    contacts.txt: pair/gran/local, kept in raw/ with --keep-raw; no measurement reads it — its
    frames are every 2000/200 steps, not at every interchange row)."""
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


def write_csv(path, cols, fmt="%.10g"):
    """cols: {name: sequence} in column order; written whole or not at all (a .tmp renamed)."""
    keys = list(cols.keys())
    n = len(cols[keys[0]]) if keys else 0
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path + ".tmp", "w") as f:
        f.write(",".join(keys) + "\n")
        for i in range(n):
            f.write(",".join(fmt % cols[k][i] for k in keys) + "\n")
    os.replace(path + ".tmp", path)
