"""A drop-in for scikit-fmm's ``distance`` and ``travel_time``.

    >>> import numpy as np
    >>> import eikon.skfmm as skfmm
    >>> x, y = np.meshgrid(np.linspace(-1, 1, 201), np.linspace(-1, 1, 201), indexing="ij")
    >>> d = skfmm.distance(x**2 + y**2 - 0.5**2, dx=0.01)
    >>> round(float(d[100, 100]), 2)   # the centre lies 0.5 inside the circle
    -0.5

What matches scikit-fmm
-----------------------
- The call signatures, keyword names and defaults (``order=2``), so that
  ``import eikon.skfmm as skfmm`` runs existing code.
- The interface: the zero level set of ``phi``. Cells where ``phi == 0`` are
  fixed at 0; every other cell with a neighbour of opposite sign is fixed at
  scikit-fmm's sub-cell estimate ``1/d^2 = sum_a 1/d_a^2``, d_a the linearly
  interpolated distance to the crossing along axis a (``dx`` per axis).
  These values are bit for bit scikit-fmm's.
- Signed distances (the sign of ``phi``); travel times are non-negative on
  both sides, with the interface values ``|d| / speed``.
- Masked ``phi`` entries and speeds below machine epsilon are obstacles: never
  entered, and they do not form an interface.
- ``narrow``: cells whose |value| exceeds it are left out. The result is a
  ``numpy.ma.MaskedArray`` exactly when some cell is left out (masked input,
  obstacles, narrow band, unreachable regions), with 0 under the mask; else a
  plain float64 ndarray, as scikit-fmm returns.
- Errors: ``ValueError`` with scikit-fmm's messages (raised as
  ``eikon.InvalidArgument``, a ``ValueError`` subclass), e.g. "the array phi
  contains no zero contour (no zero level set)".

What differs
------------
- 1-D to 4-D only (scikit-fmm goes to 12-D); no ``extension_velocities``;
  ``periodic=True`` raises ``eikon.InvalidArgument``; ``self_test`` is ignored.
- The march is eikon's fast marching: a causal upwind update (an axis whose
  neighbour is not below the solution drops out) where scikit-fmm solves the
  quadratic over every frozen neighbour. Measured against scikit-fmm 2022.08.15
  (tests/python/test_skfmm.py), the largest |eikon - skfmm| over the grid:
  first order up to a few ulp of the distance (<= 1e-13 on 2-D to 4-D circles,
  spheres, masks, anisotropic dx); second order up to about 1e-3 of a cell
  width near a few interface cells, where scikit-fmm's second-order gather
  differs (it may pair the nearer neighbour of one side with the second
  neighbour of the other, and re-updates cells two steps from a frozen one).
- Extensions, keyword-only: ``solver=`` (any eikon solver offering the order;
  the default is ``"fmm"``) and ``threads=`` for the parallel solvers.
- NaN in ``phi`` is treated as an obstacle.
"""

from __future__ import annotations

import functools

import numpy as np

from ._eikon import InvalidArgument, solve, solvers

__all__ = ["distance", "travel_time"]

# scikit-fmm masks speeds below this (its doubleEpsilon).
_EPS = np.finfo(np.float64).eps
_NO_ZERO_CONTOUR = "the array phi contains no zero contour (no zero level set)"


