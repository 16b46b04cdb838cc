"""eikon.solve, eikon.Solver and eikon.solvers: the same fields as the C++ solvers
(through `eikon solve`, in a fresh process), every input layout, every bad input
a Python exception, the GIL free during a solve, Ctrl-C stopping one."""

import json
import os
import signal
import subprocess
import sys
import textwrap
import threading

import numpy as np
import pytest

import eikon

SOLVERS = [s["name"] for s in eikon.solvers()]
CLI = os.environ.get("EIKON_CLI", "")


def needs_cli():
    if not CLI or not os.path.exists(CLI):
        pytest.skip("EIKON_CLI (the eikon command line) is not set; ctest sets it")


def random_speed(shape, seed=1, obstacles=True):
    rng = np.random.default_rng(seed)
    f = rng.uniform(0.2, 3.0, size=shape)
    if obstacles:
        f[rng.random(shape) < 0.08] = 0.0
    return f


def first_passable(f):
    return tuple(int(i) for i in np.argwhere(f > 0)[0])


# --- the registry ---------------------------------------------------------

def test_solvers_lists_the_registry_as_the_cli_does():
    needs_cli()
    out = subprocess.run([CLI, "solvers", "--json"], check=True, capture_output=True, text=True).stdout
    assert eikon.solvers() == json.loads(out)
    assert {"fmm", "fmm-binary", "ufmm", "pufmm", "fsm", "lsm", "fim"} <= set(SOLVERS)
    fmm = next(s for s in eikon.solvers() if s["name"] == "fmm")
    assert fmm["order"] == 2 and fmm["early_stop"] is True
    assert fmm["metric"] == ["isotropic", "riemannian"]
    assert next(s for s in eikon.solvers() if s["name"] == "ufmm")["metric"] == ["isotropic"]
    lsm = next(s for s in eikon.solvers() if s["name"] == "lsm")
    assert (lsm["metric"], lsm["riemannian_dims"], lsm["metric_scheme"]) == (["isotropic", "riemannian"], 2, "hopf-lax-ring")
    assert [p["name"] for p in fmm["params"]] == ["order"]


# --- the same field as the C++ API, bitwise -------------------------------

CASES = [(name, shape, tiled) for name in SOLVERS for shape in [(67, 45), (19, 23, 17)] for tiled in [False, True]]


@pytest.mark.parametrize("solver,shape,tiled", CASES, ids=[f"{s}-{len(g)}d-{'tiled' if t else 'dense'}" for s, g, t in CASES])
def test_same_field_as_the_cpp_solver_bitwise(tmp_path, solver, shape, tiled):
    needs_cli()
    f = random_speed(shape)
    src = first_passable(f)
    np.save(tmp_path / "speed.npy", f)
    spacing = [0.5 + 0.25 * a for a in range(len(shape))]
    cmd = [CLI, "solve", "--grid", "x".join(map(str, shape)), "--speed", str(tmp_path / "speed.npy"),
           "--source", ",".join(map(str, src)), "--solver", solver, "--spacing", ",".join(map(str, spacing)),
           "--threads", "2", "--out", str(tmp_path / "T.npy"), "--json"]
    if tiled:
        cmd.append("--tiled")
    cli = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
    expected = np.load(tmp_path / "T.npy")
    T, report = eikon.solve(f, src, solver=solver, spacing=spacing, threads=2, tiled=tiled)
    assert T.dtype == np.float64 and T.shape == f.shape
    np.testing.assert_array_equal(T, expected)
    assert report["status"] == cli["status"]
    assert report["accepted"] == cli["accepted"]
    assert report["unreachable"] == cli["unreachable"]
    # Every field `eikon solve --json` writes is in the report (the speed spec is "array" here).
    assert set(cli) - {"speed"} <= set(report)


def test_second_order_matches_the_cpp_solver_bitwise(tmp_path):
    needs_cli()
    f = random_speed((40, 50), obstacles=False)
    np.save(tmp_path / "speed.npy", f)
    subprocess.run([CLI, "solve", "--grid", "40x50", "--speed", str(tmp_path / "speed.npy"), "--source", "3,4",
                    "--order", "2", "--out", str(tmp_path / "T.npy")], check=True, capture_output=True)
    T, report = eikon.solve(f, (3, 4), order=2)
    np.testing.assert_array_equal(T, np.load(tmp_path / "T.npy"))
    assert report["order"] == 2


