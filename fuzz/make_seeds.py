#!/usr/bin/python3
"""Seed corpora for the fuzz targets, from the kit's own inputs: make_seeds.py OUT [DEMKIT].

OUT/<target>/ gets one file per seed:
  fuzz_law       every law block of cases/ (pretty and compact)
  fuzz_case      every case file of cases/single and cases/assembly, its id rewritten to
                 "fuzz/case" (the target loads it from <scratch>/fuzz/case.json)
  fuzz_scene     the scene object of every scene case
  fuzz_path_csv  paths built from the path cases' waypoints (+ a replay with a tangential ramp)
  fuzz_trace     traces of `DEMKIT contact path` along those paths (when DEMKIT is given)
  fuzz_checkpoint  edits of the target's own checkpoint (fuzz_checkpoint.cpp): none, a flipped
                 byte with and without the checksum fixed, truncations
plus every file of tests/bad_input/ whose name says which parser it is for.
"""
import json
import pathlib
import subprocess
import sys

top = pathlib.Path(__file__).resolve().parent.parent
out = pathlib.Path(sys.argv[1])
demkit = sys.argv[2] if len(sys.argv) > 2 else None
targets = ["fuzz_law", "fuzz_case", "fuzz_scene", "fuzz_path_csv", "fuzz_trace", "fuzz_checkpoint"]
for t in targets:
    (out / t).mkdir(parents=True, exist_ok=True)
count = {t: 0 for t in targets}


def put(target, text):
    count[target] += 1
    (out / target / f"seed-{count[target]:04d}").write_text(text)


def laws(obj):
    if isinstance(obj, dict):
        if "k1" in obj and "e" in obj:
            yield obj
        for v in obj.values():
            yield from laws(v)
    elif isinstance(obj, list):
        for v in obj:
            yield from laws(v)


paths = []
for f in sorted((top / "cases").glob("*/*.json")):
    if f.name.endswith(".golden.json") or f.parent.name not in ("single", "assembly"):
        continue
    c = json.loads(f.read_text())
    c["case"] = "fuzz/case"
    put("fuzz_case", json.dumps(c, indent=1))
    for law in laws(c):
        put("fuzz_law", json.dumps(law))
    if "scene" in c:
        put("fuzz_scene", json.dumps(c["scene"], indent=1))
    if c.get("kind") == "path":
        paths.append((c["law"], c["waypoints"]))

for i, (law, wp) in enumerate(paths[:8]):
    rows, t = ["t,delta,delta_dot"], 0.0
    for a, b in zip(wp, wp[1:]):
        for k in range(10):
            d = a + (b - a) * k / 10
            rows.append(f"{t:.9g},{d:.9g},{(b - a) * 1e3:.9g}")
            t += 1e-6
    text = "\n".join(rows) + "\n"
    put("fuzz_path_csv", text)
    if demkit:
        lp, pp = out / "law.json", out / "path.csv"
        lp.write_text(json.dumps(law))
        pp.write_text(text)
        r = subprocess.run([demkit, "contact", "path", "--params", str(lp), "--path", str(pp)],
                           capture_output=True, text=True)
        if r.returncode == 0:
            lines = r.stdout.splitlines()
            head = lines[0].split(",")
            keep = [j for j, h in enumerate(head) if h != "branch"]
            put("fuzz_trace", "\n".join(",".join(l.split(",")[j] for j in keep) for l in lines) + "\n")
put("fuzz_path_csv", "t,delta,delta_dot,v_t\n0,0,1,0\n1e-6,1e-6,1,0\n2e-6,1e-6,0,0.1\n3e-6,1e-6,0,0.1\n")
put("fuzz_trace", "t,delta,delta_dot,f_n\n0,0,0.1,0\n1e-6,1e-7,0.1,1e-4\n2e-6,0,-0.1,0\n")

# fuzz_checkpoint: steps, mode (1 fix checksum, 2 truncate), truncation length (2 bytes), edit
# offset (2 bytes), XOR bytes
for steps, mode, cut, off, xor in [(0, 0, 0, 0, b""), (200, 1, 0, 60, b"\x10"), (17, 0, 0, 300, b"\xff"),
                                   (99, 2, 500, 0, b""), (255, 3, 40, 56, b"\x01\x02"),
                                   (5, 1, 0, 80, b"\x00" * 8 + b"\xf0"),
                                   # the count of the normal contact history (header 56 + 704)
                                   # raised by 2^30, checksum fixed: a forged count that made the
                                   # reader allocate ~1.4 GB (hard.HardCheckpoint.ForgedArrayCounts...)
                                   (0, 1, 0, 763, b"\x40")]:
    count["fuzz_checkpoint"] += 1
    (out / "fuzz_checkpoint" / f"seed-{count['fuzz_checkpoint']:04d}").write_bytes(
        bytes([steps, mode, cut & 255, cut >> 8, off & 255, off >> 8]) + xor)

bad = top / "tests" / "bad_input"
kinds = {"law": "fuzz_law", "case": "fuzz_case", "scene": "fuzz_scene", "path": "fuzz_path_csv",
         "replay": "fuzz_path_csv", "trace": "fuzz_trace"}
if bad.is_dir():
    for f in sorted(bad.iterdir()):
        k = f.name.split("-", 1)[0]
        if k in kinds and f.suffix in (".json", ".csv"):
            put(kinds[k], f.read_text(errors="replace"))
print(" ".join(f"{t}={count[t]}" for t in targets))
