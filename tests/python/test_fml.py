"""eikon.fml: learning, reproductions and model files from Python, against the
command line on the same files.

Run: PYTHONPATH=build/python /usr/bin/python3 -m pytest tests/python/test_fml.py -q
Real data is found through EIKON_DATA_DIR (default: ../shared/data beside the
repository), the command line through EIKON_CLI (the eikon binary); tests that
need either skip with a message when it is missing.
"""

import _thread
import json
import os
import pathlib
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import eikon
from eikon import fml

REPO = pathlib.Path(__file__).resolve().parents[2]
DATA = pathlib.Path(os.environ.get("EIKON_DATA_DIR", REPO.parent / "shared" / "data"))
LASA = DATA / "lasa"
CLI = os.environ.get("EIKON_CLI", "")

# Small settings where the property does not need the paper's grid.
SMALL = dict(grid=(60, 45), aoi=6)


def shape_file(name="Angle"):
    path = LASA / f"{name}.mat"
    if not path.is_file():
        pytest.skip(f"real data not found: {path} (set EIKON_DATA_DIR)")
    return path


@pytest.fixture(scope="module")
def angle():
    return shape_file("Angle")


@pytest.fixture(scope="module")
def cli():
    if not CLI or not os.access(CLI, os.X_OK):
        pytest.skip("the eikon command line is not available (set EIKON_CLI to the eikon binary)")
    return CLI


def run_cli(cli, *args):
    done = subprocess.run([cli, *map(str, args)], capture_output=True, text=True, timeout=120)
    assert done.returncode in (0, 1), f"eikon {' '.join(map(str, args))}: {done.stderr}"
    return done.stdout


def read_paths_csv(path):
    """eikon reproduce --out: rows start,step,[t,]<names>, as a list of (times or None, points)."""
    lines = pathlib.Path(path).read_text().splitlines()
    header = lines[0].split(",")
    timed = header[2] == "t"
    rows = np.array([[float(v) for v in line.split(",")] for line in lines[1:]])
    out = []
    for s in range(int(rows[:, 0].max()) + 1):
        r = rows[rows[:, 0] == s]
        assert np.array_equal(r[:, 1], np.arange(len(r)))
        out.append((r[:, 2] if timed else None, r[:, 3:] if timed else r[:, 2:]))
    return out


def demo_starts(path):
    return np.array([p[0] for p in fml.read_demonstrations(path).points])


def synthetic_demos(dims, k=3, n=40, seed=1):
    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, 1.0, n)
    demos = []
    for _ in range(k):
        start = rng.uniform(-1.0, 1.0, dims) + 3.0
        demos.append(start[None, :] * (1.0 - t)[:, None] ** 2)  # curves to the origin
    return demos, [t * 2.0 for _ in range(k)]


# --- reproductions -----------------------------------------------------------


def test_every_demonstration_start_reaches_the_goal(angle):
    model = fml.learn(angle, grid=(250, 185), aoi=25, sat=0.1)
    results = model.reproduce_many(demo_starts(angle))
    assert len(results) == 7
    for r in results:
        assert r.reached and r.status == "reached", r
        assert np.array_equal(r.points[-1], model.goal)
        assert r.points.shape[1] == 2 and r.steps > 0 and r.length > 0
        assert r.final_distance <= max(model.spacing)
        assert r.times is None and r.duration is None


def test_lattice_starts_reach_the_goal_and_outside_is_a_status(angle):
    model = fml.learn(angle, **SMALL)
    lo, hi = model.geometry.bounds
    starts = [lo + (hi - lo) * np.array([a, b]) for a in np.linspace(0, 1, 5) for b in np.linspace(0, 1, 5)]
    assert all(r.reached for r in model.reproduce_many(starts))
    far = model.reproduce(hi + 100.0)
    assert far.status == "outside_workspace" and not far.reached


def test_timed_reproduction_uses_the_learned_speed(angle):
    model = fml.learn(angle, **SMALL)
    assert model.timed and model.speed.shape == model.shape
    plain = model.reproduce(demo_starts(angle)[0])
    timed = model.reproduce(demo_starts(angle)[0], dt=0.05)
    assert timed.reached and timed.times is not None
    assert len(timed.times) == len(timed.points)
    assert np.all(np.diff(timed.times) > 0) and timed.duration == timed.times[-1]
    assert np.allclose(timed.points[-1], plain.points[-1])


