#!/usr/bin/env python3
"""Missions nobody tuned (issue 14, item 6; docs/benchmarks.md, "Missions nobody tuned (issue 14)").

Writes COUNT missions drawn over the whole range a survey AUV flies, with a fixed seed, and without any navigation
growth numbers: each names a navigation grade (vehicle.navigation_grade, about a third each) and the planner
propagates its growth, horizon and cap from the sensors (generator/navigation_model.*):

  area        a quadrilateral, sides 300-1500 m, rotated; about half non-rectangular (corners moved)
  depth       8-60 m
  speed       survey 1.0-2.5 m/s, transit survey..2.5 m/s, vehicle.max_speed_mps >= both
  sonar       30-80 m per side
  navigation  mems_ahrs_dvl / fog_ins_dvl / mems_ahrs_no_dvl in turn, no `navigation` key
  gps         about 60 %: allowed, surface_distance_m 10-30, surface_time_s 0-10; else none
  contacts    about 30 %: 1-4 contacts inside the area (a revisit area)
  comm        about 30 %: a communication area near the area and data.per_leg_bytes

The generator knows nothing of the planner's results (no retries, no filtering). With --run BINARY each mission is
planned as

  BINARY plan MISSION -o DIR --time-limit 20 --simulate 20 --json

(the model check flies the certified plan 20 times by default) and the per-mission figures go to results.csv and
results.md in --out, with the aggregates against issue 14's targets at the end of results.md.

  python3 tests/bench/untuned_missions.py --seed 14 --count 60 --out /tmp/untuned --run build/release/auvplan
"""
import argparse
import csv
import json
import math
import os
import random
import subprocess
import sys
import time

GRADES = ["mems_ahrs_dvl", "fog_ins_dvl", "mems_ahrs_no_dvl"]
FULL = 99.5
WALL_LIMIT = 180  # a plan that takes longer than this is a hang (--time-limit 20 bounds planning and the checks)


def rotate(points, angle, cx=0.0, cy=0.0):
    c, s = math.cos(angle), math.sin(angle)
    return [[cx + c * x - s * y, cy + s * x + c * y] for x, y in points]