def distance(phi, dx=1.0, self_test=False, order=2, narrow=0.0, periodic=False, *, solver=None, threads=None):
    """Return the signed distance from the zero contour of the array phi.

    Parameters
    ----------
    phi : array_like or numpy.ma.MaskedArray, 1-D to 4-D
        The zero contour of this array is the interface. Masked entries are
        obstacles the distance does not pass through.
    dx : float or sequence of phi.ndim floats, optional
        The cell length per axis (default 1.0).
    self_test : bool, optional
        Accepted for scikit-fmm compatibility and ignored.
    order : {1, 2}, optional
        Order of the upwind stencil (default 2, as scikit-fmm).
    narrow : float, optional
        Narrow band half-width: cells farther than this from the interface
        are left out (masked). 0 (default): no band.
    periodic : bool or sequence of bool, optional
        Must be False: periodic boundaries are not supported.
    solver : str, optional
        eikon extension: an eikon solver (see ``eikon.solvers()``) offering
        ``order``; default ``"fmm"``.
    threads : int, optional
        eikon extension: threads for the parallel solvers (fsm, lsm, fim,
        pufmm, first order only).

    Returns
    -------
    d : numpy.ndarray or numpy.ma.MaskedArray, float64, the shape of phi
        The signed distance (the sign of phi) to the zero contour; a masked
        array, 0 under the mask, if any cell is masked, beyond the band or
        unreachable.

    Raises
    ------
    eikon.InvalidArgument (a ValueError)
        No zero contour, bad dx, order, narrow, periodic, or dimension.
    """
    problem = _Problem(phi, dx, order, narrow, periodic)
    return problem.run(None, order, narrow, solver, threads, signed=True)


def travel_time(phi, speed, dx=1.0, self_test=False, order=2, narrow=0.0, periodic=False, *, solver=None,
                threads=None):
    """Return the travel time from the zero contour of phi given the speed.

    Parameters
    ----------
    phi : array_like or numpy.ma.MaskedArray, 1-D to 4-D
        The zero contour of this array is the interface. Masked entries are
        obstacles.
    speed : array_like, the shape of phi
        The propagation speed per cell; cells with speed below machine
        epsilon (including zero and negative speeds) are obstacles.
    dx : float or sequence of phi.ndim floats, optional
        The cell length per axis (default 1.0).
    self_test : bool, optional
        Accepted for scikit-fmm compatibility and ignored.
    order : {1, 2}, optional
        Order of the upwind stencil (default 2, as scikit-fmm).
    narrow : float, optional
        Cells whose travel time exceeds this are left out (masked). 0
        (default): no limit.
    periodic : bool or sequence of bool, optional
        Must be False: periodic boundaries are not supported.
    solver : str, optional
        eikon extension: an eikon solver offering ``order``; default ``"fmm"``.
    threads : int, optional
        eikon extension: threads for the parallel solvers.

    Returns
    -------
    t : numpy.ndarray or numpy.ma.MaskedArray, float64, the shape of phi
        The travel time (non-negative on both sides of the interface); a
        masked array, 0 under the mask, if any cell is masked, an obstacle,
        beyond ``narrow`` or unreachable.

    Raises
    ------
    eikon.InvalidArgument (a ValueError)
        No zero contour, mismatched shapes, bad dx, order, narrow, periodic,
        or dimension.
    """
    problem = _Problem(phi, dx, order, narrow, periodic)
    return problem.run(problem.speed_of(speed), order, narrow, solver, threads, signed=False)


