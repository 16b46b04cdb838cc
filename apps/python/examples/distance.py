"""scikit-fmm's introductory example, run on eikon: distance, travel time, an obstacle, a narrow band.

    PYTHONPATH=build/python /usr/bin/python3 apps/python/examples/distance.py [PLOT.png]

The code is scikit-fmm's own usage with one changed line, the import. It
prints a few values (and, where scikit-fmm is installed, how far eikon's
answers are from its); with a PNG path it also draws the four fields with
matplotlib, headless.
"""

import argparse

import numpy as np

import eikon.skfmm as skfmm  # the one changed line: was `import skfmm`

N = 201


def problems():
    """scikit-fmm's example problems on [-1, 1]^2: name -> (function name, phi, positional args, keywords)."""
    X, Y = np.meshgrid(np.linspace(-1, 1, N), np.linspace(-1, 1, N))
    dx = 2.0 / (N - 1)
    phi = np.ones_like(X)
    phi[X**2 + (Y + 0.5) ** 2 < 0.1] = -1  # a disc below the centre; the interface is its edge
    speed = np.ones_like(X)
    speed[Y > 0] = 1.5  # faster in the upper half
    obstacle = (X > 0.45) & (X < 0.55) & (Y < 0.5)  # a wall right of the disc
    masked_phi = np.ma.MaskedArray(phi, obstacle)
    return {
        "distance": ("distance", phi, (dx,), {}),
        "travel time": ("travel_time", phi, (speed, dx), {}),
        "distance, obstacle": ("distance", masked_phi, (dx,), {}),
        "narrow band 0.3": ("distance", phi, (dx,), {"narrow": 0.3}),
    }


def solve_all(module):
    """name -> (field, phi) for every problem, solved by module (eikon.skfmm or skfmm)."""
    return {name: (getattr(module, fn)(phi, *args, **kwargs), phi)
            for name, (fn, phi, args, kwargs) in problems().items()}


def report(results):
    """Print eikon's values and, if scikit-fmm is installed, the largest difference from its answers."""
    try:
        import skfmm as reference
    except ImportError:
        reference = None
    theirs = solve_all(reference) if reference is not None else {}
    for name, (field, _) in results.items():
        kind = "masked" if isinstance(field, np.ma.MaskedArray) else "plain"
        line = f"{name:20s} {kind:6s} min {float(field.min()):+.4f} max {float(field.max()):+.4f}"
        if name in theirs:
            other = theirs[name][0]
            both = ~np.ma.getmaskarray(field) & ~np.ma.getmaskarray(other)
            diff = np.abs(np.ma.getdata(field) - np.ma.getdata(other))[both].max()
            line += f"   |eikon - skfmm| <= {diff:.1e}"
        print(line)


def plot(results, path):
    """Draw the four fields with their zero contour into the PNG at path."""
    import matplotlib

    matplotlib.use("Agg")  # headless
    import matplotlib.pyplot as plt

    X, Y = np.meshgrid(np.linspace(-1, 1, N), np.linspace(-1, 1, N))
    figure, axes = plt.subplots(2, 2, figsize=(9, 8), constrained_layout=True)
    for ax, (name, (field, phi)) in zip(axes.flat, results.items()):
        shown = ax.contourf(X, Y, field, 24)
        ax.contour(X, Y, np.ma.getdata(phi), [0], colors="white", linewidths=2)
        ax.set_title(f"eikon.skfmm: {name}")
        ax.set_aspect("equal")
        figure.colorbar(shown, ax=ax, shrink=0.8)
    figure.savefig(path, dpi=90)
    print(f"wrote {path}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("png", nargs="?", help="draw the fields into this PNG file (needs matplotlib)")
    args = parser.parse_args()
    results = solve_all(skfmm)
    report(results)
    if args.png:
        plot(results, args.png)


if __name__ == "__main__":
    main()
