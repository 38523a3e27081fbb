#!/usr/bin/env python3
"""The lane model against the planning system's certified plan, flown in the simulated vehicle (issue 15;
docs/benchmarks.md, "The lane model (issue 15)").

For every mission given (or every mission of DIR with GPS allowed and neither communication areas nor data to hand
over: the set measured before the lane model covered those; contacts are revisited in the turns), runs

    auvplan simulate MISSION --lanes --runs N --planning-time T --json

which plans the mission with the planning system (path `planned`), plans it with the lane model over its layouts
(path `lane_plan`), and flies both and the lawnmower on the same seeds. Prints a markdown table: planned and flown
operation times, coverage mean / min and full runs (>= 99.5 %) of both plans, the lane plan's layout (legs, fixes
mid-leg and in turns, revisits) and the ratio of the lane plan's planned time to the system's; and the lane model's plan
without mid-leg fixes (path `lane_plan_turn_fixes`) with the ratio of the two lane plans' planned times.
"""
import argparse
import glob
import json
import os
import subprocess
import sys


def eligible(path):
    m = json.load(open(path))
    data = m.get("data", {}).get("per_leg_bytes", 0)
    return m.get("gps", {}).get("allowed") and not m.get("communication_areas") and not data


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("missions", nargs="+", help="mission files, or directories of them")
    p.add_argument("--run", default="build/release/auvplan", help="the auvplan binary")
    p.add_argument("--runs", type=int, default=20)
    p.add_argument("--planning-time", type=float, default=10.0)
    a = p.parse_args()
    files = []
    for m in a.missions:
        files += sorted(glob.glob(os.path.join(m, "*.json"))) if os.path.isdir(m) else [m]
    files = [f for f in files if eligible(f)]
    print("| mission | grade | system legs | planned [s] | flown [s] | cov mean / min [%] | full | lane legs | mid / turn "
          "fixes / revisits | planned [s] | flown [s] | cov mean / min [%] | full | lane / system planned | turn fixes only: planned [s] | "
          "cov mean / min [%] | full | lane / turn-fix lane planned |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    ratios, tf_ratios = [], []
    for f in files:
        m = json.load(open(f))
        cmd = [a.run, "simulate", f, "--lanes", "--runs", str(a.runs), "--planning-time", str(a.planning_time),
               "--baseline", "none", "--json"]
        r = subprocess.run(cmd, capture_output=True, text=True)
        name = os.path.basename(f)
        grade = m.get("vehicle", {}).get("navigation_grade", "-")
        if r.returncode != 0:
            print(f"| {name} | {grade} | | | | | | | | | | | | | | | | {r.stderr.strip().splitlines()[-1][:80] if r.stderr else r.returncode} |")
            continue
        d = json.loads(r.stdout)
        sysp, lane = d["paths"]["planned"], d["paths"]["lane_plan"]
        lp = d["lane_plan"]
        sys_planned = d.get("certified_plan_operation_time_s", float("nan"))
        lane_planned = lp["cost"]
        ratio = lane_planned / sys_planned if sys_planned == sys_planned and sys_planned > 0 else float("nan")
        ratios.append(ratio)
        tf = d.get("lane_plan_turn_fixes", {})
        tfp = d["paths"].get("lane_plan_turn_fixes")
        if tf.get("solved") and tfp:
            tf_ratio = lane_planned / tf["cost"]
            tf_ratios.append(tf_ratio)
            tf_text = (f"{tf['cost']:.1f} | {tfp['coverage_mean']:.2f} / {tfp['coverage_min']:.2f} | {tfp['runs_full']} | "
                       f"{tf_ratio:.3f}")
        else:
            tf_text = "no plan | | | "
        print(f"| {name} | {grade} | {d.get('certified_plan_legs', '')} | {sys_planned:.1f} | {sysp['operation_time_mean_s']:.1f} | "
              f"{sysp['coverage_mean']:.2f} / {sysp['coverage_min']:.2f} | {sysp['runs_full']} | {lp['legs']} | "
              f"{lp['fixes_mid_leg']} / {lp['fixes_in_turns']} / {lp.get('revisits', 0)} | {lane_planned:.1f} | {lane['operation_time_mean_s']:.1f} | "
              f"{lane['coverage_mean']:.2f} / {lane['coverage_min']:.2f} | {lane['runs_full']} | {ratio:.3f} | {tf_text} |")
        sys.stdout.flush()
    ok = [x for x in ratios if x == x]
    if ok:
        print(f"\nlane / system planned time: mean {sum(ok) / len(ok):.3f} over {len(ok)} missions, "
              f"min {min(ok):.3f}, max {max(ok):.3f}")
    if tf_ratios:
        print(f"lane / lane without mid-leg fixes planned time: mean {sum(tf_ratios) / len(tf_ratios):.3f} over "
              f"{len(tf_ratios)} missions with both, min {min(tf_ratios):.3f}, max {max(tf_ratios):.3f}")


if __name__ == "__main__":
    main()