# --- auto ------------------------------------------------------------------

def test_auto_names_the_solver_it_chose_and_gives_that_solvers_field():
    n = np.arange(300)
    smooth = 1.0 + 0.5 * np.outer(np.sin(2 * np.pi * n / 300), np.sin(2 * np.pi * n[:200] / 200))
    rough = np.random.default_rng(4).uniform(1.0, 10.0, size=(300, 200))
    chosen = {}
    for name, f in [("smooth", smooth), ("rough", rough)]:
        for threads in (1, 2):
            T, report = eikon.solve(f, (40, 50), solver="auto", threads=threads)
            assert report["solver"] == "auto"
            assert report["solved_by"] in SOLVERS and report["solved_by"] != "auto"
            assert report["choice"]
            T2, direct = eikon.solve(f, (40, 50), solver=report["solved_by"], threads=threads)
            np.testing.assert_array_equal(T, T2)
            assert direct["choice"] == ""
            chosen[name] = report["solved_by"]
    # The benchmark's table: sweeps on smooth speeds, a queue on per-cell noise.
    assert chosen["smooth"] == "lsm"
    assert chosen["rough"] in {"ufmm", "pufmm"}
    # exact=1: never an untidy queue; a stop condition: a marching solver.
    _, report = eikon.solve(rough, (40, 50), solver="auto", params={"exact": 1})
    assert report["solved_by"] == "fmm"
    _, report = eikon.solve(smooth, (40, 50), solver="auto", stop_at=[(200, 150)])
    assert report["status"] == "stopped_early"
    assert next(s for s in eikon.solvers() if s["name"] == report["solved_by"])["early_stop"]


# --- exactness -------------------------------------------------------------

@pytest.mark.parametrize("order", [1, 2])
def test_uniform_speed_gives_the_distance(order):
    h = 0.01
    T, report = eikon.solve(np.ones((101, 101)), (50, 50), spacing=h, order=order, exact_error=True)
    assert report["status"] == "converged"
    # Along the axes the upwind schemes are exact.
    np.testing.assert_allclose(T[50, 50:], h * np.arange(51), rtol=0, atol=1e-12)
    # Off the axes: first order errs by O(h log 1/h) (1.31 h here); second order is held
    # to O(h) by the point source's singularity, but at a quarter of that (0.33 h).
    i, j = np.indices(T.shape)
    err = np.abs(T - h * np.hypot(i - 50, j - 50)).max()
    assert err == pytest.approx(report["max_err"], rel=1e-12)
    assert err < (1.5 * h if order == 1 else 0.4 * h)


def test_sources_keep_their_values_and_the_minimum_wins():
    T, _ = eikon.solve(np.ones((30, 30)), {(5, 5): 0.5, (20, 20): 2.0})
    assert T[5, 5] == 0.5 and T[20, 20] == 2.0
    assert T[5, 10] == pytest.approx(5.5)


def test_obstacles_are_never_entered_and_unreachable_cells_stay_inf():
    f = np.ones((20, 20))
    f[:, 10] = 0.0  # a wall with no gap
    T, report = eikon.solve(f, (5, 2))
    assert np.isinf(T[:, 10]).all() and np.isinf(T[:, 11:]).all()
    assert np.isfinite(T[:, :10]).all()
    assert report["status"] == "unreachable" and report["unreachable"] == 20 * 9


# --- inputs: every source form, every layout ------------------------------

def test_every_form_of_sources_gives_the_same_field():
    f = random_speed((25, 31), obstacles=False)
    cells = [(3, 4), (20, 9)]
    reference, _ = eikon.solve(f, {c: 0.0 for c in cells})
    for sources in [cells, tuple(cells), np.array(cells), np.array(cells, dtype=np.int32),
                    [np.array(c) for c in cells], [(np.int64(a), np.uint8(b)) for a, b in cells]]:
        T, _ = eikon.solve(f, sources)
        np.testing.assert_array_equal(T, reference)
    T, _ = eikon.solve(f, np.array(cells), source_values=[0.0, 0.0])
    np.testing.assert_array_equal(T, reference)
    one, _ = eikon.solve(f, (3, 4))
    np.testing.assert_array_equal(one, eikon.solve(f, [(3, 4)])[0])


