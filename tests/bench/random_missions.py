#!/usr/bin/env python3
"""Random missions for auvplan's mission pipeline (docs/reliability.md, "Random missions").

Writes VALID but varied missions (valid/NNNN.json) and MALFORMED ones (malformed/NNNN.json) and, with --run BINARY,
runs each through `generate`, `plan --time-limit T --json -o DIR` and, for every --simulate-every'th valid one,
`simulate --runs 5 --json`, and classifies the outcome:

  ok            exit 0, plan certified, certificate valid and covered, no NaN/null/negative time in the JSON
  infeasible    exit 1 with a reason (plan) / exit 2 naming the file and a JSON pointer (generate rejects the mission)
  rejected      exit 2 naming the file and a JSON pointer (expected for malformed missions)
  BUG-...       exit 3, a signal, a hang (wall > limit + slack), an exit-2 message without file or pointer,
                exit 0 with an inconsistent certificate or report, a sanitizer report (with an ASan binary)

  python3 tests/bench/random_missions.py --seed 1 --count 200 --out /tmp/rm --run build/release/auvplan
"""
import argparse
import json
import math
import os
import random
import subprocess
import sys
import time

EARTH_R = 6378137.0
SIM_LIMIT = 60


# ---------------------------------------------------------------------------------------------------------- geometry
def rotate(points, angle, cx=0.0, cy=0.0):
    c, s = math.cos(angle), math.sin(angle)
    return [[cx + c * x - s * y, cy + s * x + c * y] for x, y in points]


def polygon_area(p):
    a = 0.0
    for i in range(len(p)):
        x0, y0 = p[i]
        x1, y1 = p[(i + 1) % len(p)]
        a += x0 * y1 - x1 * y0
    return a / 2.0


def convex_hull(points):
    pts = sorted(set(map(tuple, points)))
    if len(pts) < 3:
        return pts

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def min_area_rectangle_sides(points):
    """(length, width) of the minimum-area bounding rectangle: length >= width."""
    hull = convex_hull(points)
    best = None
    for i in range(len(hull)):
        x0, y0 = hull[i]
        x1, y1 = hull[(i + 1) % len(hull)]
        ang = math.atan2(y1 - y0, x1 - x0)
        c, s = math.cos(-ang), math.sin(-ang)
        xs = [c * x - s * y for x, y in hull]
        ys = [s * x + c * y for x, y in hull]
        a, b = max(xs) - min(xs), max(ys) - min(ys)
        if best is None or a * b < best[0]:
            best = (a * b, max(a, b), min(a, b))
    return best[1], best[2]


def shape(rng, kind, size):
    """A simple polygon of about `size` metres, centred near the origin, counter-clockwise or clockwise."""
    if kind == "rectangle":
        w = size * rng.uniform(0.3, 1.0)
        return [[0, 0], [size, 0], [size, w], [0, w]]
    if kind == "long_thin":
        return [[0, 0], [size, 0], [size, size * rng.uniform(0.04, 0.12)], [0, size * rng.uniform(0.04, 0.12)]]
    if kind == "sliver":  # a thin triangle
        return [[0, 0], [size, size * rng.uniform(0.0, 0.05)], [size * rng.uniform(0.2, 0.8), size * rng.uniform(0.12, 0.2)]]
    if kind == "convex":
        n = rng.randint(3, 40)
        angles = sorted(rng.uniform(0, 2 * math.pi) for _ in range(n))
        ax, ay = size / 2, size / 2 * rng.uniform(0.3, 1.0)
        return [[ax * math.cos(a), ay * math.sin(a)] for a in angles]
    if kind == "many_vertices":
        n = rng.choice([200, 1000, 3000])
        ax, ay = size / 2, size / 2 * rng.uniform(0.4, 1.0)
        return [[ax * math.cos(2 * math.pi * i / n), ay * math.sin(2 * math.pi * i / n)] for i in range(n)]
    if kind == "star":  # concave, star-shaped from the origin, so simple
        n = rng.randint(5, 30)
        angles = sorted(set(round(rng.uniform(0, 2 * math.pi), 6) for _ in range(n)))
        return [[size / 2 * r * math.cos(a), size / 2 * r * math.sin(a)]
                for a, r in ((a, rng.uniform(0.45, 1.0)) for a in angles)]
    if kind == "l_shape":
        t = rng.uniform(0.3, 0.6)
        return [[0, 0], [size, 0], [size, size * t], [size * t, size * t], [size * t, size], [0, size]]
    if kind == "u_shape":
        t = rng.uniform(0.25, 0.4)
        return [[0, 0], [size, 0], [size, size], [size * (1 - t), size], [size * (1 - t), size * t],
                [size * t, size * t], [size * t, size], [0, size]]
    if kind == "collinear_vertices":  # a rectangle with extra vertices on its edges
        w = size * rng.uniform(0.3, 1.0)
        return [[0, 0], [size / 3, 0], [2 * size / 3, 0], [size, 0], [size, w / 2], [size, w], [0, w]]
    raise ValueError(kind)


SHAPES = ["rectangle", "long_thin", "sliver", "convex", "many_vertices", "star", "l_shape", "u_shape",
          "collinear_vertices"]


