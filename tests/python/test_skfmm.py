"""eikon.skfmm against scikit-fmm itself and against exact distances.

What is asserted, and why the tolerances are what they are (measured with
scikit-fmm 2022.08.15; h is the cell width):

- The frozen interface values (scikit-fmm's sub-cell initialisation) are
  bit for bit scikit-fmm's, 1-D to 4-D, any dx, with masks.
- First order in 2-D the march agrees with scikit-fmm to round-off
  (measured <= 2.7e-13, asserted 1e-11). In 3-D and 4-D too, except where
  scikit-fmm's quadratic takes in a frozen neighbour above the solution (it
  is not upwind there, e.g. spheres through grid nodes): up to 0.3 h.
- Second order: scikit-fmm's gather differs in more ways (it re-updates a
  cell two steps from a newly frozen one, replaces a queued value by a
  larger one, may pair one side's nearer neighbour with the other side's
  second neighbour); the measured differences are listed per case and
  asserted at twice the measurement.
- A slow reference march written here from scikit-fmm's algorithm
  reproduces scikit-fmm bit for bit with scikit-fmm's rules, and eikon.skfmm
  to 1e-12 (measured <= 8e-14) with upwind rules, at first and second order,
  2-D to 4-D, masks, narrow band: those rules are the whole difference.
- Against exact circle, sphere and hypersphere distances: the interface
  estimate is first-order accurate, so either order converges at O(h) in the
  max norm (second order with a smaller constant); the bounds are the
  measured constants.
"""

import heapq
import math

import numpy as np
import pytest

skfmm = pytest.importorskip("skfmm")
import eikon  # noqa: E402
import eikon.skfmm as ek  # noqa: E402


# --------------------------------------------------------------------------
# Cases


def _axes(n, dim):
    """Cell centres on [-1, 1]^dim with n per axis, and the cell width."""
    x = np.linspace(-1.0, 1.0, n)
    return np.meshgrid(*[x] * dim, indexing="ij", sparse=True), float(x[1] - x[0])


def _ball(n, dim, radius=0.5, stretch=None):
    """phi = |x| - radius (a signed distance already), cell width h."""
    X, h = _axes(n, dim)
    stretch = stretch or [1.0] * dim
    return np.sqrt(sum((s * x) ** 2 for s, x in zip(stretch, X))) - radius, h


def _case(name):
    """(phi, dx) of a named case."""
    if name == "circle":
        return _ball(101, 2)
    if name == "circle-quadratic":  # phi not a distance: tests the interpolated crossing
        X, h = _axes(101, 2)
        return X[0] ** 2 + X[1] ** 2 - 0.5**2, h
    if name == "two-circles":
        X, h = _axes(101, 2)
        a = np.hypot(X[0] - 0.4, X[1]) - 0.3
        b = np.hypot(X[0] + 0.4, X[1] + 0.2) - 0.25
        return np.minimum(a, b), h
    if name == "ellipse-anisotropic":
        X, h = _axes(101, 2)
        return np.hypot(X[0], 0.5 * X[1]) - 0.3, [h, 0.6 * h]
    if name == "masked":
        phi, h = _ball(101, 2, 0.3)
        X, _ = _axes(101, 2)
        wall = (np.abs(X[0] - 0.5) < 0.05) & (X[1] < 0.6)
        return np.ma.MaskedArray(phi, wall), h
    if name == "random":  # many small interfaces
        return np.random.default_rng(1).standard_normal((40, 50)), 1.0
    if name == "line-1d":  # phi == 0 exactly at one cell
        return np.linspace(-1.0, 2.0, 31), 0.1
    if name == "sphere":
        return _ball(31, 3)
    if name == "sphere-anisotropic":
        phi, h = _ball(31, 3, 0.4)
        return phi, [h, 1.3 * h, 0.7 * h]
    if name == "hypersphere":
        return _ball(13, 4)
    raise KeyError(name)


def _max_diff(a, b):
    """max |a - b| after checking that both are the same kind of result with the same mask."""
    assert type(a) is type(b)
    assert a.dtype == b.dtype == np.float64
    assert np.array_equal(np.ma.getmaskarray(a), np.ma.getmaskarray(b))
    return float(np.max(np.abs(np.ma.getdata(a) - np.ma.getdata(b)), initial=0.0))


# --------------------------------------------------------------------------
# Against scikit-fmm


@pytest.mark.parametrize("name", ["circle", "two-circles", "ellipse-anisotropic", "masked", "random", "sphere",
                                  "sphere-anisotropic", "hypersphere", "line-1d"])
def test_interface_values_are_scikit_fmms_bits(name):
    # A band narrower than any value keeps only the frozen interface cells.
    phi, dx = _case(name)
    ours = ek.distance(phi, dx=dx, order=1, narrow=1e-300)
    theirs = skfmm.distance(phi, dx=dx, order=1, narrow=1e-300)
    assert isinstance(ours, np.ma.MaskedArray)
    np.testing.assert_array_equal(np.ma.getmaskarray(ours), np.ma.getmaskarray(theirs))
    np.testing.assert_array_equal(ours.data, theirs.data)
    assert np.count_nonzero(~ours.mask) > 0


# Measured max |eikon - skfmm| (order 1, order 2) per case, for the record;
# the asserted bounds are about twice these, 1e-11 where the measurement is round-off.
AGREEMENT = {
    "circle": (2.0e-14, 9.5e-5),
    "circle-quadratic": (2.1e-14, 1.04e-4),
    "two-circles": (4.8e-14, 5.8e-5),
    "ellipse-anisotropic": (5.1e-14, 8.9e-6),
    "masked": (2.7e-13, 3.8e-7),
    "line-1d": (3.6e-15, 1.9e-14),
    "sphere": (1.4e-14, 2.9e-5),
    "sphere-anisotropic": (1.3e-3, 6.3e-3),  # first order: scikit-fmm's update is not upwind at some cells
    "hypersphere": (9.3e-15, 2.2e-3),
}


