#!/usr/bin/env python3
"""How close can a first-order policy (one velocity per position, as FML's
descent of T and SEDS are) come to every LASA demonstration? Issue 17 asks
for a mean Frechet distance of at most 2 mm; this estimates the floor from the
demonstrations alone:

    benchmarks/lasa_meeting_floor.py [DATA] [--eps MM] [--samples K]

Where two demonstrations i and j meet (come within --eps mm, at their
earliest such points), a first-order policy sends both reproductions on from
about one point, so they go on together and at least one of them lies
F/2 from its own demonstration, F the discrete Frechet distance of the two
remainders (triangle inequality). Per shape it prints

  matching   a lower bound on the mean: e_i + e_j >= max(e_i, e_j) >= F_ij/2,
             so the sum of the errors is at least the heaviest matching of the
             pairs' F_ij/2 (divided by the demonstrations, the mean)
  symmetric  each demonstration charged its largest F_ij/2: what a policy that
             splits every meeting down the middle gets (an estimate, not a bound)
  to-mean    the Frechet distance from each demonstration to the pointwise
             mean of all of them (time-resampled): a policy that reproduces
             the average motion

Not rigorous (it assumes reproductions pass through the meeting point and
stay together after it); it says which goals the data allow. DATA defaults
to ../shared/data/lasa beside the checkout. Needs numpy and scipy (Debian's
python3-scipy); about a minute and a half.
"""
import argparse
import glob
import os

import numpy as np
import scipy.io as sio


def frechet(p, q):
    """Discrete Frechet distance of two polylines (arrays of points)."""
    d = np.linalg.norm(p[:, None, :] - q[None, :, :], axis=2)
    c = np.empty_like(d)
    c[0, 0] = d[0, 0]
    for j in range(1, len(q)):
        c[0, j] = max(c[0, j - 1], d[0, j])
    for i in range(1, len(p)):
        prev = c[i - 1]
        best = np.minimum(prev[1:], prev[:-1])
        row = c[i]
        row[0] = max(prev[0], d[i, 0])
        for j in range(1, len(q)):
            row[j] = max(d[i, j], min(best[j - 1], row[j - 1]))
    return c[-1, -1]


def resample(x, k):
    t = np.linspace(0.0, 1.0, len(x))
    u = np.linspace(0.0, 1.0, k)
    return np.stack([np.interp(u, t, x[:, a]) for a in range(x.shape[1])], axis=1)


def meetingBound(a, b, eps):
    """F/2 of the remainders after the earliest meeting along a, and along b (the larger); 0 if they never meet."""
    d = np.linalg.norm(a[:, None, :] - b[None, :, :], axis=2)
    best = 0.0
    for s, t in [tuple(x) for x in np.argwhere(d < eps)[:1]] + [tuple(x[::-1]) for x in np.argwhere(d.T < eps)[:1]]:
        if s < len(a) - 5 and t < len(b) - 5:  # meeting at the goal says nothing
            best = max(best, frechet(a[s:], b[t:]) / 2.0)
    return best


def heaviestMatching(w, left):
    if len(left) < 2:
        return 0.0
    first, rest = left[0], left[1:]
    top = heaviestMatching(w, rest)
    for k, other in enumerate(rest):
        top = max(top, w[first, other] + heaviestMatching(w, rest[:k] + rest[k + 1:]))
    return top


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("data", nargs="?", default=os.path.join(here, "..", "..", "shared", "data", "lasa"))
    parser.add_argument("--eps", type=float, default=0.5, help="meeting distance, mm (default 0.5)")
    parser.add_argument("--samples", type=int, default=200, help="points per demonstration (default 200)")
    args = parser.parse_args()
    files = sorted(glob.glob(os.path.join(args.data, "*.mat")))
    if not files:
        raise SystemExit("lasa_meeting_floor.py: no .mat files in " + args.data)
    print("%-18s %9s %9s %9s" % ("shape", "matching", "symmetric", "to-mean"))
    rows = []
    for path in files:
        demos = sio.loadmat(path, squeeze_me=True, struct_as_record=False)["demos"]
        xs = [resample(np.asarray(d.pos, dtype=float).T, args.samples) for d in demos]
        n = len(xs)
        w = np.zeros((n, n))
        for i in range(n):
            for j in range(i + 1, n):
                w[i, j] = w[j, i] = meetingBound(xs[i], xs[j], args.eps)
        mean = np.mean(xs, axis=0)
        row = (os.path.basename(path)[:-4], heaviestMatching(w, list(range(n))) / n, float(np.mean(w.max(axis=1))),
               float(np.mean([frechet(x, mean) for x in xs])))
        rows.append(row)
        print("%-18s %9.2f %9.2f %9.2f" % row, flush=True)
    for label, keep in (("all shapes", lambda r: True), ("without Multi_Models", lambda r: not r[0].startswith("Multi"))):
        kept = [r for r in rows if keep(r)]
        print("%-18s %9.3f %9.3f %9.3f   (%s, %d)" % ("mean", *(np.mean([r[k] for r in kept]) for k in (1, 2, 3)),
                                                    label, len(kept)))


if __name__ == "__main__":
    main()
