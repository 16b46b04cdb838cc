"""`eikon lasa --grids`: the grid-resolution study, on real LASA shapes, through
the command line in fresh processes, and its figure script.

Run: EIKON_CLI=build/apps/eikon /usr/bin/python3 -m pytest tests/python/test_lasa_resolution.py -q
Real data is found through EIKON_DATA_DIR (default: ../shared/data beside the
repository); the tests skip with a message when it or the command line is missing.
"""

import csv
import json
import os
import pathlib
import subprocess
import sys

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
DATA = pathlib.Path(os.environ.get("EIKON_DATA_DIR", REPO.parent / "shared" / "data"))
LASA = DATA / "lasa"
CLI = os.environ.get("EIKON_CLI", "")
SHAPES = "Angle,CShape"
GRIDS = ("100x74", "150x111")


@pytest.fixture(scope="module")
def cli():
    if not CLI or not os.access(CLI, os.X_OK):
        pytest.skip("the eikon command line is not available (set EIKON_CLI to the eikon binary)")
    for name in SHAPES.split(","):
        if not (LASA / f"{name}.mat").is_file():
            pytest.skip(f"real data not found: {LASA / name}.mat (set EIKON_DATA_DIR)")
    return CLI


def lasa(cli, *args):
    return subprocess.run([cli, "lasa", "--data", str(LASA), "--shapes", SHAPES, *map(str, args)],
                          capture_output=True, text=True, timeout=300)


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def without_timings(table):
    return [{k: v for k, v in r.items() if "seconds" not in k} for r in table]