def _bound(measured):
    """The asserted bound for a measured difference: 1e-11 for round-off, else twice it."""
    return 1e-11 if measured < 1e-12 else 2.0 * measured


@pytest.mark.parametrize("order", [1, 2])
@pytest.mark.parametrize("name", sorted(AGREEMENT))
def test_distance_agrees_with_scikit_fmm(name, order):
    phi, dx = _case(name)
    diff = _max_diff(ek.distance(phi, dx=dx, order=order), skfmm.distance(phi, dx=dx, order=order))
    assert diff <= _bound(AGREEMENT[name][order - 1])


def test_random_field_first_order_agrees_with_scikit_fmm():
    # Second order on this field meets scikit-fmm's side-mixing gather
    # (differences up to 0.44 cell): see the reference tests.
    phi, dx = _case("random")
    assert _max_diff(ek.distance(phi, dx=dx, order=1), skfmm.distance(phi, dx=dx, order=1)) <= 1e-11


def _speeds(phi):
    """Named speed fields of phi's shape."""
    X = np.meshgrid(*[np.linspace(-1.0, 1.0, n) for n in phi.shape], indexing="ij")
    slow = np.ones(phi.shape)
    slow[(np.abs(X[0] - 0.7) < 0.05) & (X[1] < 0.5)] = 0.0  # an obstacle by speed
    return {"unit": np.ones(phi.shape), "ramp": 1.0 + 0.5 * X[0], "wave": 1.0 + 0.5 * np.sin(3.0 * X[1]),
            "zero-speed": slow}


# Measured max |eikon - skfmm| (order 1, order 2) of travel_time on the circle.
TRAVEL_AGREEMENT = {"unit": (2.0e-14, 1.27e-4), "ramp": (3.2e-14, 3.56e-4), "wave": (7.7e-14, 3.66e-4),
                    "zero-speed": (2.7e-13, 1.27e-4)}


@pytest.mark.parametrize("order", [1, 2])
@pytest.mark.parametrize("speed", sorted(TRAVEL_AGREEMENT))
def test_travel_time_agrees_with_scikit_fmm(speed, order):
    phi, h = _case("circle")
    F = _speeds(phi)[speed]
    diff = _max_diff(ek.travel_time(phi, F, dx=h, order=order), skfmm.travel_time(phi, F, dx=h, order=order))
    assert diff <= _bound(TRAVEL_AGREEMENT[speed][order - 1])


# Measured (order 1, order 2); first order: scikit-fmm's update is not upwind at some cells.
TRAVEL_3D_AGREEMENT = (3.3e-4, 6.9e-3)


@pytest.mark.parametrize("order", [1, 2])
def test_travel_time_anisotropic_3d_agrees_with_scikit_fmm(order):
    phi, h = _ball(25, 3)
    X, _ = _axes(25, 3)
    F = np.broadcast_to(1.0 + 0.3 * X[2], phi.shape)
    dx = [h, 0.8 * h, 1.2 * h]
    diff = _max_diff(ek.travel_time(phi, F, dx=dx, order=order), skfmm.travel_time(phi, F, dx=dx, order=order))
    assert diff <= _bound(TRAVEL_3D_AGREEMENT[order - 1])


@pytest.mark.parametrize("order", [1, 2])
def test_narrow_band_matches_scikit_fmm(order):
    phi, h = _case("circle")
    # A band edge between cell values: a value on it would be a round-off tie.
    ours = ek.distance(phi, dx=h, order=order, narrow=0.213)
    theirs = skfmm.distance(phi, dx=h, order=order, narrow=0.213)
    assert isinstance(ours, np.ma.MaskedArray) and isinstance(theirs, np.ma.MaskedArray)
    if order == 1:
        assert _max_diff(ours, theirs) <= 1e-11
    else:
        # The band edge may fall either side of a cell whose values differ by ~1e-4.
        edge = np.abs(np.abs(np.ma.getdata(theirs)) - 0.213) < 2e-4
        assert np.array_equal(ours.mask | edge, theirs.mask | edge)
        both = ~ours.mask & ~theirs.mask
        assert np.max(np.abs(ours.data - theirs.data)[both]) <= _bound(AGREEMENT["circle"][1])
    assert np.all(np.abs(ours[~ours.mask]) <= 0.213)
    assert np.all(ours.data[ours.mask] == 0.0)


# --------------------------------------------------------------------------
# A reference march: scikit-fmm's algorithm, with its rules or upwind rules


def _reference(phi, dx, order, upwind, narrow=0.0):
    """The slow reference march's signed distance, NaN where none (masked, beyond narrow)."""
    return _ReferenceMarch(phi, dx, order, upwind).run(narrow)


