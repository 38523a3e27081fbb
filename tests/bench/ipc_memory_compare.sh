#!/usr/bin/env bash
# Two auvplan binaries on IPC 2023 numeric instances, interleaved (old, then new, on each instance; one search at a
# time), with the default --memory-limit (docs/benchmarks.md, "IPC 2023: memory per state"). One markdown row per
# instance and binary: stop reason, time, peak RSS (/usr/bin/time), generated successors, and where the binary reports
# them (`solve --json` since 3e49180) the states its registries held and their bytes per state.
#   tests/bench/ipc_memory_compare.sh OLD NEW [TIME_LIMIT_S=60] [DOMAIN/N ...]
# Default instances: the 12 of issue 19 (counters 11/15/20, sugar 6/10/20, expedition 4/10/20, markettrader 1/5/12).
set -u
old=${1:?usage: ipc_memory_compare.sh OLD NEW [TIME_LIMIT_S] [DOMAIN/N ...]}
new=${2:?usage: ipc_memory_compare.sh OLD NEW [TIME_LIMIT_S] [DOMAIN/N ...]}
limit=${3:-60}
shift $(($# < 3 ? $# : 3))
ipc=${IPC:-$(dirname "$0")/../../../shared/benchmarks/ipc2023-numeric}
instances=("$@")
[ ${#instances[@]} -eq 0 ] && instances=(counters/11 counters/15 counters/20 sugar/6 sugar/10 sugar/20 expedition/4
  expedition/10 expedition/20 markettrader/1 markettrader/5 markettrader/12)
out=$(mktemp)
trap 'rm -f "$out" "$out.rss"' EXIT
printf "| instance | binary | stop | time [s] | peak RSS [MiB] | generated | states | bytes/state |\n"
printf "|---|---|---|---:|---:|---:|---:|---:|\n"
for x in "${instances[@]}"; do
  d=${x%/*} n=${x#*/}
  for which in old new; do
    bin=$old; [ $which = new ] && bin=$new
    /usr/bin/time -o "$out.rss" -f "%M" "$bin" solve "$ipc/$d/domain.pddl" "$ipc/$d/instances/pfile$n.pddl" \
      --time-limit "$limit" --json >"$out" 2>/dev/null
    rss=$(tail -1 "$out.rss")
    python3 - "$d pfile$n" "$which" "$rss" "$out" <<'PY'
import json, sys
name, which, rss, path = sys.argv[1:5]
j = json.load(open(path))
stop = j["status"] if j["status"] != "solved" else "solved (%s)" % j["cost"]
bps = j.get("bytes_per_state")
print("| %s | %s | %s | %.1f | %.0f | %.1f M | %s | %s |" % (
    name, which, stop, j["time_s"], int(rss) / 1024.0, j["generated"] / 1e6,
    "%.2f M" % (j["states"] / 1e6) if "states" in j else "-", "%.1f" % bps if bps else "-"))
PY
  done
done
