#!/usr/bin/env python3
"""Random survey areas with holes and no-go zones (issue 16; docs/benchmarks.md, "Random areas with holes (issue 16)").

Writes COUNT missions from a fixed seed:

  outline   a star-shaped polygon of 6-12 vertices around the origin (radius 250-550 m, each vertex at 0.55-1.0 of
            it): non-convex, simple
  holes     1-5 regular 3-6-gons (radius 15-60 m) strictly inside the outline, apart from the outline and from each
            other; each is an area hole (area.holes) or a no-go zone with a clearance of 0-25 m, about half each
  start     outside the outline's bounding box, 40-150 m beyond a corner
  vehicle   survey/transit 1.5 m/s, turning radius 10-20 m; sonar 50-80 m per side; the growth numbers of the
            harbour example (0.004 / 0.006 per m), no GPS

The generator knows nothing of the planner's results (no retries, no filtering). With --run BINARY each mission is
planned as

  BINARY plan MISSION -o DIR --time-limit 10 --model-check 0 --json

and, as the reference, the same mission with the area replaced by its outline's minimum-area bounding rectangle and
no holes or zones (generator.decomposition "bounding_rectangle": a single-direction sweep that simply flies over
the holes). From certificate.json: the final problem's validation (final_problem.valid), the model coverage of the
real region (coverage.covered, uncovered_m2) and the no-go path check (no_go.clear). The figures go to results.csv
and results.md in --out.

  python3 tests/bench/random_areas.py --seed 16 --count 30 --out /tmp/areas --run build/release/auvplan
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

WALL_LIMIT = 120  # seconds; --time-limit 10 bounds planning and the checks


def inside(p, ring):
    x, y = p
    c = False
    for i in range(len(ring)):
        (x1, y1), (x2, y2) = ring[i], ring[(i + 1) % len(ring)]
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            c = not c
    return c


def segment_distance(p, a, b):
    ax, ay = b[0] - a[0], b[1] - a[1]
    t = max(0.0, min(1.0, ((p[0] - a[0]) * ax + (p[1] - a[1]) * ay) / (ax * ax + ay * ay)))
    return math.hypot(p[0] - a[0] - t * ax, p[1] - a[1] - t * ay)


def boundary_distance(p, ring):
    return min(segment_distance(p, ring[i], ring[(i + 1) % len(ring)]) for i in range(len(ring)))


def mission(rng, index):
    n = rng.randint(6, 12)
    radius = rng.uniform(250, 550)
    angles = sorted(rng.uniform(0, 2 * math.pi) for _ in range(n))
    # at least 15 degrees between neighbours, so no vertex sits on a sliver
    for i in range(1, n):
        angles[i] = max(angles[i], angles[i - 1] + math.radians(15))
    if angles[-1] - angles[0] > 2 * math.pi - math.radians(15):
        angles = [a * (2 * math.pi - math.radians(15)) / (angles[-1] - angles[0] + 1e-9) for a in angles]
    outline = [[round(radius * rng.uniform(0.55, 1.0) * math.cos(a), 2),
                round(radius * rng.uniform(0.55, 1.0) * math.sin(a), 2)] for a in angles]

    holes, zones, placed = [], [], []  # placed: (centre, reach) of every hole and grown zone
    want = rng.randint(1, 5)
    tries = 0
    while len(placed) < want and tries < 2000:
        tries += 1
        r = rng.uniform(15, 60)
        zone = rng.random() < 0.5
        clearance = round(rng.uniform(0, 25), 1) if zone else 0.0
        reach = r + clearance
        xs, ys = [p[0] for p in outline], [p[1] for p in outline]
        c = [rng.uniform(min(xs), max(xs)), rng.uniform(min(ys), max(ys))]
        if not inside(c, outline) or boundary_distance(c, outline) < reach + 20:
            continue
        if any(math.hypot(c[0] - q[0], c[1] - q[1]) < reach + rq + 20 for q, rq in placed):
            continue
        k = rng.randint(3, 6)
        turn = rng.uniform(0, 2 * math.pi)
        poly = [[round(c[0] + r * math.cos(turn + 2 * math.pi * j / k), 2),
                 round(c[1] + r * math.sin(turn + 2 * math.pi * j / k), 2)] for j in range(k)]
        placed.append((c, reach))
        if zone:
            zones.append({"name": f"zone{len(zones)}", "polygon": poly, "clearance_m": clearance})
        else:
            holes.append(poly)

    xs, ys = [p[0] for p in outline], [p[1] for p in outline]
    cx, cy = rng.choice([min(xs), max(xs)]), rng.choice([min(ys), max(ys)])
    away = rng.uniform(40, 150)
    start = [round(cx + math.copysign(away, cx), 2), round(cy + math.copysign(away, cy), 2)]

    area = {"polygon": outline, "depth_m": 15}
    if holes:
        area["holes"] = holes
    m = {"name": f"random_area_{index}", "coordinates": "local_m", "area": area,
         "start": {"position": start, "heading_deg": round(rng.uniform(0, 360), 1), "uncertainty_m": 0},
         "vehicle": {"survey_speed_mps": 1.5, "transit_speed_mps": 1.5,
                     "min_turn_radius_m": round(rng.uniform(10, 20), 1), "max_pitch_deg": 20},
         "sonar": {"range_per_side_m": round(rng.uniform(50, 80), 1)},
         "navigation": {"growth_straight_per_m": 0.004, "growth_turning_per_m": 0.006},
         "generator": {"nearest_connections": 4, "decimals": 2}}
    if zones:
        m["no_go"] = zones
    return m, len(holes), len(zones)


def rectangle_mission(m):
    r = json.loads(json.dumps(m))
    r["area"].pop("holes", None)
    r.pop("no_go", None)
    r["generator"]["decomposition"] = "bounding_rectangle"
    r["name"] += "_rectangle"
    return r


def plan(binary, path, outdir, time_limit):
    cmd = [binary, "plan", path, "-o", outdir, "--time-limit", str(time_limit), "--model-check", "0", "--json"]
    t0 = time.monotonic()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=WALL_LIMIT)
        code, out, err = p.returncode, p.stdout, p.stderr
    except subprocess.TimeoutExpired:
        code, out, err = "timeout", "", f"no answer in {WALL_LIMIT} s"
    wall = time.monotonic() - t0
    try:
        summary = json.loads(out) if out.strip() else {}
    except json.JSONDecodeError:
        summary = {}
    cert = {}
    cert_path = os.path.join(outdir, "certificate.json")
    if os.path.exists(cert_path):
        with open(cert_path) as fh:
            cert = json.load(fh)
    return {"cmd": " ".join(cmd), "exit": code, "err": err.strip().splitlines()[-1] if err.strip() else "",
            "wall_s": wall, "summary": summary, "cert": cert}


def get(d, *keys):
    for k in keys:
        if not isinstance(d, dict) or k not in d:
            return None
        d = d[k]
    return d


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seed", type=int, default=16)
    ap.add_argument("--count", type=int, default=30)
    ap.add_argument("--out", required=True)
    ap.add_argument("--run", metavar="BINARY")
    ap.add_argument("--time-limit", type=float, default=10)
    a = ap.parse_args()
    rng = random.Random(a.seed)
    os.makedirs(a.out, exist_ok=True)
    rows = []
    for i in range(a.count):
        m, n_holes, n_zones = mission(rng, i)
        path = os.path.join(a.out, f"area-{i:03d}.json")
        with open(path, "w") as fh:
            json.dump(m, fh, indent=1)
        rect_path = os.path.join(a.out, f"area-{i:03d}-rectangle.json")
        with open(rect_path, "w") as fh:
            json.dump(rectangle_mission(m), fh, indent=1)
        if not a.run:
            continue
        c = plan(a.run, path, os.path.join(a.out, f"area-{i:03d}.out"), a.time_limit)
        r = plan(a.run, rect_path, os.path.join(a.out, f"area-{i:03d}-rectangle.out"), a.time_limit)
        cells_t, rect_t = get(c["summary"], "operation_time_s"), get(r["summary"], "operation_time_s")
        row = {"mission": os.path.basename(path), "vertices": len(m["area"]["polygon"]), "holes": n_holes,
               "zones": n_zones, "exit": c["exit"], "certified": get(c["summary"], "certified"),
               "valid": get(c["cert"], "final_problem", "valid"), "covered": get(c["cert"], "coverage", "covered"),
               "uncovered_m2": get(c["cert"], "coverage", "uncovered_m2"),
               "area_m2": get(c["cert"], "coverage", "area_m2"), "no_go_clear": get(c["cert"], "no_go", "clear"),
               "legs": get(c["summary"], "legs"), "cells_s": cells_t, "rectangle_exit": r["exit"],
               "rectangle_s": rect_t,
               "ratio": cells_t / rect_t if cells_t is not None and rect_t else None,
               "planning_s": get(c["summary"], "planning_time_s"), "wall_s": round(c["wall_s"], 2),
               "reason": "" if c["exit"] == 0 else c["err"]}
        rows.append(row)
        print(f"{row['mission']}: exit {row['exit']} valid {row['valid']} covered {row['covered']} "
              f"no_go {row['no_go_clear']} cells {cells_t} rect {rect_t} {row['reason'][:160]}", flush=True)
    if not rows:
        return 0
    with open(os.path.join(a.out, "results.csv"), "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    ok = [r for r in rows if r["exit"] == 0 and r["valid"] and r["covered"] and r["no_go_clear"]]
    ratios = sorted(r["ratio"] for r in ok if r["ratio"] is not None)
    with open(os.path.join(a.out, "results.md"), "w") as fh:
        fh.write(f"seed {a.seed}, {len(rows)} missions, `plan --time-limit {a.time_limit:g} --model-check 0`\n\n")
        fh.write("| mission | vertices | holes | zones | exit | valid | covered (uncovered m^2) | no-go clear | legs "
                 "| cells [s] | rectangle [s] | ratio | planning [s] |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            un = f"{r['uncovered_m2']:.3g}" if r["uncovered_m2"] is not None else "-"
            fmt = lambda v, f: (f % v) if v is not None else "-"
            fh.write(f"| {r['mission']} | {r['vertices']} | {r['holes']} | {r['zones']} | {r['exit']} | {r['valid']} "
                     f"| {r['covered']} ({un}) | {r['no_go_clear']} | {r['legs']} | {fmt(r['cells_s'], '%.1f')} "
                     f"| {fmt(r['rectangle_s'], '%.1f')} | {fmt(r['ratio'], '%.3f')} "
                     f"| {fmt(r['planning_s'], '%.2f')} |\n")
        fh.write(f"\n{len(ok)} of {len(rows)} planned, valid, covered and clear of the zones.")
        if ratios:
            fh.write(f" Operation time against the rectangle: median {ratios[len(ratios) // 2]:.3f}, "
                     f"min {ratios[0]:.3f}, max {ratios[-1]:.3f}, mean {sum(ratios) / len(ratios):.3f}.")
        fh.write("\n")
        fails = [r for r in rows if r not in ok]
        if fails:
            fh.write("\nFailures:\n\n")
            for r in fails:
                fh.write(f"- {r['mission']}: exit {r['exit']}, valid {r['valid']}, covered {r['covered']}, "
                         f"no_go {r['no_go_clear']}: {r['reason']}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
