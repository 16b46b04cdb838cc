// eikon: the command line. Errors become one line on stderr and exit code 2.

#include "commands.hpp"
#include "metric_spec.hpp"
#include "speed_spec.hpp"
#include "staged_outputs.hpp"

#include "eikon/error.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <exception>
#include <iostream>
#include <new>
#include <string>

namespace {

int fail(std::string message) {
  std::replace(message.begin(), message.end(), '\n', ' ');
  std::cerr << "eikon: error: " << message << "\n";
  return 2;
}

}  // namespace

// A file or directory option given as '' would otherwise read as "not given".
const CLI::Validator nonEmpty(
    [](std::string& value) { return value.empty() ? std::string("an empty name is not a file") : std::string(); },
    "PATH", "non-empty");

const CLI::Validator nonEmptyList(
    [](std::string& value) { return value.empty() ? std::string("must not be empty") : std::string(); }, "LIST",
    "non-empty");

int main(int argc, char** argv) {
  using eikon::apps::SolveArgs;
  // From the start, an interrupt removes staged outputs and exits 128 + signal.
  eikon::apps::StagedOutputs::installSignalCleanup();
  CLI::App app{"eikon: Eikonal solvers and Fast Marching Learning", "eikon"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "eikon 0.1.0");

  bool solversJson = false;
  CLI::App* solversCmd = app.add_subcommand("solvers", "List the registered solvers and their traits");
  solversCmd->add_flag("--json", solversJson, "Print a JSON array");

  SolveArgs solve;
  CLI::App* solveCmd = app.add_subcommand("solve", "Solve an Eikonal problem on a grid");
  solveCmd->add_option("--solver", solve.solver, "Solver name (see `eikon solvers`)")->capture_default_str();
  solveCmd->add_option("--grid", solve.grid, "Cells per axis, 2 to 4 axes: 1001x1001[x...]")->required();
  solveCmd->add_option("--spacing", solve.spacing, "Cell size: H for every axis, or H0,H1,... (default 1)");
  solveCmd->add_option("--source", solve.sources, "Source cell i,j[,...] with arrival 0 (repeatable)");
  solveCmd->add_option("--speed", solve.speed, eikon::apps::speedSpecHelp)->capture_default_str();
  solveCmd->add_option("--metric", solve.metric, eikon::apps::metricSpecHelp);
  solveCmd->add_option("--periodic", solve.periodic,
                       "axes that wrap around (a torus): 'all', or axis numbers such as '0,2' (each at least 3 cells)");
  solveCmd->add_option("--order", solve.order, "Accuracy order, 1 or 2 (default: the solver's, 1)");
  solveCmd->add_option("--threads", solve.threads, "Threads for parallel solvers (0: OpenMP default)");
  solveCmd->add_option("--stop-at", solve.stopAt, "Stop once this cell i,j[,...] is accepted (repeatable)");
  solveCmd->add_option("--time-budget", solve.timeBudget, "Stop after this many seconds (marching solvers)");
  solveCmd->add_option("--param", solve.params, "Solver parameter key=value (repeatable)");
  solveCmd->add_option("--out", solve.out, "Write the arrival field as .npy (float64, C order, +inf unreached)")->check(nonEmpty);
  solveCmd->add_option("--extend", solve.extend, "Extend the values this .npy (the grid's shape, float64) holds at the "
                                                 "sources along the characteristics (extension velocities)")->check(nonEmpty);
  solveCmd->add_option("--out-extension", solve.outExtension,
                       "Write the extension as .npy (float64, C order, NaN where unreached); with --extend")->check(nonEmpty);
  solveCmd->add_option("--png", solve.png, "Write a picture of the arrival field (2-D, or the slice "
                                           "through the first source on axes 0 and 1)")->check(nonEmpty);
  solveCmd->add_flag("--tiled", solve.tiled, "Store speed and arrival in tiles allocated where the front writes");
  solveCmd->add_option("--precision", solve.precision,
                       "Field type of speed and arrival: double, or float (half the memory; updates computed in double "
                       "and rounded; --out writes float32)")
      ->check(CLI::IsMember({"double", "float"}))
      ->capture_default_str();
  solveCmd->add_flag("--json", solve.json, "Print the report as one JSON object");

  eikon::apps::BenchArgs bench;
  CLI::App* benchCmd = app.add_subcommand("bench", "Compare solvers: scenarios x solvers x sizes x threads, JSON lines");
  benchCmd->add_option("--scenario", bench.scenarios, "Scenario names, comma-separated, or all "
                                                       "(empty, checker, checker100, random, sine, barriers[:K], maze, multi; "
                                                       "Riemannian: aniso-const[:RATIO[:ANGLE_DEG]], aniso-spiral[:RATIO])")
      ->capture_default_str();
  benchCmd->add_option("--dims", bench.dims, "Dimensions: 2, 3 or 4")->capture_default_str();
  benchCmd->add_option("--sizes", bench.sizes, "Cells per axis, comma-separated")->capture_default_str();
  benchCmd->add_option("--solvers", bench.solvers, "Solver names, comma-separated, or all")->capture_default_str();
  benchCmd->add_option("--threads", bench.threads, "Thread counts, comma-separated")->capture_default_str();
  benchCmd->add_option("--reps", bench.reps, "Solves per row (the row reports the median)")->capture_default_str();
  benchCmd->add_option("--param", bench.params, "Solver parameter key=value for every solver of the run (repeatable)");
  benchCmd->add_option("--precision", bench.precision, "Field type of speed and arrival: double or float")
      ->check(CLI::IsMember({"double", "float"}))
      ->capture_default_str();
  benchCmd->add_option("--out", bench.out, "Write the rows to this .jsonl file instead of stdout")->check(nonEmpty);

  std::string demoOut = "eikon-demo";
  bool solverDemo = false;
  CLI::App* demoCmd = app.add_subcommand("demo", "Learn a motion from built-in demonstrations and write its pictures");
  demoCmd->add_option("--out", demoOut, "Output directory")->check(nonEmpty)->capture_default_str();
  demoCmd->add_flag("--solver-demo", solverDemo, "Run the solver demonstration instead (walls with gaps)");

  auto addObstacles = [](CLI::App* cmd, eikon::apps::ObstacleOptions& o) {
    cmd->add_option("--obstacles", o.file, "Obstacle map: .png (2-D, stretched over the workspace, dark = occupied, transparent = free) "
                                           "or .npy occupancy grid of the workspace's shape")->check(nonEmpty);
    cmd->add_option("--box", o.boxes, "Box obstacle in world coordinates x0,y0[,...]:x1,y1[,...] (repeatable)");
    cmd->add_option("--ball", o.balls, "Ball obstacle in world coordinates cx,cy[,...]:r (repeatable)");
    cmd->add_option("--obstacle-distance", o.distance,
                    "Distance over which obstacles slow the motion (world units; default aoi cells)");
  };

  // --aoi, --sat, --metric, --anisotropy, --paper and the search: eikon learn's and eikon lasa's.
  auto addLearnChoice = [](CLI::App* cmd, eikon::apps::LearnChoiceArgs& c) {
    CLI::Option* aoi = cmd->add_option("--aoi", c.aoi, "Area of influence: dilation radius in cells (default 3)");
    CLI::Option* sat = cmd->add_option("--sat", c.sat, "Velocity away from the demonstrations, in (0, 1) (default 0.005)");
    CLI::Option* metric = cmd->add_option("--metric", c.metric,
                                          "'anisotropic' (the default: the second wave travels along the demonstrated "
                                          "direction at F and across it at F / --anisotropy; needs a riemannian "
                                          "solver) or 'isotropic' (the paper)");
    CLI::Option* ratio = cmd->add_option("--anisotropy", c.anisotropy, "With --metric anisotropic: R, in [1, 1e4] (default 10)");
    CLI::Option* search = cmd->add_flag("--auto", c.search.enabled,
                                        "Choose --aoi, --sat (and --anisotropy) by leave-one-demonstration-out: a "
                                        "pattern search from the given values, scoring each setting by the mean "
                                        "Frechet distance of the reproduction from a left-out demonstration's start "
                                        "to it");
    cmd->add_option("--auto-candidates", c.search.candidates, "With --auto: settings scored at most, in [1, 1000] (default 8)");
    cmd->add_option("--auto-budget", c.search.budget,
                    "With --auto: stop the search after this many seconds (0: no limit; the choice then depends on "
                    "the machine's speed; default 0)");
    cmd->add_flag("--paper", c.paper,
                  "The FML paper's settings (Gomez et al. 2017): isotropic, aoi 25, sat 0.1, any solver")
        ->excludes(aoi)
        ->excludes(sat)
        ->excludes(metric)
        ->excludes(ratio)
        ->excludes(search);
  };

  eikon::apps::LearnArgs learn;
  CLI::App* learnCmd = app.add_subcommand("learn", "Fast Marching Learning: learn a motion from demonstrations");
  learnCmd->add_option("--demos", learn.demos, "Demonstrations: CSV (demo,t,<coordinates>) or LASA-format .mat")->check(nonEmpty)
      ->required();
  learnCmd->add_option("--grid", learn.grid, "Cells per axis, e.g. 250x185 (default 250x185 in 2-D, 96^3, 32^4)");
  learnCmd->add_option("--cell-size", learn.cellSize, "Or the cell size in world units");
  learnCmd->add_option("--margin", learn.margin, "Margin around the demonstrations, world units (default 10 %)");
  learnCmd->add_option("--periodic", learn.periodic,
                       "Axes that wrap around (joint angles): 'all' or axis numbers such as '0,1'");
  learnCmd->add_option("--period", learn.period,
                       "One turn of the periodic axes, LO,HI in world units (default -pi,pi); write --period=LO,HI");
  addLearnChoice(learnCmd, learn.choice);
  learnCmd->add_option("--first-wave", learn.firstWave, "F_p by 'solver' (the paper's FMM) or 'exact' distance transform")
      ->capture_default_str();
  learnCmd->add_option("--variant", learn.variant, "Obstacles merged as in the 'paper' (min) or the 'authors' "
                                                   "MATLAB code (tube velocity added, FM2 joins)")
      ->capture_default_str();
  addObstacles(learnCmd, learn.obstacles);
  learnCmd->add_option("--solver", learn.solver, "Solver for both waves (see `eikon solvers`)")->capture_default_str();
  learnCmd->add_option("--param", learn.params, "Solver parameter key=value (repeatable)");
  learnCmd->add_option("--threads", learn.threads, "Threads for the parallel solvers and the distance transforms (0: OpenMP default)");
  learnCmd->add_flag("--tiled", learn.tiled, "Tiled grids: F stored only where it differs from sat; fields written "
                                             "as their allocated tiles");
  learnCmd->add_option("--out", learn.out, "Model directory (model.json, F.npy, F_demo.npy, T.npy, figure.png)")->check(nonEmpty)
      ->required();
  learnCmd->add_flag("--json", learn.json, "Print one JSON object (seconds, cells, goal, ...)");

  eikon::apps::ReproduceArgs reproduce;
  CLI::App* reproduceCmd = app.add_subcommand("reproduce", "Reproduce a learned motion from new starts");
  reproduceCmd->add_option("--model", reproduce.model, "Model directory written by `eikon learn`")->check(nonEmpty)->required();
  reproduceCmd->add_option("--from", reproduce.from, "Start x,y[,...] in world coordinates (repeatable)");
  reproduceCmd->add_option("--starts", reproduce.starts, "CSV of starts: a header of coordinate names, one per row")->check(nonEmpty);
  reproduceCmd->add_option("--demos", reproduce.demos,
                           "Also start from the first point of every demonstration in this file (CSV or .mat)")
      ->check(nonEmpty);
  reproduceCmd->add_option("--dt", reproduce.dt, "Time-parametrise with the learned speed, one sample every DT");
  addObstacles(reproduceCmd, reproduce.obstacles);
  reproduceCmd->add_option("--threads", reproduce.threads, "Threads for the solve and the distance transform when obstacles are added");
  reproduceCmd->add_option("--out", reproduce.out, "Write the paths as CSV (start,step,[t,]<coordinates>)")->check(nonEmpty);
  reproduceCmd->add_flag("--json", reproduce.json, "Print one JSON object with a result per start");

  eikon::apps::PlanArgs plan;
  CLI::App* planCmd = app.add_subcommand("plan", "FM2 path planning on an occupancy map");
  planCmd->add_option("--map", plan.map, "Occupancy map PNG (dark = occupied, transparent = free; x right, y up)")->check(nonEmpty)->required();
  planCmd->add_option("--cell-size", plan.cellSize, "World units per pixel")->capture_default_str();
  planCmd->add_option("--start", plan.start, "Start x,y in world coordinates")->required();
  planCmd->add_option("--goal", plan.goal, "Goal x,y in world coordinates")->required();
  planCmd->add_option("--sat", plan.sat, "Saturation of the normalised obstacle distance, in (0, 1]")
      ->capture_default_str();
  planCmd->add_option("--solver", plan.solver, "Solver (see `eikon solvers`)")->capture_default_str();
  planCmd->add_option("--out", plan.out, "Directory for path.csv, F.npy, T.npy, figure.png")->check(nonEmpty);
  planCmd->add_flag("--json", plan.json, "Print one JSON object");

  eikon::apps::LasaArgs lasa;
  CLI::App* lasaCmd = app.add_subcommand("lasa", "FML on every shape of the LASA handwriting data set, with metrics");
  lasaCmd->add_option("--data", lasa.data, "Folder of LASA .mat files")->check(nonEmpty)->required();
  CLI::Option* lasaGrid = lasaCmd->add_option("--grid", lasa.grid, "Cells per axis")->capture_default_str();
  lasaCmd->add_option("--grids", lasa.grids,
                      "Grid-resolution study: these grids, comma-separated (125x93,250x185,500x370); one folder of "
                      "--out per grid and resolution.csv/json beside them")
      ->check(nonEmptyList)
      ->excludes(lasaGrid);
  lasaCmd->add_flag("--fixed-tube", lasa.fixedTube,
                    "With --grids: --aoi counts cells of the first grid and scales with the others, so the tube is "
                    "as wide in mm at every grid (without it, --aoi cells at each grid)");
  addLearnChoice(lasaCmd, lasa.choice);
  lasaCmd->add_option("--first-wave", lasa.firstWave, "'solver' or 'exact'")->capture_default_str();
  lasaCmd->add_option("--solver", lasa.solver, "Solver for both waves")->capture_default_str();
  lasaCmd->add_option("--shapes", lasa.shapes, "Only these shapes, comma-separated (file names without .mat)");
  lasaCmd->add_option("--reps", lasa.reps, "Repetitions for the timings (medians)")->capture_default_str();
  lasaCmd->add_option("--lattice", lasa.lattice, "N: reproductions from N x N starts over the grid, corners included, "
                                                 "in [2, 1000] (global stability; default 11)");
  lasaCmd->add_option("--protocol", lasa.protocol,
                      "'fml': learn from every demonstration, reproduce from each start and a lattice; 'ds-opt': "
                      "demonstrations 1-4 learn, 5-7 are held out, every 2nd sample, scored as the ds-opt toolbox "
                      "scores SEDS (velocity RMSE, e-dot, DTWD) beside its stored SEDS results; FML at the paper's "
                      "settings and at --aoi/--sat")
      ->capture_default_str();
  lasaCmd->add_option("--reference", lasa.reference,
                      "With --protocol ds-opt: the SEDS results table (default DATA/reference/seds_ds-opt_stats.csv)")
      ->check(nonEmpty);
  lasaCmd->add_option("--out", lasa.out, "Directory for the tables (CSV, JSON) and figures")->check(nonEmpty)->required();
  lasaCmd->add_flag("--json", lasa.json, "Print the overall summary as one JSON object");

  eikon::apps::ArmArgs arm;
  CLI::App* armCmd = app.add_subcommand("arm", "FML in the 4-D joint space of a planar 4-link arm among obstacles");
  armCmd->add_option("--grid", arm.grid, "Cells per joint axis")->capture_default_str();
  armCmd->add_option("--demos", arm.demos, "Demonstrations to generate")->capture_default_str();
  armCmd->add_option("--starts", arm.starts, "New start configurations to reproduce from")->capture_default_str();
  armCmd->add_option("--aoi", arm.aoi, "Area of influence, cells")->capture_default_str();
  armCmd->add_option("--metric", arm.metric,
                     "'isotropic' (the paper) or 'anisotropic': the second wave travels along the demonstrated "
                     "direction at F and across it at F / --anisotropy (auto: fmm)")
      ->capture_default_str();
  armCmd->add_option("--anisotropy", arm.anisotropy, "With --metric anisotropic: R, in [1, 1e4]")->capture_default_str();
  armCmd->add_option("--solver", arm.solver,
                     "Solver for both waves; auto chooses per wave (an early-stopped --per-query wave goes to a "
                     "marching solver, an anisotropic metric to fmm)")
      ->capture_default_str();
  armCmd->add_option("--threads", arm.threads, "Threads for the parallel solvers and the distance transforms")->capture_default_str();
  armCmd->add_option("--storage", arm.storage,
                     "Grid storage: dense, tiled, or auto (dense up to 64^4 cells, where it is faster; tiled "
                     "beyond, where memory decides)")
      ->check(CLI::IsMember({"auto", "dense", "tiled"}))
      ->capture_default_str();
  armCmd->add_flag("--joint-limits", arm.jointLimits,
                   "Joints within limits (the first in [-pi, pi], the others in [-2.6, 2.6]) instead of revolute "
                   "joints that wrap around, whose scene is turned by pi so that the demonstrations cross +-pi");
  armCmd->add_flag("--per-query", arm.perQuery, "No full T: each reproduction runs its own early-stopped wave");
  armCmd->add_option("--out", arm.out, "Directory for arm.png")->check(nonEmpty);
  armCmd->add_flag("--json", arm.json, "Print one JSON object");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(e.what());
  }

  try {
    if (solversCmd->parsed()) return eikon::apps::runSolvers(solversJson);
    if (solveCmd->parsed()) return eikon::apps::runSolve(solve);
    if (demoCmd->parsed()) return solverDemo ? eikon::apps::runDemo(demoOut) : eikon::apps::runFmlDemo(demoOut);
    if (learnCmd->parsed()) return eikon::apps::runLearn(learn);
    if (reproduceCmd->parsed()) return eikon::apps::runReproduce(reproduce);
    if (planCmd->parsed()) return eikon::apps::runPlan(plan);
    if (lasaCmd->parsed()) return eikon::apps::runLasa(lasa);
    if (armCmd->parsed()) return eikon::apps::runArm(arm);
    if (benchCmd->parsed()) return eikon::apps::runBench(bench);
  } catch (const std::bad_alloc&) {
    return fail("out of memory");
  } catch (const std::exception& e) {
    return fail(eikon::apps::StagedOutputs::withFinalNames(e.what()));
  }
  return fail("no command given");
}
