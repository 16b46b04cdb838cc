"""A drop-in for scikit-fmm's ``distance``, ``travel_time`` and ``extension_velocities``.

    >>> import numpy as np
    >>> import eikon.skfmm as skfmm
    >>> x, y = np.meshgrid(np.linspace(-1, 1, 201), np.linspace(-1, 1, 201), indexing="ij")
    >>> d = skfmm.distance(x**2 + y**2 - 0.5**2, dx=0.01)
    >>> round(float(d[100, 100]), 2)   # the centre lies 0.5 inside the circle
    -0.5

What matches scikit-fmm
-----------------------
- The signatures, keyword names, positional order and defaults
  (``order=2``), so that ``import eikon.skfmm as skfmm`` runs existing code.
- The interface is the zero level set of ``phi``. Cells where ``phi == 0``
  are fixed at 0; every other cell with a neighbour of the opposite sign is
  fixed at scikit-fmm's sub-cell estimate ``1/d^2 = sum_a 1/d_a^2``, d_a the
  linearly interpolated distance to the nearer crossing along axis a (``dx``
  per axis). These values are bit for bit scikit-fmm's.
- ``periodic`` (a bool, or one per axis): those axes wrap around, for the
  interface (a sign change across the border counts) and the march alike.
- Distances are signed (the sign of ``phi``); travel times are non-negative
  on both sides, the interface cells at ``|d| / speed``.
- Masked ``phi`` entries and speeds below machine epsilon (zero, negative)
  are obstacles: never entered, and no interface forms across them.
- ``narrow``: cells whose |value| exceeds it get no value (interface cells
  always keep theirs). The result is a ``numpy.ma.MaskedArray`` exactly when
  some cell has no value (masked, an obstacle, beyond the band, unreachable),
  holding 0 under the mask; else a plain float64 ndarray.
- Errors: scikit-fmm's ``ValueError`` messages, raised as
  ``eikon.InvalidArgument`` (a ``ValueError``), e.g. "the array phi contains
  no zero contour (no zero level set)".

What differs
------------
- 1-D to 4-D only (scikit-fmm: to 12-D); a periodic axis needs at least 3 cells; ``self_test`` is ignored; NaN in
  ``phi`` is an obstacle; a NumPy scalar ``dx`` is taken (scikit-fmm refuses
  ``np.float64``).
- The march is eikon's fast marching, an upwind update: an axis whose
  neighbour is not below the solution drops out of the quadratic, and a
  queued value only decreases. scikit-fmm solves one quadratic over every
  frozen neighbour, replaces a queued value by each new update, and at
  second order also re-updates cells two steps from a newly frozen one and
  may pair one side's nearer neighbour with the other side's second
  neighbour. Measured against scikit-fmm 2022.08.15 (largest |eikon - skfmm|
  over the grid, h the cell width; tests/python/test_skfmm.py):

  ===========================  ==========================  ==================
  case                         first order                 second order
  ===========================  ==========================  ==================
  2-D circles, masks, any dx   <= 3e-13 (round-off)        <= 1.2e-4 (0.006 h)
  3-D, 4-D spheres, any dx     round-off; up to 0.3 h at   up to 0.35 h
                               spheres through grid nodes
                               (scikit-fmm not upwind)
  travel_time, 2-D             <= 3e-13                    <= 3.6e-4 (0.02 h)
  ===========================  ==========================  ==================

  A reference march that follows scikit-fmm's rules reproduces scikit-fmm bit
  for bit, and with the upwind rules reproduces eikon.skfmm to 1e-13: these
  rules are the whole difference. Against exact circle and sphere distances
  the two are equally accurate (the interface estimate is first order, so
  the max error is O(h) at either order, smaller at second order).
- ``extension_velocities``: the values at the interface are scikit-fmm's
  bits (its interpolation, ``ext_mask``, its 1/d^2 weights); off it the
  scheme is scikit-fmm's, first-order weights at either order, with the
  upwind neighbour per axis (the smaller arrival). scikit-fmm agrees to
  round-off but for 0.4 % to 6 % of the cells, at ridges where two fronts
  meet and on lines of symmetry, where the extension jumps and scikit-fmm
  at times reads the other neighbour (tests/python/test_skfmm.py). The
  error against the exact extension is scikit-fmm's. Off the interface the
  speed is only carried, so speeds of any sign are taken (within +-1e100).
- eikon extensions, keyword-only: ``solver=`` (an eikon solver offering the
  order; default ``"fmm"``; ``"lsm"`` is often faster for first order on 2
  threads) and ``threads=`` (for the parallel solvers).
"""

