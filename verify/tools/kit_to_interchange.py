#!/usr/bin/python3
"""Writes a kit uniaxial run (the --out folder of `demkit run cases/uniaxial/<case>.json`) in the
interchange format of `demkit verify uniaxial` (docs/validating-your-code.md, "Bulk verdicts"):
DEST/run.json and DEST/seed<S>/sigma<K>kPa/{confined,unloading,unconfined}.csv.

  kit_to_interchange.py KIT_OUT DEST [--seeds 1,2] [--levels 16000,36000] [--digits 17] [--thin]
                        [--columns t,H,sigma_a,Z,f_at]

The kit's CSV cells are copied as printed (17 significant digits: the same doubles) unless
--digits asks fewer. Only the format's columns are kept (t, H, sigma_a, eta, Z, f_at,
tensile_contacts); unloading.csv loses the repeated last step, unconfined.csv the relaxation rows
(stage 3). --thin keeps a confined or unloading row only every 1e-3 s (the format's limit for
those stages) besides the rows the measurement reads there (first sigma_a > 0, first >= 300 and
>= 500 Pa, the last): the files of the judge's self-test (verify/tests/bulk/) are written so.
"""
import argparse
import csv
import json
import os
import sys

COLUMNS = ["t", "H", "sigma_a", "eta", "Z", "f_at", "tensile_contacts"]
THIN_GAP = 1e-3  # s: the format's limit for confined and unloading rows


def level_folder(seed, sigma1):
    return "seed%d/sigma%gkPa" % (seed, sigma1 / 1000)


def read(path):
    with open(path, newline="") as f:
        r = csv.reader(f)
        head = next(r)
        return head, [row for row in r if row]


def cell(text, digits):
    return text if digits >= 17 else "%.*g" % (digits, float(text))


def thin(rows, ix, events):
    """Keeps the first and last rows, the event rows, and a row whenever skipping it would leave
    more than THIN_GAP to the next row."""
    t = [float(r[ix["t"]]) for r in rows]
    kept, last = [], None
    for n, row in enumerate(rows):
        if n == 0 or n == len(rows) - 1 or n in events or t[n + 1] - t[last] > THIN_GAP:
            kept.append(row)
            last = n
    return kept


def events_loading(rows, ix, stresses):
    out, passed = set(), set()
    for n, row in enumerate(rows):
        s = float(row[ix["sigma_a"]])
        for k, x in enumerate(stresses):
            if k not in passed and (s > x if k == 0 else s >= x):
                passed.add(k)
                out.add(n)
    return out


def write(path, head, rows, digits, columns):
    ix = {c: head.index(c) for c in head}
    cols = [c for c in columns if c in ix]
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path + ".tmp", "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(cols)
        for row in rows:
            w.writerow([cell(row[ix[c]], digits) for c in cols])
    os.replace(path + ".tmp", path)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("kit_out")
    ap.add_argument("dest")
    ap.add_argument("--seeds")
    ap.add_argument("--levels")
    ap.add_argument("--digits", type=int, default=17)
    ap.add_argument("--thin", action="store_true")
    ap.add_argument("--columns", help="comma-separated subset of %s" % ",".join(COLUMNS))
    a = ap.parse_args()
    columns = a.columns.split(",") if a.columns else COLUMNS
    for c in columns:
        if c not in COLUMNS:
            sys.exit("kit_to_interchange.py: --columns: unknown column '%s' (the format's: %s)"
                     % (c, ",".join(COLUMNS)))
    for c in ("t", "H", "sigma_a"):
        if c not in columns:
            sys.exit("kit_to_interchange.py: --columns: the format requires '%s'" % c)
    res = json.load(open(os.path.join(a.kit_out, "result.json")))
    par = res["parameters"]
    seeds = [int(x) for x in a.seeds.split(",")] if a.seeds else par["seeds"]
    levels = [float(x) for x in a.levels.split(",")] if a.levels else par["sigma1"]
    st = par.get("stages", {})
    stresses = [0.0, st.get("eta_f_stress_alt", 300.0), st.get("eta_f_stress", 500.0)]
    for seed in seeds:
        for s1 in levels:
            src = os.path.join(a.kit_out, level_folder(seed, s1))
            dst = os.path.join(a.dest, level_folder(seed, s1))
            head, rows = read(os.path.join(src, "confined.csv"))
            ix = {c: head.index(c) for c in head}
            rows = [r for r in rows if r[ix["stage"]] == "1"]
            if a.thin:
                rows = thin(rows, ix, events_loading(rows, ix, stresses))
            write(os.path.join(dst, "confined.csv"), head, rows, a.digits, columns)
            head, rows = read(os.path.join(src, "unloading.csv"))
            ix = {c: head.index(c) for c in head}
            rows = [r for n, r in enumerate(rows) if n == 0 or r[ix["step"]] != rows[n - 1][ix["step"]]]
            if a.thin:
                rows = thin(rows, ix, set())
            write(os.path.join(dst, "unloading.csv"), head, rows, a.digits, columns)
            head, rows = read(os.path.join(src, "unconfined.csv"))
            ix = {c: head.index(c) for c in head}
            rows = [r for r in rows if r[ix["stage"]] == "4"]
            write(os.path.join(dst, "unconfined.csv"), head, rows, a.digits, columns)
    law = {k: v for k, v in par["material"].items()}
    meta = {
        "format": "demkit-uniaxial-run 1",
        "code": "demkit",
        "version": res.get("case", "?"),
        "law": law,
        "particles": par["particles"],
        "solid_volume": res["geometry"]["solid_volume"],
        "geometry": {"mould_radius": par["geometry"]["mould_radius"],
                     "platen_radius": par["geometry"]["platen_radius"]},
        "rates": {"consolidation_speed": st.get("consolidation_speed", 5e-3),
                  "unconfined_speed": st.get("unconfined_speed", 2e-3),
                  "relax_time": st.get("relax_time", 0.1)},
        "seeds": seeds,
        "sigma1": levels,
    }
    with open(os.path.join(a.dest, "run.json"), "w") as f:
        json.dump(meta, f, indent=1)
        f.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
