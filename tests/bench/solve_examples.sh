#!/usr/bin/env bash
# Every docs/examples mission's generated problem solved by two auvplan binaries back to back (docs/benchmarks.md,
# "Numeric dominance pruning and the blind proof"): the same costs are required, expansions and times compared.
#   tests/bench/solve_examples.sh BEFORE_BINARY AFTER_BINARY [TIME_LIMIT_S]
set -euo pipefail
cd "$(dirname "$0")/../.."
before=$1 after=$2 limit=${3:-30}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf "| example | ground actions | cost | before: optimal / expanded / time [s] | after: optimal / expanded / pruned / time [s] | time ratio |\n|---|---|---|---|---|---|\n"
for f in docs/examples/*.json; do
  n=$(basename "$f" .json)
  "$after" generate "$f" -o "$work/$n" --check-limit 0 >/dev/null 2>&1 || continue
  b=$("$before" solve "$work/$n/domain.pddl" "$work/$n/problem.pddl" --time-limit "$limit" --json)
  a=$("$after" solve "$work/$n/domain.pddl" "$work/$n/problem.pddl" --time-limit "$limit" --json)
  python3 - "$n" "$b" "$a" <<'PY'
import json, sys
n, b, a = sys.argv[1], json.loads(sys.argv[2]), json.loads(sys.argv[3])
if abs(a["cost"] - b["cost"]) > 1e-6 * max(1.0, abs(b["cost"])):
    sys.exit(f"{n}: the costs differ: {b['cost']} before, {a['cost']} after")
print("| %s | %d | %.2f | %s / %d / %.3f | %s / %d / %d / %.3f | %.2f |" % (
    n, a["ground_actions"], a["cost"], b["optimal"], b["expanded"], b["time_s"], a["optimal"], a["expanded"],
    a.get("dominance_pruned", 0), a["time_s"], a["time_s"] / b["time_s"]))
PY
done
