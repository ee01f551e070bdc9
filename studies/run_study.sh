#!/usr/bin/env bash
# Runs a study's workflow (studies/Snakefile) with Snakemake; `./kit study NAME` calls it after
# building demkit, the tests call it directly:
#   studies/run_study.sh DATA WORK DEMKIT [--dry-run] [--cores N] [--profile DIR] [--cases A,B]
#                        [SNAKEMAKE ARGS...]
# --cases: only these cases of the data file (and the tables from every published run).
# DATA the study's data file, WORK its work folder (runs, checkpoints, Snakemake's metadata),
# DEMKIT the binary the tasks run. Case files: a data file with "case_dir" must have them up to
# date there (studies/make_cases.py --check); one without gets them generated into WORK/cases.
# A study killed at any moment continues when run again: a kit lock held while Snakemake runs
# (released by the kernel when every process of the run has gone) tells a stale Snakemake lock
# from a live run, and --rerun-incomplete restarts the tasks it stopped (paths from their latest
# checkpoint).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
[ $# -ge 3 ] || { echo "usage: run_study.sh DATA WORK DEMKIT [--dry-run] [--cores N] [--profile DIR] [--cases A,B] [ARGS...]" >&2; exit 2; }
data="$(realpath "$1")" work="$2" demkit="$(realpath "$3")"; shift 3
cores="$(nproc)" dry=() profile=() extra=() only=()
while [ $# -gt 0 ]; do
  case "$1" in
    --dry-run|-n) dry=(--dry-run); shift ;;
    --cores|-c) [[ "${2:-}" =~ ^[1-9][0-9]*$ ]] || { echo "kit study: --cores: must be a positive integer (got '${2:-}')" >&2; exit 2; }
                cores="$2"; shift 2 ;;
    --profile) [ -f "${2:-}/config.yaml" ] || { echo "kit study: --profile: '${2:-}' has no config.yaml" >&2; exit 2; }
               profile=(--profile "$(realpath "$2")"); shift 2 ;;
    --cases) [[ "${2:-}" =~ ^[A-Za-z0-9._,-]+$ ]] || { echo "kit study: --cases: a comma-separated list of case names (got '${2:-}')" >&2; exit 2; }
             only=("cases=$2"); shift 2 ;;
    *) extra+=("$1"); shift ;;
  esac
done
command -v snakemake > /dev/null || { echo "kit study: snakemake is not installed (Debian package snakemake; ./kit installs it)" >&2; exit 2; }
mkdir -p "$work"
work="$(realpath "$work")"
if /usr/bin/python3 -c 'import json,sys; sys.exit(0 if json.load(open(sys.argv[1])).get("case_dir") else 1)' "$data"; then
  /usr/bin/python3 "$here/make_cases.py" "$data" --check > /dev/null || exit 2
else
  /usr/bin/python3 "$here/make_cases.py" "$data" --out "$work/cases" > /dev/null
fi
if [ ${#only[@]} -gt 0 ]; then
  /usr/bin/python3 - "$data" "${only[0]#cases=}" <<'PY' || exit 2
import json, sys
names = {c["name"] for c in json.load(open(sys.argv[1]))["cases"]}
bad = [n for n in sys.argv[2].split(",") if n not in names]
if bad:
    sys.exit(f"kit study: --cases: {sys.argv[1]} has no case '{bad[0]}'")
PY
fi
args=(--snakefile "$here/Snakefile" --directory "$work" --config "data=$data" "demkit=$demkit" "${only[@]}"
      --cores "$cores" --rerun-incomplete --rerun-triggers mtime --keep-going "${profile[@]}")
if [ ${#dry[@]} -eq 0 ]; then
  exec 9> "$work/.kit-study.lock"
  flock -n 9 || { echo "kit study: a study is already running in $work" >&2; exit 1; }
  # we hold the kit lock, so a Snakemake lock left in $work is a killed run's
  snakemake "${args[@]}" --unlock > /dev/null 2>&1 || true
fi
exec snakemake "${args[@]}" "${dry[@]}" "${extra[@]}"