def mission(rng, index):
    grade = GRADES[index % 3]
    length = rng.uniform(300, 1500)
    width = rng.uniform(300, 1500)
    quad = [[0.0, 0.0], [length, 0.0], [length, width], [0.0, width]]
    kind = "rectangle"
    if rng.random() < 0.5:  # a general quadrilateral: each corner moved by up to 15 % of the shorter side
        kind = "quadrilateral"
        d = 0.15 * min(length, width)
        quad = [[x + rng.uniform(-d, d), y + rng.uniform(-d, d)] for x, y in quad]
    angle = rng.uniform(0, 2 * math.pi)
    quad = rotate(quad, angle)
    if rng.random() < 0.5:
        quad.reverse()
    xs, ys = [p[0] for p in quad], [p[1] for p in quad]
    # start: outside the area, 20-200 m beyond a corner
    corner = rng.choice(quad)
    mx, my = sum(xs) / 4, sum(ys) / 4
    away = rng.uniform(20, 200)
    dx, dy = corner[0] - mx, corner[1] - my
    n = math.hypot(dx, dy)
    start = [corner[0] + dx / n * away, corner[1] + dy / n * away]

    survey = round(rng.uniform(1.0, 2.5), 2)
    transit = round(rng.uniform(survey, 2.5), 2)
    vehicle = {"navigation_grade": grade, "survey_speed_mps": survey, "transit_speed_mps": transit,
               "max_speed_mps": round(max(transit, survey) + rng.uniform(0.0, 0.5), 2),
               "min_turn_radius_m": round(rng.uniform(5, 20), 1), "max_pitch_deg": round(rng.uniform(15, 30), 1)}
    depth = round(rng.uniform(8, 60), 1)
    r = round(rng.uniform(30, 80), 1)
    tags = [grade, kind]
    m = {"name": f"untuned_{index}", "coordinates": "local_m",
         "area": {"polygon": [[round(x, 2), round(y, 2)] for x, y in quad], "depth_m": depth},
         "start": {"position": [round(v, 2) for v in start], "heading_deg": round(rng.uniform(0, 360), 1),
                   "uncertainty_m": round(rng.uniform(0, 5), 2)},
         "vehicle": vehicle, "sonar": {"range_per_side_m": r}}
    if rng.random() < 0.6:
        m["gps"] = {"allowed": True, "surface_distance_m": round(rng.uniform(10, 30), 1),
                    "surface_time_s": round(rng.uniform(0, 10), 1)}
        tags.append("gps")
    else:
        tags.append("no_gps")
    if rng.random() < 0.3:  # a revisit area: contacts inside the area, seen on a heading
        k = rng.randint(1, 4)
        px, py = rng.uniform(0.2, 0.8), rng.uniform(0.2, 0.8)
        heading = rng.uniform(0, 360)
        contacts = []
        for i in range(k):
            u, v = min(0.95, px + 0.03 * i), py
            # bilinear point of the quadrilateral
            a, b, c, dd = quad
            x = (1 - u) * (1 - v) * a[0] + u * (1 - v) * b[0] + u * v * c[0] + (1 - u) * v * dd[0]
            y = (1 - u) * (1 - v) * a[1] + u * (1 - v) * b[1] + u * v * c[1] + (1 - u) * v * dd[1]
            contacts.append({"name": f"k{i}", "position": [round(x, 2), round(y, 2)],
                             "uncertainty_m": round(rng.uniform(0.5, 3), 2),
                             "heading_deg": round(heading + rng.uniform(-10, 10), 1)})
        m["contacts"] = contacts
        tags.append("contacts")
    if rng.random() < 0.3:  # a communication area beside a random edge, and data per leg
        i = rng.randrange(4)
        a, b = quad[i], quad[(i + 1) % 4]
        t = rng.uniform(0.2, 0.8)
        ex, ey = b[0] - a[0], b[1] - a[1]
        el = math.hypot(ex, ey)
        nx, ny = ey / el, -ex / el  # the outward normal of a counter-clockwise polygon
        if sum(quad[j][0] * quad[(j + 1) % 4][1] - quad[(j + 1) % 4][0] * quad[j][1] for j in range(4)) < 0:
            nx, ny = -nx, -ny
        side = rng.uniform(60, 200)
        off = rng.uniform(0, 150) + side / 2
        cx, cy = a[0] + t * ex + nx * off, a[1] + t * ey + ny * off
        square = rotate([[-side / 2, -side / 2], [side / 2, -side / 2], [side / 2, side / 2], [-side / 2, side / 2]],
                        rng.uniform(0, math.pi / 2), cx, cy)
        m["communication_areas"] = [{"name": "com0", "polygon": [[round(x, 2), round(y, 2)] for x, y in square],
                                     "bit_rate_bytes_per_s": round(rng.uniform(10, 1000), 1)}]
        m["data"] = {"per_leg_bytes": round(rng.uniform(10, 2000), 1)}
        tags.append("comm")
    return m, tags


def number(d, *keys):
    for k in keys:
        if not isinstance(d, dict) or k not in d:
            return None
        d = d[k]
    return d