class _Problem:
    """phi as eikon solves it: float64, C order, 2-D to 4-D, with its obstacles.

    Attributes
    ----------
    phi : numpy.ndarray
        float64, C-contiguous (the caller's array when it already is); a 1-D
        phi gains a leading axis of extent 1, since eikon starts at 2-D.
    spacing : tuple of float
        dx per axis of ``phi``.
    mask : numpy.ndarray of bool or None
        The obstacles (masked entries), None if there are none.
    shape : tuple of int
        The caller's shape, that of the result.
    """

    def __init__(self, phi, dx, order, narrow, periodic):
        _check_options(order, narrow, periodic)
        mask = np.ma.getmask(phi)
        data = np.ascontiguousarray(np.ma.getdata(phi), dtype=np.float64)
        if not 1 <= data.ndim <= 4:
            raise InvalidArgument(f"eikon.skfmm takes a 1-D to 4-D phi, got {data.ndim}-D")
        self.shape = data.shape
        self.spacing = _spacing(dx, data.ndim)
        # np.ma.nomask, or an all-False mask, is no obstacle at all.
        self.mask = np.asarray(mask, dtype=bool) if mask is not np.ma.nomask and mask.any() else None
        if data.ndim == 1:
            data = data[np.newaxis, :]
            self.spacing = (1.0,) + self.spacing
            self.mask = None if self.mask is None else self.mask[np.newaxis, :]
        self.phi = data

    def speed_of(self, speed):
        """The speed as float64 C order of phi's shape; speeds below epsilon join the obstacles.

        The caller's array is returned as it is when it needs no change, so
        that eikon reads it without a copy.
        """
        speed = np.ascontiguousarray(np.ma.getdata(speed), dtype=np.float64)
        if speed.shape != self.shape:
            raise InvalidArgument("phi and speed must have the same shape")
        speed = speed.reshape(self.phi.shape)
        slow = speed < _EPS
        if slow.any():
            self.mask = slow if self.mask is None else self.mask | slow
        return speed

    def run(self, speed, order, narrow, solver, threads, signed):
        """Solve from the interface; the scikit-fmm-shaped result (see distance)."""
        front = _Front(self.phi, self.mask, self.spacing)
        # Unsigned: each side marches |T|; the sign comes back at the end.
        values = np.abs(front.values if speed is None else front.values / speed.ravel()[front.flat])
        options = {"solver": solver or "fmm", "threads": threads, "spacing": self.spacing,
                   "order": order, "limit": narrow if narrow > 0 else None}
        if order == 1:
            T, complete = _march_once(self.speed_for(speed, None, front), front.cells, values, options)
        else:
            across = None if speed is None else _readable_across(front, values)
            T, complete = _march_sides(self, speed, front, values, options, across)
        if signed:
            np.negative(T, out=T, where=front.neg)
        return _result(T, complete, self.shape)

    def speed_for(self, speed, keep, front):
        """The eikon speed: the given one (ones for a distance), 0 where no cell may be entered.

        keep: cells a one-sided solve may enter (None: all). Obstacles and
        NaN phi are never entered. Returns the caller's speed untouched when
        nothing is closed.
        """
        closed = ~front.known if keep is None else ~(keep & front.known)
        if speed is None:
            return (~closed).astype(np.float64)
        if not closed.any():
            return speed
        return np.where(closed, 0.0, speed)


class _Front:
    """The cells scikit-fmm freezes before marching, with its values.

    Attributes
    ----------
    pos, neg : numpy.ndarray of bool
        phi > 0, phi < 0 outside the obstacles.
    known : numpy.ndarray of bool
        Cells that are neither obstacles nor NaN.
    flat : numpy.ndarray of int64, (k,)
        Flat indices of the frozen cells: phi == 0, then the interface cells.
    cells : numpy.ndarray of int64, (k, N)
        The same as index rows, for eikon.solve.
    values : numpy.ndarray of float64, (k,)
        Their signed distances: 0 at phi == 0, else sign(phi) sqrt(1 / sum_a 1/d_a^2).
    """

    def __init__(self, phi, mask, spacing):
        pos, neg = phi > 0, phi < 0
        if mask is not None:
            pos &= ~mask
            neg &= ~mask
        zero = phi == 0
        if mask is not None:
            zero &= ~mask
        self.pos, self.neg = pos, neg
        self.known = pos | neg | zero
        zeros = np.flatnonzero(zero)
        border, values = _interface(phi, mask, pos, neg, spacing)
        if zeros.size == 0 and border.size == 0:
            raise InvalidArgument(_NO_ZERO_CONTOUR)
        self.flat = np.concatenate([zeros, border])
        self.values = np.concatenate([np.zeros(zeros.size), values])
        self.cells = np.stack(np.unravel_index(self.flat, phi.shape), axis=1)