def to_lonlat(points, lon0, lat0):
    """Local metres (east, north) to [lon, lat] on a sphere; longitudes wrapped into [-180, 180]."""
    out = []
    for x, y in points:
        lat = lat0 + math.degrees(y / EARTH_R)
        lon = lon0 + math.degrees(x / (EARTH_R * math.cos(math.radians(lat0))))
        lon = (lon + 180.0) % 360.0 - 180.0
        out.append([round(lon, 9), round(lat, 9)])
    return out


# ------------------------------------------------------------------------------------------------------ valid missions
def valid_mission(rng, index):
    tags = []
    kind = rng.choice(SHAPES)
    size = rng.choice([60, 150, 400, 1000, 3000, 10000]) * rng.uniform(0.7, 1.4)
    poly = shape(rng, kind, size)
    angle = rng.uniform(0, 2 * math.pi)
    cx, cy = rng.uniform(-500, 500), rng.uniform(-500, 500)
    if rng.random() < 0.1:
        cx, cy = 500000 + rng.uniform(0, 1e5), 6000000 + rng.uniform(0, 1e5)  # UTM-sized
        tags.append("utm")
    poly = rotate(poly, angle, cx, cy)
    if rng.random() < 0.5:
        poly.reverse()
    if rng.random() < 0.15:
        poly.append(list(poly[0]))  # closing repeat
        tags.append("closed")
    tags.append(kind)
    length, width = min_area_rectangle_sides(poly[:-1] if "closed" in tags else poly)
    legs_along = "longest_edge" if rng.random() < 0.85 else "shortest_edge"
    if legs_along == "shortest_edge":
        length, width = width, length

    # sonar: the number of legs between 1.2 and ~40 swaths (rarely up to ~120)
    swaths = rng.choice([1.3, 2, 3, 5, 8, 15, 30, 40]) if rng.random() < 0.95 else rng.uniform(60, 120)
    r = width / swaths / 2.0
    sonar = {"range_per_side_m": round(r, 3)}
    if rng.random() < 0.15:  # the same range from a PoD curve: p falls linearly from 1 at r/2 to 0 at 2r; k = 2/3
        sonar = {"pod_curve": [{"range_m": 0, "probability": 0.2}, {"range_m": r / 2, "probability": 1.0},
                               {"range_m": 2 * r, "probability": 0.0}], "pod_threshold": round(2 / 3, 6)}
        tags.append("pod")

    u0 = rng.choice([0, 0, 0.1, 0.5, 2, 5]) * (r / 50)
    # growth: from 0 to nearly a swath per leg
    g = rng.choice([0, 0.001, 0.005, 0.0177, 0.03, 0.08, 0.3]) * rng.uniform(0.5, 1.5)
    # mostly a growth that leaves the no-fix lawnmower feasible (a leg's growth below a fifth of the swath), sometimes
    # up to nearly a swath per leg (then only GPS fixes or revisits can cover the area, or nothing)
    cap = (0.5 / swaths if rng.random() < 0.75 else 0.95) * 2 * r
    if (g * length + u0) >= cap:
        g = max(0.0, (cap - u0) / length) * rng.uniform(0.2, 1.0)
    nav = {"growth_straight_per_m": round(g, 6)}
    if rng.random() < 0.7:
        nav["growth_turning_per_m"] = round(g * rng.uniform(1.0, 2.0), 6)

    turn = rng.choice([0.5, 2, 5, 10, 25, 100, 400]) * rng.uniform(0.8, 1.2)
    vehicle = {"survey_speed_mps": round(rng.uniform(0.3, 3.0), 3), "min_turn_radius_m": round(turn, 3),
               "max_pitch_deg": round(rng.choice([2, 10, 20, 45, 80, 89.5]), 3)}
    if rng.random() < 0.6:
        vehicle["transit_speed_mps"] = round(rng.uniform(0.3, 4.0), 3)

    # start: inside, on the way, far away
    where = rng.choice(["inside", "near", "far", "very_far"])
    tags.append("start_" + where)
    xs = [p[0] for p in poly]
    ys = [p[1] for p in poly]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    if where == "inside":
        sx, sy = mx, my
    else:
        d = {"near": 0.2, "far": 3.0, "very_far": 30.0}[where] * size + 20
        a = rng.uniform(0, 2 * math.pi)
        sx, sy = min(xs) + (max(xs) - min(xs)) / 2 + d * math.cos(a), min(ys) + (max(ys) - min(ys)) / 2 + d * math.sin(a)
    start = {"position": [sx, sy], "heading_deg": round(rng.uniform(-360, 720), 3), "uncertainty_m": round(u0, 4)}

    depth = rng.choice([0, 0.5, 5, 12.5, 40, 200, 3000]) * rng.uniform(0.8, 1.2)
    m = {"name": f"random_{index}", "area": {"polygon": poly, "depth_m": round(depth, 3)}, "start": start,
         "vehicle": vehicle, "sonar": sonar, "navigation": nav}

    if rng.random() < 0.55:
        gps = {"allowed": rng.random() < 0.85}
        for key, choices in (("surface_distance_m", [0, 5, 20, 100]), ("surface_time_s", [0, 10, 60]),
                             ("fix_uncertainty_m", [0, 0.5, 1, 3])):
            if rng.random() < 0.8:
                gps[key] = min(rng.choice(choices), round(1.8 * r, 3)) if key == "fix_uncertainty_m" else rng.choice(choices)
        m["gps"] = gps
        tags.append("gps" if gps["allowed"] else "gps_off")

    # contacts: a line of contacts near one side of the area
    if rng.random() < 0.3:
        n = rng.randint(1, 6)
        a = rng.uniform(0, 2 * math.pi)
        bx, by = mx + (size * rng.uniform(0.3, 1.2)) * math.cos(a), my + (size * rng.uniform(0.3, 1.2)) * math.sin(a)
        heading = rng.uniform(0, 360)
        spacing = rng.choice([5, 20, 40, 200])
        m["contacts"] = [{"name": f"k{i}", "position": [bx + i * spacing * math.sin(math.radians(heading)),
                                                           by + i * spacing * math.cos(math.radians(heading))],
                          "uncertainty_m": round(rng.choice([0, 0.3, 1, 2.5, 10]), 3),
                          "heading_deg": round(heading + rng.uniform(-10, 10), 3)} for i in range(n)]
        tags.append("contacts")

    # communication areas and data
    if rng.random() < 0.3:
        areas = []
        for i in range(rng.randint(1, 2)):
            a = rng.uniform(0, 2 * math.pi)
            d = size * rng.uniform(0.0, 1.5)
            csize = max(size * rng.uniform(0.05, 0.5), 1.0)
            cpoly = rotate(shape(rng, rng.choice(["rectangle", "convex", "l_shape", "star"]), csize),
                           rng.uniform(0, 6.3), mx + d * math.cos(a), my + d * math.sin(a))
            areas.append({"name": f"com{i}", "polygon": cpoly,
                          "bit_rate_bytes_per_s": rng.choice([0.01, 1, 10, 1000, 1e6])})
        m["communication_areas"] = areas
        per_leg = rng.choice([0, 0.5, 31.08, 1000, 1e6])
        data = {"per_leg_bytes": per_leg}
        if rng.random() < 0.6:
            data["threshold_bytes"] = round(per_leg * rng.choice([1.01, 1.5, 3, 10]) + rng.choice([0, 1]), 3) or 1.0
        m["data"] = data
        tags.append("comm")
    elif "gps" in tags and rng.random() < 0.2:
        m["data"] = {"per_leg_bytes": rng.choice([1, 100]), "threshold_bytes": rng.choice([150, 1000])}
        tags.append("data_gps")

    if rng.random() < 0.7:
        m["generator"] = {"legs_along": legs_along, "nearest_connections": rng.choice([1, 2, 4, 8]),
                          "distance_threshold_m": rng.choice([1e9, 1e9, size * 2, size * 0.5]),
                          "cluster_max_length_m": rng.choice([0, 50, 100, 1000]),
                          "cluster_max_angle_deg": rng.choice([0, 20, 180]),
                          "decimals": rng.choice([0, 1, 2, 2, 3, 6]),
                          "deadlock_free": rng.random() < 0.85, "comm_guard": rng.random() < 0.2}
    elif legs_along != "longest_edge":
        m["generator"] = {"legs_along": legs_along}

    # the numbers rounded down to generator.decimals digits must stay positive (docs/mission-format.md)
    unit = 10.0 ** -m.get("generator", {}).get("decimals", 2)
    for key in ("survey_speed_mps", "transit_speed_mps"):
        if key in vehicle:
            vehicle[key] = max(vehicle[key], 2 * unit)
    for a in m.get("communication_areas", []):
        a["bit_rate_bytes_per_s"] = max(a["bit_rate_bytes_per_s"], 2 * unit)
    if "threshold_bytes" in m.get("data", {}):
        m["data"]["threshold_bytes"] = max(m["data"]["threshold_bytes"], m["data"]["per_leg_bytes"] + 3 * unit)

    # coordinates: wgs84 (anywhere, near the antimeridian, high latitudes, south) or local with an origin
    c = rng.random()
    if c < 0.35:
        lon0, lat0 = rng.choice([(rng.uniform(-180, 180), rng.uniform(-60, 60)), (179.999, rng.uniform(-60, 60)),
                                 (-179.999, rng.uniform(-60, 60)), (rng.uniform(-180, 180), rng.uniform(75, 88)),
                                 (rng.uniform(-180, 180), rng.uniform(-88, -60)), (0.0, 0.0)])
        if abs(lat0) > 80 and size > 3000:
            lat0 = math.copysign(80, lat0)
        m["coordinates"] = "wgs84"
        for obj, key in [(m["area"], "polygon"), (m["start"], "position")] + \
                [(k, "position") for k in m.get("contacts", [])] + [(a, "polygon") for a in m.get("communication_areas", [])]:
            pts = obj[key] if key == "polygon" else [obj[key]]
            pts = to_lonlat([[x - cx, y - cy] for x, y in pts], lon0, lat0)
            obj[key] = pts if key == "polygon" else pts[0]
        if any(abs(p[1]) > 89 for p in m["area"]["polygon"] + [m["start"]["position"]]):
            m["start"]["position"][1] = max(-89, min(89, m["start"]["position"][1]))
        if rng.random() < 0.5:
            m["origin"] = {"lat_deg": round(lat0, 6), "lon_deg": round(lon0, 6)}
        tags.append("wgs84" if abs(abs(lon0) - 180) > 1 else "wgs84_antimeridian")
        if abs(lat0) > 60:
            tags.append("high_lat")
    else:
        for obj, key in [(m["area"], "polygon"), (m["start"], "position")]:
            pass
        m["area"]["polygon"] = [[round(x, 3), round(y, 3)] for x, y in m["area"]["polygon"]]
        m["start"]["position"] = [round(v, 3) for v in m["start"]["position"]]
        if c < 0.5:
            m["coordinates"] = "local_m"
            m["origin"] = {"lat_deg": round(rng.uniform(-89, 89), 5), "lon_deg": round(rng.uniform(-180, 180), 5)}
            tags.append("local_origin")
    return m, tags


