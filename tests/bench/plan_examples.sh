#!/usr/bin/env bash
# The planning time of `auvplan plan` on every docs/examples mission for several binaries, interleaved in the same
# run (docs/benchmarks.md, the system table): the median planning_time_s of RUNS runs each, and the planned time.
#   tests/bench/plan_examples.sh RUNS BINARY [BINARY...]
# A binary that knows --model-check is run with --model-check 0 (the planning time does not include it anyway).
set -euo pipefail
cd "$(dirname "$0")/../.."
runs=$1; shift
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
header="| mission |"; rule="|---|"
for b in "$@"; do header+=" $b: op. time [s] / planning [s] |"; rule+="---|"; done
echo "$header"; echo "$rule"
for f in docs/examples/*.json tests/system/data/from_docs.json; do
  row="| $(basename "$f") |"
  for b in "$@"; do
    extra=()
    if "$b" plan --help 2>/dev/null | grep -q -- --model-check; then extra=(--model-check 0); fi
    times=()
    op="-"
    for ((i = 0; i < runs; ++i)); do
      if out=$("$b" plan "$f" -o "$work/o" --json "${extra[@]}" 2>/dev/null); then :; fi
      t=$(python3 -c 'import json,sys; d=json.loads(sys.argv[1]); print(d.get("planning_time_s", "nan"))' "$out" 2>/dev/null || echo nan)
      op=$(python3 -c 'import json,sys; d=json.loads(sys.argv[1]); v=d.get("operation_time_s"); print("%.1f" % v if v else "-")' "$out" 2>/dev/null || echo -)
      times+=("$t")
    done
    median=$(printf "%s\n" "${times[@]}" | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}')
    row+=" $op / $(printf %.2f "$median") |"
  done
  echo "$row"
done