LAYOUTS = {
    "float64-C": lambda f: f,
    "float32": lambda f: f.astype(np.float32),
    "float64-F": lambda f: np.asfortranarray(f),
    "strided-view": lambda f: np.repeat(f, 2, axis=1)[:, ::2],
    "transposed-twice": lambda f: f.T.copy().T,
    "int": lambda f: np.rint(f).astype(np.int32),
    "bool": lambda f: f > 1.0,
    "list": lambda f: f.tolist(),
    "read-only": lambda f: np.broadcast_to(f, f.shape),
}


@pytest.mark.parametrize("layout", LAYOUTS)
def test_every_layout_gives_the_field_of_its_float64_c_copy(layout):
    f = LAYOUTS[layout](random_speed((33, 21)))
    c = np.ascontiguousarray(f, dtype=np.float64)
    src = first_passable(c)
    expected, _ = eikon.solve(c, src)
    before = np.array(f, copy=True)
    # A float32 speed is solved in float unless asked (the float tests below).
    T, report = eikon.solve(f, src, precision="double")
    np.testing.assert_array_equal(T, expected)
    np.testing.assert_array_equal(np.asarray(f), before)  # the input is never written
    # A list becomes a float64 C array on the way in: nothing further to copy.
    assert report["speed_copied"] == (layout not in ("float64-C", "read-only", "list"))


def test_float64_c_input_is_read_in_place_and_T_is_a_new_array():
    f = np.ones((50, 40))
    T, report = eikon.solve(f, (0, 0))
    assert not report["speed_copied"]
    assert not np.shares_memory(T, f)
    assert T.flags.c_contiguous and T.flags.owndata and T.flags.writeable


@pytest.mark.parametrize("shape", [(9, 10), (5, 6, 7), (4, 5, 3, 6)])
def test_two_to_four_dimensions(shape):
    T, report = eikon.solve(np.ones(shape), (0,) * len(shape))
    assert report["dims"] == len(shape) and report["grid"] == list(shape)
    assert T[(1,) + (0,) * (len(shape) - 1)] == 1.0
    assert np.isfinite(T).all()


# --- stop conditions -------------------------------------------------------

def test_stop_conditions_end_early_with_final_values_only():
    f = np.ones((200, 200))
    full, _ = eikon.solve(f, (0, 0))
    T, report = eikon.solve(f, (0, 0), stop_at=(20, 20))
    assert report["status"] == "stopped_early" and report["stop_reason"] == "target_reached"
    finite = np.isfinite(T)
    np.testing.assert_array_equal(T[finite], full[finite])
    assert finite[20, 20] and not finite[199, 199]

    T, report = eikon.solve(f, (0, 0), arrival_limit=10.0)
    assert report["stop_reason"] == "arrival_limit"
    assert T[np.isfinite(T)].max() <= 10.0
    np.testing.assert_array_equal(np.isfinite(T), full <= 10.0)


def test_solvers_without_early_stop_refuse_stop_conditions():
    with pytest.raises(ValueError, match="does not support stop conditions"):
        eikon.solve(np.ones((10, 10)), (0, 0), solver="fsm", stop_at=(5, 5))


# --- the stateful Solver ---------------------------------------------------

def test_a_solver_object_reused_gives_the_fields_of_fresh_solves():
    s = eikon.Solver("fmm", order=2)
    assert s.name == "fmm" and s.order == 2 and s.params == {"order": "2"}
    assert repr(s) == "eikon.Solver('fmm', {'order': 2})"
    for shape in [(40, 30), (12, 13, 14), (40, 30)]:
        f = random_speed(shape, seed=len(shape), obstacles=False)
        T, _ = s.solve(f, (1,) * len(shape))
        np.testing.assert_array_equal(T, eikon.solve(f, (1,) * len(shape), order=2)[0])
    u = eikon.Solver("pufmm", {"width": 0.5})
    assert u.params == {"width": "0.5"}
    assert u.info["name"] == "pufmm"


# --- bad input: a Python exception naming the value, never a crash ---------

