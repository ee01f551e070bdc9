#!/bin/bash
# Runs one uniaxial case for reports/flow-function.md and records how it ran:
#   reports/flow-function/run_case.sh cases/uniaxial/eskal-flow-function.json [OUTDIR] [demkit options]
# OUTDIR defaults to reports/flow-function/runs/<case name>. Writes OUTDIR/meta.json (command,
# machine, load average at start and end, start/end time) next to demkit's result.json and CSVs,
# then removes the VTK snapshots (large; not used by the report). DEMKIT overrides build/demkit.
set -euo pipefail
top="$(cd "$(dirname "$0")/../.." && pwd)"
case_file="$1"; shift
name="$(basename "$case_file" .json)"
out="${1:-$top/reports/flow-function/runs/$name}"; [ $# -gt 0 ] && shift
demkit="${DEMKIT:-$top/build/demkit}"
load() { cut -d' ' -f1 /proc/loadavg; }
start="$(date -u +%FT%TZ)"; l0="$(load)"
cmd="demkit run $case_file --out $out $*"
rc=0
"$demkit" run "$case_file" --out "$out" "$@" > /dev/null || rc=$?
l1="$(load)"; end="$(date -u +%FT%TZ)"
[ "$rc" -eq 0 ] || { echo "run_case.sh: $name failed (exit $rc)" >&2; exit "$rc"; }
find "$out" -type d -name vtk -prune -exec rm -rf {} +
/usr/bin/python3 "$top/reports/flow-function/thin_curves.py" "$out" >&2
/usr/bin/python3 - "$out/meta.json" "$cmd" "$start" "$end" "$l0" "$l1" <<'PY'
import json, os, sys
path, cmd, start, end, l0, l1 = sys.argv[1:]
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
meta = {"command": cmd, "start": start, "end": end, "load_start": float(l0), "load_end": float(l1),
        "machine": f"{cpu}, {os.cpu_count()} cores", "host": os.uname().nodename}
with open(path + ".tmp", "w") as f:
    json.dump(meta, f, indent=1)
os.replace(path + ".tmp", path)
PY
echo "run_case.sh: $name -> $out" >&2
