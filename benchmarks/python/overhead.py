#!/usr/bin/env python3
"""What eikon.solve costs over the C++ call, and two Python threads against one.

    PYTHONPATH=build/python /usr/bin/python3 benchmarks/python/overhead.py [--build build] [--quick]

1. eikon.solve against solvers::solve in C++ (build/benchmarks/solve_call: the
   arrival allocated and filled, the scratch made, the solve) on the same
   random speed field, 1024^2 and 256^3, fmm. Rounds alternate C++ and Python
   on the noisy shared machine; the table gives the median of the per-round
   ratios of medians, and the Python wall time less the solver's own
   report["seconds"] (what the binding itself adds).
2. Two Python threads, each solving its own 1024^2 field with its own Solver,
   against the same two solves one after the other: the wall-time ratio
   (2 cores: ideally 0.5), and the fields compared bitwise with the serial ones.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import threading
import time

import numpy as np

import eikon


def speed_field(shape, seed):
    return np.random.default_rng(seed).uniform(0.5, 2.0, size=shape)


def cpp_times(binary, path, source, solver, reps, threads):
    out = subprocess.run([binary, path, ",".join(map(str, source)), solver, str(reps), str(threads)],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)["seconds"]


def python_times(f, source, solver, reps, threads):
    walls, inner = [], []
    for _ in range(reps):
        start = time.perf_counter()
        _, report = eikon.solve(f, source, solver=solver, threads=threads)
        walls.append(time.perf_counter() - start)
        inner.append(report["seconds"])
    return walls, inner


def overhead(binary, shape, solver, rounds, reps, threads):
    f = speed_field(shape, seed=7)
    source = tuple(n // 2 for n in shape)
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "speed.npy")
        np.save(path, f)
        ratios, cpp_all, py_all, binding = [], [], [], []
        for _ in range(rounds):
            cpp = cpp_times(binary, path, source, solver, reps, threads)
            walls, inner = python_times(f, source, solver, reps, threads)
            ratios.append(statistics.median(walls) / statistics.median(cpp))
            cpp_all += cpp
            py_all += walls
            binding += [w - s for w, s in zip(walls, inner)]
    return {"grid": "x".join(map(str, shape)), "solver": solver, "cpp_s": statistics.median(cpp_all),
            "python_s": statistics.median(py_all), "ratio": statistics.median(ratios),
            "binding_s": statistics.median(binding)}


def two_threads(shape, rounds):
    fields = [speed_field(shape, seed=s) for s in (1, 2)]
    source = tuple(n // 2 for n in shape)
    solvers_ = [eikon.Solver("fmm"), eikon.Solver("fmm")]
    serial_fields = [s.solve(f, source)[0] for s, f in zip(solvers_, fields)]
    ratios = []
    for _ in range(rounds):
        start = time.perf_counter()
        for s, f in zip(solvers_, fields):
            s.solve(f, source)
        serial = time.perf_counter() - start
        results = [None, None]

        def work(k):
            results[k] = solvers_[k].solve(fields[k], source)[0]

        threads = [threading.Thread(target=work, args=(k,)) for k in (0, 1)]
        start = time.perf_counter()
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        parallel = time.perf_counter() - start
        for a, b in zip(serial_fields, results):
            assert np.array_equal(a, b), "a concurrent solve gave a different field"
        ratios.append(parallel / serial)
    return statistics.median(ratios)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default="build", help="the build directory (holds benchmarks/solve_call)")
    parser.add_argument("--quick", action="store_true", help="fewer rounds")
    args = parser.parse_args()
    binary = os.path.join(args.build, "benchmarks", "solve_call")
    if not os.path.exists(binary):
        sys.exit(f"{binary} not found: build the target solve_call")
    rounds, reps = (3, 3) if args.quick else (7, 5)
    print(f"eikon {eikon.__version__}, {os.cpu_count()} cores, {rounds} rounds of {reps} solves each way")
    print(f"{'grid':>12} {'solver':>6} {'C++ s':>9} {'Python s':>9} {'ratio':>7} {'binding ms':>11}")
    for shape in [(1024, 1024), (256, 256, 256)]:
        r = overhead(binary, shape, "fmm", rounds, reps, 1)
        print(f"{r['grid']:>12} {r['solver']:>6} {r['cpp_s']:9.4f} {r['python_s']:9.4f} {r['ratio']:7.3f} "
              f"{1e3 * r['binding_s']:11.3f}")
    ratio = two_threads((1024, 1024), rounds)
    print(f"two Python threads, two 1024x1024 fmm solves: wall {ratio:.3f} of the serial pair (bitwise the same fields)")


if __name__ == "__main__":
    main()