def test_arrays_learn_as_the_file_does(angle):
    demos = fml.read_demonstrations(angle)
    assert demos.dims == 2 and demos.names == ["x", "y"] and demos.timed and len(demos) == 7
    from_file = fml.learn(angle, **SMALL)
    from_arrays = fml.learn(demos.points, times=demos.times, names=demos.names, **SMALL)
    from_object = fml.learn(demos, **SMALL)
    for m in (from_arrays, from_object):
        assert np.array_equal(m.arrival, from_file.arrival)
        assert np.array_equal(m.speed, from_file.speed, equal_nan=True)
        assert m.names == ["x", "y"]


def test_models_in_3d_and_4d_from_arrays(tmp_path):
    for dims, grid in ((3, 20), (4, 10)):
        demos, times = synthetic_demos(dims)
        for tiled in (False, True):
            model = fml.learn(demos, times=times, grid=grid, aoi=2, tiled=tiled)
            assert model.dims == dims and model.tiled == tiled and model.shape == (grid,) * dims
            assert model.timed == (not tiled)
            r = model.reproduce(demos[0][0])
            assert r.reached, r
            model.save(tmp_path / f"m{dims}{tiled}")
            again = fml.load(tmp_path / f"m{dims}{tiled}")
            assert np.array_equal(again.reproduce(demos[0][0]).points, r.points)


def test_a_model_without_the_full_arrival_runs_its_own_waves(angle, tmp_path):
    full = fml.learn(angle, **SMALL)
    lazy = fml.learn(angle, full_arrival=False, **SMALL)
    assert np.all(np.isinf(lazy.arrival)) and lazy.options["full_arrival"] is False
    start = demo_starts(angle)[0]
    assert lazy.reproduce(start).reached
    assert np.allclose(lazy.reproduce(start).points[-1], full.reproduce(start).points[-1])
    with pytest.raises(ValueError, match="full_arrival=False"):
        lazy.save(tmp_path / "m")


# --- obstacles ---------------------------------------------------------------


def test_obstacles_as_shapes_and_masks(angle):
    geometry = fml.workspace(angle, **{"grid": SMALL["grid"]})
    ball = fml.Ball((-20.0, 10.0), 4.0)
    box = fml.Box((-40.0, 20.0), (-35.0, 30.0))
    by_shapes = fml.learn(angle, obstacles=[ball, box], **SMALL)
    assert by_shapes.geometry == geometry
    occupied = by_shapes.obstacles
    assert occupied.dtype == bool and occupied.shape == geometry.shape and occupied.any()
    by_mask = fml.learn(angle, obstacles=occupied, **SMALL)
    assert np.array_equal(by_mask.arrival, by_shapes.arrival)
    by_ints = fml.learn(angle, obstacles=occupied.astype(np.int32).tolist(), **SMALL)
    assert np.array_equal(by_ints.velocity, by_shapes.velocity)
    assert np.all(by_shapes.velocity[occupied] == 0) and np.all(np.isinf(by_shapes.arrival[occupied]))
    for r in by_shapes.reproduce_many(demo_starts(angle)):
        assert r.reached
        cells = by_shapes.cell_of(r.points)
        assert not occupied[tuple(cells.T)].any(), "a path crosses an obstacle cell"


def test_set_obstacles_replaces_and_a_bad_mask_leaves_the_model(angle):
    model = fml.learn(angle, **SMALL)
    free_t = model.arrival
    model.set_obstacles(fml.Ball((-20.0, 10.0), 4.0))
    assert model.obstacles.any() and not np.array_equal(model.arrival, free_t)
    with_ball = model.arrival
    goal_cell = model.cell_of(model.goal)
    mask = np.zeros(model.shape, bool)
    mask[goal_cell] = True
    with pytest.raises(ValueError, match="goal"):
        model.set_obstacles(mask)
    assert np.array_equal(model.arrival, with_ball)  # unchanged
    model.set_obstacles([model.obstacles, fml.Box((-40.0, 20.0), (-35.0, 30.0))], obstacle_distance=3.0)
    assert model.options["obstacle_distance"] == 3.0
    model.set_obstacles(None)
    assert model.obstacles is None and np.array_equal(model.arrival, free_t)


