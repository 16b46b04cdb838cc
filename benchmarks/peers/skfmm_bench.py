#!/usr/bin/env python3
"""Run the `empty` and `sine` scenarios through scikit-fmm and print rows in
`eikon bench`'s JSON-lines format (solver "scikit-fmm"), so both land in one table.

    /usr/bin/python3 benchmarks/peers/skfmm_bench.py --dims 2 --sizes 1024,2048 --reps 3 >> results.jsonl

Needs Debian's python3-scikit-fmm (run with /usr/bin/python3). The source is
the zero level set of phi = 1 with phi = -1 at the central cell, the usual
way to give scikit-fmm a point; that set lies about half a cell around the
cell, so max_err/mean_err are left null (not comparable), and only the
times are. Speeds follow eikon's scenario definitions.
"""
import argparse
import json
import platform
import statistics
import sys
import time

try:
    import numpy as np
    import skfmm
except ImportError as e:  # a clear line, not a traceback
    sys.exit(f"skfmm_bench.py: {e}; install Debian's python3-scikit-fmm and run with /usr/bin/python3")


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor()


def speed_field(scenario, shape):
    if scenario == "empty":
        return None
    grids = np.meshgrid(*[np.arange(n) for n in shape], indexing="ij")
    p = 0.5 * np.ones(shape)
    for g, n in zip(grids, shape):
        p = p * np.sin(2 * np.pi * g / n)
    return 1.0 + p


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenario", default="empty,sine")
    ap.add_argument("--dims", type=int, default=2)
    ap.add_argument("--sizes", default="256,512,1024")
    ap.add_argument("--reps", type=int, default=3)
    args = ap.parse_args()
    for scenario in args.scenario.split(","):
        if scenario not in ("empty", "sine"):
            sys.exit(f"skfmm_bench.py: scenario '{scenario}' is not available here (empty, sine)")
        for size in map(int, args.sizes.split(",")):
            shape = (size,) * args.dims
            phi = np.ones(shape)
            phi[(size // 2,) * args.dims] = -1.0
            speed = speed_field(scenario, shape)
            seconds = []
            for _ in range(args.reps):
                t0 = time.perf_counter()
                if speed is None:
                    skfmm.distance(phi)
                else:
                    skfmm.travel_time(phi, speed)
                seconds.append(time.perf_counter() - t0)
            row = {"scenario": scenario, "solver": "scikit-fmm", "dims": args.dims, "grid": list(shape),
                   "size": size, "cells": int(np.prod(shape)), "threads": 1, "threads_requested": 1,
                   "reps": args.reps, "seconds": statistics.median(seconds), "seconds_min": min(seconds),
                   "seconds_max": max(seconds), "status": "converged", "max_err": None, "mean_err": None,
                   "reference": "none", "peak_bytes": None, "cpu": cpu_model(), "cores": None,
                   "compiler": f"scikit-fmm {getattr(skfmm, '__version__', '?')}, numpy {np.__version__}",
                   "revision": None}
            print(json.dumps(row), flush=True)
            print(f"scikit-fmm {scenario} {args.dims}D {size}: {row['seconds']:.4f} s", file=sys.stderr)


if __name__ == "__main__":
    main()
