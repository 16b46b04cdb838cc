"""Direction-aware learning through the command line, in fresh processes, on a
real LASA shape: `eikon learn --metric anisotropic` writes a model whose metric
`eikon reproduce` reads back, with and without obstacles added.

Run: EIKON_CLI=build/apps/eikon /usr/bin/python3 -m pytest tests/python/test_fml_anisotropic_cli.py -q
Real data is found through EIKON_DATA_DIR (default: ../shared/data beside the
repository); the tests skip with a message when it or the command line is missing.
"""

import csv
import json
import math
import shutil

import pytest

from cli_support import DATA, eikon, require_cli

SHAPE = DATA / "lasa" / "Angle.mat"


@pytest.fixture(scope="module")
def cli():
    return require_cli(SHAPE)


@pytest.fixture(scope="module")
def model(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("aniso") / "model"
    done = eikon(cli, "learn", "--demos", SHAPE, "--aoi", 10, "--sat", 0.01, "--metric", "anisotropic",
                 "--anisotropy", 8, "--out", out, "--json")
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["metric"] == "anisotropic"
    return out


def test_the_model_stores_its_metric(model):
    meta = json.loads((model / "model.json").read_text())
    assert (meta["metric"], meta["anisotropy"], meta["version"]) == ("anisotropic", 8, 2)
    for f in ("metric_00.npy", "metric_01.npy", "metric_11.npy"):
        assert (model / f).stat().st_size > 0


def test_every_demonstration_start_reaches_the_goal_in_a_new_process(cli, model):
    done = eikon(cli, "reproduce", "--model", model, "--demos", SHAPE, "--json")
    assert done.returncode == 0, done.stderr
    report = json.loads(done.stdout)
    assert report["count"] == 7 and report["reached"] == 7


def test_an_added_ball_is_avoided_and_the_goal_still_reached(cli, model, tmp_path):
    paths = tmp_path / "paths.csv"
    plain = eikon(cli, "reproduce", "--model", model, "--from", "-40,20", "--out", paths, "--json")
    assert plain.returncode == 0, plain.stderr
    rows = list(csv.DictReader(open(paths)))
    middle = rows[len(rows) // 2]
    cx, cy = float(middle["x"]), float(middle["y"])  # a ball where the motion passed
    done = eikon(cli, "reproduce", "--model", model, "--from", "-40,20", "--ball", f"{cx},{cy}:2",
                 "--out", tmp_path / "around.csv", "--json")
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["reached"] == 1
    around = list(csv.DictReader(open(tmp_path / "around.csv")))
    assert min(math.hypot(float(r["x"]) - cx, float(r["y"]) - cy) for r in around) > 1.5


def test_a_solver_without_riemannian_metrics_is_refused_before_learning(cli, tmp_path):
    done = eikon(cli, "learn", "--demos", SHAPE, "--metric", "anisotropic", "--solver", "ufmm",
                 "--out", tmp_path / "m")
    assert done.returncode == 2
    assert "an anisotropic metric needs a riemannian solver; 'ufmm'" in done.stderr, done.stderr
    assert len(done.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "m").exists()


def test_a_model_json_that_drops_the_version_is_refused(cli, model, tmp_path):
    bad = tmp_path / "bad"
    shutil.copytree(model, bad)
    meta = json.loads((bad / "model.json").read_text())
    meta["version"] = 1
    (bad / "model.json").write_text(json.dumps(meta))
    done = eikon(cli, "reproduce", "--model", bad, "--from", "-40,20")
    assert done.returncode == 2
    assert "field 'version' is 1, but the model is anisotropic (version 2)" in done.stderr, done.stderr