def _interface(phi, mask, pos, neg, spacing):
    """scikit-fmm's interface cells and signed sub-cell distances.

    A cell is on the interface when a neighbour along some axis has phi of
    the opposite sign (product < 0, as scikit-fmm tests it). Along axis a
    the crossing lies at d = dx_a phi_i / (phi_i - phi_j); the nearer of the
    two sides counts, and the axes combine as 1/d^2 = sum_a 1/d_a^2, in
    scikit-fmm's order of operations so that the values are its bits.

    Returns
    -------
    (flat, values) : int64 (k,), float64 (k,)
    """
    candidates = _sign_change(pos, neg)
    flat = np.flatnonzero(candidates)
    del candidates
    data = phi.ravel()
    here = data[flat]
    dsum = np.zeros(flat.size)
    crossed = np.zeros(flat.size, dtype=bool)
    unmasked = None if mask is None else ~mask.ravel()
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        for axis, h in enumerate(spacing):
            stride = phi.strides[axis] // phi.itemsize
            coord = (flat // stride) % phi.shape[axis]
            nearest = np.full(flat.size, np.inf)
            for step, inside in ((-1, coord > 0), (1, coord < phi.shape[axis] - 1)):
                other = data[np.where(inside, flat + step * stride, flat)]
                cross = inside & (here * other < 0)
                if unmasked is not None:
                    cross &= unmasked[np.where(inside, flat + step * stride, flat)]
                d = np.where(cross, h * here / (here - other), np.inf)
                nearest = np.minimum(nearest, d)
                crossed |= cross
            dsum += np.where((nearest > 0) & (nearest < np.inf), 1 / nearest / nearest, 0.0)
        # dsum == 0 only when phi_i / (phi_i - phi_j) underflows: the crossing is at the cell.
        values = np.where(dsum > 0, np.sqrt(1 / dsum), 0.0)
    np.negative(values, out=values, where=here < 0)
    return flat[crossed], values[crossed]


def _sign_change(pos, neg):
    """Cells with a neighbour of the opposite sign along some axis (a superset of the interface)."""
    out = np.zeros(pos.shape, dtype=bool)
    for axis in range(pos.ndim):
        lo = tuple(slice(None, -1) if a == axis else slice(None) for a in range(pos.ndim))
        hi = tuple(slice(1, None) if a == axis else slice(None) for a in range(pos.ndim))
        change = (pos[lo] & neg[hi]) | (neg[lo] & pos[hi])
        out[lo] |= change
        out[hi] |= change
    return out


def _march_once(speed, cells, values, options):
    """First order: one solve of |T| from every frozen cell.

    A cell off the interface has no neighbour of the other sign, so the two
    sides never meet in a first-order stencil and one solve is both.

    Returns
    -------
    (T, complete) : unsigned arrival (inf where not reached), and whether every cell was reached
    """
    T, report = _solve(speed, cells, values, options, 0.0)
    return T, report["accepted"] == T.size


def _march_sides(problem, speed, front, values, options, across):
    """Second order: one solve per side, each seeing the other side's frozen cells negative.

    scikit-fmm's second-order stencil reads signed values two cells away, so
    a cell next to the interface extrapolates across it, (4 T1 - T2) / 3
    with T2 < 0. Each side is solved with the other side closed but its
    frozen cells kept as sources of value -|v|. The side's values are
    shifted by the largest such |v|, since eikon's fmm heap orders
    non-negative arrivals only.

    Parameters
    ----------
    values : numpy.ndarray, (k,)
        |value| of each frozen cell (front.flat order).
    across : numpy.ndarray of bool, (k,), or None
        The frozen cells the other side may read; None: all.

    Returns
    -------
    (T, complete) : unsigned arrival (inf where not reached), and False (not counted here)
    """
    T = None
    # phi == 0 cells (value 0) belong to both sides.
    for side, own in ((front.pos, front.values >= 0), (front.neg, front.values <= 0)):
        seen = ~own if across is None else ~own & across
        shift = float(values.max(initial=0.0, where=seen))
        seeds = np.where(own, shift + values, shift - values)
        cells, flat = front.cells, front.flat
        if across is not None:
            seen |= own
            seeds, cells, flat = seeds[seen], cells[seen], flat[seen]
        region = side.copy()
        region.ravel()[flat] = True
        part, _ = _solve(problem.speed_for(speed, region, front), cells, seeds, options, shift)
        part -= shift
        if T is None:
            T = part
        else:
            np.copyto(T, part, where=side)
    return T, False


def _readable_across(front, values):
    """travel_time's rule for reading a frozen cell from the other side.

    scikit-fmm's travel-time marcher holds non-negative times and negates a
    second neighbour across the interface, but reads it only when it is not
    larger than the first neighbour it is read through (T2 <= T1). One solve
    per side cannot make that choice per direction, so a frozen cell is made
    readable when it holds through any of its frozen neighbours of the
    opposite sign (measured closer to scikit-fmm than requiring all).

    Returns
    -------
    numpy.ndarray of bool, (k,)
    """
    shape = front.pos.shape
    order = np.argsort(front.flat)
    sorted_flat = front.flat[order]
    readable = np.zeros(front.flat.size, dtype=bool)
    for axis, extent in enumerate(shape):
        stride = int(np.prod(shape[axis + 1:], dtype=np.int64))
        coord = (front.flat // stride) % extent
        for step, inside in ((-1, coord > 0), (1, coord < extent - 1)):
            neighbour = front.flat + step * stride
            at = np.minimum(np.searchsorted(sorted_flat, neighbour), sorted_flat.size - 1)
            j = order[at]
            through = inside & (sorted_flat[at] == neighbour) & (front.values[j] * front.values < 0)
            readable |= through & (values <= values[j])
    return readable


def _solve(speed, cells, values, options, shift):
    """One eikon.solve with the frozen cells as Dirichlet sources, values shifted by shift.

    The narrow band is eikon's arrival limit where the solver can stop
    early, else the converged values beyond it are dropped afterwards (the
    same cells: both keep exactly the arrivals within the band).
    """
    limit = options["limit"]
    early = limit is not None and _stops_early(options["solver"])
    T, report = solve(speed, cells, source_values=values, spacing=options["spacing"], solver=options["solver"],
                      order=options["order"], threads=options["threads"],
                      arrival_limit=limit + shift if early else None)
    if limit is not None and not early:
        beyond = T > limit + shift
        beyond.ravel()[np.ravel_multi_index(cells.T, T.shape)] = False  # frozen cells stay, as in scikit-fmm
        T[beyond] = np.inf
        report["accepted"] -= int(np.count_nonzero(beyond))
    return T, report


@functools.cache
def _stops_early(name):
    """Whether eikon solver name honours an arrival limit (marching solvers do)."""
    return any(info["name"] == name and info["early_stop"] for info in solvers())


def _result(T, complete, shape):
    """scikit-fmm's return: a plain array when every cell has a value, else masked with 0 under the mask."""
    T = T.reshape(shape)
    if complete:
        return T
    missing = np.isinf(T)
    if not missing.any():
        return T
    T[missing] = 0.0
    return np.ma.MaskedArray(T, missing)


def _check_options(order, narrow, periodic):
    """scikit-fmm's checks of order, narrow and periodic, with its messages."""
    if order not in (1, 2):
        raise InvalidArgument("order must be 1 or 2")
    if narrow < 0:
        raise InvalidArgument('parameter "narrow" must be greater than or equal to zero.')
    if np.any(periodic):
        raise InvalidArgument("periodic boundaries are not supported by eikon.skfmm (periodic must be False)")


def _spacing(dx, ndim):
    """dx as a tuple of ndim positive floats (a scalar applies to every axis)."""
    dx = np.asarray(dx, dtype=np.float64)
    if dx.ndim == 0:
        dx = np.full(ndim, float(dx))
    if dx.ndim != 1 or dx.size != ndim:
        raise InvalidArgument("dx must be of length len(phi.shape)")
    if not np.all(dx > 0):
        raise InvalidArgument("dx must be greater than zero")
    return tuple(float(h) for h in dx)