def test_threads_share_a_model(angle):
    model = fml.learn(angle, **SMALL)
    starts = demo_starts(angle)
    errors = []

    def reproduce():
        try:
            for _ in range(10):
                assert all(r.reached for r in model.reproduce_many(starts))
                assert model.arrival.shape == model.shape
        except Exception as e:  # noqa: BLE001 (reported below)
            errors.append(e)

    workers = [threading.Thread(target=reproduce) for _ in range(3)]
    for w in workers:
        w.start()
    for k in range(8):
        model.set_obstacles(fml.Ball((-20.0, 10.0), 2.0 + k % 3) if k % 2 else None)
    for w in workers:
        w.join()
    assert not errors, errors


# --- model files -------------------------------------------------------------


@pytest.mark.parametrize("tiled", [False, True])
def test_save_load_round_trip_is_bitwise(angle, tmp_path, tiled):
    model = fml.learn(angle, obstacles=fml.Ball((-20.0, 10.0), 4.0), tiled=tiled, **SMALL)
    model.save(tmp_path / "m")
    loaded = fml.load(tmp_path / "m")
    assert loaded.tiled == tiled and loaded.geometry == model.geometry and loaded.names == ["x", "y"]
    assert np.array_equal(loaded.goal, model.goal)
    for field in ("demo_velocity", "velocity", "arrival", "obstacles"):
        assert np.array_equal(getattr(loaded, field), getattr(model, field)), field
    assert (loaded.speed is None) == tiled
    if not tiled:
        assert np.array_equal(loaded.speed, model.speed, equal_nan=True)
    starts = demo_starts(angle)
    for a, b in zip(model.reproduce_many(starts), loaded.reproduce_many(starts)):
        assert np.array_equal(a.points, b.points) and a.steps == b.steps
    model.save(tmp_path / "m")  # a model directory is replaced
    (tmp_path / "notes").mkdir()
    (tmp_path / "notes" / "mine.txt").write_text("keep me")
    with pytest.raises(OSError, match="not an eikon model"):
        model.save(tmp_path / "notes")


@pytest.mark.parametrize("tiled", [False, True])
def test_a_cli_model_reproduces_in_python_as_in_the_cli(angle, cli, tmp_path, tiled):
    model_dir = tmp_path / "m"
    run_cli(cli, "learn", "--demos", angle, "--grid", "60x45", "--aoi", 6, "--ball", "-20,10:4",
            *(["--tiled"] if tiled else []), "--out", model_dir)
    run_cli(cli, "reproduce", "--model", model_dir, "--demos", angle, "--out", tmp_path / "paths.csv")
    model = fml.load(model_dir)
    assert model.tiled == tiled
    cli_paths = read_paths_csv(tmp_path / "paths.csv")
    ours = model.reproduce_many(demo_starts(angle))
    assert len(cli_paths) == len(ours) == 7
    for (_, points), r in zip(cli_paths, ours):
        assert np.array_equal(points, r.points)  # 17 significant digits: exact
    if not tiled:
        run_cli(cli, "reproduce", "--model", model_dir, "--demos", angle, "--dt", 0.05,
                "--out", tmp_path / "timed.csv")
        for (times, points), start in zip(read_paths_csv(tmp_path / "timed.csv"), demo_starts(angle)):
            r = model.reproduce(start, dt=0.05)
            assert np.array_equal(times, r.times) and np.array_equal(points, r.points)


def test_python_learns_what_the_cli_learns(angle, cli, tmp_path):
    out = run_cli(cli, "learn", "--demos", angle, "--grid", "60x45", "--aoi", 6, "--json", "--out", tmp_path / "m")
    cli_report = json.loads(out)
    model = fml.learn(angle, **SMALL)
    report = model.report
    assert set(report) == set(cli_report) - {"out"}
    for key in ("dims", "grid", "cells", "tube_cells", "goal", "solver", "status", "tiled"):
        assert report[key] == cli_report[key], key
    assert np.array_equal(model.arrival, np.load(tmp_path / "m" / "T.npy"))
    assert np.array_equal(model.velocity, np.load(tmp_path / "m" / "F.npy"))
    assert np.array_equal(model.speed, np.load(tmp_path / "m" / "speed.npy"), equal_nan=True)


