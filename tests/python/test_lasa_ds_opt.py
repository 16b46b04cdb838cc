"""`eikon lasa --protocol ds-opt`: FML on the ds-opt protocol beside the stored
SEDS results, on real LASA shapes, through the command line in fresh processes.

Run: EIKON_CLI=build/apps/eikon /usr/bin/python3 -m pytest tests/python/test_lasa_ds_opt.py -q
Real data is found through EIKON_DATA_DIR (default: ../shared/data beside the
repository); the tests skip with a message when it or the command line is missing.
"""

import csv
import json
import math
import os
import pathlib
import subprocess
import sys

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
DATA = pathlib.Path(os.environ.get("EIKON_DATA_DIR", REPO.parent / "shared" / "data"))
LASA = DATA / "lasa"
REFERENCE = LASA / "reference" / "seds_ds-opt_stats.csv"
CLI = os.environ.get("EIKON_CLI", "")
SHAPES = ("Line", "Sine")
FIGURES = ("rmse_train", "rmse_test", "edot_train", "edot_test", "dtwd_train", "dtwd_test")


@pytest.fixture(scope="module")
def cli():
    if not CLI or not os.access(CLI, os.X_OK):
        pytest.skip("the eikon command line is not available (set EIKON_CLI to the eikon binary)")
    for path in [LASA / f"{s}.mat" for s in SHAPES] + [REFERENCE]:
        if not path.is_file():
            pytest.skip(f"real data not found: {path} (set EIKON_DATA_DIR)")
    return CLI