from __future__ import annotations

import functools

import numpy as np

from ._eikon import InvalidArgument, solve, solvers

__all__ = ["distance", "travel_time", "extension_velocities"]

# scikit-fmm treats speeds below this (its doubleEpsilon) as masked.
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
        Order of the upwind stencil (default 2, as in scikit-fmm).
    narrow : float, optional
        Narrow band half-width: cells farther than this from the interface
        get no value (masked). 0 (default): no band.
    periodic : bool or sequence of bool, optional
        Axes that wrap around: True for all, or one flag per axis (each
        periodic axis at least 3 cells).
    solver : str, optional
        eikon extension: the eikon solver (``eikon.solvers()``), one that
        offers ``order``; default ``"fmm"``.
    threads : int, optional
        eikon extension: threads for the parallel solvers (fsm, lsm, fim,
        pufmm: first order only).

    Returns
    -------
    d : numpy.ndarray or numpy.ma.MaskedArray of float64, the shape of phi
        The distance to the zero contour, with the sign of phi. A masked
        array, 0 under the mask, if some cell has no value (masked, beyond
        the band, or cut off by masked cells).

    Raises
    ------
    eikon.InvalidArgument (a ValueError)
        No zero contour; bad dx, order, narrow, periodic or dimension.
    """
    problem = _Problem(phi, dx, order, narrow, periodic)
    return problem.solve(None, order, narrow, solver, threads, signed=True)


def travel_time(phi, speed, dx=1.0, self_test=False, order=2, narrow=0.0, periodic=False, *, solver=None,
                threads=None):
    """Return the travel time from the zero contour of phi given the speed.

    Parameters
    ----------
    phi : array_like or numpy.ma.MaskedArray, 1-D to 4-D
        The zero contour of this array is the interface. Masked entries are
        obstacles.
    speed : array_like, the shape of phi
        The propagation speed per cell. Cells with a speed below machine
        epsilon (so zero and negative speeds) are obstacles.
    dx : float or sequence of phi.ndim floats, optional
        The cell length per axis (default 1.0).
    self_test : bool, optional
        Accepted for scikit-fmm compatibility and ignored.
    order : {1, 2}, optional
        Order of the upwind stencil (default 2, as in scikit-fmm).
    narrow : float, optional
        Cells whose travel time exceeds this get no value (masked). 0
        (default): no limit.
    periodic : bool or sequence of bool, optional
        Axes that wrap around: True for all, or one flag per axis (each
        periodic axis at least 3 cells).
    solver : str, optional
        eikon extension: the eikon solver, one that offers ``order``;
        default ``"fmm"``.
    threads : int, optional
        eikon extension: threads for the parallel solvers.

    Returns
    -------
    t : numpy.ndarray or numpy.ma.MaskedArray of float64, the shape of phi
        The travel time, non-negative on both sides of the interface. A
        masked array, 0 under the mask, if some cell has no value (masked,
        an obstacle, beyond ``narrow``, or unreachable).

    Raises
    ------
    eikon.InvalidArgument (a ValueError)
        No zero contour; speed of another shape; bad dx, order, narrow or
        dimension; a bad periodic.
    """
    problem = _Problem(phi, dx, order, narrow, periodic)
    return problem.solve(problem.take_speed(speed), order, narrow, solver, threads, signed=False)


def extension_velocities(phi, speed, dx=1.0, self_test=False, order=2, ext_mask=None, narrow=0.0, periodic=False, *,
                         solver=None, threads=None):
    """Return the signed distance from the zero contour of phi and the speed extended off it.

    The extension f_ext solves grad f_ext . grad d = 0 (Adalsteinsson &
    Sethian 1999): constant along the normals of the interface, from the
    speed at the interface, as scikit-fmm's ``extension_velocities``.

    Parameters
    ----------
    phi : array_like or numpy.ma.MaskedArray, 1-D to 4-D
        The zero contour of this array is the interface. Masked entries are
        obstacles.
    speed : array_like, the shape of phi
        The quantity to extend; only its values next to the interface are
        read (any values, within +-1e100).
    dx : float or sequence of phi.ndim floats, optional
        The cell length per axis (default 1.0).
    self_test : bool, optional
        Accepted for scikit-fmm compatibility and ignored.
    order : {1, 2}, optional
        Order of the upwind stencil of the distance and of the extension
        (default 2).
    ext_mask : array_like of bool, the shape of phi, optional
        Cells whose speed is not used at the interface: where an interface
        cell is in it, the value at a crossing is its neighbour's; where
        the neighbour is, the cell's own.
    narrow : float, optional
        Cells farther than this from the interface get no value (masked).
    periodic : bool or sequence of bool, optional
        Axes that wrap around.
    solver, threads : optional
        eikon extensions, as for ``distance``.

    Returns
    -------
    (d, f_ext) : two numpy.ndarray, or numpy.ma.MaskedArray where some cell
        has no value (masked, beyond the band, cut off), 0 under the mask
        (the same cells in both).

    Raises
    ------
    eikon.InvalidArgument (a ValueError)
        No zero contour; speed or ext_mask of another shape; bad dx, order,
        narrow, periodic or dimension.
    """
    problem = _Problem(phi, dx, order, narrow, periodic)
    values = problem.take_values(speed)
    mask = None
    if ext_mask is not None:
        mask = np.asarray(ext_mask)
        if mask.shape != problem.shape:
            raise InvalidArgument(f"ext_mask has shape {mask.shape}; phi has {problem.shape}")
        mask = mask.astype(bool).reshape(problem.phi.shape)
    return problem.solve(None, order, narrow, solver, threads, signed=True,
                         extension=(values, mask))


class _Problem:
    """phi as eikon solves it: float64, C order, 2-D to 4-D, with its obstacles.

    Attributes
    ----------
    phi : numpy.ndarray
        float64, C-contiguous (the caller's array when it already is, never
        written); a 1-D phi gains a leading axis of extent 1, since eikon
        starts at 2-D.
    spacing : tuple of float
        dx per axis of ``phi``.
    mask : numpy.ndarray of bool or None
        The obstacles; None if there are none.
    shape : tuple of int
        The caller's shape, that of the result.
    """

    def __init__(self, phi, dx, order, narrow, periodic):
        _check_options(order, narrow)
        mask = np.ma.getmask(phi)
        data = np.ascontiguousarray(np.ma.getdata(phi), dtype=np.float64)
        if not 1 <= data.ndim <= 4:
            raise InvalidArgument(f"eikon.skfmm takes a 1-D to 4-D phi, got {data.ndim}-D")
        self.shape = data.shape
        self.spacing = _spacing(dx, data.ndim)
        self.periodic = _periodic_axes(periodic, data.ndim)
        # np.ma.nomask, or a mask of no True, is no obstacle at all.
        self.mask = np.asarray(mask, dtype=bool) if mask is not np.ma.nomask and mask.any() else None
        if data.ndim == 1:
            data = data[np.newaxis, :]
            self.spacing = (1.0,) + self.spacing
            self.periodic = (False,) + self.periodic
            self.mask = None if self.mask is None else self.mask[np.newaxis, :]
        self.phi = data

    def take_values(self, values):
        """A per-cell array given as ``speed``: float64 in C order, in phi's shape (scikit-fmm's shape check)."""
        values = np.ascontiguousarray(np.ma.getdata(values), dtype=np.float64)
        if values.shape != self.shape:
            raise InvalidArgument("phi and speed must have the same shape")
        return values.reshape(self.phi.shape)

    def take_speed(self, speed):
        """The speed, float64 in C order, in phi's shape; its cells below epsilon join the obstacles.

        The caller's array itself when it is float64 and C-contiguous, so
        that eikon reads it without a copy.
        """
        speed = self.take_values(speed)
        slow = speed < _EPS
        if slow.any():
            self.mask = slow if self.mask is None else self.mask | slow
        return speed

    def solve(self, speed, order, narrow, solver, threads, signed, extension=None):
        """March from the interface; the scikit-fmm-shaped result (see distance).

        extension: (values, ext_mask) to extend from the interface (see
        extension_velocities); then the result is (d, f_ext).
        """
        front = _Front(self.phi, self.mask, self.spacing, self.periodic)
        extend = None if extension is None else _front_values(front, self.phi, self.mask, self.spacing,
                                                              self.periodic, *extension)
        # Each side marches |T|; the sign comes back at the end.
        values = np.abs(front.values if speed is None else front.values / speed.ravel()[front.flat])
        options = {"solver": solver or "fmm", "threads": threads, "spacing": self.spacing, "order": order,
                   "limit": narrow if narrow > 0 else None, "periodic": self.periodic}
        if order == 1:
            T, E, complete = _march_once(_speed_for(speed, front.open, self.phi.shape), front.cells, values, options,
                                         extend)
        else:
            across = None if speed is None else _readable_across(front, values, self.periodic)
            T, E, complete = _march_sides(front, speed, values, options, across, extend)
        if signed:
            np.negative(T, out=T, where=front.neg)
        if E is None:
            return _result(T, complete, self.shape)
        missing = np.isinf(T)
        return _result(T, complete, self.shape), _result(E, complete, self.shape, missing)


class _Front:
    """The cells scikit-fmm freezes before marching, with its values.

    Attributes
    ----------
    neg : numpy.ndarray of bool
        phi < 0 outside the obstacles (``pos``, phi > 0, is made when asked).
    open : numpy.ndarray of bool or None
        The cells a march may enter (not masked, not NaN); None: all.
    flat : numpy.ndarray of int64, (k,)
        Flat indices of the frozen cells: phi == 0 (the first ``zeros``), then the interface.
    cells : numpy.ndarray of int64, (k, N)
        The same cells as index rows, for eikon.solve.
    values : numpy.ndarray of float64, (k,)
        Their signed distances: 0 where phi == 0, else
        sign(phi) sqrt(1 / sum_a 1/d_a^2).
    """

    def __init__(self, phi, mask, spacing, periodic):
        # Full-grid passes are the cost here: each is counted (first order: <= 3 of phi).
        self._phi, self._mask = phi, mask
        self.neg = phi < 0
        zero = phi == 0
        if mask is not None:
            self.neg &= ~mask
            zero &= ~mask
        # min propagates NaN: one read of phi, no array written.
        nan = np.isnan(phi.min())
        self.open = None
        if mask is not None or nan:
            self.open = ~mask if mask is not None else np.ones(phi.shape, dtype=bool)
            if nan:
                self.open &= ~np.isnan(phi)
        zeros = np.flatnonzero(zero)
        del zero
        border, values = _interface(phi, mask, self.neg, spacing, periodic)
        if zeros.size == 0 and border.size == 0:
            raise InvalidArgument(_NO_ZERO_CONTOUR)
        self.zeros = zeros.size
        self.flat = np.concatenate([zeros, border])
        self.values = np.concatenate([np.zeros(zeros.size), values])
        self.cells = np.stack(np.unravel_index(self.flat, phi.shape), axis=1)

    @functools.cached_property
    def pos(self):
        """phi > 0 outside the obstacles (second order only needs it)."""
        pos = self._phi > 0
        if self._mask is not None:
            pos &= ~self._mask
        return pos


def _neighbours(flat, coord, extent, stride, periodic):
    """Per side (-1, +1): (inside, at), whether the neighbour along an axis exists and its flat index.

    On a periodic axis it always does: across the border it is the cell at the
    other end. Elsewhere ``at`` is the cell itself where there is none.
    """
    for step, edge in ((-1, coord == 0), (1, coord == extent - 1)):
        if periodic:
            yield np.ones(flat.size, dtype=bool), flat + step * stride - np.where(edge, step * extent * stride, 0)
        else:
            yield ~edge, np.where(edge, flat, flat + step * stride)


def _interface(phi, mask, neg, spacing, periodic):
    """scikit-fmm's interface cells and signed sub-cell distances.

    A cell is on the interface when a neighbour along some axis, neither
    masked, has phi of the opposite sign (product < 0, scikit-fmm's test).
    Along axis a the crossing lies at d = dx_a phi_i / (phi_i - phi_j); the
    nearer side counts, and the axes combine as 1/d^2 = sum_a 1/d_a^2, in
    scikit-fmm's order of operations so that the values are its bits. Only
    the few cells next to a sign change are looked at.

    Returns
    -------
    (flat, values) : int64 (k,), float64 (k,)
    """
    flat = _sign_change_cells(neg, mask, periodic)
    data = phi.ravel()
    here = data[flat]
    dsum = np.zeros(flat.size)
    crossed = np.zeros(flat.size, dtype=bool)
    open_ = None if mask is None else ~mask.ravel()
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        for axis, h in enumerate(spacing):
            stride = phi.strides[axis] // phi.itemsize
            coord = (flat // stride) % phi.shape[axis]
            nearest = np.full(flat.size, np.inf)
            for inside, at in _neighbours(flat, coord, phi.shape[axis], stride, periodic[axis]):
                other = data[at]
                cross = inside & (here * other < 0)
                if open_ is not None:
                    cross &= open_[at]
                nearest = np.minimum(nearest, np.where(cross, h * here / (here - other), np.inf))
                crossed |= cross
            dsum += np.where((nearest > 0) & (nearest < np.inf), 1 / nearest / nearest, 0.0)
        # dsum == 0 only when phi_i / (phi_i - phi_j) underflows: the crossing is at the cell.
        values = np.where(dsum > 0, np.sqrt(1 / dsum), 0.0)
    np.negative(values, out=values, where=here < 0)
    return flat[crossed], values[crossed]


def _front_values(front, phi, mask, spacing, periodic, speed, ext_mask):
    """scikit-fmm's extension values at the frozen cells.

    At phi == 0 the cell's own speed. At an interface cell, per axis the
    speed at the nearer crossing (the first side on a tie), linearly
    interpolated between the cell and its neighbour, or the neighbour's
    where the cell is in ext_mask, or the cell's where the neighbour is;
    the axes combine weighted by 1/d_a^2, d_a the distance to the crossing,
    in scikit-fmm's order of operations. Where d_a^2 underflows the crossing
    is at the cell: the mean of those axes' values alone (scikit-fmm divides
    infinities there); where every d_a does, the cell's own speed.

    Returns
    -------
    numpy.ndarray of float64, (k,), in front.flat order
    """
    data, values = phi.ravel(), speed.ravel()
    flat = front.flat[front.zeros:]
    here, own = data[flat], values[flat]
    num = np.zeros(flat.size)
    den = np.zeros(flat.size)
    on_num = np.zeros(flat.size)
    on_count = np.zeros(flat.size)
    open_ = None if mask is None else ~mask.ravel()
    em = None if ext_mask is None else ext_mask.ravel()
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        for axis, h in enumerate(spacing):
            stride = phi.strides[axis] // phi.itemsize
            coord = (flat // stride) % phi.shape[axis]
            nearest = np.zeros(flat.size)
            carried = np.zeros(flat.size)
            for inside, at in _neighbours(flat, coord, phi.shape[axis], stride, periodic[axis]):
                other = data[at]
                cross = inside & (here * other < 0)
                if open_ is not None:
                    cross &= open_[at]
                d = h * here / (here - other)
                take = cross & ((nearest == 0) | (nearest > d))
                there = values[at]
                v = own + d / h * (there - own)
                if em is not None:
                    v = np.where(em[flat], there, np.where(em[at], own, v))
                nearest = np.where(take, d, nearest)
                carried = np.where(take, v, carried)
            used = nearest != 0
            num += np.where(used, carried / (nearest * nearest), 0.0)
            den += np.where(used, 1 / (nearest * nearest), 0.0)
            # A crossing so near the cell that d^2 underflows outweighs every other: its value alone.
            at_cell = used & (nearest * nearest == 0)
            on_num += np.where(at_cell, carried, 0.0)
            on_count += at_cell
        border = np.where(den != 0, num / den, own)
        border = np.where(on_count > 0, on_num / np.maximum(on_count, 1), border)
    return np.concatenate([values[front.flat[:front.zeros]], border])


def _sign_change_cells(neg, mask, periodic):
    """Flat indices of the unmasked cells whose neighbour along some axis differs in phi < 0.

    A superset of the interface (a zero or NaN neighbour also counts, and in
    flat order the last cell of a row meets the first of the next);
    _interface keeps the true crossings. One contiguous comparison per axis
    on the flat array, then work on the few cells found only; on a periodic
    axis also the first layer against the last.
    """
    flat = neg.ravel()
    found = []
    for axis in range(neg.ndim):
        stride = neg.strides[axis] // neg.itemsize
        lo = np.flatnonzero(flat[:-stride] != flat[stride:])
        found += [lo, lo + stride]
        if periodic[axis]:
            first = np.take(neg, 0, axis=axis)
            where = list(np.nonzero(first != np.take(neg, -1, axis=axis)))
            for layer in (0, neg.shape[axis] - 1):
                cell = where[:axis] + [np.full(where[0].size, layer)] + where[axis:]
                found.append(np.ravel_multi_index(cell, neg.shape))
    cells = np.unique(np.concatenate(found))
    return cells if mask is None else cells[~mask.ravel()[cells]]


def _speed_for(speed, region, shape):
    """The speed eikon solves with: the given one (1 for a distance), 0 outside region.

    region: the cells the march may enter, None for all. The caller's speed
    is passed on untouched when no cell is closed.
    """
    if speed is None:
        return np.ones(shape) if region is None else region.astype(np.float64)
    return speed if region is None else np.where(region, speed, 0.0)


def _march_once(speed, cells, values, options, extend=None):
    """First order: one solve of |T| from every frozen cell.

    A cell off the interface has no neighbour of the other sign, so the two
    sides never meet in a first-order stencil and one solve marches both.

    Returns
    -------
    (T, E, complete) : unsigned arrival (inf where none), the extension of
        ``extend`` (None without), and whether every cell has a value
    """
    T, E, report = _solve(speed, cells, values, options, extend)
    return T, E, report["accepted"] == T.size


def _march_sides(front, speed, values, options, across, extend=None):
    """Second order: one solve per side, each seeing the other side's frozen cells negative.

    scikit-fmm's second-order stencil reads signed values two cells away, so
    a cell next to the interface extrapolates across it, (4 T1 - T2) / 3
    with T2 < 0. Each side is solved with the other side closed but for its
    frozen cells, kept as sources of value -|v| (Dirichlet data of either
    sign: every solver orders negative arrivals below positive ones).

    Parameters
    ----------
    values : numpy.ndarray, (k,)
        |value| of each frozen cell (front.flat order).
    across : numpy.ndarray of bool, (k,), or None
        The frozen cells the other side may read; None: all.
    extend : numpy.ndarray, (k,), or None
        A value per frozen cell to extend, each side from the cells it reads.

    Returns
    -------
    (T, E, complete) : unsigned arrival (inf where none), the extension
        (None without ``extend``), and False (not counted here)
    """
    T = None
    E = None
    # phi == 0 cells (value 0) belong to both sides.
    for side, own in ((front.pos, front.values >= 0), (front.neg, front.values <= 0)):
        seen = ~own if across is None else ~own & across
        seeds = np.where(own, values, -values)
        cells, flat, carried = front.cells, front.flat, extend
        if across is not None:
            seen |= own
            seeds, cells, flat = seeds[seen], cells[seen], flat[seen]
            carried = None if extend is None else extend[seen]
        region = side.copy()
        region.ravel()[flat] = True
        if front.open is not None:
            region &= front.open
        part, part_e, _ = _solve(_speed_for(speed, region, region.shape), cells, seeds, options, carried)
        if T is None:
            T, E = part, part_e
        else:
            np.copyto(T, part, where=side)
            if E is not None:
                np.copyto(E, part_e, where=side)
    return T, E, False


def _readable_across(front, values, periodic):
    """travel_time's rule for reading a frozen cell from the other side.

    scikit-fmm's travel-time marcher holds non-negative times and negates a
    second neighbour across the interface, but reads it only when it is not
    larger than the first neighbour it is read through (T2 <= T1). One solve
    per side cannot choose per direction, so a frozen cell is readable when
    that holds through any of its frozen neighbours of the opposite sign
    (measured closer to scikit-fmm than requiring all).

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
        for inside, neighbour in _neighbours(front.flat, coord, extent, stride, periodic[axis]):
            at = np.minimum(np.searchsorted(sorted_flat, neighbour), sorted_flat.size - 1)
            j = order[at]
            through = inside & (sorted_flat[at] == neighbour) & (front.values[j] * front.values < 0)
            readable |= through & (values <= values[j])
    return readable