def run(binary, path, outdir, time_limit, simulate, reuse):
    cmd = [binary, "plan", path, "-o", outdir, "--time-limit", str(time_limit), "--simulate", str(simulate), "--json"]
    raw = path[:-5] + ".run.json"  # the command's exit code, stdout and stderr, for --reuse
    if reuse:
        with open(raw) as fh:
            saved = json.load(fh)
        code, out, err, wall = saved["exit"], saved["stdout"], saved["stderr"], saved["wall_s"]
    else:
        t0 = time.time()
        try:
            p = subprocess.run(cmd, capture_output=True, text=True, timeout=WALL_LIMIT)
            code, out, err = p.returncode, p.stdout, p.stderr
        except subprocess.TimeoutExpired:
            code, out, err = "hang", "", f"no answer after {WALL_LIMIT} s"
        wall = time.time() - t0
        with open(raw, "w") as fh:
            json.dump({"command": cmd, "exit": code, "stdout": out, "stderr": err, "wall_s": wall}, fh, indent=1)
    if code == "hang":
        return {"exit": "hang", "wall_s": wall, "reason": err, "outcome": "BUG hang"}
    row = {"exit": code, "wall_s": wall}
    summary = None
    try:
        summary = json.loads(out) if out.strip() else None
    except json.JSONDecodeError:
        pass
    reason = " ".join(line.strip() for line in err.splitlines() if line.strip())[:300]
    row["reason"] = reason
    cert = None
    try:
        with open(os.path.join(outdir, "certificate.json")) as f:
            cert = json.load(f)
    except (OSError, json.JSONDecodeError):
        pass
    if summary:
        row["status"] = summary.get("status")
        row["certified"] = summary.get("certified")
        row["legs"] = summary.get("legs")
        row["planned_s"] = summary.get("operation_time_s")
        row["lawnmower_planned_s"] = summary.get("lawnmower_operation_time_s")
        row["planning_s"] = summary.get("planning_time_s")
        row["growth_per_m"] = number(summary, "navigation", "growth_straight_per_m")
        row["growth_turning_per_m"] = number(summary, "navigation", "growth_turning_per_m")
        row["horizon_m"] = number(summary, "navigation", "horizon_m")
        row["cap_m"] = number(summary, "navigation", "max_uncertainty_m")
        row["nav_source"] = number(summary, "navigation", "source")
        row["actions"] = " ".join(f"{k} {v}" for k, v in sorted((summary.get("actions") or {}).items()))
        sim = number(summary, "simulated_coverage", "paths") or {}
        for name, key in (("planned", "plan"), ("lawnmower", "lawn")):
            p = sim.get(name) or {}
            row[f"{key}_cov_mean"] = p.get("coverage_mean")
            row[f"{key}_cov_min"] = p.get("coverage_min")
            row[f"{key}_full"] = p.get("runs_full")
            row[f"{key}_flown_s"] = p.get("operation_time_mean_s")
            row[f"{key}_incomplete"] = p.get("runs_incomplete")
        row["sim_runs"] = number(summary, "simulated_coverage", "runs_completed")
    mc = (cert or {}).get("model_check") or (summary or {}).get("model_check") or {}
    row["mc_verdict"] = mc.get("verdict")
    row["mc_legs"] = mc.get("legs")
    row["mc_legs_within"] = mc.get("legs_within_3sigma")
    row["mc_legs_within_pct"] = mc.get("legs_within_percent")
    row["mc_flown_s"] = mc.get("flown_operation_time_mean_s")
    row["mc_planned_s"] = mc.get("planned_operation_time_s")
    row["mc_time_error_pct"] = mc.get("time_error_percent")
    row["mc_runs"] = mc.get("runs_completed")
    row["mc_cov_mean"] = mc.get("coverage_mean_percent")
    row["mc_cov_min"] = mc.get("coverage_min_percent")
    if code == 0:
        row["outcome"] = "certified"
    elif code == 1 and summary and summary.get("legs"):
        row["outcome"] = "not certified" if mc.get("verdict") == "does not hold" else "planned, exit 1"
    elif code == 1:
        row["outcome"] = "infeasible"
    elif code == 2:
        row["outcome"] = "rejected"
    else:
        row["outcome"] = f"BUG exit {code}"
    return row


def f(v, fmt="{:.1f}"):
    return "" if v is None else fmt.format(v)


