#!/usr/bin/env bash
# Optimality certificates (docs/verification.md, "Measured"): for each task, the blind A* without and with
# --certificate, then the check, each the minimum CPU time (user + system) of REPEATS runs, with peak RSS and the
# certificate's size. Compares two binaries in one run: BASE (e.g. a build of an older commit) and NEW.
#   tests/bench/certificate_bench.sh BASE NEW [REPEATS] > table.tsv
# The survey problems come from tests/bench/survey_pddl (next to NEW's build), the IPC 2023 ones from
# ../shared/benchmarks/ipc2023-numeric (pfile1 of the domains the blind A* proves within 20 s).
set -euo pipefail
BASE=$1 NEW=$2 REPEATS=${3:-3}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=$(dirname "$NEW")
IPC=$ROOT/../shared/benchmarks/ipc2023-numeric
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
"$BUILD/tests/bench/survey_pddl" 8 g "$T/s8g_d.pddl" "$T/s8g_p.pddl" > /dev/null
"$BUILD/tests/bench/survey_pddl" 12 - "$T/s12t_d.pddl" "$T/s12t_p.pddl" > /dev/null
"$BUILD/tests/bench/survey_pddl" 12 g "$T/s12g_d.pddl" "$T/s12g_p.pddl" > /dev/null
TASKS=(
  "gps40 $ROOT/tests/planner/data/survey_gps40_domain.pddl $ROOT/tests/planner/data/survey_gps40_problem.pddl"
  "survey8-tg $T/s8g_d.pddl $T/s8g_p.pddl"
  "survey12-t $T/s12t_d.pddl $T/s12t_p.pddl"
  "survey12-tg $T/s12g_d.pddl $T/s12g_p.pddl"
)
for d in counters fo-counters farmland zenotravel rover expedition; do
  TASKS+=("$d/pfile1 $IPC/$d/domain.pddl $IPC/$d/instances/pfile1.pddl")
done

# The minimum CPU seconds and the peak RSS (MB) of REPEATS runs of a command: "cpu rss".
measure() {
  local best="" rss=0
  for ((r = 0; r < REPEATS; ++r)); do
    /usr/bin/time -f "%U %S %M" -o "$T/time" "$@" > "$T/out" 2>&1 || true
    read -r u s m < <(tail -n 1 "$T/time")  # after "Command exited with non-zero status" (unsolvable: exit 1)
    local cpu
    cpu=$(echo "$u + $s" | bc)
    if [[ -z $best ]] || (($(echo "$cpu < $best" | bc))); then best=$cpu; fi
    ((m > rss)) && rss=$m
  done
  echo "$best $((rss / 1024))"
}

printf "task\tbinary\tsearch_cpu_s\tsearch_rss_mb\twith_cert_cpu_s\twith_cert_rss_mb\toverhead_pct\tcert_bytes\tstates\tcheck_cpu_s\tcheck_rss_mb\tcheck/search\tresult\n"
for task in "${TASKS[@]}"; do
  read -r name dom prob <<< "$task"
  for bin in "$BASE" "$NEW"; do
    label=$([[ $bin == "$BASE" ]] && echo base || echo new)
    solve=("$bin" solve "$dom" "$prob" --optimal --heuristic blind --time-limit 60)
    read -r s_cpu s_rss <<< "$(measure "${solve[@]}")"
    read -r c_cpu c_rss <<< "$(measure "${solve[@]}" --certificate "$T/cert")"
    bytes=$(stat -c %s "$T/cert" 2> /dev/null || echo 0)
    states=$(grep -a -m1 '^states ' "$T/cert" | cut -d' ' -f2 || true)
    reps=$REPEATS
    [[ $label == base && $name == survey12-tg ]] && REPEATS=1  # the old checker takes minutes here
    read -r k_cpu k_rss <<< "$(measure "$bin" verify "$dom" "$prob" --check-certificate "$T/cert")"
    REPEATS=$reps
    result=$(grep -o -m1 'certified\|rejected\|unsupported' "$T/out" || echo none)
    over=- ratio=-  # a search below the 0.01 s resolution: no ratio
    if (($(echo "$s_cpu > 0" | bc))); then
      over=$(echo "scale=1; 100 * ($c_cpu - $s_cpu) / $s_cpu" | bc)
      ratio=$(echo "scale=2; $k_cpu / $s_cpu" | bc)
    fi
    printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n" "$name" "$label" "$s_cpu" "$s_rss" "$c_cpu" "$c_rss" \
      "$over" "$bytes" "${states:-0}" "$k_cpu" "$k_rss" "$ratio" "$result"
  done
done