@pytest.fixture(scope="module")
def study(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("study")
    done = lasa(cli, "--grids", ",".join(GRIDS), "--aoi", 10, "--out", out, "--json")
    assert done.returncode == 0, done.stderr
    return out, json.loads(done.stdout)


def test_every_grid_of_the_study_is_the_run_of_that_grid_alone(cli, study, tmp_path):
    out, report = study
    assert [g["grid"] for g in report["grids"]] == [[100, 74], [150, 111]]
    for grid in GRIDS:
        alone = tmp_path / grid
        done = lasa(cli, "--grid", grid, "--aoi", 10, "--out", alone, "--json")
        assert done.returncode == 0, done.stderr
        assert without_timings(rows(out / grid / "summary.csv")) == without_timings(rows(alone / "summary.csv"))
        for shape in SHAPES.split(","):
            assert without_timings(rows(out / grid / f"{shape}.csv")) == without_timings(rows(alone / f"{shape}.csv"))
            assert (out / grid / f"{shape}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_the_resolution_table_has_a_row_per_grid_and_shape_and_every_start_reaches_the_goal(study):
    out, report = study
    table = rows(out / "resolution.csv")
    assert [(r["grid"], r["shape"]) for r in table] == [(g, s) for g in GRIDS for s in ("Angle", "CShape", "all")]
    for r in table:
        assert r["reached"] == r["demos"] and r["lattice_reached"] == r["lattice"], r
        assert int(r["cells"]) == eval(r["grid"].replace("x", "*"))
    for g, overall in zip(GRIDS, report["grids"]):
        alone = json.loads((out / g / "summary.json").read_text())["overall"]
        assert overall == alone
    saved = json.loads((out / "resolution.json").read_text())
    assert saved == report


def test_fixed_tube_holds_the_tube_width_in_mm_and_plain_aoi_counts_cells(cli, study, tmp_path):
    out, plain_report = study
    fixed = tmp_path / "fixed"
    done = lasa(cli, "--grids", ",".join(GRIDS), "--aoi", 10, "--fixed-tube", "--out", fixed, "--json")
    assert done.returncode == 0, done.stderr
    report = json.loads(done.stdout)
    assert [(g["aoi"], g.get("fixed_tube")) for g in report["grids"]] == [(10.0, True), (10.0, True)]
    assert all("fixed_tube" not in g for g in plain_report["grids"])
    for table, fixed_tube in ((rows(fixed / "resolution.csv"), True), (rows(out / "resolution.csv"), False)):
        for shape in SHAPES.split(","):
            coarse, fine = (r for r in table if r["shape"] == shape)
            # The workspace's bounds are the same at both grids, so the cell
            # shrinks by about 100/150 (within the bounds' rounding to cells).
            ratio = float(fine["cell_mm"]) / float(coarse["cell_mm"])
            assert ratio == pytest.approx(100 / 150, rel=0.03)
            assert float(fine["aoi_mm"]) == pytest.approx(float(fine["aoi_cells"]) * float(fine["cell_mm"]), rel=1e-5)
            assert float(coarse["aoi_cells"]) == 10.0
            if fixed_tube:  # the same width in mm: more cells on the finer grid
                assert float(fine["aoi_mm"]) == pytest.approx(float(coarse["aoi_mm"]), rel=1e-5)
                assert float(fine["aoi_cells"]) == pytest.approx(10 / ratio, rel=1e-5)
            else:
                assert float(fine["aoi_cells"]) == 10.0
                assert float(fine["aoi_mm"]) == pytest.approx(float(coarse["aoi_mm"]) * ratio, rel=1e-5)
    # The first grid is the same run either way; the finer one learns with the wider tube.
    assert without_timings(rows(fixed / GRIDS[0] / "summary.csv")) == without_timings(rows(out / GRIDS[0] / "summary.csv"))
    assert without_timings(rows(fixed / GRIDS[1] / "summary.csv")) != without_timings(rows(out / GRIDS[1] / "summary.csv"))


def test_a_study_that_fails_midway_leaves_nothing_behind(cli, tmp_path):
    # aoi 40 on 100x74 covers CShape's whole workspace, which is refused when
    # CShape is learned: after Angle's files were staged.
    out = tmp_path / "out"
    done = lasa(cli, "--grids", "100x74,150x111", "--aoi", 40, "--out", out)
    assert done.returncode == 2, done.stdout + done.stderr
    assert "\nAngle " in done.stdout and "CShape" not in done.stdout
    assert "covers the whole workspace" in done.stderr
    assert done.stderr.startswith("eikon: error: ") and done.stderr.count("\n") == 1
    assert not out.exists()


@pytest.mark.parametrize("args, message", [
    (("--grids", "100x74,100x74"), "--grids names '100x74' twice"),
    (("--grids", "100x74,,150x111"), "--grids '100x74,,150x111' has an empty grid"),
    (("--grids", "10x10x10"), "--grids must be 2-D for LASA, got '10x10x10'"),
    (("--grids", "100x74,abc"), "--grids 'abc' must give 2 to 4 extents, e.g. 1001x1001"),
    (("--grids", "100x74,0x5"), "--grids '0x5' has an extent below 1"),
    (("--grids", "100x74,1x5"), "--grids '1x5' has an axis below 2 cells"),
    (("--grids", "100x74,0100x74"), "--grids names '100x74' and '0100x74', the same grid"),
    (("--grids", ""), "--grids: must not be empty"),
    (("--grid", "100x74", "--grids", "150x111"), "--grid excludes --grids"),
    (("--fixed-tube",), "--fixed-tube needs --grids"),
    (("--grids", ",".join(f"{60 + k}x45" for k in range(17))), "--grids lists more than 16 grids"),
    (("--grids", "100x74", "--aoi", "-1"), "--aoi is -1; it must lie in [0, 10000]"),
])
def test_bad_study_options_are_one_line_errors_and_write_nothing(cli, tmp_path, args, message):
    out = tmp_path / "out"
    done = lasa(cli, *args, "--out", out)
    assert done.returncode == 2
    assert done.stderr == f"eikon: error: {message}\n"
    assert done.stdout == ""
    assert not out.exists()


def test_the_figure_script_plots_the_study(study, tmp_path):
    pytest.importorskip("matplotlib")
    out, _ = study
    done = subprocess.run([sys.executable, str(REPO / "benchmarks" / "lasa_resolution.py"), str(out / "resolution.csv"),
                           "--out", str(tmp_path)], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "resolution.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    md = (tmp_path / "resolution.md").read_text()
    for g in GRIDS:
        assert f"| {g} | {eval(g.replace('x', '*'))} |" in md
    bad = tmp_path / "bad.csv"
    bad.write_text("grid,cells\n1x1,1\n")
    done = subprocess.run([sys.executable, str(REPO / "benchmarks" / "lasa_resolution.py"), str(bad), "--out",
                           str(tmp_path)], capture_output=True, text=True, timeout=120)
    assert done.returncode != 0 and "is not an `eikon lasa --grids` resolution.csv" in done.stderr