def test_the_defaults_paper_and_auto_are_the_clis(angle, cli, tmp_path):
    for args, kwargs in (((), {}), (("--paper",), dict(paper=True)),
                         (("--auto", "--auto-candidates", 3), dict(auto=True, search_candidates=3))):
        out = tmp_path / f"m{len(args)}"
        cli_report = json.loads(run_cli(cli, "learn", "--demos", angle, "--grid", "125x93", *args, "--json",
                                        "--out", out))
        candidates = kwargs.pop("search_candidates", None)
        if candidates:  # Python's search takes the library's default count: compare its first settings
            model = fml.learn(angle, grid=(125, 93), **kwargs)
            tried = model.report["auto"]["tried"]
            assert tried[:candidates] == cli_report["auto"]["tried"]
            continue
        model = fml.learn(angle, grid=(125, 93), **kwargs)
        stored = json.loads((out / "model.json").read_text())
        assert model.options["metric"] == stored["metric"]
        assert (model.options["aoi"], model.options["sat"]) == (stored["aoi"], stored["sat"])
        assert np.array_equal(model.arrival, np.load(out / "T.npy"))


def test_the_default_grid_is_the_clis(angle, cli, tmp_path):
    cli_report = json.loads(run_cli(cli, "learn", "--demos", angle, "--json", "--out", tmp_path / "m"))
    assert list(fml.workspace(angle).shape) == cli_report["grid"]


@pytest.mark.parametrize("tiled", [False, True])
def test_a_python_model_is_read_by_the_cli(angle, cli, tmp_path, tiled):
    model = fml.learn(angle, obstacles=[fml.Ball((-20.0, 10.0), 4.0)], tiled=tiled, **SMALL)
    model.save(tmp_path / "m")
    out = run_cli(cli, "reproduce", "--model", tmp_path / "m", "--demos", angle, "--json",
                  "--out", tmp_path / "paths.csv")
    assert json.loads(out)["reached"] == 7
    for (_, points), r in zip(read_paths_csv(tmp_path / "paths.csv"), model.reproduce_many(demo_starts(angle))):
        assert np.array_equal(points, r.points)


# --- fields and geometry -----------------------------------------------------


def test_fields_have_the_grids_shape_and_geometry(angle):
    model = fml.learn(angle, grid=(80, 50), aoi=8)
    g = model.geometry
    assert g.shape == model.shape == (80, 50) and g.dims == model.dims == 2
    assert g.spacing[0] == g.spacing[1] and g.origin == model.origin
    for name in ("demo_velocity", "velocity", "arrival", "speed"):
        a = getattr(model, name)
        assert isinstance(a, np.ndarray) and a.shape == (80, 50) and a.dtype == np.float64, name
    assert model.obstacles is None
    sat = model.options["sat"]
    assert np.all((model.demo_velocity >= sat) & (model.demo_velocity <= 1.0))
    assert model.arrival[model.cell_of(model.goal)] == 0.0 and np.all(model.arrival >= 0)
    x, y = model.axes
    assert np.allclose(x, g.origin[0] + g.spacing[0] * np.arange(80))
    assert np.allclose(y, g.origin[1] + g.spacing[1] * np.arange(50))
    lo, hi = g.bounds
    assert np.allclose(lo, g.origin) and np.allclose(hi, [x[-1], y[-1]])
    model.arrival[0, 0] = -1.0  # a copy: the model is untouched
    assert model.arrival[0, 0] >= 0


def test_cell_of_and_world_of_round_trip(angle):
    model = fml.learn(angle, grid=(80, 50), aoi=8)
    cells = np.stack(np.meshgrid(np.arange(80), np.arange(50), indexing="ij"), axis=-1).reshape(-1, 2)
    worlds = model.world_of(cells)
    assert worlds.shape == (80 * 50, 2)
    assert np.array_equal(model.cell_of(worlds), cells)
    assert model.world_of((3, 4)).tolist() == worlds[3 * 50 + 4].tolist()
    assert model.cell_of(model.world_of((3, 4))) == (3, 4)
    rng = np.random.default_rng(0)
    lo, hi = model.geometry.bounds
    points = rng.uniform(lo, hi, size=(200, 2))
    nearest = model.world_of(model.cell_of(points))
    assert np.all(np.abs(nearest - points) <= 0.5 * np.array(model.spacing) * (1 + 1e-12))
    assert model.geometry.contains((79, 49)) and not model.geometry.contains((80, 0))


