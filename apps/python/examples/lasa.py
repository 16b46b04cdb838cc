#!/usr/bin/env python3
"""Learn a LASA handwriting shape with eikon.fml and plot it.

    PYTHONPATH=build/python /usr/bin/python3 apps/python/examples/lasa.py \\
        [SHAPE.mat] [--out angle.png] [--grid 250x185] [--aoi 3] [--sat 0.005] [--paper]

Learns the shape (default: Angle.mat of the shared data, found through
EIKON_DATA_DIR or ../shared/data beside the repository), reproduces it from
every demonstration's start and from a lattice of starts, prints the LASA
figures of ``eikon lasa`` for it, and draws the arrival field T (filled
contours), the demonstrations, the reproductions and the goal to a PNG.
"""

import argparse
import os
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import eikon  # noqa: E402
from eikon import fml  # noqa: E402

REPO = pathlib.Path(__file__).resolve().parents[3]
DATA = pathlib.Path(os.environ.get("EIKON_DATA_DIR", REPO.parent / "shared" / "data"))


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("shape", nargs="?", default=str(DATA / "lasa" / "Angle.mat"),
                   help="a LASA-format .mat file (default: %(default)s)")
    p.add_argument("--out", default="lasa.png", help="the PNG to write (default: %(default)s)")
    p.add_argument("--grid", default="250x185", help="cells per axis (default: %(default)s, the paper's)")
    p.add_argument("--aoi", type=float, default=None, help="area of influence, cells (default: the library's, 3)")
    p.add_argument("--sat", type=float, default=None,
                   help="velocity away from the demonstrations (default: the library's, 0.005)")
    p.add_argument("--paper", action="store_true", help="the paper's settings: isotropic, aoi 25, sat 0.1")
    p.add_argument("--lattice", type=int, default=7, help="lattice x lattice extra starts (default: %(default)s)")
    return p.parse_args(argv)


def main(argv=None):
    args = parse_args(argv)
    grid = tuple(int(c) for c in args.grid.split("x"))
    demos = fml.read_demonstrations(args.shape)
    settings = dict(paper=True) if args.paper else dict(aoi=args.aoi, sat=args.sat)
    model = fml.learn(demos, grid=grid, **settings)
    starts = [d[0] for d in demos.points]
    reproductions = model.reproduce_many(starts)
    lo, hi = model.geometry.bounds
    u = np.linspace(0.0, 1.0, args.lattice)
    lattice = model.reproduce_many([lo + (hi - lo) * np.array([a, b]) for a in u for b in u])

    scores = fml.lasa.evaluate(args.shape, grid=grid, **settings)
    print(f"{pathlib.Path(args.shape).stem}: {scores['reached']}/{scores['demos']} reproductions and "
          f"{scores['lattice_reached']}/{scores['lattice']} lattice starts reached the goal; "
          f"Frechet {scores['frechet_mean']:.3f}, DTW {scores['dtw_per_point_mean']:.3f}/point, "
          f"SEA {scores['sea_mean']:.1f}; learned in {model.report['seconds'] * 1e3:.1f} ms")

    x, y = model.axes
    arrival = np.where(np.isfinite(model.arrival), model.arrival, np.nan)
    fig, ax = plt.subplots(figsize=(8, 8 * (hi[1] - lo[1]) / (hi[0] - lo[0]) + 0.5))
    # Axis 0 of the fields is x: transpose for matplotlib's rows-are-y convention.
    filled = ax.contourf(x, y, arrival.T, levels=30, cmap="viridis")
    fig.colorbar(filled, ax=ax, label="arrival time T")
    o = model.options
    ax.contour(x, y, model.demo_velocity.T, levels=[o["sat"] + 1e-9], colors="white", linewidths=0.5,
               linestyles="dotted")
    for r in lattice:
        ax.plot(*r.points.T, color="cyan", linewidth=0.6, alpha=0.7)
    for k, d in enumerate(demos.points):
        ax.plot(*d.T, color="orange", linewidth=2, label="demonstrations" if k == 0 else None)
    for k, r in enumerate(reproductions):
        ax.plot(*r.points.T, color="magenta", linewidth=1.5, label="reproductions" if k == 0 else None)
    ax.plot(*model.goal, "r*", markersize=14, label="goal")
    ax.set_xlabel(demos.names[0])
    ax.set_ylabel(demos.names[1])
    ax.set_aspect("equal")
    ax.set_title(f"FML on {pathlib.Path(args.shape).stem} ({model.shape[0]}x{model.shape[1]}, "
                 f"{o['metric']}, aoi {o['aoi']:g}, sat {o['sat']:g}; eikon {eikon.__version__})")
    ax.legend(loc="best", fontsize="small")
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"figure in {args.out}")
    return 0 if all(r.reached for r in reproductions) else 1


if __name__ == "__main__":
    sys.exit(main())
