// eikon: the command line. Errors become one line on stderr and exit code 2.

#include "commands.hpp"
#include "speed_spec.hpp"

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

int main(int argc, char** argv) {
  using eikon::apps::SolveArgs;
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
  solveCmd->add_option("--order", solve.order, "Accuracy order, 1 or 2 (default: the solver's, 1)");
  solveCmd->add_option("--threads", solve.threads, "Threads for parallel solvers (0: OpenMP default)");
  solveCmd->add_option("--stop-at", solve.stopAt, "Stop once this cell i,j[,...] is accepted (repeatable)");
  solveCmd->add_option("--time-budget", solve.timeBudget, "Stop after this many seconds (marching solvers)");
  solveCmd->add_option("--param", solve.params, "Solver parameter key=value (repeatable)");
  solveCmd->add_option("--out", solve.out, "Write the arrival field as .npy (float64, C order, +inf unreached)");
  solveCmd->add_option("--png", solve.png, "Write a picture of the arrival field (2-D, or the slice "
                                           "through the first source on axes 0 and 1)");
  solveCmd->add_flag("--json", solve.json, "Print the report as one JSON object");

  eikon::apps::BenchArgs bench;
  CLI::App* benchCmd = app.add_subcommand("bench", "Compare solvers: scenarios x solvers x sizes x threads, JSON lines");
  benchCmd->add_option("--scenario", bench.scenarios, "Scenario names, comma-separated, or all "
                                                       "(empty, checker, checker100, random, sine, barriers[:K], maze, multi)")
      ->capture_default_str();
  benchCmd->add_option("--dims", bench.dims, "Dimensions: 2, 3 or 4")->capture_default_str();
  benchCmd->add_option("--sizes", bench.sizes, "Cells per axis, comma-separated")->capture_default_str();
  benchCmd->add_option("--solvers", bench.solvers, "Solver names, comma-separated, or all")->capture_default_str();
  benchCmd->add_option("--threads", bench.threads, "Thread counts, comma-separated")->capture_default_str();
  benchCmd->add_option("--reps", bench.reps, "Solves per row (the row reports the median)")->capture_default_str();
  benchCmd->add_option("--out", bench.out, "Write the rows to this .jsonl file instead of stdout");

  std::string demoOut = "eikon-demo";
  CLI::App* demoCmd = app.add_subcommand("demo", "Run the built-in demonstration and write its pictures");
  demoCmd->add_option("--out", demoOut, "Output directory")->capture_default_str();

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
    if (demoCmd->parsed()) return eikon::apps::runDemo(demoOut);
    if (benchCmd->parsed()) return eikon::apps::runBench(bench);
  } catch (const std::bad_alloc&) {
    return fail("out of memory");
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  return fail("no command given");
}