class _ReferenceMarch:
    """A slow fast march written from scikit-fmm's algorithm (2-D to 4-D, flat C-order indices).

    upwind=False follows scikit-fmm's rules: one quadratic over the nearest
    frozen neighbour of every axis, solved in scikit-fmm's order of
    operations (ties between values steer the march) with the root chosen by
    the sign of phi; a queued value replaced by each new update; the second
    neighbour kept from the first side that offered one; cells two steps
    beyond a newly frozen one re-updated; cells of equal value frozen
    together. upwind=True uses eikon.skfmm's rules: axes whose value is not
    below the solution drop out, a queued value only decreases, the second
    neighbour comes from the side of the first (a side reads its own cells
    and the other side's interface cells), no re-update two steps out.
    """

    def __init__(self, phi, dx, order, upwind):
        self.mask = np.ma.getmaskarray(phi).ravel()
        self.data = np.ma.getdata(phi).astype(float).ravel()
        self.shape = np.shape(phi)
        self.dims = range(len(self.shape))
        self.dx = np.broadcast_to(np.asarray(dx, dtype=float), (len(self.shape),))
        self.strides = [int(np.prod(self.shape[a + 1:])) for a in self.dims]
        self.coords = np.stack(np.unravel_index(np.arange(self.data.size), self.shape), axis=1)
        self.order, self.upwind = order, upwind
        self.value = np.zeros(self.data.size)
        self.frozen = (self.data == 0) & ~self.mask
        self.heap, self.queued = [], {}

    def neighbour(self, i, axis, step):
        """The unmasked cell step cells from i along axis, or -1."""
        c = self.coords[i][axis] + step
        j = i + step * self.strides[axis]
        return j if 0 <= c < self.shape[axis] and not self.mask[j] else -1

    def run(self, narrow):
        self.freeze_interface()
        self.initial = self.frozen.copy()
        for i in np.flatnonzero(~self.frozen & ~self.mask):  # the first narrow band
            if any(self.frozen[j] for a in self.dims for s in (-1, 1) if (j := self.neighbour(i, a, s)) >= 0):
                self.offer(i, self.update(i, self.order))
        while (top := self.live_top()) is not None and not (narrow and top[0] > narrow):
            for i in self.freeze_batch(top[0]):
                self.update_around(i)
        out = self.value.copy()
        out[~self.frozen] = np.nan
        return out.reshape(self.shape)

    def freeze_interface(self):
        """phi == 0 stays 0; next to a sign change, 1/d^2 = sum_a 1/d_a^2 (the nearer crossing per axis)."""
        data, frozen = self.data, self.frozen
        for i in np.flatnonzero(~frozen & ~self.mask):
            dsum, border = 0.0, False
            for axis in self.dims:
                nearest = math.inf
                for step in (-1, 1):
                    j = self.neighbour(i, axis, step)
                    if j >= 0 and data[i] * data[j] < 0:
                        border = True
                        nearest = min(nearest, self.dx[axis] * data[i] / (data[i] - data[j]))
                if 0 < nearest < math.inf:
                    dsum += 1 / nearest / nearest
            if border:
                self.value[i] = math.copysign(math.sqrt(1 / dsum), data[i])
                frozen[i] = True

    def usable(self, i, k, first):
        """Whether frozen k, two steps from i beyond the neighbour of value first, gives second order."""
        if not self.upwind:  # scikit-fmm: not farther from the interface than first, signs as they are
            value = self.value[k]
            return (value <= first and first >= 0) or (value >= first and first <= 0)
        sign = 1.0 if self.data[i] > 0 else -1.0
        return sign * self.value[k] <= sign * first and (self.data[k] * self.data[i] >= 0 or self.initial[k])

    def terms(self, i, order):
        """(value, 1/dx^2 of the axis, second order?) per axis with a frozen neighbour."""
        out = []
        for axis in self.dims:
            first = second = None
            for step in (-1, 1):
                j = self.neighbour(i, axis, step)
                if j >= 0 and self.frozen[j] and (first is None or abs(self.value[j]) < abs(first)):
                    first = self.value[j]
                    if self.upwind:
                        second = None
                    k = self.neighbour(i, axis, 2 * step) if order == 2 else -1
                    if k >= 0 and self.frozen[k] and self.usable(i, k, first):
                        second = self.value[k]
            idx2 = 1 / self.dx[axis] / self.dx[axis]
            if second is not None:
                out.append(((1.0 / 3.0) * (4 * first - second), idx2, True))
            elif first is not None:
                out.append((first, idx2, False))
        return out

    def update(self, i, order):
        """The tentative signed value of cell i from its frozen neighbours."""
        sign = 1.0 if self.data[i] > np.finfo(float).eps else -1.0
        terms = [(v, idx2 * (2.25 if two else 1.0)) for v, idx2, two in self.terms(i, order)]
        if self.upwind:  # add axes in increasing |value| while they are below the solution
            a = b = c = 0.0
            s = None
            for v, coef in sorted((sign * v, coef) for v, coef in terms):
                if s is not None and s <= v:
                    break
                a, b, c = a + coef, b + coef * v, c + coef * v * v
                s = (b + math.sqrt(max(b * b - a * (c - 1), 0.0))) / a
            return sign * s
        a = b = c = 0.0
        for v, coef in terms:
            a += coef
            b -= coef * 2 * v
            c += coef * (v * v)
        c -= 1
        det = b * b - 4 * a * c
        if det >= 0:
            return (-b + sign * math.sqrt(det)) / 2.0 / a
        # scikit-fmm's fallbacks: second order to first, first to the quadratic's minimum.
        return self.update(i, 1) if order == 2 else -b / (2.0 * a)

    def offer(self, i, d):
        if self.upwind and i in self.queued and abs(d) >= abs(self.queued[i]):
            return
        self.queued[i] = self.value[i] = d
        heapq.heappush(self.heap, (abs(d), i))

    def live_top(self):
        """The smallest live queued (key, cell), left queued; None if there is none."""
        heap = self.heap
        while heap and (self.frozen[heap[0][1]] or abs(self.queued[heap[0][1]]) != heap[0][0]):
            heapq.heappop(heap)  # a stale entry
        return heap[0] if heap else None

    def freeze_batch(self, key):
        """Freeze the queued cells of value key: all of them (scikit-fmm) or the first (eikon)."""
        batch = []
        while (top := self.live_top()) is not None and top[0] == key and not (self.upwind and batch):
            heapq.heappop(self.heap)
            self.frozen[top[1]] = True
            batch.append(top[1])
        return batch

    def update_around(self, i):
        """Update the open neighbours of newly frozen i (and, by scikit-fmm's rules, those two steps out)."""
        for axis in self.dims:
            for step in (-1, 1):
                j = self.neighbour(i, axis, step)
                if j >= 0 and not self.frozen[j] and (d := self.update(j, self.order)):
                    self.offer(j, d)
                if self.order == 2 and not self.upwind and j >= 0 and self.frozen[j]:
                    k = self.neighbour(i, axis, 2 * step)
                    if k >= 0 and not self.frozen[k] and k in self.queued and (d := self.update(k, 2)):
                        self.offer(k, d)


