#!/usr/bin/env bash
# kit:run — the README's main command, `./kit run`, on a scratch copy of the source tree as a
# fresh clone has it (the tracked files), with this build's binaries (DEMKIT_BUILD_DIR). Fails
# when `./kit run` exits non-zero or does not write its report. A JSON file planted below a peer
# code's report/ folder (data beside the cases, with content no case reader accepts) must be left
# alone: only cases/<group>/<name>.json is a case (cases::is_case_file).
#   tests/kit_run.sh SOURCE_DIR BUILD_DIR WORK_DIR
set -euo pipefail
src="$1" build="$2" work="$3"
rm -rf "$work"
mkdir -p "$work/tree"
if git -C "$src" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  # the tracked files as they are in the work tree now (a fresh clone of this state)
  (cd "$src" && git ls-files -z | xargs -0 cp --parents -t "$work/tree")
else
  (cd "$src" && tar --exclude='./build*' --exclude='./reports/out' -cf - .) | (cd "$work/tree" && tar -xf -)
fi
# ../shared beside the tree, as beside a clone
[ -d "$src/../shared" ] && ln -s "$(cd "$src/../shared" && pwd)" "$work/shared"
mkdir -p "$work/tree/cases/peers/planted/report"
echo '{"this": "is a peer code'"'"'s verdict, not a case"}' >"$work/tree/cases/peers/planted/report/verdict.json"
status=0
(cd "$work/tree" && DEMKIT_BUILD_DIR="$build" ./kit run) >"$work/stdout" 2>"$work/stderr" || status=$?
if [ "$status" -ne 0 ]; then
  tail -n 30 "$work/stderr"
  echo "kit:run: ./kit run exited $status (log: $work/stderr)"
  exit 1
fi
for f in reports/out/report.md reports/out/summary.json reports/flow-function.md; do
  if [ ! -s "$work/tree/$f" ]; then
    echo "kit:run: ./kit run exited 0 but $f is missing or empty"
    exit 1
  fi
done
grep -q '^# ' "$work/tree/reports/out/report.md" || { echo "kit:run: report.md has no title"; exit 1; }
# every single case of the tree was run (a discovery rule that finds none must not pass)
n_single=$(find "$work/tree/cases/single" -maxdepth 1 -name '*.json' ! -name '*.golden.json' | wc -l)
if ! grep -q "^${n_single}/${n_single} single cases and [0-9]*/[0-9]* scene cases pass" "$work/stderr"; then
  grep "single cases" "$work/stderr" || true
  echo "kit:run: expected all ${n_single} single cases run and passed"
  exit 1
fi
echo "kit:run: ./kit run exited 0 and wrote reports/out/report.md ($(wc -l <"$work/tree/reports/out/report.md") lines)"