def _solve(speed, cells, values, options, extend=None):
    """One eikon.solve with the frozen cells as Dirichlet sources.

    The narrow band is eikon's arrival limit where the solver can stop
    early; otherwise the converged values beyond it are dropped afterwards
    (the same cells: both keep exactly the arrivals within the band, and
    the extension there depends on cells of smaller arrival only).

    Returns
    -------
    (T, E, report) : E the extension of ``extend`` (a value per cell of
        ``cells``), None without it
    """
    limit = options["limit"]
    early = limit is not None and _stops_early(options["solver"])
    result = solve(speed, cells, source_values=values, spacing=options["spacing"], periodic=options["periodic"],
                   solver=options["solver"], order=options["order"], threads=options["threads"],
                   arrival_limit=limit if early else None, extend=extend,
                   extend_order=None if extend is None else 1, precision="double")
    T, E, report = result if extend is not None else (result[0], None, result[1])
    if limit is not None and not early:
        beyond = T > limit
        beyond.ravel()[np.ravel_multi_index(cells.T, T.shape)] = False  # frozen cells keep theirs
        T[beyond] = np.inf
        if E is not None:
            E[beyond] = np.nan
        report["accepted"] -= int(np.count_nonzero(beyond))
    return T, E, report


@functools.cache
def _stops_early(name):
    """Whether the eikon solver name honours an arrival limit (the marching ones do)."""
    return any(info["name"] == name and info["early_stop"] for info in solvers())


def _result(T, complete, shape, missing=None):
    """scikit-fmm's return: a plain array when every cell has a value, else masked with 0 under the mask.

    missing: the cells without a value, where T is not an arrival (an
    extension); default where T is infinite.
    """
    T = T.reshape(shape)
    if complete:
        return T
    missing = np.isinf(T) if missing is None else missing.reshape(shape)
    if not missing.any():
        return T
    T[missing] = 0.0
    return np.ma.MaskedArray(T, missing)


def _check_options(order, narrow):
    """scikit-fmm's checks of order and narrow, with its messages."""
    if order not in (1, 2):
        raise InvalidArgument("order must be 1 or 2")
    if narrow < 0:
        raise InvalidArgument('parameter "narrow" must be greater than or equal to zero.')


def _periodic_axes(periodic, ndim):
    """scikit-fmm's periodic as ndim bools: a bool for every axis, or a sequence of one per axis."""
    if isinstance(periodic, (bool, np.bool_)):
        return (bool(periodic),) * ndim
    if hasattr(periodic, "__len__") and len(periodic) == ndim:
        return tuple(bool(v) for v in periodic)
    raise InvalidArgument('parameter "periodic" must be of type bool or sequence of type bool of length phi.ndim.')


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