# --- bad input ---------------------------------------------------------------


def bad_inputs():
    demo = np.column_stack([np.linspace(0, 10, 30), np.linspace(5, 0, 30)])
    return {
        "wrong dims": (lambda: fml.learn([np.zeros((10, 5))]), ValueError, "5 coordinates"),
        "ragged dims": (lambda: fml.learn([demo, np.zeros((4, 3))]), ValueError, r"demos\[1\] has 3 coordinates per point; demos\[0\] has 2"),
        "1-D demo": (lambda: fml.learn([np.zeros(5)]), ValueError, r"\(5,\)"),
        "NaN point": (lambda: fml.learn([np.where(np.arange(60).reshape(30, 2) == 7, np.nan, demo)]),
                      ValueError, "point 3, coordinate 1 is nan"),
        "bad aoi": (lambda: fml.learn(demo, aoi=-1.5), ValueError, "aoi is -1.5"),
        "huge aoi": (lambda: fml.learn(demo, aoi=1e9), ValueError, r"aoi is 1e\+09"),
        "bad sat": (lambda: fml.learn(demo, sat=1.5), ValueError, "sat is 1.5"),
        "zero sat": (lambda: fml.learn(demo, sat=0), ValueError, "sat is 0"),
        "text sat": (lambda: fml.learn(demo, sat="high"), ValueError, "'high'"),
        "unknown solver": (lambda: fml.learn(demo, solver="nope"), ValueError, "nope"),
        "unknown param": (lambda: fml.learn(demo, params={"bogus": 1}), ValueError, "bogus"),
        "bad threads": (lambda: fml.learn(demo, threads=100000), ValueError, "threads is 100000"),
        "bad first wave": (lambda: fml.learn(demo, first_wave="fast"), ValueError, "first_wave .*'fast'"),
        "bad variant": (lambda: fml.learn(demo, variant="mine"), ValueError, "variant .*'mine'"),
        "grid axes": (lambda: fml.learn(demo, grid=(10, 10, 10)), ValueError, "10x10x10 has 3 axes"),
        "grid too small": (lambda: fml.learn(demo, grid=(1, 10)), ValueError, "axis 0 has 1"),
        "grid and cell size": (lambda: fml.learn(demo, grid=20, cell_size=0.5), ValueError, "not both"),
        "bad cell size": (lambda: fml.learn(demo, cell_size=-2.0), ValueError, "cell_size is -2"),
        "bad margin": (lambda: fml.learn(demo, margin=-3.0), ValueError, "margin is -3"),
        "bad obstacle distance": (lambda: fml.learn(demo, obstacle_distance=0.0), ValueError,
                                  "obstacle_distance is 0"),
        "missing file": (lambda: fml.learn("/nonexistent/demos.mat"), OSError, "/nonexistent/demos.mat"),
        "missing model": (lambda: fml.load("/nonexistent/model"), OSError, "/nonexistent/model"),
        "bad path type": (lambda: fml.learn(42), ValueError, "int"),
        "empty demos": (lambda: fml.learn([]), ValueError, "empty"),
        "wrong mask shape": (lambda: fml.learn(demo, grid=(20, 20), obstacles=np.zeros((3, 4))), ValueError,
                             r"\(3, 4\)"),
        "NaN in mask": (lambda: fml.learn(demo, grid=(20, 20), obstacles=np.where(np.eye(20) > 0, np.nan, 0.0)),
                        ValueError, r"cell \(0, 0\) is nan"),
        "3-D ball in 2-D": (lambda: fml.learn(demo, obstacles=fml.Ball((1, 2, 3), 1.0)), ValueError,
                            "3 coordinates; the grid is 2-D"),
        "bad radius": (lambda: fml.Ball((1, 2), -1.0), ValueError, "radius is -1"),
        "NaN box": (lambda: fml.Box((0, float("nan")), (1, 1)), ValueError, "nan"),
        "bad times": (lambda: fml.learn([demo], times=[np.arange(29.0)]), ValueError, "30 points but 29"),
        "bad metric": (lambda: fml.learn(demo, metric="round"), ValueError, "metric must be 'isotropic' or "
                       "'anisotropic', got 'round'"),
        "metric not a str": (lambda: fml.learn(demo, metric=2), ValueError, "metric must be a str, got 2"),
        "bad anisotropy": (lambda: fml.learn(demo, anisotropy=0.5), ValueError, "anisotropy is 0.5"),
        "paper and aoi": (lambda: fml.learn(demo, paper=True, aoi=4), ValueError, "paper sets aoi, sat and metric"),
        "paper and auto": (lambda: fml.learn(demo, paper=True, auto=True), ValueError, "auto chooses them"),
        "auto from one": (lambda: fml.learn(demo, auto=True), ValueError, "at least two demonstrations"),
        "isotropic solver": (lambda: fml.learn(demo, solver="ufmm"), ValueError, "'ufmm' solves isotropic"),
    }