def _reference_case(name):
    """Small cases for the slow reference march."""
    if name == "circle":
        return _ball(41, 2)
    if name == "circle-anisotropic":
        phi, h = _ball(41, 2, 0.45)
        return phi, [h, 0.7 * h]
    if name == "masked":
        phi, h = _ball(41, 2, 0.3)
        X, _ = _axes(41, 2)
        return np.ma.MaskedArray(phi, (np.abs(X[0] - 0.5) < 0.06) & (X[1] < 0.6)), h
    if name == "random":
        return np.random.default_rng(1).standard_normal((20, 25)), 1.0
    if name == "sphere":  # scikit-fmm's first order is not upwind here
        return _ball(21, 3)
    if name == "hypersphere":
        phi, h = _ball(9, 4)
        return phi, [h, 1.1 * h, 0.9 * h, 1.2 * h]
    raise KeyError(name)


def _nan_max_diff(a, b):
    """max |a - b| where both have values, after checking that they have values at the same cells."""
    assert np.array_equal(np.isnan(a), np.isnan(b))
    return float(np.nanmax(np.abs(a - b)))


REFERENCE_CASES = ["circle", "circle-anisotropic", "masked", "random", "sphere", "hypersphere"]


@pytest.mark.parametrize("order", [1, 2])
@pytest.mark.parametrize("name", REFERENCE_CASES)
def test_reference_with_scikit_fmm_rules_is_scikit_fmm(name, order):
    phi, dx = _reference_case(name)
    theirs = np.ma.filled(skfmm.distance(phi, dx=dx, order=order), np.nan)
    # Bit for bit: the reference does scikit-fmm's arithmetic in its order.
    np.testing.assert_array_equal(_reference(phi, dx, order, upwind=False), theirs)


@pytest.mark.parametrize("order", [1, 2])
@pytest.mark.parametrize("name", REFERENCE_CASES)
def test_eikon_is_the_reference_with_upwind_rules(name, order):
    phi, dx = _reference_case(name)
    ours = np.ma.filled(ek.distance(phi, dx=dx, order=order), np.nan)
    assert _nan_max_diff(_reference(phi, dx, order, upwind=True), ours) <= 1e-12


def test_reference_narrow_band_with_upwind_rules():
    phi, h = _reference_case("circle")
    ours = np.ma.filled(ek.distance(phi, dx=h, order=2, narrow=0.163), np.nan)
    assert _nan_max_diff(_reference(phi, h, 2, upwind=True, narrow=0.163), ours) <= 1e-12


# --------------------------------------------------------------------------
# Against exact distances


# Measured max |d - exact| / h away from the centre (|x| > 0.2), per (dim, order),
# at the resolutions tested; both orders are O(h) because the interface
# initialisation is first-order accurate.
EXACT_ERROR = {(2, 1): 0.41, (2, 2): 0.21, (3, 1): 0.77, (3, 2): 0.34, (4, 1): 1.07, (4, 2): 0.31}


@pytest.mark.parametrize("dim,sizes", [(2, (51, 101, 201)), (3, (21, 41)), (4, (9, 13, 17))])
@pytest.mark.parametrize("order", [1, 2])
def test_distance_to_circle_sphere_and_hypersphere(dim, sizes, order):
    errors = []
    for n in sizes:
        phi, h = _ball(n, dim)
        d = ek.distance(phi, dx=h, order=order)
        away = phi > 0.2 - 0.5  # |x| > 0.2: the centre is a kink of the distance
        error = float(np.max(np.abs(d - phi)[away]))
        assert error <= 1.1 * EXACT_ERROR[(dim, order)] * h
        errors.append(error)
    # Halving h must shrink the error (first-order convergence).
    assert errors[-1] < 0.75 * errors[0]


@pytest.mark.parametrize("dim,n", [(2, 201), (3, 41)])
def test_second_order_is_more_accurate_than_first(dim, n):
    phi, h = _ball(n, dim)
    away = phi > 0.2 - 0.5
    error = [float(np.max(np.abs(ek.distance(phi, dx=h, order=o) - phi)[away])) for o in (1, 2)]
    assert error[1] < 0.6 * error[0]


# --------------------------------------------------------------------------
# scikit-fmm's semantics


def test_signs_follow_phi_and_zero_stays_zero():
    phi, h = _case("line-1d")
    d = ek.distance(phi, dx=h)
    assert isinstance(d, np.ndarray) and not isinstance(d, np.ma.MaskedArray)
    assert d.shape == phi.shape
    assert np.all(np.sign(d) == np.sign(phi))
    np.testing.assert_allclose(d, phi, atol=1e-12)  # phi is already a distance on a line


