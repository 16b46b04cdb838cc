"""eikon.skfmm.distance against scikit-fmm's distance, same run, same inputs.

    PYTHONPATH=build/python /usr/bin/python3 benchmarks/python/skfmm_bench.py [--quick] [--json FILE]

Each grid holds a circle (2-D) or sphere (3-D) of radius 0.5 on [-1, 1]^N.
Every configuration of a grid is timed once per round, the rounds
interleaved, so that the shared, noisy machine slows all of them alike; the
table gives medians and the same-run ratio skfmm / eikon. "prep" is the
share of eikon.skfmm's time spent outside eikon.solve (its NumPy pre- and
post-processing). Full run: about 5 minutes on 2 cores; --quick: under a
minute.
"""

import argparse
import json
import os
import platform
import statistics
import sys
import time

import numpy as np

import eikon
import eikon.skfmm as ek

try:
    import skfmm
except ImportError:  # a benchmark against scikit-fmm needs it
    sys.exit("skfmm_bench: scikit-fmm is not installed (apt-get install python3-scikit-fmm)")

# (label, cells per axis, dims, rounds); the large grids get fewer rounds to fit the time.
FULL = [("1024^2", 1024, 2, 5), ("4096^2", 4096, 2, 3), ("256^3", 256, 3, 2)]
QUICK = [("512^2", 512, 2, 3), ("1024^2", 1024, 2, 3), ("128^3", 128, 3, 3)]

# (order, eikon solver); order 2 is scikit-fmm's default and only fmm offers it.
CONFIGS = [(1, "fmm"), (1, "lsm"), (2, "fmm")]


def ball(n, dims):
    """phi = |x| - 0.5 on n^dims cells of [-1, 1]^dims, and the cell width."""
    x = np.linspace(-1.0, 1.0, n)
    axes = np.meshgrid(*[x] * dims, indexing="ij", sparse=True)
    return np.sqrt(sum(a * a for a in axes)) - 0.5, float(x[1] - x[0])


class SolveClock:
    """Wraps eikon.skfmm's eikon.solve to add up the seconds spent inside it."""

    def __init__(self):
        self.seconds = 0.0
        self._solve = ek.solve

    def __call__(self, *args, **kwargs):
        start = time.perf_counter()
        try:
            return self._solve(*args, **kwargs)
        finally:
            self.seconds += time.perf_counter() - start


def timed(fn):
    """Wall seconds of one call of fn."""
    start = time.perf_counter()
    fn()
    return time.perf_counter() - start


def bench_grid(label, n, dims, rounds, threads):
    """Time every configuration on one grid; a list of result rows."""
    phi, h = ball(n, dims)
    clock = SolveClock()
    ek.solve = clock
    samples = {key: [] for key in CONFIGS}
    prep = {key: [] for key in CONFIGS}
    reference = {order: [] for order in {o for o, _ in CONFIGS}}
    try:
        for _ in range(rounds):
            for order in reference:
                reference[order].append(timed(lambda: skfmm.distance(phi, dx=h, order=order)))
            for order, solver in CONFIGS:
                clock.seconds = 0.0
                total = timed(lambda: ek.distance(phi, dx=h, order=order, solver=solver, threads=threads))
                samples[(order, solver)].append(total)
                prep[(order, solver)].append((total - clock.seconds) / total)
    finally:
        ek.solve = clock._solve
    rows = []
    for order, solver in CONFIGS:
        ours = statistics.median(samples[(order, solver)])
        theirs = statistics.median(reference[order])
        rows.append({"grid": label, "cells": phi.size, "order": order, "solver": solver, "threads": threads,
                     "eikon_s": ours, "skfmm_s": theirs, "ratio": theirs / ours,
                     "prep_share": statistics.median(prep[(order, solver)]), "rounds": rounds})
    return rows


def print_row(row):
    print(f"{row['grid']:>8} {row['order']:>5} {row['solver']:>6} {row['eikon_s']:>9.3f} {row['skfmm_s']:>9.3f}"
          f" {row['ratio']:>7.1f}x {100 * row['prep_share']:>5.0f}%", flush=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="smaller grids, for a check in under a minute")
    parser.add_argument("--threads", type=int, default=2, help="threads for the parallel solvers (default 2)")
    parser.add_argument("--json", metavar="FILE", help="also write one JSON line per result row to FILE")
    args = parser.parse_args()

    print(f"eikon {eikon.__version__}, scikit-fmm {skfmm.__version__}, numpy {np.__version__}, "
          f"{platform.machine()}, {os.cpu_count()} cores; medians of interleaved rounds")
    print(f"{'grid':>8} {'order':>5} {'solver':>6} {'eikon s':>9} {'skfmm s':>9} {'ratio':>8} {'prep':>6}")
    start = time.perf_counter()
    rows = []
    for label, n, dims, rounds in (QUICK if args.quick else FULL):
        for row in bench_grid(label, n, dims, rounds, args.threads):
            print_row(row)
            rows.append(row)
    print(f"total {time.perf_counter() - start:.0f} s")
    if args.json:
        with open(args.json, "w") as out:
            for row in rows:
                out.write(json.dumps(row) + "\n")


if __name__ == "__main__":
    main()