COLUMNS = ["id", "grade", "gps", "extras", "shape", "size_m", "depth_m", "speed_mps", "range_m", "outcome", "exit",
           "legs", "actions", "growth_per_m", "horizon_m", "cap_m", "planned_s", "lawnmower_planned_s", "plan_x_lawn",
           "mc_flown_s", "mc_time_error_pct", "lawn_flown_s", "flown_x_lawn_flown", "mc_legs", "mc_legs_within",
           "mc_legs_within_pct", "mc_verdict", "plan_cov_mean", "plan_cov_min", "plan_full", "lawn_cov_mean",
           "lawn_cov_min", "lawn_full", "sim_runs", "mc_runs", "planning_s", "wall_s", "reason"]


def markdown(rows, args, commit):
    runs = args.simulate
    out = []
    out.append("| # | grade | GPS | extras | area [m] | z [m] | v [m/s] | r [m] | outcome | legs | growth [/m] | "
               "horizon [m] | planned [s] | x lawn | flown [s] | off [%] | lawn flown [s] | x lawn flown | "
               "legs within [%] | verdict | plan cov mean / min [%] | full | lawn cov mean [%] | lawn full | "
               "planning [s] |")
    out.append("|" + "---|" * 25)
    for r in [r for r in rows if r.get("legs")]:
        out.append("| " + " | ".join([
            str(r["id"]), r["grade"], r["gps"], r["extras"] or "-", r["size_m"] + ("" if r["shape"] == "rectangle" else " q"),
            f(r["depth_m"]), f(r["speed_mps"], "{:.2f}"), f(r["range_m"]), r["outcome"] + ("" if r["outcome"] in ("certified",) else f" (exit {r['exit']})"),
            f(r.get("legs"), "{}"), f(r.get("growth_per_m"), "{:.4f}"), f(r.get("horizon_m"), "{:.0f}"),
            f(r.get("planned_s")), f(r.get("plan_x_lawn"), "{:.3f}"), f(r.get("mc_flown_s")),
            f(r.get("mc_time_error_pct"), "{:+.2f}"), f(r.get("lawn_flown_s")), f(r.get("flown_x_lawn_flown"), "{:.3f}"),
            f(r.get("mc_legs_within_pct")), r.get("mc_verdict") or "",
            (f(r.get("plan_cov_mean"), "{:.2f}") + " / " + f(r.get("plan_cov_min"), "{:.2f}")) if r.get("plan_cov_mean") is not None else "",
            (f(r.get("plan_full"), "{}") + ("" if r.get("sim_runs") in (None, runs) else f" of {r.get('sim_runs')}")),
            f(r.get("lawn_cov_mean"), "{:.2f}"), f(r.get("lawn_full"), "{}"),
            f(r.get("planning_s"), "{:.2f}")]) + " |")
    rest = [r for r in rows if not r.get("legs")]
    if rest:
        out.append("")
        out.append("Without a plan:")
        out.append("")
        out.append("| # | grade | GPS | extras | area [m] | z [m] | v [m/s] | r [m] | outcome | why (stderr) |")
        out.append("|" + "---|" * 10)
        for r in rest:
            why = r.get("reason", "").replace("|", "/")
            for cut in ("/navigation: ", "no plan: "):
                if cut in why:
                    why = why.split(cut, 1)[1]
            if "cannot be covered" in why:
                why = "cannot be covered: " + ("allow GPS fixes" if "allow GPS" in why else "with GPS fixes at any horizon too")
            out.append("| " + " | ".join([
                str(r["id"]), r["grade"], r["gps"], r["extras"] or "-",
                r["size_m"] + ("" if r["shape"] == "rectangle" else " q"), f(r["depth_m"]), f(r["speed_mps"], "{:.2f}"),
                f(r["range_m"]), f"{r['outcome']} (exit {r['exit']})", why[:140]]) + " |")
    return "\n".join(out)