def test_travel_time_is_non_negative_on_both_sides():
    phi, h = _case("circle")
    t = ek.travel_time(phi, np.full(phi.shape, 2.0), dx=h, order=1)
    assert np.all(t >= 0)
    np.testing.assert_allclose(t, np.abs(ek.distance(phi, dx=h, order=1)) / 2.0, rtol=1e-14)


def test_unit_speed_travel_time_is_the_distance_bit_for_bit():
    phi, h = _case("two-circles")
    np.testing.assert_array_equal(ek.travel_time(phi, np.ones(phi.shape), dx=h, order=1),
                                  np.abs(ek.distance(phi, dx=h, order=1)))


def test_masked_cells_are_obstacles_and_masked_in_the_result():
    phi, h = _case("masked")
    d = ek.distance(phi, dx=h)
    assert isinstance(d, np.ma.MaskedArray)
    np.testing.assert_array_equal(d.mask, phi.mask)
    assert np.all(d.data[d.mask] == 0.0)
    # Behind the wall the distance is longer than the straight line.
    unmasked = ek.distance(phi.data, dx=h)
    assert np.max(d - unmasked) > 0.1


def test_speeds_below_epsilon_are_obstacles():
    phi, h = _case("circle")
    F = np.ones(phi.shape)
    F[10:20, 10:20] = 1e-17
    F[30:35, 80:85] = -1.0
    t = ek.travel_time(phi, F, dx=h)
    theirs = skfmm.travel_time(phi, F, dx=h)
    np.testing.assert_array_equal(t.mask, theirs.mask)
    assert t.mask[15, 15] and t.mask[32, 82] and not t.mask[50, 50]


def test_unreachable_region_is_masked():
    phi, h = _ball(41, 2, 0.3)
    ring = np.abs(phi - 0.4) < 0.05  # a closed ring around the circle
    d = ek.distance(np.ma.MaskedArray(phi, ring), dx=h, order=1)
    theirs = skfmm.distance(np.ma.MaskedArray(phi, ring), dx=h, order=1)
    outside = phi > 0.45
    assert np.all(d.mask[outside]) and np.array_equal(d.mask, theirs.mask)


@pytest.mark.parametrize("order", [1, 2])
def test_nan_in_phi_is_an_obstacle(order):
    phi, h = _ball(41, 2)
    phi[5:8, 5:8] = np.nan
    d = ek.distance(phi, dx=h, order=order)
    assert isinstance(d, np.ma.MaskedArray) and np.count_nonzero(d.mask) == 9 and d.mask[5:8, 5:8].all()
    as_masked = ek.distance(np.ma.MaskedArray(phi, np.isnan(phi)), dx=h, order=order)
    np.testing.assert_array_equal(d, as_masked)
    np.testing.assert_array_equal(d.mask, as_masked.mask)


def test_plain_array_unless_some_cell_has_no_value():
    phi, h = _case("circle")
    assert type(ek.distance(np.ma.MaskedArray(phi), dx=h)) is np.ndarray
    assert type(ek.distance(np.ma.MaskedArray(phi, np.zeros(phi.shape, bool)), dx=h)) is np.ndarray
    assert type(ek.distance(phi, dx=h, narrow=10.0)) is np.ndarray
    assert type(ek.distance(phi, dx=h, narrow=0.1)) is np.ma.MaskedArray


def test_inputs_are_not_modified_and_any_array_like_is_taken():
    phi, h = _case("circle")
    before = phi.copy()
    ek.distance(phi, dx=h)
    np.testing.assert_array_equal(phi, before)
    as_list = ek.distance(phi.tolist(), dx=h, order=1)
    as_float32 = ek.distance(phi.astype(np.float32), dx=h, order=1)
    assert as_list.dtype == as_float32.dtype == np.float64
    np.testing.assert_array_equal(as_list, ek.distance(phi, dx=h, order=1))
    assert _max_diff(as_float32, skfmm.distance(phi.astype(np.float32), dx=h, order=1)) <= 1e-11


def test_all_zero_phi_is_zero_everywhere():
    np.testing.assert_array_equal(ek.distance(np.zeros((4, 5))), skfmm.distance(np.zeros((4, 5))))


def test_scalar_dx_as_numpy_float_is_accepted():
    phi, h = _case("circle")
    np.testing.assert_array_equal(ek.distance(phi, dx=np.float64(h)), ek.distance(phi, dx=h))


def test_positional_arguments_follow_scikit_fmm():
    phi, h = _case("circle")
    # distance(phi, dx, self_test, order, narrow, periodic)
    np.testing.assert_array_equal(ek.distance(phi, h, False, 1, 0.0, False), ek.distance(phi, dx=h, order=1))
    F = np.ones(phi.shape)
    np.testing.assert_array_equal(ek.travel_time(phi, F, h, True, 1), ek.travel_time(phi, F, dx=h, order=1))


# --------------------------------------------------------------------------
# Errors, as scikit-fmm raises them


@pytest.mark.parametrize("call", [
    lambda m: m.distance(np.ones((5, 5))),
    lambda m: m.distance(np.ma.MaskedArray(np.array([[-1.0, 1.0]]), [[True, True]])),
    lambda m: m.travel_time(np.ones((5, 5)), np.ones((5, 5))),
])
def test_no_zero_contour_raises_value_error_like_scikit_fmm(call):
    with pytest.raises(ValueError) as theirs:
        call(skfmm)
    with pytest.raises(eikon.InvalidArgument) as ours:
        call(ek)
    assert isinstance(ours.value, ValueError)
    assert str(ours.value) == str(theirs.value)