@pytest.mark.parametrize("case", list(bad_inputs()))
def test_bad_input_raises_an_exception_naming_the_value(case):
    call, kind, message = bad_inputs()[case]
    with pytest.raises(kind, match=message):
        call()


def test_bad_reproduction_input_raises(angle, tmp_path):
    model = fml.learn(angle, **SMALL)
    untimed = fml.learn(np.column_stack([np.linspace(0, 10, 30), np.linspace(5, 0, 30)]), grid=20, aoi=2)
    cases = [
        (lambda: model.reproduce((1.0, 2.0, 3.0)), "3 coordinates; the model is 2-D"),
        (lambda: model.reproduce((float("nan"), 2.0)), "start coordinate 0 is nan"),
        (lambda: model.reproduce("here"), "'here'"),
        (lambda: model.reproduce_many([(0.0, 1.0), (0.0, float("inf"))]), r"starts\[1\] coordinate 1 is inf"),
        (lambda: model.reproduce_many(np.zeros((3, 3))), r"shape \(3, 3\)"),
        (lambda: model.reproduce_many(np.zeros((100001, 2))), "100001 starts; at most 100000"),
        (lambda: model.reproduce((0.0, 1.0), dt=-1.0), "dt must be finite and positive, got -1"),
        (lambda: untimed.reproduce((0.0, 1.0), dt=0.1), "dt needs a learned speed"),
        (lambda: model.set_obstacles(np.ones((2, 2))), r"\(2, 2\)"),
        (lambda: model.cell_of((1.0,)), "1 coordinates"),
        (lambda: model.world_of((1, 2.5)), "2.5"),
    ]
    for call, message in cases:
        with pytest.raises(ValueError, match=message):
            call()
    (tmp_path / "junk").mkdir()
    (tmp_path / "junk" / "model.json").write_text("{}")
    with pytest.raises(OSError, match="model.json"):
        fml.load(tmp_path / "junk")


# --- the GIL and Ctrl-C ------------------------------------------------------

BIG = dict(grid=(1000, 750), aoi=25)
HUGE = dict(grid=(1600, 1200), aoi=25)  # long enough that stopping early shows


def test_another_thread_runs_during_a_long_learn(angle):
    count, stop = [0], [False]

    def spin():
        while not stop[0]:
            count[0] += 1

    spinner = threading.Thread(target=spin)
    spinner.start()
    try:
        time.sleep(0.05)
        before, t0 = count[0], time.perf_counter()
        model = fml.learn(angle, **BIG)
        seconds, during = time.perf_counter() - t0, count[0] - before
    finally:
        stop[0] = True
        spinner.join()
    assert model.shape == (1000, 750)
    assert seconds > 0.1, "the learn was too short to tell"
    # With the GIL held the spinner would not move at all during the call.
    assert during > 100000 * seconds, f"the counter advanced {during} in {seconds:.2f} s"