def aggregates(rows, runs):
    lines = []
    allp = [r for r in rows if r.get("legs")]
    # the coverage targets are judged on the missions whose --simulate flew all its runs within --time-limit; a run
    # count of 0 reports a coverage of 0, which is no measurement
    planned = [r for r in allp if r.get("sim_runs") == runs]
    partial = [r for r in allp if r.get("sim_runs") != runs]
    cert = [r for r in rows if r["outcome"] == "certified"]
    lines.append(f"- missions: {len(rows)}; certified {len(cert)}; " + ", ".join(
        f"{o} {sum(1 for r in rows if r['outcome'] == o)}" for o in sorted(set(r["outcome"] for r in rows)) if o != "certified"))
    for g in GRADES:
        for gps in ("yes", "no"):
            sel = [r for r in rows if r["grade"] == g and r["gps"] == gps]
            if sel:
                lines.append(f"  - {g}, GPS {gps}: {len(sel)} missions, planned {sum(1 for r in sel if r.get('legs'))}, "
                             f"rejected {sum(1 for r in sel if r['outcome'] == 'rejected')}, "
                             f"no plan {sum(1 for r in sel if r['outcome'] == 'infeasible')}")
    lines.append(f"- planned: {len(allp)}; simulated {runs} runs within --time-limit: {len(planned)}"
                 + ("; fewer: " + ", ".join(f"#{r['id']} {r.get('sim_runs')}" + (f" (mean {r['plan_cov_mean']:.2f} %, {r['plan_full']} full)" if r.get("sim_runs") else "")
                                           for r in partial) if partial else ""))
    if planned:
        low = [r for r in planned if r["plan_cov_mean"] < FULL]
        avg = sum(r["plan_cov_mean"] for r in planned) / len(planned)
        lines.append(f"- mean coverage >= 99.5 % on every planned mission: {len(planned) - len(low)} of {len(planned)}"
                     + (f" (below: " + ", ".join(f"#{r['id']} {r['plan_cov_mean']:.2f}" for r in low) + ")" if low else "")
                     + f"; averaged over all: {avg:.3f} % (target >= 99.8 %)")
        need = math.ceil(0.9 * runs)
        short = [r for r in planned if (r.get("plan_full") or 0) < need]
        # a mission whose --simulate stopped early has fewer runs: it cannot show 18 of 20
        lines.append(f"- >= 90 % of runs full (>= {need} of {runs}) on every mission: {len(planned) - len(short)} of {len(planned)}"
                     + (" (short: " + ", ".join(f"#{r['id']} {r['plan_full']} of {r.get('sim_runs')} flown" for r in short) + ")" if short else ""))
    if allp:
        tot = sum(r.get("mc_legs") or 0 for r in allp)
        within = sum(r.get("mc_legs_within") or 0 for r in allp)
        if tot:
            lines.append(f"- planned 3-sigma holds over all runs: {within} of {tot} legs ({100.0 * within / tot:.2f} %, target >= 99 %); "
                         f"missions below 99 %: " + (", ".join(f"#{r['id']} {r['mc_legs_within_pct']:.1f}" for r in allp
                                                              if r.get("mc_legs_within_pct") is not None and r["mc_legs_within_pct"] < 99) or "none"))
        stopped = [r for r in allp if r.get("mc_verdict") not in ("holds", "does not hold")]
        if stopped:
            lines.append(f"- model check stopped by --time-limit (claims nothing; its runs completed): " + ", ".join(
                f"#{r['id']} {r.get('mc_runs')} of {runs}" for r in stopped) + f"; simulated runs completed: " + ", ".join(
                f"#{r['id']} {r.get('sim_runs')}" for r in stopped))
        off = [r for r in allp if r.get("mc_time_error_pct") is not None and abs(r["mc_time_error_pct"]) > 2]
        errs = [r["mc_time_error_pct"] for r in allp if r.get("mc_time_error_pct") is not None]
        if errs:
            lines.append(f"- flown time within 2 % of the planned on every mission: {len(errs) - len(off)} of {len(errs)} "
                         f"(range {min(errs):+.2f} .. {max(errs):+.2f} %)"
                         + (" (off: " + ", ".join(f"#{r['id']} {r['mc_time_error_pct']:+.2f}" for r in off) + ")" if off else ""))
        lawn = [r for r in planned if r.get("lawn_cov_mean") is not None]
        if lawn:
            lines.append(f"- the lawnmower, the same runs: mean coverage {sum(r['lawn_cov_mean'] for r in lawn) / len(lawn):.3f} %, "
                         f"{sum(1 for r in lawn if r['lawn_cov_mean'] >= FULL)} of {len(lawn)} missions >= 99.5 %, "
                         f"full runs {sum(r['lawn_full'] or 0 for r in lawn)} of {runs * len(lawn)}")
        lines.append("- the price of being right, operation time against the lawnmower's (planned / lawnmower planned; "
                     "flown / lawnmower flown), mean / min / max:")
        for g in GRADES + ["all"]:
            sel = [r for r in allp if g in ("all", r["grade"]) and r.get("plan_x_lawn")]
            if not sel:
                continue
            a = [r["plan_x_lawn"] for r in sel]
            b = [r["flown_x_lawn_flown"] for r in sel if r.get("flown_x_lawn_flown")]
            lines.append(f"  - {g} ({len(sel)} missions): planned {sum(a) / len(a):.3f} / {min(a):.3f} / {max(a):.3f}"
                         + (f"; flown {sum(b) / len(b):.3f} / {min(b):.3f} / {max(b):.3f}" if b else ""))
    return "\n".join(lines)


