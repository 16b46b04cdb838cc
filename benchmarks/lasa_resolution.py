#!/usr/bin/env python3
"""The grid-resolution study's figure: `eikon lasa --grids ...` writes
resolution.csv; this turns it into

    benchmarks/lasa_resolution.py OUT/resolution.csv [MORE.csv ...] --out DIR

  resolution.png  quality (mean Frechet and DTW per point, mm) and time (median
                  learn and reproduce, ms) against the grid's cells, one line
                  per input file (e.g. --aoi in cells at each grid, and
                  --fixed-tube), over all shapes
  resolution.md   the same numbers as a table, and each shape's Frechet per grid

Needs Debian's python3-matplotlib (scripts/install-deps --bench).
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLUMNS = ("grid", "cells", "shape", "frechet_mean", "dtw_per_point_mean", "sea_mean", "learn_seconds",
           "reproduce_seconds")


def load(path):
    """The rows of one resolution.csv: {'all': [...], 'shapes': {name: [...]}} in grid order."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"lasa_resolution.py: cannot read {path}: {e.strerror}")
    if not rows or any(c not in rows[0] for c in COLUMNS):
        sys.exit(f"lasa_resolution.py: {path} is not an `eikon lasa --grids` resolution.csv "
                 f"(needs the columns {', '.join(COLUMNS)})")
    out = {"all": [], "shapes": {}}
    for n, row in enumerate(rows, 2):
        try:
            r = {"grid": row["grid"], "cells": int(row["cells"]), "frechet": float(row["frechet_mean"]),
                 "dtw": float(row["dtw_per_point_mean"]), "sea": float(row["sea_mean"]),
                 "learn_ms": 1e3 * float(row["learn_seconds"]), "reproduce_ms": 1e3 * float(row["reproduce_seconds"]),
                 "aoi_mm": row.get("aoi_mm", "")}
        except ValueError as e:
            sys.exit(f"lasa_resolution.py: {path}:{n}: {e}")
        if row["shape"] == "all":
            out["all"].append(r)
        else:
            out["shapes"].setdefault(row["shape"], []).append(r)
    out["all"].sort(key=lambda r: r["cells"])
    for rows in out["shapes"].values():
        rows.sort(key=lambda r: r["cells"])
    if not out["all"]:
        sys.exit(f"lasa_resolution.py: {path} has no 'all' rows")
    return out


def label_of(path):
    return os.path.basename(os.path.dirname(os.path.abspath(path))) or path


def figure(studies, out):
    fig, (quality, time) = plt.subplots(1, 2, figsize=(11, 4.2))
    for label, study in studies:
        cells = [r["cells"] for r in study["all"]]
        quality.plot(cells, [r["frechet"] for r in study["all"]], "o-", label=f"{label}: Fréchet")
        quality.plot(cells, [r["dtw"] for r in study["all"]], "s--", label=f"{label}: DTW per point")
        time.plot(cells, [r["learn_ms"] for r in study["all"]], "o-", label=f"{label}: learn")
        time.plot(cells, [r["reproduce_ms"] for r in study["all"]], "s--", label=f"{label}: reproduce")
    for ax in (quality, time):
        ax.set_xscale("log")
        ax.set_xlabel("cells")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    quality.set_ylabel("mean over the demonstrations, mm")
    quality.set_title("quality against the grid")
    time.set_yscale("log")
    time.set_ylabel("median, ms")
    time.set_title("time against the grid")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "resolution.png"), dpi=110)
    plt.close(fig)


def table(studies, out):
    lines = []
    for label, study in studies:
        lines += [f"## {label}", "", "| grid | cells | Fréchet mm | DTW mm/point | SEA mm² | learn ms | reproduce ms |",
                  "| --- | --- | --- | --- | --- | --- | --- |"]
        for r in study["all"]:
            lines.append(f"| {r['grid']} | {r['cells']} | {r['frechet']:.2f} | {r['dtw']:.2f} | {r['sea']:.1f} | "
                         f"{r['learn_ms']:.2f} | {r['reproduce_ms']:.4f} |")
        grids = [r["grid"] for r in study["all"]]
        lines += ["", "Fréchet (mm) per shape:", "", "| shape | " + " | ".join(grids) + " |",
                  "| --- |" + " --- |" * len(grids)]
        for name, rows in sorted(study["shapes"].items()):
            lines.append(f"| {name} | " + " | ".join(f"{r['frechet']:.2f}" for r in rows) + " |")
        lines.append("")
    with open(os.path.join(out, "resolution.md"), "w") as f:
        f.write("\n".join(lines))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv", nargs="+", help="resolution.csv files of `eikon lasa --grids`")
    parser.add_argument("--out", required=True, help="folder for resolution.png and resolution.md")
    args = parser.parse_args()
    studies = [(label_of(p), load(p)) for p in args.csv]  # every input read before anything is written
    os.makedirs(args.out, exist_ok=True)
    figure(studies, args.out)
    table(studies, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