@pytest.mark.parametrize("kwargs", [{"order": 3}, {"narrow": -1.0}, {"dx": [1.0, 2.0, 3.0]}, {"dx": 0.0},
                                    {"dx": [1.0, -1.0]}])
def test_bad_arguments_raise_value_error_like_scikit_fmm(kwargs):
    phi, _ = _ball(11, 2)
    with pytest.raises(ValueError) as theirs:
        skfmm.distance(phi, **kwargs)
    with pytest.raises(eikon.InvalidArgument) as ours:
        ek.distance(phi, **kwargs)
    assert str(ours.value) == str(theirs.value)


def test_speed_of_another_shape_raises_value_error_like_scikit_fmm():
    phi, _ = _ball(11, 2)
    with pytest.raises(ValueError, match="same shape"):
        skfmm.travel_time(phi, np.ones((3, 3)))
    with pytest.raises(eikon.InvalidArgument, match="phi and speed must have the same shape"):
        ek.travel_time(phi, np.ones((3, 3)))


def _torus_circle(n, centre, radius, periodic):
    """phi of a circle on [-1, 1]^2 (n cells per axis) that crosses the borders: the
    distance to the nearest of its images along the periodic axes, so that phi itself wraps."""
    x = np.linspace(-1.0, 1.0, n)
    h = float(x[1] - x[0])
    X = np.meshgrid(x, x, indexing="ij", sparse=True)
    period = n * h
    phi = np.inf
    for i in (-1, 0, 1) if periodic[0] else (0,):
        for j in (-1, 0, 1) if periodic[1] else (0,):
            phi = np.minimum(phi, np.hypot(X[0] - centre[0] - i * period, X[1] - centre[1] - j * period) - radius)
    return phi, h


# Measured max |eikon - skfmm| with periodic axes (order 1, order 2): as without them.
PERIODIC_AGREEMENT = {"distance": (1.5e-13, 3.6e-4), "travel_time": (1.8e-13, 4.1e-4)}


@pytest.mark.parametrize("order", [1, 2])
@pytest.mark.parametrize("periodic", [True, (True, False), [0, 1]])
@pytest.mark.parametrize("kind", sorted(PERIODIC_AGREEMENT))
def test_periodic_axes_agree_with_scikit_fmm(kind, periodic, order):
    flags = (periodic,) * 2 if isinstance(periodic, bool) else tuple(bool(p) for p in periodic)
    phi, h = _torus_circle(101, (0.9, -0.85), 0.3, flags)
    if kind == "distance":
        ours = ek.distance(phi, dx=h, order=order, periodic=periodic)
        theirs = skfmm.distance(phi, dx=h, order=order, periodic=periodic)
    else:
        F = np.broadcast_to(1.0 + 0.5 * np.sin(3.0 * np.linspace(-1.0, 1.0, 101)), phi.shape)
        ours = ek.travel_time(phi, F, dx=h, order=order, periodic=periodic)
        theirs = skfmm.travel_time(phi, F, dx=h, order=order, periodic=periodic)
    assert _max_diff(ours, theirs) <= _bound(PERIODIC_AGREEMENT[kind][order - 1])
    # The wrap matters: without it the far side is another answer.
    assert _max_diff(ek.distance(phi, dx=h, order=order), skfmm.distance(phi, dx=h, order=order, periodic=periodic)) > 0.1


def test_periodic_interface_forms_across_the_border_like_scikit_fmm():
    # phi that does not wrap: its sign changes between the last and first
    # rows, an interface only a periodic axis sees (first order: round-off).
    phi, h = _torus_circle(101, (0.9, -0.85), 0.3, (False, False))
    for periodic in (True, (True, False), (False, True)):
        assert _max_diff(ek.distance(phi, dx=h, order=1, periodic=periodic),
                         skfmm.distance(phi, dx=h, order=1, periodic=periodic)) <= 1e-11
        mask = np.zeros(phi.shape, dtype=bool)
        mask[40:45, :60] = True
        masked = np.ma.MaskedArray(phi, mask)
        assert _max_diff(ek.distance(masked, dx=h, order=1, periodic=periodic),
                         skfmm.distance(masked, dx=h, order=1, periodic=periodic)) <= 1e-11


@pytest.mark.parametrize("periodic", [(True,), (True, False, True), "yes"])
def test_bad_periodic_raises_value_error_like_scikit_fmm(periodic):
    phi, _ = _ball(11, 2)
    with pytest.raises(ValueError) as theirs:
        skfmm.distance(phi, periodic=periodic)
    with pytest.raises(eikon.InvalidArgument) as ours:
        ek.distance(phi, periodic=periodic)
    assert str(ours.value) == str(theirs.value)


def test_periodic_axis_of_two_cells_is_refused():
    phi = np.array([[-1.0, 1.0, 1.0, 1.0], [1.0, 1.0, 1.0, 1.0]])
    with pytest.raises(eikon.InvalidArgument, match="periodic axis 0 is 2; a periodic axis needs at least 3 cells"):
        ek.distance(phi, periodic=True)
    assert ek.distance(phi, periodic=(False, True)).shape == phi.shape


def test_periodic_false_per_axis_is_accepted():
    phi, h = _ball(11, 2)
    np.testing.assert_array_equal(ek.distance(phi, dx=h, periodic=(False, False)), ek.distance(phi, dx=h))


def test_five_dimensions_are_refused():
    phi = np.ones((3,) * 5)
    phi[0] = -1.0
    with pytest.raises(eikon.InvalidArgument, match="1-D to 4-D"):
        ek.distance(phi)


