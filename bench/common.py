"""Helpers shared by the kit's Python scripts: bench/ (peers.py, fronts.py, scaling.py, limit.py,
perf_check.py) and the LIGGGHTS peers under cases/peers/ (which put this folder on sys.path).
Standard library only."""
import argparse
import json
import os
import sys


def run_main(main, prog, error_exit):
    """sys.exit(main()); a RuntimeError ends the script with the one line "PROG: message" on stderr
    and exit code error_exit."""
    try:
        sys.exit(main())
    except RuntimeError as e:
        sys.stderr.write("%s: %s\n" % (prog, e))
        sys.exit(error_exit)


def section_parser():
    """The arguments of every section script of `./kit bench` (bench/performance.py runs them):
    --build BUILD (the build folder with the binaries) and --out DIR (where its JSON goes); the
    script adds its own."""
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", required=True)
    ap.add_argument("--out", required=True)
    return ap


def write_json(directory, name, obj):
    """DIRECTORY/NAME as JSON (indent 1, no final newline); DIRECTORY is made when missing."""
    os.makedirs(directory, exist_ok=True)
    with open(os.path.join(directory, name), "w") as f:
        json.dump(obj, f, indent=1)


# The first lines of every LIGGGHTS 3.8 input bench/ writes: granular atoms, fixed boundaries,
# ghost velocities (needed by the granular pair styles), SI units.
LIGGGHTS_HEADER = """atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
"""


def edinburgh_properties(types, e, mu, k1, k2_over_k1, kadh_over_k1, f0, surface_energy):
    """The fix property/global lines LIGGGHTS' edinburgh/stiffness model reads. Each value is put in
    as it is formatted (str()): one number with `types` = 1, or a string with one number per type
    pair for more types. The overlap and adhesion exponents are 1 (the linear EEPA, n = 1)."""
    return f"""fix pE  all property/global coefficientRestitution peratomtypepair {types} {e}
fix pMu all property/global coefficientFriction peratomtypepair {types} {mu}
fix pK1 all property/global LoadingStiffness peratomtypepair {types} {k1}
fix pK2 all property/global UnloadingStiffness peratomtypepair {types} {k2_over_k1}
fix pKc all property/global coefficientAdhesionStiffness peratomtypepair {types} {kadh_over_k1}
fix pF0 all property/global pullOffForce peratomtypepair {types} {f0}
fix pN  all property/global overlapExponent scalar 1.0
fix pX  all property/global adhesionExponent scalar 1.0
fix pG  all property/global surfaceEnergy peratomtypepair {types} {surface_energy}
"""