# -------------------------------------------------------------------------------------------------- malformed missions
def base_mission():
    return {"name": "base", "area": {"polygon": [[0, 0], [310, 8], [305, 355], [-4, 350]], "depth_m": 40},
            "start": {"position": [-30, -40], "heading_deg": 0, "uncertainty_m": 0},
            "vehicle": {"survey_speed_mps": 1.2, "transit_speed_mps": 1.2, "min_turn_radius_m": 10, "max_pitch_deg": 20},
            "sonar": {"range_per_side_m": 50}, "navigation": {"growth_straight_per_m": 0.0177},
            "gps": {"allowed": True, "surface_distance_m": 20, "surface_time_s": 10, "fix_uncertainty_m": 1.0}}


def comm_mission():
    m = base_mission()
    m["communication_areas"] = [{"name": "c0", "polygon": [[380, 120], [470, 120], [470, 230], [380, 230]],
                                 "bit_rate_bytes_per_s": 10}]
    m["data"] = {"per_leg_bytes": 31.08, "threshold_bytes": 100}
    return m


def set_path(m, path, value):
    obj = m
    for k in path[:-1]:
        obj = obj[k]
    if value is DELETE:
        del obj[path[-1]]
    else:
        obj[path[-1]] = value


DELETE = object()

# (label, mission builder, expected substring of the message: the JSON pointer or the cause)
MALFORMED = [
    ("bowtie", lambda m: set_path(m, ["area", "polygon"], [[0, 0], [300, 300], [300, 0], [0, 300]]), "/area/polygon"),
    ("duplicate_vertex", lambda m: set_path(m, ["area", "polygon"], [[0, 0], [310, 8], [310, 8], [305, 355], [-4, 350]]), "/area/polygon"),
    ("touching_vertex", lambda m: set_path(m, ["area", "polygon"], [[0, 0], [300, 0], [150, 150], [300, 300], [0, 300], [150, 150]]), "/area/polygon"),
    ("collinear", lambda m: set_path(m, ["area", "polygon"], [[0, 0], [100, 0], [200, 0]]), "/area/polygon"),
    ("empty_polygon", lambda m: set_path(m, ["area", "polygon"], []), "/area/polygon"),
    ("two_points", lambda m: set_path(m, ["area", "polygon"], [[0, 0], [100, 0]]), "/area/polygon"),
    ("point_3d", lambda m: set_path(m, ["area", "polygon"], [[0, 0, 0], [300, 0, 0], [300, 300, 0]]), "/area/polygon/0"),
    ("point_string", lambda m: set_path(m, ["area", "polygon"], [[0, 0], "300,0", [300, 300]]), "/area/polygon/1"),
    ("polygon_object", lambda m: set_path(m, ["area", "polygon"], {"a": 1}), "/area/polygon"),
    ("spike", lambda m: set_path(m, ["area", "polygon"], [[0, 0], [300, 0], [300, 300], [150, 300], [150, 600], [150, 300], [0, 300]]), "/area/polygon"),
    ("negative_depth", lambda m: set_path(m, ["area", "depth_m"], -1), "/area/depth_m"),
    ("depth_string", lambda m: set_path(m, ["area", "depth_m"], "40"), "/area/depth_m"),
    ("huge_depth", lambda m: set_path(m, ["area", "depth_m"], 1e300), "/area/depth_m"),
    ("zero_speed", lambda m: set_path(m, ["vehicle", "survey_speed_mps"], 0), "/vehicle/survey_speed_mps"),
    ("negative_transit_speed", lambda m: set_path(m, ["vehicle", "transit_speed_mps"], -1.2), "/vehicle/transit_speed_mps"),
    ("tiny_speed", lambda m: set_path(m, ["vehicle", "survey_speed_mps"], 1e-300), "/vehicle/survey_speed_mps"),
    ("tiny_turn_radius", lambda m: set_path(m, ["vehicle", "min_turn_radius_m"], 1e-300), "/gps"),
    ("huge_speed", lambda m: set_path(m, ["vehicle", "survey_speed_mps"], 1e300), None),  # valid: times round to 0
    ("zero_turn_radius", lambda m: set_path(m, ["vehicle", "min_turn_radius_m"], 0), "/vehicle/min_turn_radius_m"),
    ("huge_turn_radius", lambda m: set_path(m, ["vehicle", "min_turn_radius_m"], 1e300), "/vehicle/min_turn_radius_m"),
    ("pitch_90", lambda m: set_path(m, ["vehicle", "max_pitch_deg"], 90), "/vehicle/max_pitch_deg"),
    ("pitch_zero", lambda m: set_path(m, ["vehicle", "max_pitch_deg"], 0), "/vehicle/max_pitch_deg"),
    ("pitch_tiny", lambda m: set_path(m, ["vehicle", "max_pitch_deg"], 1e-300), "/gps"),
    ("nan_literal", "NAN_TEXT", "not valid JSON"),
    ("infinity_literal", "INF_TEXT", "not valid JSON"),
    ("overflow_number", "OVERFLOW_TEXT", "not valid JSON"),
    ("missing_area", lambda m: set_path(m, ["area"], DELETE), "/area"),
    ("missing_polygon", lambda m: set_path(m, ["area", "polygon"], DELETE), "/area/polygon"),
    ("missing_depth", lambda m: set_path(m, ["area", "depth_m"], DELETE), "/area/depth_m"),
    ("missing_start", lambda m: set_path(m, ["start"], DELETE), "/start"),
    ("missing_position", lambda m: set_path(m, ["start", "position"], DELETE), "/start/position"),
    ("missing_vehicle", lambda m: set_path(m, ["vehicle"], DELETE), "/vehicle"),
    ("missing_sonar_range", lambda m: set_path(m, ["sonar", "range_per_side_m"], DELETE), "/sonar"),
    ("missing_growth", lambda m: set_path(m, ["navigation", "growth_straight_per_m"], DELETE), "/navigation/growth_straight_per_m"),
    ("gps_allowed_string", lambda m: set_path(m, ["gps", "allowed"], "yes"), "/gps/allowed"),
    ("decimals_fraction", lambda m: set_path(m, ["generator"], {"decimals": 2.5}), "/generator/decimals"),
    ("decimals_seven", lambda m: set_path(m, ["generator"], {"decimals": 7}), "/generator/decimals"),
    ("decimals_huge", lambda m: set_path(m, ["generator"], {"decimals": 1e20}), "/generator/decimals"),
    ("nearest_zero", lambda m: set_path(m, ["generator"], {"nearest_connections": 0}), "/generator/nearest_connections"),
    ("nearest_huge", lambda m: set_path(m, ["generator"], {"nearest_connections": 4e9}), "/generator/nearest_connections"),
    ("threshold_zero", lambda m: set_path(m, ["generator"], {"distance_threshold_m": 0}), "/generator/distance_threshold_m"),
    ("cluster_angle_200", lambda m: set_path(m, ["generator"], {"cluster_max_angle_deg": 200}), "/generator/cluster_max_angle_deg"),
    ("legs_along_bad", lambda m: set_path(m, ["generator"], {"legs_along": "diagonal"}), "/generator/legs_along"),
    ("unknown_key", lambda m: set_path(m, ["vehicle", "max_speed_mps"], 2), "/vehicle/max_speed_mps"),
    ("unknown_top_key", lambda m: set_path(m, ["areas"], []), "/areas"),
    ("bad_coordinates", lambda m: set_path(m, ["coordinates"], "utm"), "/coordinates"),
    ("lat_95", lambda m: (set_path(m, ["coordinates"], "wgs84"), set_path(m, ["area", "polygon"], [[10, 95], [10.01, 95], [10.01, 95.01]])), "/area/polygon/0"),
    ("lon_200", lambda m: (set_path(m, ["coordinates"], "wgs84"), set_path(m, ["area", "polygon"], [[200, 10], [200.01, 10], [200.01, 10.01]])), "/area/polygon/0"),
    ("origin_lat_90", lambda m: set_path(m, ["origin"], {"lat_deg": 90, "lon_deg": 0}), "/origin/lat_deg"),
    ("local_1e9", lambda m: set_path(m, ["area", "polygon"], [[0, 0], [1e9, 0], [1e9, 1e9], [0, 1e9]]), "/area/polygon/1"),
    ("zero_bit_rate", lambda m: m["communication_areas"][0].update(bit_rate_bytes_per_s=0), "/communication_areas/0/bit_rate_bytes_per_s"),
    ("negative_bit_rate", lambda m: m["communication_areas"][0].update(bit_rate_bytes_per_s=-5), "/communication_areas/0/bit_rate_bytes_per_s"),
    ("comm_name_r1", lambda m: m["communication_areas"][0].update(name="r1"), "/communication_areas/0/name"),
    ("comm_name_start", lambda m: m["communication_areas"][0].update(name="start"), "/communication_areas/0/name"),
    ("comm_name_duplicate", lambda m: m["communication_areas"].append(dict(m["communication_areas"][0])), "/communication_areas/1/name"),
    ("comm_polygon_bowtie", lambda m: m["communication_areas"][0].update(polygon=[[380, 120], [470, 230], [470, 120], [380, 230]]), "/communication_areas/0/polygon"),
    ("comm_polygon_empty", lambda m: m["communication_areas"][0].update(polygon=[]), "/communication_areas/0/polygon"),
    ("threshold_below_per_leg", lambda m: m["data"].update(threshold_bytes=20), "/data/threshold_bytes"),
    ("threshold_equal_per_leg", lambda m: m["data"].update(threshold_bytes=31.08), "/data/threshold_bytes"),
    ("data_without_handover", lambda m: (m.pop("communication_areas"), m["gps"].update(allowed=False)), "/data/per_leg_bytes"),
    ("negative_per_leg", lambda m: m["data"].update(per_leg_bytes=-1), "/data/per_leg_bytes"),
    ("start_uncertainty_above_swath", lambda m: set_path(m, ["start", "uncertainty_m"], 120), "/sonar"),
    ("negative_uncertainty", lambda m: set_path(m, ["start", "uncertainty_m"], -1), "/start/uncertainty_m"),
    ("growth_huge", lambda m: set_path(m, ["navigation", "growth_straight_per_m"], 1e6), "/sonar"),
    ("growth_negative", lambda m: set_path(m, ["navigation", "growth_straight_per_m"], -0.01), "/navigation/growth_straight_per_m"),
    ("sonar_wider_than_area", lambda m: set_path(m, ["sonar", "range_per_side_m"], 400), "/area/polygon"),
    ("sonar_zero", lambda m: set_path(m, ["sonar", "range_per_side_m"], 0), "/sonar/range_per_side_m"),
    ("sonar_both", lambda m: m["sonar"].update(pod_curve=[{"range_m": 0, "probability": 1}, {"range_m": 10, "probability": 0}], pod_threshold=0.5), "/sonar"),
    ("pod_decreasing", lambda m: set_path(m, ["sonar"], {"pod_curve": [{"range_m": 50, "probability": 1}, {"range_m": 10, "probability": 0}], "pod_threshold": 0.5}), "/sonar/pod_curve/1/range_m"),
    ("pod_probability_2", lambda m: set_path(m, ["sonar"], {"pod_curve": [{"range_m": 0, "probability": 2}, {"range_m": 10, "probability": 0}], "pod_threshold": 0.5}), "/sonar/pod_curve/0/probability"),
    ("pod_never_reached", lambda m: set_path(m, ["sonar"], {"pod_curve": [{"range_m": 0, "probability": 0.2}, {"range_m": 10, "probability": 0}], "pod_threshold": 0.5}), "/sonar/pod_curve"),
    ("gps_fix_above_swath", lambda m: m["gps"].update(fix_uncertainty_m=100), "/gps/fix_uncertainty_m"),
    ("contact_missing_position", lambda m: set_path(m, ["contacts"], [{"uncertainty_m": 1, "heading_deg": 0}]), "/contacts/0/position"),
    ("contacts_object", lambda m: set_path(m, ["contacts"], {"position": [0, 0]}), "/contacts"),
    ("contact_nan_heading", lambda m: set_path(m, ["contacts"], [{"position": [0, -50], "uncertainty_m": 1, "heading_deg": None}]), "/contacts/0/heading_deg"),
    ("contact_negative_uncertainty", lambda m: set_path(m, ["contacts"], [{"position": [0, -50], "uncertainty_m": -1, "heading_deg": 0}]), "/contacts/0/uncertainty_m"),
    ("heading_bool", lambda m: set_path(m, ["start", "heading_deg"], True), "/start/heading_deg"),
    ("name_number", lambda m: set_path(m, ["name"], 5), "/name"),
    ("top_array", "TOP_ARRAY", "expected"),
    ("empty_file", "EMPTY", "not valid JSON"),
    ("truncated", "TRUNCATED", "not valid JSON"),
    ("not_json", "GARBAGE", "not valid JSON"),
    ("deep_nesting", "DEEP", "not valid JSON"),
    ("null_area", lambda m: set_path(m, ["area"], None), "/area"),
    ("huge_heading", lambda m: set_path(m, ["start", "heading_deg"], 1e300), None),  # valid: a heading modulo 360
    ("tiny_transit_speed", lambda m: set_path(m, ["vehicle", "transit_speed_mps"], 0.004), "/vehicle/transit_speed_mps"),
    ("speed_rounds_to_zero", lambda m: (set_path(m, ["vehicle", "survey_speed_mps"], 0.4), set_path(m, ["generator"], {"decimals": 0})), "/vehicle/survey_speed_mps"),
    ("bit_rate_rounds_to_zero", lambda m: m["communication_areas"][0].update(bit_rate_bytes_per_s=0.001), "/communication_areas/0/bit_rate_bytes_per_s"),
    ("threshold_rounds_to_per_leg", lambda m: (m["data"].update(per_leg_bytes=0.5, threshold_bytes=0.505), set_path(m, ["generator"], {"decimals": 0})), "/data/threshold_bytes"),
    ("helix_turns_absurd", lambda m: set_path(m, ["vehicle", "max_pitch_deg"], 1e-6), "/gps"),
    ("depth_1e9", lambda m: set_path(m, ["area", "depth_m"], 1e9), "/area/depth_m"),
]