def probe(binary, missions, out):
    """What the leg direction and GPS change (diagnosis, not the benchmark): `generate --json` of each mission as it
    is, with generator.legs_along "shortest_edge", and without GPS with GPS allowed (surface_distance_m 20)."""
    def gen(m):
        path = os.path.join(out, "probe.json")
        with open(path, "w") as fh:
            json.dump(m, fh)
        p = subprocess.run([binary, "generate", path, "-o", os.path.join(out, "probe.out"), "--json"],
                           capture_output=True, text=True, timeout=WALL_LIMIT)
        if p.returncode != 0:
            return "rejected" if p.returncode == 2 else f"exit {p.returncode}"
        s = json.loads(p.stdout)
        return f"{s['legs']} legs of {float(s['leg_length_m']):.0f} m, {s['leg_spacing_m']:.1f} m apart, growth {s['navigation']['growth_straight_per_m']:.4f}"
    lines = ["| # | grade | GPS | as written | legs along the shortest edge | with GPS allowed |", "|---|---|---|---|---|---|"]
    for i, _, m, _ in missions:
        short = json.loads(json.dumps(m))
        short["generator"] = {"legs_along": "shortest_edge"}
        gps = ""
        if "gps" not in m:
            g = json.loads(json.dumps(m))
            g["gps"] = {"allowed": True, "surface_distance_m": 20}
            gps = gen(g)
        lines.append(f"| {i} | {m['vehicle']['navigation_grade']} | {'yes' if 'gps' in m else 'no'} | {gen(m)} | {gen(short)} | {gps} |")
    with open(os.path.join(out, "probe.md"), "w") as fh:
        fh.write("\n".join(lines) + "\n")
    print("\n".join(lines))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seed", type=int, default=14)
    ap.add_argument("--count", type=int, default=60)
    ap.add_argument("--out", default="/tmp/untuned_missions")
    ap.add_argument("--run", metavar="BINARY", help="plan the missions with this auvplan binary")
    ap.add_argument("--time-limit", type=float, default=20)
    ap.add_argument("--simulate", type=int, default=20)
    ap.add_argument("--probe", action="store_true", help="with --run: only `generate` each mission as written, with "
                    "its legs along the shortest edge and (without GPS) with GPS allowed; writes probe.md")
    ap.add_argument("--reuse", action="store_true", help="re-read the saved runs (NNN.run.json) instead of planning")
    ap.add_argument("--only", type=str, default=None, help="comma-separated mission indices to run (development)")
    args = ap.parse_args()
    rng = random.Random(args.seed)
    os.makedirs(args.out, exist_ok=True)
    missions = []
    for i in range(args.count):
        m, tags = mission(rng, i)
        p = os.path.join(args.out, f"{i:03d}.json")
        with open(p, "w") as fh:
            json.dump(m, fh, indent=1)
        missions.append((i, p, m, tags))
    print(f"wrote {len(missions)} missions to {args.out}", file=sys.stderr)
    if not args.run:
        return 0
    if args.probe:
        probe(args.run, missions, args.out)
        return 0
    only = None if args.only is None else {int(x) for x in args.only.split(",")}
    commit = subprocess.run(["git", "-C", os.path.dirname(os.path.abspath(__file__)), "rev-parse", "--short", "HEAD"],
                            capture_output=True, text=True).stdout.strip()
    rows = []
    t_all = time.time()
    for i, p, m, tags in missions:
        if only is not None and i not in only:
            continue
        poly = m["area"]["polygon"]
        sides = [math.hypot(poly[(j + 1) % 4][0] - poly[j][0], poly[(j + 1) % 4][1] - poly[j][1]) for j in range(4)]
        row = {"id": i, "grade": m["vehicle"]["navigation_grade"], "gps": "yes" if "gps" in m else "no",
               "extras": "+".join(t for t in tags if t in ("contacts", "comm")), "shape": tags[1],
               "size_m": f"{(sides[0] + sides[2]) / 2:.0f}x{(sides[1] + sides[3]) / 2:.0f}",
               "depth_m": m["area"]["depth_m"], "speed_mps": m["vehicle"]["survey_speed_mps"],
               "range_m": m["sonar"]["range_per_side_m"]}
        row.update(run(args.run, p, p[:-5] + ".out", args.time_limit, args.simulate, args.reuse))
        if row.get("planned_s") and row.get("lawnmower_planned_s"):
            row["plan_x_lawn"] = row["planned_s"] / row["lawnmower_planned_s"]
        if row.get("mc_flown_s") and row.get("lawn_flown_s"):
            row["flown_x_lawn_flown"] = row["mc_flown_s"] / row["lawn_flown_s"]
        rows.append(row)
        print(f"#{i:3d} {row['grade']:17s} {row['gps']:3s} {row['extras']:14s} {row['outcome']:14s} "
              f"legs {row.get('legs')} planned {f(row.get('planned_s'))} x{f(row.get('plan_x_lawn'), '{:.3f}')} "
              f"cov {f(row.get('plan_cov_mean'), '{:.2f}')} full {row.get('plan_full')} "
              f"lawn {f(row.get('lawn_cov_mean'), '{:.2f}')} legs-in {f(row.get('mc_legs_within_pct'))} "
              f"off {f(row.get('mc_time_error_pct'), '{:+.2f}')} {row.get('mc_verdict')} wall {row['wall_s']:.1f} s "
              f"{'' if row['outcome'] == 'certified' else row.get('reason', '')[:160]}", flush=True)
    wall = sum(r["wall_s"] for r in rows)  # the commands' wall time (also with --reuse)
    with open(os.path.join(args.out, "results.csv"), "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=COLUMNS, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow(r)
    cmd = (f"python3 tests/bench/untuned_missions.py --seed {args.seed} --count {args.count} --out {args.out} "
           f"--run {args.run}" + ("" if args.time_limit == 20 else f" --time-limit {args.time_limit}")
           + ("" if args.simulate == 20 else f" --simulate {args.simulate}"))
    with open(os.path.join(args.out, "results.md"), "w") as fh:
        fh.write(f"Command: `{cmd}` (commit {commit}; {len(rows)} missions in {wall:.0f} s wall)\n\n")
        fh.write(markdown(rows, args, commit) + "\n\n")
        fh.write(aggregates(rows, args.simulate) + "\n")
    print(f"\n{len(rows)} missions in {wall:.0f} s; {args.out}/results.csv, results.md\n")
    print(aggregates(rows, args.simulate))
    return 1 if any(r["outcome"].startswith("BUG") or r["exit"] == "hang" for r in rows) else 0


if __name__ == "__main__":
    sys.exit(main())
