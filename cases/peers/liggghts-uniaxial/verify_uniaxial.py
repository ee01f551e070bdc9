"""`demkit verify uniaxial` from Python: the one measurement of both codes' runs.

judge(demkit, run, reference) runs `DEMKIT verify uniaxial --run RUN --reference REFERENCE
--format json` and returns (exit code, the parsed verdict, its stderr). RUN is an interchange folder
(run_uniaxial.py's OUT/interchange), REFERENCE a kit result.json or its folder (`demkit run
--out`) or another interchange folder. Exit 0 agree, 1 deviate or undecided; exit 2 (bad input)
raises BadInput with the command's stderr line.
"""
import json
import subprocess


class BadInput(RuntimeError):
    pass


def command(demkit, run, reference):
    return [demkit, "verify", "uniaxial", "--run", run, "--reference", reference, "--format",
            "json"]


def judge(demkit, run, reference):
    cmd = command(demkit, run, reference)
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode not in (0, 1) or not r.stdout:
        raise BadInput("%s: exit %d: %s" % (" ".join(cmd), r.returncode,
                                            r.stderr.strip() or "no output"))
    return r.returncode, json.loads(r.stdout), r.stderr


def rows(verdict, quantity):
    """The comparisons of one quantity, by sigma1 (Pa)."""
    return {float(c["sigma1"]): c for c in verdict["comparisons"] if c["quantity"] == quantity}
