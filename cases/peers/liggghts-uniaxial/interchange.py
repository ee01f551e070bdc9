"""LIGGGHTS' level series in the interchange format of `demkit verify uniaxial`
(docs/validating-your-code.md §9), so that the kit measures LIGGGHTS' curves with its own code.

A level's series (liggghts_output.read_liggghts_series: rows every print_every steps, stage 1
loading, 2 unloading, 3 relaxation, 4 unconfined) has no row at the two events the format ends a
stage at — the sigma1 crossing and the platen free fall at the end of a stop-rule chunk, between
two rows — so level.in prints them (step, platen height, sigma_a) and they are added here:

  confined.csv    stage 1 rows up to the first with sigma_a >= sigma1, else the crossing event
  unloading.csv   stage 2 rows up to the first with no geometric touch (nt = 0), else the
                  platen-free event
  unconfined.csv  stage 4 rows

Columns t, H, sigma_a. t = step x dt (exact); H and sigma_a as LIGGGHTS printed them (the series:
6 significant digits of H; the events: every digit). No Z or f_at column: LIGGGHTS' contact
dump is every 2000 (confined) and 200 (unconfined) steps, not at every row, so the judge does not
judge Z and f_at at the peak for LIGGGHTS (its notes say so).
"""
import json
import os

from liggghts_output import write_csv


def events(log_lines):
    """{'loaded': (step, zp, sigma_a), 'unloaded': (...)} from level.in's demkit lines."""
    out = {}
    for ln in log_lines:
        for key in ("loaded", "unloaded"):
            if ln.startswith("demkit: %s " % key):
                kv = dict(tok.split("=", 1) for tok in ln.split()[2:] if "=" in tok)
                out[key] = (int(float(kv["step"])), float(kv["zp"]), float(kv["sigma_a"]))
    return out


def _write(path, rows):
    write_csv(path, dict(zip(("t", "H", "sigma_a"), zip(*rows))) if rows else
              {"t": [], "H": [], "sigma_a": []}, "%r")


def write_level(folder, series, ev, p, sigma1):
    st, step, H = series["stage"], series["step"], series["H"]
    sa = series["F"] / p["area"]
    dt = p["dt"]

    def rows(idx):
        return [(float(step[i] * dt), float(H[i]), float(sa[i])) for i in idx]

    load = [i for i in range(len(st)) if st[i] == 1]
    conf = []
    for i in load:
        conf.append(i)
        if sa[i] >= sigma1:
            break
    conf_rows = rows(conf)
    if not conf or sa[conf[-1]] < sigma1:
        s_ev, z_ev, a_ev = ev["loaded"]
        conf_rows = [r for r in conf_rows if r[0] < s_ev * dt] + [(s_ev * dt, z_ev, a_ev)]
    unl = [i for i in range(len(st)) if st[i] == 2 and step[i] * dt >= conf_rows[-1][0]]
    un = []
    for i in unl:
        un.append(i)
        if series["touching"][i] == 0:
            break
    un_rows = rows(un)
    if not un or series["touching"][un[-1]] != 0:
        s_ev, z_ev, a_ev = ev["unloaded"]
        un_rows = [r for r in un_rows if r[0] < s_ev * dt] + [(s_ev * dt, z_ev, a_ev)]
    unc_rows = rows([i for i in range(len(st)) if st[i] == 4])
    _write(os.path.join(folder, "confined.csv"), conf_rows)
    _write(os.path.join(folder, "unloading.csv"), un_rows)
    _write(os.path.join(folder, "unconfined.csv"), unc_rows)


def write_run_json(path, p, case, variant, code, seeds, levels):
    law = dict(case.get("material", {}))
    # LIGGGHTS' Coulomb limit is mu |F_n| of the total normal force (README.md, difference 1);
    # its limitForce is off in the matched variant, on by default
    law["friction_limit"] = "total-normal"
    # and its tangential stiffness is kt = kn = k1 (edinburgh model; README.md, difference 2)
    law["kt"] = p["k1"]
    law["limit_force"] = variant != "matched"
    meta = {"format": "demkit-uniaxial-run 1", "code": code, "version": "3.8.0 (%s)" % variant,
            "law": law, "particles": p["n_bodies"], "solid_volume": p["solid_volume"],
            "geometry": {"mould_radius": p["mould_radius"], "platen_radius": p["platen_radius"]},
            "rates": {"consolidation_speed": p["v_consolidate"],
                      "unconfined_speed": p["v_unconfined"], "relax_time": p["relax_time"]},
            "seeds": seeds, "sigma1": levels}
    with open(path + ".tmp", "w") as f:
        json.dump(meta, f, indent=1)
        f.write("\n")
    os.replace(path + ".tmp", path)
