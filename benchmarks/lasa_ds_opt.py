#!/usr/bin/env python3
"""The ds-opt comparison's figure (the FML paper's Fig. 13 and Table 1 against
SEDS): `eikon lasa --protocol ds-opt` writes ds-opt.csv; this turns it into

    benchmarks/lasa_ds_opt.py OUT/ds-opt.csv --out DIR

  ds-opt.png  per shape, one bar per method: test DTWD (raw sum, mm), test
              velocity RMSE (mm/s) and test e-dot, the means over the shapes
              in each panel's legend

Needs Debian's python3-matplotlib (scripts/install-deps --bench).
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FIGURES = (("dtwd_test", "test DTWD (raw sum), mm"), ("rmse_test", "test velocity RMSE, mm/s"),
           ("edot_test", "test e-dot"))
COLUMNS = ("method", "shape") + tuple(f for f, _ in FIGURES)


def load(path):
    """{method: {shape: {figure: value}}} in the file's order, 'all' rows included."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"lasa_ds_opt.py: cannot read {path}: {e.strerror}")
    if not rows or any(c not in rows[0] for c in COLUMNS):
        sys.exit(f"lasa_ds_opt.py: {path} is not an `eikon lasa --protocol ds-opt` ds-opt.csv "
                 f"(needs the columns {', '.join(COLUMNS)})")
    methods = {}
    for n, row in enumerate(rows, 2):
        try:
            methods.setdefault(row["method"], {})[row["shape"]] = {f: float(row[f]) for f, _ in FIGURES}
        except (TypeError, ValueError) as e:
            sys.exit(f"lasa_ds_opt.py: {path}:{n}: {e}")
    shapes = [set(rows) for rows in methods.values()]
    if any(s != shapes[0] for s in shapes):
        sys.exit(f"lasa_ds_opt.py: {path}: the methods do not cover the same shapes")
    return methods


def figure(methods, out):
    shapes = [s for s in next(iter(methods.values())) if s != "all"]
    fig, axes = plt.subplots(len(FIGURES), 1, figsize=(max(8, 0.45 * len(shapes)), 9), sharex=True)
    width = 0.8 / len(methods)
    for ax, (key, label) in zip(axes, FIGURES):
        for k, (name, rows) in enumerate(methods.items()):
            xs = [i + (k - (len(methods) - 1) / 2) * width for i in range(len(shapes))]
            mean = rows["all"][key] if "all" in rows else float("nan")
            ax.bar(xs, [rows[s][key] for s in shapes], width, label=f"{name} (mean {mean:.3g})")
        ax.set_ylabel(label)
        ax.grid(True, axis="y", alpha=0.3)
        ax.legend(fontsize=8)
    axes[-1].set_xticks(range(len(shapes)))
    axes[-1].set_xticklabels(shapes, rotation=60, ha="right", fontsize=8)
    axes[0].set_title("LASA, ds-opt protocol: demonstrations 1-4 learn, 5-7 held out")
    fig.tight_layout()
    # Written beside the target and renamed: a failed run leaves no half-written figure.
    target = os.path.join(out, "ds-opt.png")
    staged = os.path.join(out, ".ds-opt.png.partial")
    try:
        fig.savefig(staged, dpi=110, format="png")
        os.replace(staged, target)
    finally:
        plt.close(fig)
        if os.path.exists(staged):
            os.remove(staged)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv", help="ds-opt.csv of `eikon lasa --protocol ds-opt`")
    parser.add_argument("--out", required=True, help="folder for ds-opt.png")
    args = parser.parse_args()
    methods = load(args.csv)  # read before anything is written
    os.makedirs(args.out, exist_ok=True)
    figure(methods, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
