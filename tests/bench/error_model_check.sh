#!/usr/bin/env bash
# The vehicle's error model on the certified and the lane plans (issue 15; tests/bench/data/lane_error_check.md):
# `plan --lanes` on every mission with GPS allowed and neither communication areas nor data to hand over, then the
# two error_model_check entries of its certificate.json as a markdown row.
#   tests/bench/error_model_check.sh OUT_DIR MISSION...   (e.g. /tmp/errc /tmp/untuned_l/*.json)
set -uo pipefail
cd "$(dirname "$0")/../.."
out_root=$1
shift
for f in "$@"; do
  python3 -c "
import json, sys
m = json.load(open(sys.argv[1]))
data = m.get('data', {}).get('per_leg_bytes', 0) if isinstance(m.get('data'), dict) else 0
sys.exit(0 if m.get('gps', {}).get('allowed') and not m.get('communication_areas') and not data else 1)" "$f" || continue
  out="$out_root/$(basename "$f" .json)"
  rm -rf "$out"
  mkdir -p "$out"
  timeout 300 build/release/auvplan plan "$f" -o "$out" --lanes --time-limit 20 --model-check 0 > "$out/stdout" 2>&1
  python3 - "$f" "$out" <<'PY'
import json, os, sys
mission, out = sys.argv[1], sys.argv[2]
name = os.path.basename(mission)
try:
    c = json.load(open(os.path.join(out, "certificate.json")))
except OSError:
    print(f"| {name} | no plan: {open(os.path.join(out, 'stdout')).read().strip().splitlines()[-1]} |")
    sys.exit(0)
lane = c.get("lane_plan", {})
grade = json.load(open(mission)).get("vehicle", {}).get("navigation_grade", "-")
def verdict(e):
    if not e or not e.get("applicable"):
        return "-"
    return "%s %d/%d %.2f" % ("holds" if e["holds"] else "FAILS", e["violations"], e["sections_checked"], e["least_margin_m"])
certified, lanes = c.get("error_model_check"), lane.get("error_model_check")
print(f"| {name} | {grade} | {verdict(certified)} | {(certified or {}).get('least_margin_at', '')} | "
      f"{lane.get('legs', '-')} | {verdict(lanes)} | {(lanes or {}).get('least_margin_at', '')} |")
PY
done