def lasa(cli, *args, shapes=",".join(SHAPES)):
    return subprocess.run([cli, "lasa", "--data", str(LASA), "--protocol", "ds-opt", "--shapes", shapes,
                           *map(str, args)], capture_output=True, text=True, timeout=300)


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="module")
def run(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("dsopt")
    done = lasa(cli, "--aoi", 5, "--sat", 0.005, "--out", out, "--json")
    assert done.returncode == 0, done.stderr
    return out, json.loads(done.stdout)


def test_the_tables_figures_and_json_are_written_and_agree(run):
    out, report = run
    assert json.loads((out / "ds-opt.json").read_text()) == report
    assert [m["name"] for m in report["methods"]] == ["fml-paper", "fml", "seds"]
    for name in ("fml-paper", "fml"):
        for shape in SHAPES:
            assert (out / name / f"{shape}.png").stat().st_size > 0
    table = rows(out / "ds-opt.csv")
    assert [(r["method"], r["shape"]) for r in table] == [
        (m, s) for m in ("fml-paper", "fml", "seds") for s in (*SHAPES, "all")]
    for method in report["methods"]:
        for shape in method["shapes"]:
            row = next(r for r in table if r["method"] == method["name"] and r["shape"] == shape["shape"])
            for f in FIGURES:
                assert float(row[f]) == pytest.approx(shape[f], rel=1e-5)
    md = (out / "ds-opt.md").read_text()
    assert "| DTWD (raw sum), test [mm] |" in md and "fml-paper |" in md


def test_the_seds_column_is_the_stored_table(run):
    _, report = run
    stored = {r["shape"]: r for r in rows(REFERENCE)}
    seds = next(m for m in report["methods"] if m["name"] == "seds")
    for shape in seds["shapes"]:
        for f in FIGURES:
            assert shape[f] == pytest.approx(float(stored[shape["shape"]][f + "_mean"]), rel=1e-12)


def test_every_fml_reproduction_reaches_the_goal_and_the_figures_are_in_range(run):
    _, report = run
    for method in report["methods"][:2]:
        for shape in method["shapes"]:
            assert shape["reproductions"] == 7  # 4 learned from, 3 held out
            assert shape["reached"] == 7 and shape["truncated"] == 0
            assert 0 <= shape["edot_train"] <= 2 and 0 <= shape["edot_test"] <= 2
            assert all(shape[f] > 0 and math.isfinite(shape[f]) for f in FIGURES)
        assert method["overall"]["reached"] == 7 * len(SHAPES)


def test_overall_is_the_mean_over_the_shapes(run):
    _, report = run
    for method in report["methods"]:
        for f in FIGURES:
            mean = sum(s[f] for s in method["shapes"]) / len(method["shapes"])
            assert method["overall"][f] == pytest.approx(mean, rel=1e-12)


def test_the_given_settings_at_the_papers_values_are_the_paper_column(cli, tmp_path):
    done = lasa(cli, "--paper", "--out", tmp_path, "--json", shapes="Line")
    assert done.returncode == 0, done.stderr
    paper, given, _ = json.loads(done.stdout)["methods"]
    assert (paper["aoi"], paper["sat"]) == (given["aoi"], given["sat"]) == (25, 0.1)
    for f in FIGURES:
        assert paper["shapes"][0][f] == given["shapes"][0][f]


def test_a_narrow_tube_follows_the_held_out_demonstrations_closer_than_the_papers(run):
    # The finding the protocol exists for: the paper's wide tube lets the second
    # wave cut across the shape; aoi 5, sat 0.005 keeps the motion on it.
    _, report = run
    paper, narrow, _ = report["methods"]
    assert narrow["overall"]["dtwd_test"] < paper["overall"]["dtwd_test"]


@pytest.mark.parametrize("args, message", [
    (("--grids", "100x74,150x111"), "--protocol ds-opt takes one --grid, not --grids"),
    (("--fixed-tube",), "--fixed-tube needs --grids, which --protocol ds-opt does not take"),
    (("--lattice", 5), "--lattice is the fml protocol's"),
    (("--metric", "round"), "--metric must be 'isotropic' or 'anisotropic', got 'round'"),
    (("--anisotropy", 0.5), "--anisotropy is 0.5; it must lie in [1, 10000]"),
    (("--aoi", -1), "--aoi is -1"),
    (("--grid", "1x5"), "--grid '1x5' has an axis below 2 cells"),
])
def test_bad_options_are_one_line_errors_and_leave_nothing(cli, tmp_path, args, message):
    out = tmp_path / "out"
    done = subprocess.run([cli, "lasa", "--data", str(LASA), "--protocol", "ds-opt", "--shapes", "Line",
                           "--out", str(out), *map(str, args)], capture_output=True, text=True, timeout=300)
    assert done.returncode == 2, done.stderr
    assert message in done.stderr and len(done.stderr.strip().splitlines()) == 1, done.stderr
    assert not out.exists()


def test_a_bad_reference_names_the_file_line_and_field(cli, tmp_path):
    ref = tmp_path / "ref.csv"
    ref.write_text("shape,rmse_train_mean,rmse_test_mean,edot_train_mean,edot_test_mean,dtwd_train_mean,"
                   "dtwd_test_mean\nLine,1,2,0.1,0.2,100,-3.5\n")
    done = lasa(cli, "--reference", ref, "--out", tmp_path / "out", shapes="Line")
    assert done.returncode == 2
    assert f"{ref}:2, dtwd_test_mean: '-3.5' is negative" in done.stderr, done.stderr
    assert not (tmp_path / "out").exists()


def test_a_shape_the_reference_lacks_is_an_error(cli, tmp_path):
    done = lasa(cli, "--out", tmp_path / "out", shapes="Line,Nope")
    assert done.returncode == 2 and "--shapes names 'Nope', which" in done.stderr, done.stderr
    assert not (tmp_path / "out").exists()


def test_an_unknown_protocol_is_an_error(cli, tmp_path):
    done = subprocess.run([cli, "lasa", "--data", str(LASA), "--protocol", "nope", "--out", str(tmp_path / "out")],
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 2 and "--protocol must be 'fml' or 'ds-opt', got 'nope'" in done.stderr, done.stderr
    assert not (tmp_path / "out").exists()


def test_a_reference_shape_that_is_not_a_file_name_is_refused(cli, tmp_path):
    ref = tmp_path / "ref.csv"
    ref.write_text("shape,rmse_train_mean,rmse_test_mean,edot_train_mean,edot_test_mean,dtwd_train_mean,"
                   "dtwd_test_mean\n../Line,1,2,0.1,0.2,100,3.5\n")
    done = subprocess.run([cli, "lasa", "--data", str(LASA), "--protocol", "ds-opt", "--reference", str(ref),
                           "--out", str(tmp_path / "out")], capture_output=True, text=True, timeout=60)
    assert done.returncode == 2 and "shape '../Line' is not a plain file name" in done.stderr, done.stderr
    assert not (tmp_path / "out").exists()


def test_reference_is_refused_without_the_protocol(cli, tmp_path):
    done = subprocess.run([cli, "lasa", "--data", str(LASA), "--reference", str(REFERENCE), "--out",
                           str(tmp_path / "out")], capture_output=True, text=True, timeout=60)
    assert done.returncode == 2 and "--reference needs --protocol ds-opt" in done.stderr, done.stderr


def test_the_figure_script_plots_the_comparison(run, tmp_path):
    pytest.importorskip("matplotlib")
    out, _ = run
    done = subprocess.run([sys.executable, str(REPO / "benchmarks" / "lasa_ds_opt.py"), str(out / "ds-opt.csv"),
                           "--out", str(tmp_path)], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "ds-opt.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    uneven = tmp_path / "uneven.csv"
    uneven.write_text("method,shape,rmse_test,edot_test,dtwd_test\nfml,Line,1,0.1,5\nseds,Sine,2,0.2,6\n")
    done = subprocess.run([sys.executable, str(REPO / "benchmarks" / "lasa_ds_opt.py"), str(uneven), "--out",
                           str(tmp_path / "u")], capture_output=True, text=True, timeout=120)
    assert done.returncode != 0 and "the methods do not cover the same shapes" in done.stderr, done.stderr
    bad = tmp_path / "bad.csv"
    bad.write_text("method,shape\nfml,Line\n")
    done = subprocess.run([sys.executable, str(REPO / "benchmarks" / "lasa_ds_opt.py"), str(bad), "--out",
                           str(tmp_path)], capture_output=True, text=True, timeout=120)
    assert done.returncode != 0 and "is not an `eikon lasa --protocol ds-opt` ds-opt.csv" in done.stderr