def test_ctrl_c_stops_a_learn(angle):
    t0 = time.perf_counter()
    fml.learn(angle, **HUGE)
    full = time.perf_counter() - t0
    timer = threading.Timer(0.1, _thread.interrupt_main)
    timer.start()
    t0 = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        fml.learn(angle, **HUGE)
    stopped = time.perf_counter() - t0
    timer.join()
    assert stopped < 0.1 + 0.8 * full, f"stopped after {stopped:.2f} s, a learn takes {full:.2f} s"


# --- the LASA protocol -------------------------------------------------------


def strip_timings(d):
    if isinstance(d, dict):
        return {k: strip_timings(v) for k, v in d.items() if "seconds" not in k and k not in ("model", "paths")}
    if isinstance(d, list):
        return [strip_timings(v) for v in d]
    return d


def test_lasa_evaluate_gives_the_figures_of_eikon_lasa(angle, cli, tmp_path):
    run_cli(cli, "lasa", "--data", angle.parent, "--shapes", "Angle", "--out", tmp_path / "out", "--json")
    cli_shape = json.loads((tmp_path / "out" / "Angle.json").read_text())
    ours = fml.lasa.evaluate(angle)
    assert set(ours) - {"model", "paths"} == set(cli_shape)
    assert strip_timings(ours) == strip_timings(cli_shape)
    assert ours["reached"] == ours["demos"] == 7 and ours["lattice_reached"] == ours["lattice"] == 121
    assert ours["grid"] == [250, 185] and ours["model"].shape == (250, 185)
    assert len(ours["paths"]) == 7 and all(p.shape[1] == 2 for p in ours["paths"])


def test_lasa_evaluate_on_a_folder_gives_the_summary(angle, cli, tmp_path):
    shape_file("CShape")
    run_cli(cli, "lasa", "--data", angle.parent, "--shapes", "CShape,Angle", "--grid", "60x45", "--aoi", 6,
            "--out", tmp_path / "out")
    cli_summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    ours = fml.lasa.evaluate(angle.parent, shapes=["CShape", "Angle"], grid=(60, 45), aoi=6)
    assert strip_timings(ours["overall"]) == strip_timings(cli_summary["overall"])
    assert [s["shape"] for s in ours["shapes"]] == ["Angle", "CShape"]
    for s, c in zip(ours["shapes"], cli_summary["shapes"]):
        assert strip_timings({k: v for k, v in s.items() if k != "demonstrations"}) == strip_timings(c)
    with pytest.raises(ValueError, match="Nowhere"):
        fml.lasa.evaluate(angle.parent, shapes=["Nowhere"])
    with pytest.raises(ValueError, match="reps is 0"):
        fml.lasa.evaluate(angle, reps=0)