BAD = {
    "source outside": (lambda: eikon.solve(np.ones((5, 5)), (9, 9)), ValueError, r"source \(9, 9\) is outside the 5x5 grid"),
    "negative index": (lambda: eikon.solve(np.ones((5, 5)), (-1, 2)), ValueError, r"\(-1, 2\) is outside"),
    "float index": (lambda: eikon.solve(np.ones((5, 5)), (1.5, 1)), ValueError, "must be an integer, got 1.5"),
    "bool index": (lambda: eikon.solve(np.ones((5, 5)), (True, 1)), ValueError, "must be an integer, got True"),
    "huge index": (lambda: eikon.solve(np.ones((5, 5)), (2**70, 1)), ValueError, str(2**70)),
    "index of wrong length": (lambda: eikon.solve(np.ones((5, 5)), [(1, 2, 3)]), ValueError, "has 3 indices; the grid is 2-D"),
    "source on obstacle": (lambda: eikon.solve(np.zeros((5, 5)), (1, 1)), ValueError, "lies on an obstacle"),
    "negative speed": (lambda: eikon.solve(-np.ones((5, 5)), (1, 1)), ValueError, r"negative \(-1\)"),
    "NaN speed": (lambda: eikon.solve(np.full((5, 5), np.nan), (1, 1)), ValueError, "is NaN"),
    "tiny speed": (lambda: eikon.solve(np.full((5, 5), 1e-60), (1, 1)), ValueError, "1e-60"),
    "1-D speed": (lambda: eikon.solve(np.ones(5), (1,)), ValueError, "1 dimensions; eikon works in 2 to 4"),
    "5-D speed": (lambda: eikon.solve(np.ones((2,) * 5), (0,) * 5), ValueError, "5 dimensions"),
    "empty axis": (lambda: eikon.solve(np.ones((0, 5)), None), ValueError, "0"),
    "complex speed": (lambda: eikon.solve(np.ones((5, 5), dtype=complex), (1, 1)), ValueError, "dtype complex128"),
    "string speed": (lambda: eikon.solve("abc", (1, 1)), ValueError, "dtype <U3"),
    "None speed": (lambda: eikon.solve(None, (1, 1)), ValueError, "must be a NumPy array, got None"),
    "ragged speed": (lambda: eikon.solve([[1.0, 2.0], [1.0]], (0, 0)), ValueError, "not array-like"),
    "masked speed": (lambda: eikon.solve(np.ma.masked_array(np.ones((5, 5))), (1, 1)), ValueError, "masked array"),
    "NaN source value": (lambda: eikon.solve(np.ones((5, 5)), {(1, 1): float("nan")}), ValueError, "nan"),
    "source value type": (lambda: eikon.solve(np.ones((5, 5)), {(1, 1): "a"}), ValueError, "'a'"),
    "source_values count": (lambda: eikon.solve(np.ones((5, 5)), np.array([[1, 1]]), source_values=[1.0, 2.0]),
                            ValueError, "2 values for 1 sources"),
    "unknown solver": (lambda: eikon.solve(np.ones((5, 5)), (1, 1), solver="nope"), ValueError, "unknown solver 'nope'"),
    "unknown param": (lambda: eikon.solve(np.ones((5, 5)), (1, 1), params={"zz": 1}), ValueError, "no parameter 'zz'"),
    "param out of range": (lambda: eikon.Solver("pufmm", {"width": -3}), ValueError, "-3"),
    "param not a number": (lambda: eikon.Solver("pufmm", {"width": [1]}), ValueError, r"\[1\]"),
    "order too high": (lambda: eikon.solve(np.ones((5, 5)), (1, 1), solver="fsm", order=2), ValueError, "offers order 1, not 2"),
    "order contradicting param": (lambda: eikon.solve(np.ones((5, 5)), (1, 1), order=1, params={"order": 2}), ValueError,
                                  "contradicts"),
    "threads": (lambda: eikon.solve(np.ones((5, 5)), (1, 1), threads=-1), ValueError, "threads is -1"),
    "threads too many": (lambda: eikon.solve(np.ones((5, 5)), (1, 1), threads=100000), ValueError, "100000"),
    "zero spacing": (lambda: eikon.solve(np.ones((5, 5)), (1, 1), spacing=0), ValueError, "spacing along axis 0 is 0"),
    "spacing count": (lambda: eikon.solve(np.ones((5, 5)), (1, 1), spacing=(1, 2, 3)), ValueError, "3 values; the grid is 2-D"),
    "NaN origin": (lambda: eikon.solve(np.ones((5, 5)), (1, 1), origin=(0, float("nan"))), ValueError, "nan"),
    "time budget": (lambda: eikon.solve(np.ones((5, 5)), (1, 1), time_budget=-1), ValueError, "got -1"),
    "stop outside": (lambda: eikon.solve(np.ones((5, 5)), (1, 1), stop_at=(7, 7)), ValueError, r"\(7, 7\) is outside"),
    "arrival limit NaN": (lambda: eikon.solve(np.ones((5, 5)), (1, 1), arrival_limit=float("nan")), ValueError, "NaN"),
    "params not a dict": (lambda: eikon.solve(np.ones((5, 5)), (1, 1), params=[1]), ValueError, r"\[1\]"),
    "periodic count": (lambda: eikon.solve(np.ones((5, 5)), (1, 1), periodic=(True,)), ValueError,
                       "periodic has 1 values; the grid is 2-D"),
    "periodic not a flag": (lambda: eikon.solve(np.ones((5, 5)), (1, 1), periodic=(True, 2)), ValueError,
                            "periodic must be True or False .* got 2"),
    "periodic axis too short": (lambda: eikon.solve(np.ones((2, 5)), (1, 1), periodic=True), ValueError,
                                "periodic axis 0 is 2; a periodic axis needs at least 3 cells"),
}