# --------------------------------------------------------------------------
# eikon extensions: solver= and threads=


@pytest.mark.parametrize("solver", ["fmm-binary", "fsm", "lsm", "fim"])
def test_other_exact_solvers_give_the_first_order_solution(solver):
    phi, h = _case("masked")
    reference = ek.distance(phi, dx=h, order=1)
    other = ek.distance(phi, dx=h, order=1, solver=solver, threads=2)
    # fmm-binary is the same march; the iterative solvers converge to 1e-12 relative.
    assert _max_diff(other, reference) <= (0.0 if solver == "fmm-binary" else 1e-10)


@pytest.mark.parametrize("narrow", [0.213, 1e-300])  # 1e-300: interface cells only, which keep their values
@pytest.mark.parametrize("solver", ["fsm", "lsm"])
def test_narrow_band_with_a_solver_that_cannot_stop_early(solver, narrow):
    phi, h = _case("circle")
    reference = ek.distance(phi, dx=h, order=1, narrow=narrow)
    ours = ek.distance(phi, dx=h, order=1, narrow=narrow, solver=solver, threads=2)
    assert _max_diff(ours, reference) <= 1e-10
    assert np.count_nonzero(~ours.mask) > 0


def test_second_order_with_a_first_order_solver_is_refused():
    phi, h = _case("circle")
    with pytest.raises(eikon.InvalidArgument):
        ek.distance(phi, dx=h, order=2, solver="fsm")


# --------------------------------------------------------------------------
# extension_velocities


def _extension_speed(phi):
    """A smooth speed over the grid, to be extended off the interface."""
    idx = np.indices(np.shape(phi)).astype(float)
    return 1.0 + 0.3 * np.sin(0.2 * idx[0]) + 0.2 * np.cos(0.15 * idx[-1])


def _extension_reference(d, seeds, dx):
    """The extension from the frozen cells (``seeds``, masked elsewhere), cells taken in increasing |d|.

    Each cell's value is the first-order weighted mean over the axes of the
    upwind neighbour's value (the smaller T below the cell's, the lower
    side on a tie), weight (T - T_n) / h^2: Adalsteinsson & Sethian's
    scheme, as scikit-fmm's finalizePoint computes it.
    """
    shape = d.shape
    T = np.abs(np.ma.getdata(d)).ravel()
    valid = ~np.ma.getmaskarray(d).ravel()
    E = np.where(np.ma.getmaskarray(seeds).ravel(), np.nan, np.ma.getdata(seeds).ravel())
    dx = np.broadcast_to(np.asarray(dx, dtype=float), (len(shape),))
    strides = [int(np.prod(shape[a + 1:])) for a in range(len(shape))]
    for i in np.lexsort((np.arange(T.size), T)):
        if not valid[i] or not np.isnan(E[i]):
            continue
        cell = np.unravel_index(i, shape)
        num = den = 0.0
        for a, h in enumerate(dx):
            pick = None
            for side in (-1, 1):
                j = i + side * strides[a]
                if 0 <= cell[a] + side < shape[a] and valid[j] and T[j] < T[i] and (pick is None or T[j] < T[pick]):
                    pick = j
            if pick is not None:
                w = (T[i] - T[pick]) / (h * h)
                num += w * E[pick]
                den += w
        E[i] = num / den
    return E.reshape(shape)


EXTENSION_CASES = ["circle", "two-circles", "ellipse-anisotropic", "masked", "random", "sphere", "hypersphere"]


@pytest.mark.parametrize("name", EXTENSION_CASES + ["line-1d"])
def test_extension_values_at_the_interface_are_scikit_fmms_bits(name):
    phi, dx = _case(name)
    speed = _extension_speed(phi)
    ext_mask = np.zeros(np.shape(phi), dtype=bool)
    ext_mask[..., ::3] = True
    for mask in (None, ext_mask):
        ours = ek.extension_velocities(phi, speed, dx=dx, order=1, narrow=1e-300, ext_mask=mask)[1]
        theirs = skfmm.extension_velocities(phi, speed, dx=dx, order=1, narrow=1e-300,
                                            ext_mask=None if mask is None else mask.astype(int))[1]
        np.testing.assert_array_equal(ours.mask, theirs.mask)
        np.testing.assert_array_equal(ours.data, theirs.data)


@pytest.mark.parametrize("order", [1, 2])
@pytest.mark.parametrize("name", EXTENSION_CASES)
def test_extension_is_the_upwind_scheme_on_its_distance(name, order):
    phi, dx = _case(name)
    speed = _extension_speed(phi)
    seeds = ek.extension_velocities(phi, speed, dx=dx, order=1, narrow=1e-300)[1]
    d, f = ek.extension_velocities(phi, speed, dx=dx, order=order)
    valid = ~np.ma.getmaskarray(f)
    assert np.max(np.abs(np.ma.getdata(f) - _extension_reference(d, seeds, dx))[valid]) <= 1e-12
    assert _max_diff(d, ek.distance(phi, dx=dx, order=order)) == 0.0


# Measured share of cells where eikon and scikit-fmm 2022.08.15 differ (by
# more than 1e-9 at first order, 1e-3 at second, where the distances differ
# by ~1e-4), (order 1, order 2). On the circles the reference reproduces
# scikit-fmm too: a cell whose two neighbours' arrivals differ in the last
# bits (lines of symmetry) may take the other one's value, where the
# extension jumps. At ridges (two-circles, random) and in 4-D at second
# order scikit-fmm reads a neighbour that is not the upwind one.
EXTENSION_AGREEMENT = {"circle": (0.0037, 0.0037), "two-circles": (0.058, 0.029), "ellipse-anisotropic": (0.0059, 0.0077),
                       "masked": (0.0050, 0.0021), "random": (0.029, 0.030), "sphere": (0.0048, 0.0061),
                       "hypersphere": (0.0, 0.024)}


