"""Automatic parameters through the command line, in fresh processes, on a real
LASA shape: `eikon learn --auto` chooses aoi, sat and R by leave-one-out, stores
the choice and its score in model.json, and `eikon reproduce` reads the model
back; `eikon lasa --auto` reports each shape's choice.

Run: EIKON_CLI=build/apps/eikon /usr/bin/python3 -m pytest tests/python/test_fml_auto_cli.py -q
Real data is found through EIKON_DATA_DIR (default: ../shared/data beside the
repository); the tests skip with a message when it or the command line is missing.
"""

import csv
import json
import math

import pytest

from cli_support import DATA, eikon, require_cli

LASA = DATA / "lasa"
SHAPE = LASA / "Leaf_1.mat"


@pytest.fixture(scope="module")
def cli():
    return require_cli(SHAPE)


@pytest.fixture(scope="module")
def learned(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("auto") / "model"
    done = eikon(cli, "learn", "--demos", SHAPE, "--metric", "anisotropic", "--aoi", 5, "--sat", 0.01,
                 "--auto", "--auto-candidates", 5, "--out", out, "--json")
    assert done.returncode == 0, done.stderr
    return out, json.loads(done.stdout)


def test_the_choice_and_its_score_are_in_the_report_and_model_json(learned):
    out, report = learned
    meta = json.loads((out / "model.json").read_text())
    search = meta["auto"]
    assert search == report["auto"]
    assert (meta["aoi"], meta["sat"], meta["anisotropy"]) == (search["aoi"], search["sat"], search["anisotropy"])
    assert (report["aoi"], report["sat"]) == (search["aoi"], search["sat"])
    assert search["folds"] == 7 and search["learns"] == 7 * len(search["tried"])
    assert 1 <= len(search["tried"]) <= 5
    first = search["tried"][0]
    assert (first["aoi"], first["sat"], first["anisotropy"]) == (5, 0.01, 10)
    scores = [t["score"] for t in search["tried"] if t["score"] is not None]
    assert search["score"] == min(scores) <= search["start_score"] == first["score"]
    # A LASA shape is in millimetres: a held-out reproduction within a few of its demonstration.
    assert 0 < search["score"] < 10
    assert report["seconds"] >= report["search_seconds"] == search["seconds"]


def test_every_start_reaches_the_goal_in_a_new_process(cli, learned):
    out, _ = learned
    done = eikon(cli, "reproduce", "--model", out, "--demos", SHAPE, "--json")
    assert done.returncode == 0, done.stderr
    report = json.loads(done.stdout)
    assert report["count"] == 7 and report["reached"] == 7


def test_a_model_json_whose_record_names_another_setting_is_refused(cli, learned, tmp_path):
    out, _ = learned
    copy = tmp_path / "model"
    copy.mkdir()
    for f in out.iterdir():
        (copy / f.name).write_bytes(f.read_bytes())
    meta = json.loads((copy / "model.json").read_text())
    meta["auto"]["sat"] = 0.5
    (copy / "model.json").write_text(json.dumps(meta))
    done = eikon(cli, "reproduce", "--model", copy, "--from", "-20,10")
    assert done.returncode == 2
    assert "field 'auto': the search record's sat is 0.5, but the model's sat is" in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1


@pytest.mark.parametrize("args, message", [
    (["--auto-candidates", 4], "--auto-candidates needs --auto"),
    (["--auto-budget", 1], "--auto-budget needs --auto"),
    (["--auto", "--auto-candidates", 0], "--auto-candidates"),
    (["--auto", "--auto-budget", -1], "--auto-budget"),
])
def test_bad_search_options_exit_2_with_one_line(cli, tmp_path, args, message):
    done = eikon(cli, "learn", "--demos", SHAPE, *args, "--out", tmp_path / "m")
    assert done.returncode == 2
    assert message in done.stderr and len(done.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "m").exists()


def test_one_demonstration_cannot_be_left_out(cli, tmp_path):
    demos = tmp_path / "one.csv"
    demos.write_text("demo,t,x,y\n" + "".join(f"0,{k * 0.1},{10 - k},{0.5 * k}\n" for k in range(11)))
    done = eikon(cli, "learn", "--demos", demos, "--auto", "--out", tmp_path / "m")
    assert done.returncode == 2
    assert "at least two demonstrations" in done.stderr and "got 1" in done.stderr
    assert not (tmp_path / "m").exists()


def test_lasa_reports_each_shapes_choice(cli, tmp_path):
    out = tmp_path / "lasa"
    done = eikon(cli, "lasa", "--data", LASA, "--shapes", "Leaf_1,Line", "--metric", "anisotropic",
                 "--auto", "--auto-candidates", 3, "--out", out, "--json")
    assert done.returncode == 0, done.stderr
    overall = json.loads(done.stdout)
    assert overall["auto"] is True and overall["reached"] == overall["demos"] == 14
    rows = {r["shape"]: r for r in csv.DictReader(open(out / "summary.csv"))}
    cv = []
    for shape in ("Leaf_1", "Line"):
        per = json.loads((out / f"{shape}.json").read_text())
        row = rows[shape]
        assert float(row["aoi"]) == per["aoi"] == per["auto"]["aoi"]
        assert float(row["sat"]) == per["sat"] == per["auto"]["sat"]
        assert math.isclose(float(row["cv_frechet"]), per["auto"]["score"], rel_tol=1e-5)
        cv.append(per["auto"]["score"])
    assert math.isclose(overall["cv_frechet_mean"], sum(cv) / 2, rel_tol=1e-12)


def test_lasa_lattice_is_11_by_11_by_default_and_checked(cli, tmp_path):
    done = eikon(cli, "lasa", "--data", LASA, "--shapes", "Line", "--out", tmp_path / "a", "--json")
    assert done.returncode == 0, done.stderr
    overall = json.loads(done.stdout)
    assert overall["lattice"] == overall["lattice_reached"] == 121
    done = eikon(cli, "lasa", "--data", LASA, "--shapes", "Line", "--lattice", 3, "--out", tmp_path / "b", "--json")
    assert json.loads(done.stdout)["lattice"] == 9
    done = eikon(cli, "lasa", "--data", LASA, "--shapes", "Line", "--lattice", 1, "--out", tmp_path / "c")
    assert done.returncode == 2 and "--lattice is 1; it must lie in [2, 1000]" in done.stderr


def test_lasa_refuses_fixed_tube_with_auto(cli, tmp_path):
    done = eikon(cli, "lasa", "--data", LASA, "--grids", "125x93,250x185", "--fixed-tube", "--auto",
                 "--out", tmp_path / "x")
    assert done.returncode == 2 and "--fixed-tube" in done.stderr


def test_learn_is_direction_aware_by_default_and_paper_gives_the_papers_settings(cli, tmp_path):
    default = eikon(cli, "learn", "--demos", SHAPE, "--out", tmp_path / "default", "--json")
    assert default.returncode == 0, default.stderr
    meta = json.loads((tmp_path / "default" / "model.json").read_text())
    assert (meta["metric"], meta["anisotropy"], meta["aoi"], meta["sat"], meta["version"]) == \
        ("anisotropic", 10, 3, 0.005, 2)
    paper = eikon(cli, "learn", "--demos", SHAPE, "--paper", "--out", tmp_path / "paper", "--json")
    assert paper.returncode == 0, paper.stderr
    meta = json.loads((tmp_path / "paper" / "model.json").read_text())
    assert (meta["metric"], meta["aoi"], meta["sat"], meta["version"]) == ("isotropic", 25, 0.1, 1)
    assert "anisotropy" not in meta
    for model in ("default", "paper"):
        done = eikon(cli, "reproduce", "--model", tmp_path / model, "--demos", SHAPE, "--json")
        assert done.returncode == 0, done.stderr
        assert json.loads(done.stdout)["reached"] == 7


@pytest.mark.parametrize("args, message", [
    (["--paper", "--aoi", 5], "excludes --paper"),
    (["--paper", "--auto"], "excludes --paper"),
    (["--solver", "ufmm"], "'ufmm' solves isotropic problems only"),
])
def test_paper_and_the_default_metric_refuse_what_contradicts_them(cli, tmp_path, args, message):
    done = eikon(cli, "learn", "--demos", SHAPE, *args, "--out", tmp_path / "m")
    assert done.returncode == 2
    assert message in done.stderr and len(done.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "m").exists()