# --- periodic axes ---------------------------------------------------------

@pytest.mark.parametrize("solver", SOLVERS)
@pytest.mark.parametrize("order", [1, 2])
@pytest.mark.parametrize("tiled", [False, True])
def test_a_torus_is_the_unrolled_grid_with_the_source_images(solver, order, tiled):
    if order == 2 and not any(i["name"] == solver and i["order"] >= 2 for i in eikon.solvers()):
        pytest.skip(f"{solver} is first order")
    f = random_speed((40, 30), obstacles=False)
    src = (1, 28)
    T, report = eikon.solve(f, [src], periodic=(True, True), solver=solver, order=order, tiled=tiled, threads=2)
    assert report["periodic"] == [True, True]
    sources = [(src[0] + i * 40, src[1] + j * 30) for i in range(3) for j in range(3)]
    B, _ = eikon.solve(np.tile(f, (3, 3)), sources, order=order)
    exact = next(i for i in eikon.solvers() if i["name"] == solver)["exact"]
    np.testing.assert_allclose(T, B[40:80, 30:60], rtol=1e-9 if exact else 1e-2, atol=0)


def test_periodic_on_one_axis_only_and_the_short_way_round():
    T, _ = eikon.solve(np.ones((50, 20, 7)), (1, 10, 3), periodic=[True, False, False])
    assert T[49, 10, 3] == pytest.approx(2.0)     # across the border
    assert T[1, 19, 3] == pytest.approx(9.0)      # axis 1 does not wrap
    T0, _ = eikon.solve(np.ones((50, 20, 7)), (1, 10, 3))
    assert T0[49, 10, 3] == pytest.approx(48.0)


@pytest.mark.parametrize("case", BAD)
def test_bad_input_raises_a_python_exception_naming_it(case):
    call, kind, message = BAD[case]
    with pytest.raises(kind, match=message):
        call()


def test_errors_are_eikon_errors_and_builtin_ones():
    assert issubclass(eikon.InvalidArgument, eikon.Error) and issubclass(eikon.InvalidArgument, ValueError)
    assert issubclass(eikon.ResourceError, MemoryError) and issubclass(eikon.IoError, OSError)
    with pytest.raises(eikon.InvalidArgument):
        eikon.solve(np.ones((5, 5)), (9, 9))


def test_the_memory_guard_refuses_a_solve_larger_than_memory_before_allocating():
    # A broadcast view costs no memory; solving it would need a 29 TiB copy.
    f = np.broadcast_to(np.float32(1.0), (40000, 40000, 2500))
    with pytest.raises(eikon.ResourceError, match="40000x40000x2500"):
        eikon.solve(f, (0, 0, 0))


# --- the GIL, threads, Ctrl-C ---------------------------------------------

def maze(n, walls_every=8):
    """A serpentine maze: walls every few rows, each with a gap at alternating ends."""
    f = np.ones((n, n))
    for k, row in enumerate(range(walls_every, n - 1, walls_every)):
        f[row, :] = 0.0
        if k % 2 == 0:
            f[row, -2:] = 1.0
        else:
            f[row, :2] = 1.0
    return f


