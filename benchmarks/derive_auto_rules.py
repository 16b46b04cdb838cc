#!/usr/bin/env python3
"""Derive the thresholds of the `auto` solver (solvers/src/auto_choice.cpp) from
`eikon bench` rows, and check `auto` against the fastest solver of each row.

    benchmarks/derive_auto_rules.py ROWS.jsonl [ROWS.jsonl ...] [--markdown OUT.md]

The rows come from benchmarks/run_auto.sh (every scenario in 2-D to 4-D, two
sizes each, 1 and 2 threads, every solver and `auto` in one run). Each file is
one run; a row group is one problem (dimension, scenario, size) at one thread
count in one run, so that several runs of a problem whose winner changes
from run to run all count: the thresholds minimise the worst ratio over every
run given.

For isotropic problems without stop conditions the rule of auto_choice.cpp
is, in order: a queue if roughness > roughSweeps; lsm in 2-D and 3-D; in 4-D,
for a uniform speed from one source fim below fimUniformBelow cells and lsm
from it, or with obstacles fim from fimObstaclesFrom cells; ufmm for any
other problem with obstacles; else a queue; a queue is pufmm from
parallelQueueCells[dims] cells, ufmm below. choose() below is that rule. Its thresholds do not depend
on the thread count (auto gives the same bits with any): they are fitted to
the rows of the machine's threads (--threads, default 2, the project's 2-core
machine); the rows of other thread counts are shown beside. Of the cut points
between the measured values, the thresholds whose choices are worst off
against each row's fastest solver by the least are taken (ties: the smaller
mean ratio).
Rows of `auto` give its choice (`solved_by`) and its
time over the fastest other solver of the same run. Exit status 1 if an
`auto` row at --threads is more than --goal (1.25) times the fastest.
"""
import argparse
import collections
import itertools
import json
import math
import sys

ISOTROPIC_QUEUES = ("ufmm", "pufmm")


def load(paths):
    """Every row of every file, tagged with its file's index: each file is one run."""
    rows = []
    for run, path in enumerate(paths):
        with open(path) as f:
            rows.extend(dict(json.loads(line), run=run) for line in f if line.strip())
    return rows


def groups_of(rows):
    groups = collections.defaultdict(dict)
    features = {}
    for r in rows:
        key = (r["dims"], r["scenario"], r["size"], r["threads_requested"], r["run"])
        groups[key][r["solver"]] = r
        if "features" in r:
            features[(r["dims"], r["scenario"], r["size"])] = r["features"]
    return groups, features


def cut_points(values):
    """Geometric midpoints between consecutive distinct values, and one below and above."""
    v = sorted(set(values))
    cuts = [v[0] / 2 if v[0] > 0 else -1.0]
    for a, b in zip(v, v[1:]):
        cuts.append(math.sqrt(a * b) if a > 0 else b / 2)
    cuts.append(v[-1] * 2 if v[-1] > 0 else 1.0)
    return cuts


def rule_rows(groups, features, threads_for):
    """(features, times) of every isotropic row at threads_for threads with
    lsm, ufmm, pufmm and fim measured."""
    out = []
    for (dims, scenario, size, threads, _run), solvers in groups.items():
        if threads != threads_for or scenario.startswith("aniso") or (dims, scenario, size) not in features:
            continue
        times = {s: r["seconds"] for s, r in solvers.items() if s != "auto"}
        if all(s in times for s in ("lsm", "fim") + ISOTROPIC_QUEUES):
            f = dict(features[(dims, scenario, size)], dims=dims, cells=size ** dims)
            out.append((f, times))
    return out


def choose(f, rough_sweeps, parallel_cells, fim_uniform_below, fim_obstacles_from):
    """auto_choice.cpp's rule for an isotropic problem without stop conditions."""
    def queue():
        return "pufmm" if f["cells"] >= parallel_cells[f["dims"]] else "ufmm"
    if f["roughness"] > rough_sweeps:
        return queue()
    if f["dims"] < 4:
        return "lsm"
    obstacles = f["passable"] < f["cells"]
    if f["contrast"] == 1.0 and f["sources"] == 1:
        if obstacles and f["cells"] >= fim_obstacles_from:
            return "fim"
        if not obstacles:
            return "fim" if f["cells"] < fim_uniform_below else "lsm"
    if obstacles:
        return "ufmm"
    return queue()