def malformed_mission(rng, index):
    label, build, expected = MALFORMED[index % len(MALFORMED)]
    m = comm_mission() if "comm" in label or "bit_rate" in label or ("threshold_" in label and label != "threshold_zero") \
        or "per_leg" in label or "data_" in label else base_mission()
    if isinstance(build, str):
        text = json.dumps(m)
        text = {"NAN_TEXT": text.replace('"depth_m": 40', '"depth_m": NaN'),
                "INF_TEXT": text.replace('"depth_m": 40', '"depth_m": Infinity'),
                "OVERFLOW_TEXT": text.replace('"depth_m": 40', '"depth_m": 1e400'),
                "TOP_ARRAY": "[" + text + "]", "EMPTY": "", "TRUNCATED": text[: len(text) // 2],
                "GARBAGE": "area: polygon", "DEEP": "[" * 100000}[build]
        return label, text, expected
    build(m)
    return label, json.dumps(m, indent=1), expected


# ----------------------------------------------------------------------------------------------------------- running
def run(cmd, timeout):
    t = time.time()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, errors="replace")
        return p.returncode, p.stdout, p.stderr, time.time() - t
    except subprocess.TimeoutExpired as e:
        return "timeout", "", "", time.time() - t


def json_problems(value, path=""):
    """NaN, infinity, null numbers and negative times anywhere in a JSON value."""
    out = []
    if isinstance(value, dict):
        for k, v in value.items():
            if v is None and k not in ("better_cost", "total_operation_time_s"):
                out.append(f"{path}/{k} is null")
            elif isinstance(v, float) and not math.isfinite(v):
                out.append(f"{path}/{k} = {v}")
            elif isinstance(v, (int, float)) and not isinstance(v, bool) and v < 0 and \
                    (k.endswith("_s") or "time" in k or k.endswith("_m") or "coverage" in k):
                out.append(f"{path}/{k} = {v} < 0")
            else:
                out.extend(json_problems(v, f"{path}/{k}"))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            out.extend(json_problems(v, f"{path}/{i}"))
    return out