@pytest.mark.parametrize("order", [1, 2])
@pytest.mark.parametrize("name", sorted(EXTENSION_AGREEMENT))
def test_extension_agrees_with_scikit_fmm(name, order):
    phi, dx = _case(name)
    speed = _extension_speed(phi)
    d, f = ek.extension_velocities(phi, speed, dx=dx, order=order)
    d2, f2 = skfmm.extension_velocities(phi, speed, dx=dx, order=order)
    np.testing.assert_array_equal(np.ma.getmaskarray(f), np.ma.getmaskarray(f2))
    differs = np.abs(np.ma.getdata(f) - np.ma.getdata(f2)) > (1e-9 if order == 1 else 1e-3)
    assert np.count_nonzero(differs) <= 1.5 * EXTENSION_AGREEMENT[name][order - 1] * differs.size + 1
    if name in ("circle", "masked", "sphere") or (name == "hypersphere" and order == 1):
        seeds = ek.extension_velocities(phi, speed, dx=dx, order=1, narrow=1e-300)[1]
        valid = ~np.ma.getmaskarray(f2)
        assert np.max(np.abs(np.ma.getdata(f2) - _extension_reference(d2, seeds, dx))[valid]) <= 1e-12


@pytest.mark.parametrize("order", [1, 2])
def test_extension_from_a_circle_is_as_accurate_as_scikit_fmms(order):
    # Exact: the interface speed carried along the normals, cos 3t + x(0.5, t).
    n = 201
    X, h = _axes(n, 2)
    r, t = np.hypot(X[0], X[1]), np.arctan2(X[1], X[0])
    speed = np.cos(3 * t) + X[0] + 0 * X[1]
    exact = np.cos(3 * t) + 0.5 * np.cos(t)
    f = ek.extension_velocities(r - 0.5, speed, dx=h, order=order)[1]
    f2 = skfmm.extension_velocities(r - 0.5, speed, dx=h, order=order)[1]
    ring = (np.abs(r - 0.5) > 2 * h) & (r > 0.15) & (r < 0.9)
    ours, theirs = np.abs(f - exact)[ring], np.abs(f2 - exact)[ring]
    assert ours.max() <= 1.01 * theirs.max() and ours.mean() <= 1.01 * theirs.mean()
    assert ours.max() < 0.14  # measured 0.127 (inside, where the normals converge) at either order


@pytest.mark.parametrize("periodic", [True, (True, False)])
def test_extension_wraps_like_scikit_fmm(periodic):
    flags = (periodic,) * 2 if isinstance(periodic, bool) else periodic
    phi, h = _torus_circle(101, (0.9, -0.85), 0.3, flags)
    speed = _extension_speed(phi)
    f = ek.extension_velocities(phi, speed, dx=h, order=1, periodic=periodic)[1]
    f2 = skfmm.extension_velocities(phi, speed, dx=h, order=1, periodic=periodic)[1]
    diff = np.abs(f - f2)
    # Round-off but for ridge and symmetry cells (measured 3.0 % and 2.0 % of the cells).
    assert np.count_nonzero(diff > 1e-9) <= 0.045 * diff.size
    assert np.median(diff) <= 1e-13


def test_extension_narrow_band_and_masks_follow_the_distance():
    phi, dx = _case("masked")
    speed = _extension_speed(phi)
    d, f = ek.extension_velocities(phi, speed, dx=dx, order=1, narrow=0.2)
    assert isinstance(f, np.ma.MaskedArray) and isinstance(d, np.ma.MaskedArray)
    np.testing.assert_array_equal(f.mask, d.mask)
    np.testing.assert_array_equal(f.mask, ek.distance(phi, dx=dx, order=1, narrow=0.2).mask)
    assert np.all(f.data[f.mask] == 0.0)
    assert np.all(np.abs(d[~d.mask]) <= 0.2 + 1e-12)


def test_extension_bad_input_raises_value_error():
    phi, _ = _ball(11, 2)
    with pytest.raises(ValueError) as theirs:
        skfmm.extension_velocities(phi, np.ones((11, 10)))
    with pytest.raises(eikon.InvalidArgument) as ours:
        ek.extension_velocities(phi, np.ones((11, 10)))
    assert str(ours.value) == str(theirs.value)
    with pytest.raises(eikon.InvalidArgument, match=r"ext_mask has shape \(3, 3\); phi has \(11, 11\)"):
        ek.extension_velocities(phi, np.ones((11, 11)), ext_mask=np.zeros((3, 3)))
    bad = np.ones((11, 11))
    bad[5, 2] = np.nan  # next to the interface of the circle of radius 0.5
    with pytest.raises(eikon.InvalidArgument, match="the extension value at source"):
        ek.extension_velocities(phi, bad)


def test_extension_with_a_crossing_at_the_cell_takes_its_value():
    # |phi| so small that d^2 underflows: the crossing is at the cell.
    phi = np.array([[1.0, 1.0, 1.0], [1e-170, -1.0, -1.0], [1.0, 1.0, 1.0]])
    speed = np.array([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]])
    d, f = ek.extension_velocities(phi, speed, order=1)
    assert np.all(np.isfinite(f)) and f[1, 0] == 4.0  # interpolated at the cell itself
