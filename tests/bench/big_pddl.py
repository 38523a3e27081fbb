#!/usr/bin/env python3
"""Large PDDL problems for the IPC 2023 numeric domains zenotravel and block-grouping (the domain files are in
/work/shared/benchmarks/ipc2023-numeric/<domain>/domain.pddl), for measuring how `auvplan solve --time-limit` holds
on tasks of a million ground actions and more (docs/benchmarks.md, "solve --time-limit on large tasks").

  big_pddl.py zenotravel PLANES CITIES PERSONS SEED > problem.pddl
      ground actions: 2 * PLANES * CITIES * (CITIES - 1) flights + 2 * PERSONS * PLANES * CITIES board / debark
      + PLANES refuel (+ 1 per step: total-time)
  big_pddl.py block-grouping BLOCKS SIZE SEED > problem.pddl
      ground actions: 4 * BLOCKS moves + 4 * BLOCKS * (BLOCKS - 1) / 2 goal actions (one per alternative of each
      pair's "not on the same cell" disjunction)

Same arguments, same file (random.Random(SEED)).
"""
import random
import sys


def zenotravel(planes, cities, persons, seed):
    rng = random.Random(seed)
    out = [f"(define (problem big-zeno-{planes}-{cities}-{persons})", "(:domain zenotravel)", "(:objects"]
    out += [f"\tplane{i} - aircraft" for i in range(1, planes + 1)]
    out += [f"\tperson{i} - person" for i in range(1, persons + 1)]
    out += [f"\tcity{i} - city" for i in range(cities)]
    out += ["\t)", "(:init"]
    for i in range(1, planes + 1):
        cap = rng.randint(300, 700)
        out += [f"\t(located plane{i} city{rng.randrange(cities)})", f"\t(= (capacity plane{i}) {cap})",
                f"\t(= (fuel plane{i}) {rng.randint(10, cap)})", f"\t(= (slow-burn plane{i}) {rng.randint(1, 5)})",
                f"\t(= (fast-burn plane{i}) {rng.randint(6, 15)})", f"\t(= (onboard plane{i}) 0)",
                f"\t(= (zoom-limit plane{i}) {rng.randint(1, 10)})"]
    out += [f"\t(located person{i} city{rng.randrange(cities)})" for i in range(1, persons + 1)]
    for a in range(cities):
        for b in range(cities):
            if a != b:
                out.append(f"\t(= (distance city{a} city{b}) {rng.randint(10, 40)})")
    out += ["\t(= (total-fuel-used) 0)", ")", "(:goal (and"]
    out += [f"\t(located person{i} city{rng.randrange(cities)})" for i in range(1, persons + 1)]
    out += ["\t))", "(:metric minimize (+ (* 3 (total-time))  (* 4 (total-fuel-used))))", ")"]
    return "\n".join(out) + "\n"


def block_grouping(blocks, size, seed):
    rng = random.Random(seed)
    names = [f"b{i}" for i in range(1, blocks + 1)]
    out = [f"(define (problem big-blocks-{blocks}-{size})", "  (:domain mt-block-grouping)", "  (:objects",
           "    " + " ".join(names) + " - block", "  )", "  (:init"]
    for b in names:
        out += [f"    (= (x {b}) {rng.randint(1, size)})", f"    (= (y {b}) {rng.randint(1, size)})"]
    out += [f"    (= (max_x) {size})", "    (= (min_x) 1)", f"    (= (max_y) {size})", "    (= (min_y) 1)", "  )",
            "  (:goal (and"]
    for i in range(blocks):
        for j in range(i + 1, blocks):
            a, b = names[i], names[j]
            out.append(f"    (or (not (= (x {a}) (x {b}))) (not (= (y {a}) (y {b}))))")
    out += ["  ))", ")"]
    return "\n".join(out) + "\n"


def main(argv):
    if len(argv) == 6 and argv[1] == "zenotravel":
        sys.stdout.write(zenotravel(*map(int, argv[2:])))
    elif len(argv) == 5 and argv[1] == "block-grouping":
        sys.stdout.write(block_grouping(*map(int, argv[2:])))
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv)
