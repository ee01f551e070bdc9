"""The fields of a uniaxial result.json that depend on the run, not on the physics.

A resumed run, a run through the study engine and an ordinary `demkit run` of the same case give
the same result.json but for its wall-clock fields (names with "second": wall_seconds,
cpu_seconds, ...) and `jobs` (how many processes ran it); the tests that compare such runs bit
for bit compare what is left (cases/hard/resume_uniaxial.py, studies/tests/test_study.py).
"""


def without_wall_clock(x):
    """x (a parsed result.json, or any part of it) without its wall-clock fields and `jobs`."""
    if isinstance(x, dict):
        return {k: without_wall_clock(v) for k, v in x.items() if "second" not in k and k != "jobs"}
    if isinstance(x, list):
        return [without_wall_clock(v) for v in x]
    return x