def derive(groups, features, threads_for):
    rows = rule_rows(groups, features, threads_for)
    if not rows:
        return None
    dims_seen = sorted({f["dims"] for f, _ in rows})
    cell_cuts = {d: cut_points([f["cells"] for f, _ in rows if f["dims"] == d]) for d in dims_seen}
    four = cell_cuts.get(4, [math.inf])
    best = None
    for r_cut in cut_points([f["roughness"] for f, _ in rows]):
        for cuts in itertools.product(*(cell_cuts[d] for d in dims_seen), four, four):
            parallel = dict(zip(dims_seen, cuts[:len(dims_seen)]))
            uniform_below, obstacles_from = cuts[len(dims_seen):]
            ratios = [t[choose(f, r_cut, parallel, uniform_below, obstacles_from)] / min(t.values()) for f, t in rows]
            score = (max(ratios), sum(ratios) / len(ratios))
            if best is None or score < best[0]:
                best = (score, r_cut, parallel, uniform_below, obstacles_from)
    (worst, mean), r_cut, parallel, uniform_below, obstacles_from = best
    return {"roughSweeps": r_cut, "parallelQueueCells": parallel, "fimUniformBelow": uniform_below,
            "fimObstaclesFrom": obstacles_from, "worst": worst, "mean": mean, "rows": len(rows)}


def table(groups, features, goal, threads_for):
    names = ["lsm", "ufmm", "pufmm", "fmm", "fim", "fsm", "fmm-binary"]
    lines = ["| dims | scenario | size | threads | run | roughness | fastest | s | " + " | ".join(names) +
             " | auto chose | auto / fastest |",
             "|" + " --- |" * (10 + len(names))]
    worst = {}  # threads -> (ratio, row)
    over = []   # rows at threads_for above the goal
    for key in sorted(groups):
        dims, scenario, size, threads, run = key
        solvers = groups[key]
        times = {s: r["seconds"] for s, r in solvers.items() if s != "auto"}
        if not times:
            continue
        fastest = min(times, key=times.get)
        best = times[fastest]
        feature = features.get((dims, scenario, size), {})
        cells = [f"{times[s] / best:.2f}" if s in times else "" for s in names]
        chose, ratio = "", ""
        if "auto" in solvers:
            a = solvers["auto"]
            chose = a.get("solved_by", "")
            r = a["seconds"] / best
            ratio = f"{r:.2f}"
            if r > worst.get(threads, (0.0, None))[0]:
                worst[threads] = (r, key)
            if r > goal and threads == threads_for:
                over.append((key, r))
        lines.append(f"| {dims} | {scenario} | {size} | {threads} | {run} | {feature.get('roughness', float('nan')):.3g} | "
                     f"{fastest} | {best:.4f} | " + " | ".join(cells) + f" | {chose} | {ratio} |")
    return lines, worst, over


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("rows", nargs="+")
    parser.add_argument("--markdown", help="write the table and the thresholds to this file")
    parser.add_argument("--goal", type=float, default=1.25, help="largest acceptable auto / fastest")
    parser.add_argument("--threads", type=int, default=2, help="the thread count the rules are chosen for")
    args = parser.parse_args()
    loaded = load(args.rows)
    groups, features = groups_of(loaded)
    rules = derive(groups, features, args.threads)
    lines, worst, over = table(groups, features, args.goal, args.threads)
    origin = sorted({(r.get("revision", "?"), r.get("cpu", "?"), r.get("cores", "?"), r.get("compiler", "?")) for r in loaded})
    out = ["# auto's rules, derived", "",
           f"From {len(loaded)} rows of `eikon bench` ({', '.join(args.rows)}): " +
           "; ".join(f"revision {rev}, {cpu}, {cores} cores, {cc}" for rev, cpu, cores, cc in origin) +
           ". Times are medians of the row's solves; ratios are to the fastest solver of the row, `auto` aside. "
           "The `auto` columns show what auto chose when its run was made, under the rules of that revision; "
           "the rule's line below scores the rules fitted here on the other solvers' times.", ""]
    if rules:
        cells = ", ".join(f"{d}-D {c:.4g}" for d, c in rules["parallelQueueCells"].items())
        out += [f"- roughSweeps = {rules['roughSweeps']:.3g}; parallelQueueCells: {cells}; "
                f"fimUniformBelow {rules['fimUniformBelow']:.4g}; fimObstaclesFrom {rules['fimObstaclesFrom']:.4g}. "
                f"over the {rules['rows']} isotropic rows with {args.threads} threads the rule's choice is at worst {rules['worst']:.2f}, "
                f"on average {rules['mean']:.3f} times the fastest solver", ""]
    for threads in sorted(worst):
        r, key = worst[threads]
        goal = f"; {len(over)} row(s) above {args.goal}" if threads == args.threads else " (not a goal: the rules assume the machine's threads)"
        out.append(f"- auto / fastest with {threads} thread(s): worst {r:.2f} at {key}{goal}")
    out.append("")
    out += lines
    text = "\n".join(out) + "\n"
    sys.stdout.write(text)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(text)
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main())