def test_another_python_thread_runs_during_a_solve():
    f = random_speed((1500, 1500), obstacles=False)
    count = [0]
    stop = threading.Event()

    def counter():
        while not stop.is_set():
            count[0] += 1

    t = threading.Thread(target=counter)
    t.start()
    try:
        before = count[0]
        _, report = eikon.solve(f, (0, 0))
        during = count[0] - before
    finally:
        stop.set()
        t.join()
    assert report["status"] == "converged"
    # With the GIL held for the whole solve the counter could not move while it ran.
    assert during > 10000, (during, report["seconds"])


def test_concurrent_solves_from_python_threads_give_the_serial_fields():
    fields = [random_speed((150, 160), seed=s) for s in range(4)]
    serial = [eikon.solve(f, first_passable(f))[0] for f in fields]
    results = [None] * len(fields)

    def work(k):
        results[k] = eikon.solve(fields[k], first_passable(fields[k]))[0]

    threads = [threading.Thread(target=work, args=(k,)) for k in range(len(fields))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for a, b in zip(serial, results):
        np.testing.assert_array_equal(a, b)


def test_one_solver_object_shared_by_threads_runs_one_solve_at_a_time():
    s = eikon.Solver("fmm")
    f = random_speed((120, 130))
    expected = s.solve(f, first_passable(f))[0]
    results = []
    threads = [threading.Thread(target=lambda: results.append(s.solve(f, first_passable(f))[0])) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(results) == 4
    for r in results:
        np.testing.assert_array_equal(r, expected)


CTRL_C = textwrap.dedent("""
    import os, signal, sys, threading, time
    import numpy as np
    import eikon
    sys.path.insert(0, {here!r})
    from test_solve import maze
    f = maze(3000, walls_every=4)   # fsm needs thousands of sweeps: minutes uninterrupted
    threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
    start = time.monotonic()
    try:
        eikon.solve(f, (0, 0), solver="fsm", threads=1)
        print("finished")
    except KeyboardInterrupt:
        print("interrupted after %.2f s" % (time.monotonic() - start))
""")


def test_ctrl_c_stops_a_long_solve_with_keyboard_interrupt():
    script = CTRL_C.format(here=os.path.dirname(os.path.abspath(__file__)))
    # The uninterrupted solve takes minutes; the timeout fails the test if Ctrl-C does not stop it.
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=60,
                         env=dict(os.environ))
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith("interrupted after"), out.stdout + out.stderr


def test_a_python_signal_handler_runs_and_its_exception_stops_the_solve():
    script = CTRL_C.replace("except KeyboardInterrupt:", "except TimeoutError:").replace(
        "threading.Timer", "signal.signal(signal.SIGINT, lambda *a: (_ for _ in ()).throw(TimeoutError()))\nthreading.Timer")
    script = script.format(here=os.path.dirname(os.path.abspath(__file__)))
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith("interrupted after"), out.stdout + out.stderr


# --- documentation ---------------------------------------------------------

def test_help_reads_well():
    doc = eikon.solve.__doc__
    assert doc.startswith("solve(speed, sources, *,")
    for word in ["Parameters", "Returns", "Raises", "GIL", "source_values", "stop_at"]:
        assert word in doc
    assert eikon.Solver.__doc__ and eikon.Solver.solve.__doc__ and eikon.solvers.__doc__
    assert eikon.__doc__.startswith("eikon: Eikonal solvers")


# --- no input crashes it ---------------------------------------------------

def test_random_garbage_inputs_raise_python_exceptions_and_never_crash():
    rng = np.random.default_rng(2026)
    values = [None, 0, -1, 2**63, 1.5, float("nan"), float("inf"), "x", b"x", [], [[]], (), {}, {1: 2}, object(),
              np.array([]), np.zeros((0, 3), dtype=int), np.ones((2, 2)), np.array([[1, 2]]), np.array([[-5, 2]]),
              np.array([1e308, -1e308]), slice(1), [(1, 2), "a"], [(1, 2), (1,)]]
    names = ["sources", "source_values", "spacing", "origin", "threads", "stop_at", "time_budget", "arrival_limit",
             "params", "solver", "order"]
    for _ in range(600):
        kwargs = {}
        for name in rng.choice(names, size=rng.integers(1, 4), replace=False):
            kwargs[str(name)] = values[rng.integers(len(values))]
        sources = kwargs.pop("sources", (1, 1))
        shape = tuple(int(n) for n in rng.integers(1, 5, size=rng.integers(1, 6)))
        try:
            eikon.solve(rng.uniform(-0.5, 2.0, size=shape), sources, **kwargs)
        except (ValueError, TypeError, MemoryError, OverflowError):
            pass  # each a clear Python exception; anything else (or a crash) fails the test


@pytest.mark.parametrize("solver", SOLVERS)
def test_negative_source_values_order_below_positive_ones(solver):
    # fmm once popped a -1 source after a 0.3 one (its heap keyed on raw bit patterns).
    T, _ = eikon.solve(np.ones((5, 5)), {(2, 2): -1.0, (2, 3): 0.3}, solver=solver)
    assert T[2, 2] == -1.0 and T[2, 3] == 0.3
    assert T[2, 1] == pytest.approx(0.0, abs=1e-12) and T[0, 2] == pytest.approx(1.0)


# --- extension velocities -------------------------------------------------


@pytest.mark.parametrize("solver", SOLVERS)
def test_extension_carries_each_sources_value_and_is_nan_where_nothing_arrives(solver):
    f = random_speed((40, 50), seed=3)
    cells = np.argwhere(f > 0)[[0, 700, 1400]]
    T, E, report = eikon.solve(f, cells, solver=solver, extend=[1.0, 2.0, 4.0], threads=2)
    assert report["extension"]["cells"] == np.count_nonzero(np.isfinite(T))
    assert np.array_equal(np.isnan(E), np.isinf(T))
    reached = np.isfinite(T)
    # A weighted mean of the sources' values; each source keeps its own.
    assert np.all((E[reached] >= 1.0) & (E[reached] <= 4.0))
    assert [E[tuple(c)] for c in cells] == [1.0, 2.0, 4.0]
    T2, E2, _ = eikon.solve(f, cells, solver=solver, extend=[1.0, 2.0, 4.0], threads=1, tiled=True)
    assert np.array_equal(T, T2) and np.array_equal(E, E2, equal_nan=True)


def test_extension_order_follows_the_solve_unless_asked():
    f = np.ones((30, 30))
    band = [(i, j) for i in range(30) for j in range(30) if i + j < 2]
    values = [float(j - i) for i, j in band]
    _, E2, _ = eikon.solve(f, band, order=2, extend=values)
    _, E1, _ = eikon.solve(f, band, order=2, extend=values, extend_order=1)
    assert not np.array_equal(E1, E2)
    with pytest.raises(eikon.InvalidArgument, match="extend_order is 3; it must lie in"):
        eikon.solve(f, band, extend=values, extend_order=3)
    with pytest.raises(eikon.InvalidArgument, match="extend has 2 values for 3 sources"):
        eikon.solve(f, band, extend=[1.0, 2.0])


def test_extension_a_cell_given_twice_takes_the_value_of_the_source_that_holds():
    f = np.ones((10, 10))
    _, E, _ = eikon.solve(f, [(5, 5), (5, 5), (0, 0)], source_values=[0.5, 0.0, 0.0], extend=[7.0, 3.0, 3.0])
    assert E[5, 5] == 3.0 and np.max(np.abs(E - 3.0)) <= 1e-14  # means of 3.0, to round-off


def test_cli_extension_is_what_the_library_computes(tmp_path):
    needs_cli()
    f = random_speed((33, 27), seed=4, obstacles=False)
    values = np.random.default_rng(2).uniform(-1.0, 1.0, size=f.shape)
    np.save(tmp_path / "speed.npy", f)
    np.save(tmp_path / "values.npy", values)
    for order in (1, 2):
        out = tmp_path / f"ext{order}.npy"
        run = subprocess.run([CLI, "solve", "--grid", "33x27", "--speed", str(tmp_path / "speed.npy"), "--source", "3,4",
                              "--source", "30,20", "--order", str(order), "--extend", str(tmp_path / "values.npy"),
                              "--out-extension", str(out), "--json"], capture_output=True, text=True, check=True)
        assert json.loads(run.stdout)["extension"]["cells"] == f.size
        _, E, _ = eikon.solve(f, [(3, 4), (30, 20)], order=order, extend=[values[3, 4], values[30, 20]])
        assert np.array_equal(np.load(out), E)
    bad = subprocess.run([CLI, "solve", "--grid", "27x33", "--source", "3,4", "--extend", str(tmp_path / "values.npy"),
                          "--out-extension", str(tmp_path / "bad.npy")], capture_output=True, text=True)
    assert bad.returncode == 2 and "has shape 33x27 but the grid is 27x33" in bad.stderr
    assert not (tmp_path / "bad.npy").exists()


def test_extend_order_without_extend_is_an_error():
    with pytest.raises(eikon.InvalidArgument, match="extend_order needs extend"):
        eikon.solve(np.ones((5, 5)), (1, 1), extend_order=1)


# --- single-precision fields -----------------------------------------------

@pytest.mark.parametrize("solver", SOLVERS)
def test_a_float32_speed_is_solved_in_float_without_a_copy_and_agrees_with_float64(solver):
    f32 = random_speed((48, 40), seed=5).astype(np.float32)
    src = first_passable(f32)
    T32, r32 = eikon.solve(f32, src, solver=solver)
    assert T32.dtype == np.float32 and r32["precision"] == "float" and r32["speed_copied"] is False
    # The same speeds in float64 (float32 values are exact there): only the fields' precision differs.
    T64, r64 = eikon.solve(f32.astype(np.float64), src, solver=solver)
    assert T64.dtype == np.float64 and r64["precision"] == "double"
    assert r32["grid_bytes"] * 2 == r64["grid_bytes"]
    reached = np.isfinite(T64)
    assert np.array_equal(np.isfinite(T32), reached)
    # Float rounding along a path of at most rows + cols updates (test_float_fields.cpp).
    bound = (48 + 40) * 2.0**-24 * T64[reached] + 1e-12 * T64[reached]
    assert np.all(np.abs(T32[reached].astype(np.float64) - T64[reached]) <= bound)


def test_precision_overrides_the_dtype_with_one_converting_copy():
    f = random_speed((30, 20), seed=6)
    T, r = eikon.solve(f, first_passable(f), precision="float")
    assert T.dtype == np.float32 and r["precision"] == "float" and r["speed_copied"] is True
    T, r = eikon.solve(f.astype(np.float32), first_passable(f), precision="double")
    assert T.dtype == np.float64 and r["precision"] == "double" and r["speed_copied"] is True
    T, r = eikon.Solver("lsm").solve(f.astype(np.float32), first_passable(f), tiled=True)
    assert T.dtype == np.float32 and r["precision"] == "float" and r["tiled"] is True


def test_bad_precision_and_float_extension_and_unholdable_values_are_errors():
    f = np.ones((10, 10), dtype=np.float32)
    with pytest.raises(eikon.InvalidArgument, match="precision must be 'float', 'double' or None, got 'half'"):
        eikon.solve(f, (0, 0), precision="half")
    with pytest.raises(eikon.InvalidArgument, match="extend is computed on float64 fields"):
        eikon.solve(f, (0, 0), extend=[1.0])
    with pytest.raises(eikon.InvalidArgument, match="a float field cannot hold this problem's arrival times") as raised:
        eikon.solve(np.full((10, 10), 1e-29, dtype=np.float32), (0, 0))
    assert "float64 arrays in Python" in str(raised.value)  # the remedy a Python caller has


def test_cli_float_fields_write_float32_that_the_library_reproduces(tmp_path):
    needs_cli()
    f = random_speed((37, 29), seed=8).astype(np.float32)
    np.save(tmp_path / "speed.npy", f.astype(np.float64))
    src = first_passable(f)
    for solver in ("fmm", "lsm", "pufmm"):
        out = tmp_path / f"{solver}.npy"
        run = subprocess.run([CLI, "solve", "--grid", "37x29", "--speed", str(tmp_path / "speed.npy"), "--source",
                              f"{src[0]},{src[1]}", "--solver", solver, "--precision", "float", "--out", str(out),
                              "--json"], capture_output=True, text=True, check=True)
        report = json.loads(run.stdout)
        assert report["precision"] == "float"
        T = np.load(out)
        assert T.dtype == np.float32
        expected, _ = eikon.solve(f, src, solver=solver)
        assert np.array_equal(T, expected)
    bad = subprocess.run([CLI, "solve", "--grid", "9x9", "--source", "0,0", "--precision", "half"],
                         capture_output=True, text=True)
    assert bad.returncode == 2 and "half" in bad.stderr
