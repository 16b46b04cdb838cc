#pragma once
// The eikon subcommands. Each returns the process exit code and throws
// eikon::Error (or std::exception) for main to turn into one line on stderr.

#include <string>
#include <vector>

namespace eikon::apps {

struct SolveArgs {
  std::string solver = "fmm";
  std::string grid;
  std::string spacing;
  std::vector<std::string> sources;
  std::string speed = "uniform";
  int order = 0;  // 0: the solver's default
  int threads = 0;
  std::vector<std::string> stopAt;
  std::string timeBudget;  // seconds; empty: none
  std::vector<std::string> params;
  std::string out;
  std::string png;
  bool json = false;
};

struct BenchArgs {
  std::string scenarios = "empty";
  int dims = 2;
  std::string sizes = "256,512";
  std::string solvers = "fmm,ufmm,fsm";
  std::string threads = "1,2";
  int reps = 3;
  std::string out;
};

int runSolvers(bool json);
int runBench(const BenchArgs& args);
int runSolve(const SolveArgs& args);
int runDemo(const std::string& outDir);

}  // namespace eikon::apps