def test_the_lasa_example_writes_a_figure(angle, tmp_path):
    pytest.importorskip("matplotlib")
    example = REPO / "apps" / "python" / "examples" / "lasa.py"
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(pathlib.Path(eikon.__file__).parent.parent), env.get("PYTHONPATH", "")])
    done = subprocess.run([sys.executable, str(example), str(angle), "--grid", "60x45", "--aoi", "6",
                           "--out", str(tmp_path / "angle.png")], capture_output=True, text=True, env=env, timeout=120)
    assert done.returncode == 0, done.stderr
    assert "7/7 reproductions" in done.stdout
    assert (tmp_path / "angle.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


# --- documentation -----------------------------------------------------------


def test_everything_is_documented():
    for obj in (fml, fml.learn, fml.load, fml.read_demonstrations, fml.workspace, fml.Model, fml.Model.reproduce,
                fml.Model.reproduce_many, fml.Model.set_obstacles, fml.Model.save, fml.Reproduction, fml.Geometry,
                fml.Geometry.cell_of, fml.Geometry.world_of, fml.Demonstrations, fml.Box, fml.Ball, fml.lasa,
                fml.lasa.evaluate, fml.lasa.shapes):
        assert obj.__doc__ and len(obj.__doc__) > 40, obj
    assert "Parameters" in fml.learn.__doc__ and "Raises" in fml.learn.__doc__
    stub = pathlib.Path(fml.__file__).with_name("__init__.pyi")
    assert stub.is_file(), "type stubs are installed beside the package"


# --- periodic axes (joint angles) -----------------------------------------


def _seam_demos_csv(path):
    """Three demonstrations whose angle (axis 0) goes from 2.7 through +-pi to -2.7, wrapped as encoders report it."""
    rows = ["demo,t,angle,y"]
    for d, offset in enumerate((-0.06, 0.0, 0.06)):
        for k in range(41):
            s = k / 40
            a = 2.7 + s * (2 * np.pi - 5.4) + offset * np.sin(np.pi * s)
            a = a - 2 * np.pi if a >= np.pi else a
            rows.append(f"{d},{0.05 * k:.2f},{a!r},{s + offset * np.sin(np.pi * s)!r}")
    path.write_text("\n".join(rows) + "\n")


def test_cli_learns_on_a_periodic_axis_and_reproduces_the_short_way(cli, tmp_path):
    demos = tmp_path / "seam.csv"
    _seam_demos_csv(demos)
    model_dir = tmp_path / "m"
    out = json.loads(run_cli(cli, "learn", "--demos", demos, "--cell-size", 2 * np.pi / 96, "--aoi", 4,
                             "--periodic", "0", "--out", model_dir, "--json"))
    assert out["status"] == "converged"
    stored = json.loads((model_dir / "model.json").read_text())
    assert stored["periodic"] == [True, False]
    starts = tmp_path / "starts.csv"
    starts.write_text("angle,y\n2.7,0\n-3.0,0.8\n3.1,0.1\n")
    done = json.loads(run_cli(cli, "reproduce", "--model", model_dir, "--starts", starts, "--out",
                              tmp_path / "paths.csv", "--json"))
    assert done["reached"] == 3
    model = fml.load(model_dir)
    for (_, points), start in zip(read_paths_csv(tmp_path / "paths.csv"), [(2.7, 0.0), (-3.0, 0.8), (3.1, 0.1)]):
        # Unwrapped and continuous: no jump of a turn (a step is at most a
        # few cells: the anisotropic descent's fallback moves to a stencil
        # cell), and under half a turn along the angle.
        assert np.max(np.linalg.norm(np.diff(points, axis=0), axis=1)) < 8 * 2 * np.pi / 96
        assert abs(points[-1, 0] - start[0]) < np.pi
        assert np.array_equal(points, model.reproduce(start).points)  # the loader keeps the periodic axis


def test_cli_periodic_options_are_checked(cli, tmp_path):
    demos = tmp_path / "seam.csv"
    _seam_demos_csv(demos)
    for args, message in ((["--periodic", "2"], "--periodic '2' names axis 2"),
                          (["--period=1,1"], "--period needs --periodic axes"),
                          (["--periodic", "0", "--period=1,1"], "--period [1, 1) is empty"),
                          (["--periodic", "0", "--period=1"], "--period '1' must be LO,HI")):
        done = subprocess.run([cli, "learn", "--demos", str(demos), "--out", str(tmp_path / "bad"), *args],
                              capture_output=True, text=True, timeout=60)
        assert done.returncode == 2 and message in done.stderr, done.stderr
        assert not (tmp_path / "bad").exists()


def test_python_learns_on_a_periodic_axis_as_the_cli_does(cli, tmp_path):
    demos = tmp_path / "seam.csv"
    _seam_demos_csv(demos)
    h = 2 * np.pi / 96
    run_cli(cli, "learn", "--demos", demos, "--cell-size", h, "--aoi", 4, "--periodic", "0", "--out", tmp_path / "m")
    model = fml.learn(str(demos), cell_size=h, aoi=4, periodic=(True, False))
    assert model.geometry.periodic == (True, False)
    assert fml.workspace(str(demos), cell_size=h, periodic=[1, 0]) == model.geometry
    assert np.array_equal(model.arrival, fml.load(tmp_path / "m").arrival)
    r = model.reproduce((3.1, 0.1))
    assert r.reached and abs(r.points[-1, 0] - 3.1) < np.pi
    with pytest.raises(eikon.InvalidArgument, match="period needs periodic axes"):
        fml.learn(str(demos), cell_size=h, period=(0, 1))
    with pytest.raises(eikon.InvalidArgument, match=r"period must be \(lo, hi\)"):
        fml.learn(str(demos), cell_size=h, periodic=True, period=(0, 1, 2))
