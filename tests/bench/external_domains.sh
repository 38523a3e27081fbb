#!/usr/bin/env bash
# Robustness run of auvplan on public benchmark domains outside the repository (docs/benchmarks.md, "External
# domains"). The data is NOT in the repository: DIR/<domain>/domain.pddl plus one or more problems DIR/<domain>/*.pddl,
# taken from the public GitHub repositories AI-Planning/classical-domains and anubhav-gres/classical-domains (IPC
# 1998-2014 classical and ADL domains) and other public PDDL collections (IPC 2002 numeric depots, plant-watering,
# a numeric satellite and transport, a derived-predicate and a durative domain); where no small instance was stored,
# a small problem was written by hand for the public domain. docs/benchmarks.md lists which is which.
#
# For each pair: `auvplan ground D P --json`, then `auvplan solve D P --time-limit T --json --plan F` and, when a plan
# was written, `auvplan validate D P F` (solve already replays every plan through the validator and exits 3 on a
# rejected one). One tab-separated line per pair:
#   domain  problem  ground-outcome  solve-outcome  wall-seconds  message (first 200 bytes of a failure)
# Outcomes: ok | parse-error | unsupported | crash(signal N) | crash(exit 3) | hang(killed) | rc=N, and for solve the
# status (solved / unsolvable / timeout / memory) with cost, plan length and the validator's last line.
#
# Usage: tests/bench/external_domains.sh AUVPLAN DIR [TIME_LIMIT_S=10]
set -u
bin=${1:?usage: external_domains.sh AUVPLAN DIR [TIME_LIMIT_S]}
dir=${2:?usage: external_domains.sh AUVPLAN DIR [TIME_LIMIT_S]}
limit=${3:-10}

classify() {  # exit code, output -> outcome
  local rc=$1 out=$2
  if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then echo "hang(killed)"; return; fi
  if [ "$rc" -ge 128 ]; then echo "crash(signal $((rc - 128)))"; return; fi
  if [ "$rc" -eq 3 ]; then echo "crash(exit 3)"; return; fi
  if grep -q 'unsupported feature' <<<"$out"; then echo unsupported; return; fi
  if [ "$rc" -eq 2 ]; then echo parse-error; return; fi
  echo "rc=$rc"
}

for d in "$dir"/*/; do
  name=$(basename "$d")
  dom="$d/domain.pddl"
  for p in "$d"/*.pddl; do
    [ "$(basename "$p")" = domain.pddl ] && continue
    g=$(timeout -s KILL 120 "$bin" ground "$dom" "$p" --json 2>&1); grc=$?
    if [ $grc -eq 0 ]; then gout=ok; else gout=$(classify $grc "$g"); fi
    plan=$(mktemp)
    rm -f "$plan"
    start=$(date +%s.%N)
    s=$(timeout -s KILL $((limit * 3 + 10)) "$bin" solve "$dom" "$p" --time-limit "$limit" --json --plan "$plan" 2>&1)
    src=$?
    elapsed=$(echo "$(date +%s.%N) - $start" | bc)
    verdict=-
    if [ -s "$plan" ]; then verdict=$("$bin" validate "$dom" "$p" "$plan" 2>&1 | tail -1); fi
    rm -f "$plan"
    sout=$(python3 -c '
import json, sys
try:
    j = json.loads(sys.stdin.read())
except ValueError:
    print("nojson"); sys.exit()
print("%s cost=%s len=%s" % (j.get("status"), j.get("cost"), len(j.get("plan") or [])))' <<<"$s")
    if [ "$sout" = nojson ]; then sout=$(classify $src "$s"); fi
    msg=""
    if [ $grc -ne 0 ]; then msg=$(head -c 200 <<<"$g" | tr '\n' ' '); fi
    printf '%s\t%s\t%s\t%s validate=%s\t%.1fs\t%s\n' "$name" "$(basename "$p")" "$gout" "$sout" "$verdict" \
      "$elapsed" "$msg"
  done
done
