#pragma once
/// @file
/// @brief The benchmark runner: scenarios × solvers × sizes × threads → one JSON row each.
///
/// Modelled on OMPL's tools::Benchmark: benchmarking is a library facility fed
/// with solvers and problems, writing machine-readable rows; plotting is a
/// separate script (benchmarks/plot.py). The runner never prints: rows and
/// progress lines go to the callbacks.

#include "eikon/solvers/param_set.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace eikon::scenarios {

struct BenchConfig {
  std::vector<std::string> scenarios;  ///< names, or "all"
  int dims = 2;
  std::vector<std::int64_t> sizes;     ///< cells per axis
  std::vector<std::string> solvers;    ///< registered names, or "all"
  std::vector<int> threads{1};
  int reps = 3;                        ///< solves per row; the row reports their median
  /// Solver parameters, given to every solver of the run; a solver that does
  /// not declare one is an error (before any solve).
  solvers::ParamSet params;
  /// The fields' type: "double", or "float" (the scenario's speed rounded to
  /// float, solved on float grids; errors measured in double as for double).
  std::string precision = "double";
};

/// Facts about the machine and build, written into every row.
struct MachineInfo {
  std::string cpu;
  int cores = 0;
  std::string compiler;
  std::string revision;  ///< git describe at configure time
};

MachineInfo machineInfo();

/// @brief Expands "all" (the Riemannian scenarios among all only when a
/// solver of the run solves them) and checks every name, dimension, size,
/// thread count and rep count.
/// @throw eikon::InvalidArgument naming the first bad entry, or a Riemannian
///        scenario (ScenarioInfo::riemannian) none of whose solvers solves it.
BenchConfig expandConfig(BenchConfig config);

/// @brief Runs every combination of @p config (expanded), solving `reps` times each.
/// A Riemannian scenario runs only the solvers whose traits say `riemannian`.
///
/// Row fields: the last solve's report as toJson (report_json.hpp) writes it
/// (status, stop_reason, accepted, unreachable, iterations, updates,
/// peak_bytes, threads), with seconds the median of the reps (engine::median:
/// the mean of the two middle values for an even count), seconds_min,
/// seconds_max; scenario, solver, dims, grid, size, cells, threads_requested,
/// reps; max_err, mean_err (absolute, in the units of T, over the cells the
/// solve reached, infinite (null) if it left a reachable cell at +inf,
/// against `reference`: "exact" where the scenario's solution is known (a
/// constant metric's: metric_error.hpp), otherwise "fmm", the first-order
/// fast marching field on the same grid, metric included); for a Riemannian scenario `reference_max` (the largest
/// reference value, the scale of its errors), `ratio` and, for aniso-const,
/// `angle_deg`;
/// params (the key=value pairs given, an object), and the machine facts cpu,
/// cores, compiler, revision. Rows written before the report's one JSON form
/// call `iterations` `sweeps`.
void runBenchmarks(const BenchConfig& config, const std::function<void(const nlohmann::json&)>& row,
                   const std::function<void(std::string_view)>& progress);

}  // namespace eikon::scenarios
