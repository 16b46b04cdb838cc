#pragma once
// The eikon subcommands. Each returns the process exit code and throws
// eikon::Error (or std::exception) for main to turn into one line on stderr.

#include <optional>
#include <string>
#include <vector>

namespace eikon::apps {

struct SolveArgs {
  std::string solver = "fmm";
  std::string grid;
  std::string spacing;
  std::vector<std::string> sources;
  std::string speed = "uniform";
  std::string metric;  // --metric SPEC (metric_spec.hpp); empty: isotropic
  std::string periodic;  // --periodic AXES (parsePeriodicAxes); empty: none
  int order = 0;  // 0: the solver's default
  int threads = 0;
  std::vector<std::string> stopAt;
  std::string timeBudget;  // seconds; empty: none
  std::vector<std::string> params;
  std::string out;
  std::string extend;        // --extend VALUES.npy: values at the sources to extend; empty: none
  std::string outExtension;  // --out-extension E.npy, with --extend
  std::string png;
  std::string outDir;  // created (and removed on failure) for the outputs: the solver demo's folder
  bool tiled = false;
  std::string precision = "double";  // --precision: the fields' type, double or float
  bool json = false;
};

struct BenchArgs {
  std::string scenarios = "empty";
  int dims = 2;
  std::string sizes = "256,512";
  std::string solvers = "fmm,ufmm,fsm";
  std::string threads = "1,2";
  int reps = 3;
  std::vector<std::string> params;
  std::string precision = "double";  // --precision: the fields' type, double or float
  std::string out;
};

struct ObstacleOptions {
  std::string file;
  std::vector<std::string> boxes;
  std::vector<std::string> balls;
  std::optional<double> distance;  // world units; unset: aoi cells
  bool any() const { return !file.empty() || !boxes.empty() || !balls.empty(); }
};

// --auto, --auto-candidates, --auto-budget: the parameter search (fml/parameter_search.hpp).
struct SearchArgs {
  bool enabled = false;
  std::optional<int> candidates;  // settings scored at most; unset: ParameterSearchOptions' default
  std::optional<double> budget;   // seconds; 0: none
};

// The learn settings `eikon learn` and `eikon lasa` share. Unset values take
// the library's defaults (fml::LearnOptions), or with --paper the paper's.
struct LearnChoiceArgs {
  std::optional<double> aoi;
  std::optional<double> sat;
  std::optional<std::string> metric;  // "isotropic" or "anisotropic": direction-aware FML
  std::optional<double> anisotropy;   // R of an anisotropic metric
  bool paper = false;                 // the paper's settings: isotropic, aoi 25, sat 0.1
  SearchArgs search;
};

struct LearnArgs {
  std::string demos;
  std::string grid;       // "250x185"
  std::optional<double> cellSize;  // or this
  std::optional<double> margin;    // unset: 10 % of the largest extent
  std::string periodic;  // --periodic AXES: joint angles that wrap; empty: none
  std::string period;    // --period LO,HI: one turn of those axes; empty: -pi,pi
  LearnChoiceArgs choice;
  std::string firstWave = "solver";
  std::string variant = "paper";
  ObstacleOptions obstacles;
  std::string solver = "auto";
  std::vector<std::string> params;
  int threads = 0;
  bool tiled = false;
  std::string out;
  bool json = false;
};

struct ReproduceArgs {
  std::string model;
  std::vector<std::string> from;
  std::string starts;
  std::string demos;  // reproduce from the first point of each demonstration in this file
  double dt = 0.0;
  ObstacleOptions obstacles;  // added to the model before reproducing
  int threads = 0;
  std::string out;
  bool json = false;
};

struct PlanArgs {
  std::string map;
  double cellSize = 1.0;
  std::string start;
  std::string goal;
  double sat = 0.2;
  std::string solver = "auto";
  std::string out;
  bool json = false;
};

struct LasaArgs {
  std::string data;
  std::string grid = "250x185";
  std::string grids;  // comma-separated: the grid-resolution study; empty: --grid alone
  bool fixedTube = false;  // with grids: aoi in cells of the first grid, scaled with the others
  LearnChoiceArgs choice;
  std::string firstWave = "solver";
  std::string solver = "auto";
  std::string shapes;  // comma-separated subset; empty: every .mat file
  int reps = 1;        // learn/reproduce repetitions for the timings (median)
  std::optional<int> lattice;  // lattice x lattice starts over the grid (global stability); unset: 11
  std::string protocol = "fml";  // "fml": every demonstration and a lattice; "ds-opt": vs stored SEDS results
  std::string reference;         // ds-opt: the SEDS table; empty: DATA/reference/seds_ds-opt_stats.csv
  std::string out;
  bool json = false;
};

struct ArmArgs {
  int grid = 64;
  int demos = 5;
  int starts = 20;
  double aoi = 3.0;
  std::string metric = "isotropic";  // or "anisotropic": direction-aware FML
  double anisotropy = 10.0;          // R of an anisotropic metric
  std::string solver = "auto";  // the registered auto: chosen per wave
  int threads = 2;
  bool perQuery = false;
  bool jointLimits = false;  // joints within limits instead of wrapping around
  std::string storage = "auto";  // auto | dense | tiled
  std::string out;
  bool json = false;
};

int runArm(const ArmArgs& args);
int runLearn(const LearnArgs& args);
int runReproduce(const ReproduceArgs& args);
int runPlan(const PlanArgs& args);
int runLasa(const LasaArgs& args);
/// `eikon lasa --protocol ds-opt`: FML at the paper's and the given settings beside the stored SEDS results.
int runLasaDsOpt(const LasaArgs& args);
int runFmlDemo(const std::string& outDir);

int runSolvers(bool json);
int runBench(const BenchArgs& args);
int runSolve(const SolveArgs& args);
int runDemo(const std::string& outDir);

}  // namespace eikon::apps