def sanitizer(stderr):
    return any(s in stderr for s in ("AddressSanitizer", "runtime error:", "LeakSanitizer", "UndefinedBehaviorSanitizer"))


def classify_exit(code, out, err, wall, limit, path, what):
    if code == "timeout":
        return "BUG-hang", f"{what}: no answer after {wall:.1f} s"
    if sanitizer(err):
        return "BUG-sanitizer", f"{what}: " + err[:400]
    if code < 0:
        return "BUG-signal", f"{what}: signal {-code}: {err[-400:]}"
    if code not in (0, 1, 2):
        return "BUG-exit%d" % code, f"{what}: {err[-400:]}"
    if limit and wall > limit * 1.5 + 2:
        return "BUG-slow", f"{what}: {wall:.1f} s at a {limit} s limit"
    if code == 2 and (path not in err or not err.strip()):
        return "BUG-message", f"{what}: exit 2 without the file name: {err[:300]}"
    return None, None


def check_mission(binary, path, outdir, limit, simulate, valid):
    """Returns (outcome, detail)."""
    os.makedirs(outdir, exist_ok=True)
    code, out, err, wall = run([binary, "generate", path, "-o", os.path.join(outdir, "gen"), "--json"], 60)
    bug, detail = classify_exit(code, out, err, wall, None, path, "generate")
    if bug:
        return bug, detail
    if code == 2:
        return ("infeasible-generate" if valid else "rejected"), err.strip().splitlines()[-1][:300]
    if code == 1:
        # generate's own check proved the problem unsolvable (issue 21; e.g. generator.deadlock_free true, i.e.
        # has_survey, with data to hand over): a "no" with the reason, which must name the mission file.
        if path not in err:
            return "BUG-message", f"generate: exit 1 without the file name: {err[:300]}"
        return "unsolvable-generate", err.strip().splitlines()[-1][:300]
    if code != 0:
        return "BUG-generate-exit%d" % code, err[:300]
    if not valid:
        return "accepted", "generate accepted it"
    code, out, err, wall = run([binary, "plan", path, "--time-limit", str(limit), "--json", "-o",
                                os.path.join(outdir, "plan")], limit * 10 + 30)
    bug, detail = classify_exit(code, out, err, wall, limit, path, "plan")
    if bug:
        return bug, detail
    if code == 2:
        return "BUG-plan-exit2-after-generate-ok", err.strip()[:300]
    try:
        summary = json.loads(out)
    except ValueError:
        return "BUG-plan-json", f"plan --json printed no JSON: {out[:200]} {err[:200]}"
    problems = json_problems(summary)
    if code == 1:
        if problems:
            return "BUG-plan-json-values", "; ".join(problems[:5])
        reason = summary.get("status", "?") + ": " + str(summary.get("explanation", err.strip()[:200]))
        if summary.get("status") == "timeout" or "time limit" in reason:
            return "infeasible-plan-timeout", reason[:300]
        # Plausible when the mission's own generator limits (k nearest, distance threshold, no deadlock fix) make
        # the connection graph too sparse: the same mission with the default generator parameters then plans.
        with open(path) as f:
            m = json.load(f)
        if "generator" in m and set(m["generator"]) - {"legs_along", "decimals"}:
            m["generator"] = {k: v for k, v in m["generator"].items() if k in ("legs_along", "decimals")}
            relaxed = path[:-5] + ".relaxed.json"
            with open(relaxed, "w") as f:
                json.dump(m, f)
            c2, o2, e2, _ = run([binary, "plan", relaxed, "--time-limit", str(limit), "--json", "-o",
                                 os.path.join(outdir, "relaxed")], limit * 10 + 30)
            if c2 == 0:
                return "infeasible-plan-generator-limits", reason[:300]
        return "infeasible-plan", reason[:300]
    # exit 0: the certificate must say valid and covered
    try:
        cert = json.load(open(os.path.join(outdir, "plan", "certificate.json")))
    except (OSError, ValueError) as e:
        return "BUG-certificate", str(e)
    problems += ["certificate" + p for p in json_problems(cert)]
    if not summary.get("valid") or not summary.get("certified"):
        problems.append(f"summary valid={summary.get('valid')} certified={summary.get('certified')}")
    if not cert.get("final_problem", {}).get("valid"):
        problems.append("certificate final_problem.valid false")
    if not cert.get("coverage", {}).get("covered"):
        problems.append(f"coverage not covered: {cert.get('coverage')}")
    if summary.get("operation_time_s", 0) <= 0:
        problems.append(f"operation_time_s {summary.get('operation_time_s')}")
    if problems:
        return "BUG-inconsistent", "; ".join(problems[:6])
    if simulate:
        code, out, err, wall = run([binary, "simulate", path, "--runs", "5", "--json", "--threads", "1",
                                    "--planning-time", str(limit), "--time-limit", str(SIM_LIMIT)], SIM_LIMIT * 2 + 30)
        bug, detail = classify_exit(code, out, err, wall, None, path, "simulate")
        if bug:
            return bug, detail
        try:
            report = json.loads(out)
        except ValueError:
            return "BUG-simulate-exit%d-json" % code, (out[:200] + err[:200])
        if code == 1 and report.get("stopped_by") in ("memory", "timeout") and not json_problems(report):
            return "ok-sim-limited", f"simulate stopped by {report['stopped_by']} after {report.get('runs_completed')} runs " \
                                     f"(operation time {summary['operation_time_s']:.3g} s)"
        if code != 0:
            return "BUG-simulate-exit%d" % code, err.strip()[:300]
        problems = json_problems(report)
        for name, p in report.get("paths", {}).items():
            for k in ("coverage_mean", "coverage_min"):
                if not (0 <= p.get(k, -1) <= 100.0000001):
                    problems.append(f"{name}/{k} = {p.get(k)}")
        if report.get("runs_completed") != 5 and report.get("stopped_by") != "timeout":
            problems.append(f"runs_completed {report.get('runs_completed')}")
        if problems:
            return "BUG-simulate-report", "; ".join(problems[:6])
        planned = report["paths"].get("planned", {})
        if report.get("runs_completed") != 5:
            return "ok-sim-timeout", f"op {summary['operation_time_s']:.1f} s, {report.get('runs_completed')} runs in {SIM_LIMIT} s"
        return "ok-simulated", f"op {summary['operation_time_s']:.1f} s, sim coverage mean {planned.get('coverage_mean', 0):.2f} %"
    return "ok", f"op {summary['operation_time_s']:.1f} s, {summary.get('legs')} legs, {summary.get('iterations')} it"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--count", type=int, default=100, help="valid missions (and as many malformed)")
    ap.add_argument("--malformed", type=int, default=None, help="malformed missions (default: every kind once)")
    ap.add_argument("--out", default="/tmp/random_missions")
    ap.add_argument("--run", metavar="BINARY", help="run the missions through this auvplan binary")
    ap.add_argument("--time-limit", type=float, default=4.0)
    ap.add_argument("--simulate-every", type=int, default=5, help="simulate every k-th planned valid mission (0: none)")
    ap.add_argument("--only", choices=["valid", "malformed"], default=None)
    args = ap.parse_args()
    rng = random.Random(args.seed)
    files = []
    os.makedirs(os.path.join(args.out, "valid"), exist_ok=True)
    os.makedirs(os.path.join(args.out, "malformed"), exist_ok=True)
    if args.only != "malformed":
        for i in range(args.count):
            m, tags = valid_mission(rng, i)
            p = os.path.join(args.out, "valid", f"{i:04d}.json")
            with open(p, "w") as f:
                json.dump(m, f, indent=1)
            files.append((p, True, ",".join(tags), None))
    if args.only != "valid":
        n = len(MALFORMED) if args.malformed is None else args.malformed
        for i in range(n):
            label, text, expected = malformed_mission(rng, i)
            p = os.path.join(args.out, "malformed", f"{i:04d}-{label}.json")
            with open(p, "w") as f:
                f.write(text)
            files.append((p, False, label, expected))
    print(f"wrote {len(files)} missions to {args.out}", file=sys.stderr)
    if not args.run:
        return 0
    counts = {}
    results = []
    planned = 0
    for p, valid, tags, expected in files:
        if p.endswith(".relaxed.json"):
            continue
        sim = False
        outdir = p[:-5] + ".out"
        outcome, detail = check_mission(args.run, p, outdir, args.time_limit, False, valid)
        if valid and outcome == "ok" and args.simulate_every:
            planned += 1
            if planned % args.simulate_every == 1 or args.simulate_every == 1:
                outcome, detail = check_mission(args.run, p, outdir, args.time_limit, True, valid)
                sim = True
        if not valid and expected is None:  # a value that looks extreme but is valid: it must plan
            outcome, detail = check_mission(args.run, p, outdir, args.time_limit, False, True)
            outcome = "accepted-" + outcome
        elif not valid and outcome == "rejected" and expected not in detail:
            outcome = "BUG-message-pointer"
            detail = f"expected '{expected}' in: {detail}"
        if not valid and outcome == "accepted":
            outcome = "BUG-accepted-malformed"
        key = ("valid" if valid else "malformed", outcome)
        counts[key] = counts.get(key, 0) + 1
        results.append({"file": p, "valid": valid, "tags": tags, "outcome": outcome, "detail": detail, "simulated": sim})
        print(f"{outcome:34s} {os.path.basename(p):40s} {tags[:60]:60s} {detail}", flush=True)
    with open(os.path.join(args.out, "results.json"), "w") as f:
        json.dump(results, f, indent=1)
    print("\ncounts:")
    for (kind, outcome), n in sorted(counts.items()):
        print(f"  {kind:10s} {outcome:34s} {n}")
    return 1 if any(o.startswith("BUG") for _, o in counts) else 0


if __name__ == "__main__":
    sys.exit(main())
