#include "cli_parse.hpp"
#include "commands.hpp"
#include "metric_spec.hpp"
#include "png_image.hpp"
#include "speed_spec.hpp"
#include "staged_outputs.hpp"

#include "eikon/engine/field_error.hpp"
#include "eikon/engine/grid_convert.hpp"
#include "eikon/engine/memory.hpp"
#include "eikon/engine/with_dims.hpp"
#include "eikon/error.hpp"
#include "eikon/fml_io/npy_io.hpp"
#include "eikon/scenarios/metric_error.hpp"
#include "eikon/scenarios/report_json.hpp"
#include "eikon/solvers/extension.hpp"
#include "eikon/solvers/solve.hpp"
#include "eikon/solvers/registry.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <iostream>
#include <limits>

namespace eikon::apps {

namespace {

template <int N>
engine::Coord<N> toCoord(const std::vector<std::int64_t>& v) {
  engine::Coord<N> c;
  for (int a = 0; a < N; ++a) c[a] = v[a];
  return c;
}

// Error against the exact solution for uniform speed, over the cells the solve reached.
template <int N, class GridT>
engine::FieldError exactError(const GridT& arrival, const solvers::Problem<GridT>& p, double speed) {
  std::vector<engine::DistanceSource<N>> at;
  for (const auto& s : p.sources()) at.push_back({arrival.layout().cellOf(s.index), s.value});
  return engine::exactDistanceError(arrival, std::span<const engine::DistanceSource<N>>(at), speed);
}

// Error against the exact solution for a constant metric and uniform speed.
template <int N, class GridT>
engine::FieldError exactMetricError(const GridT& arrival, const solvers::Problem<GridT>& p,
                                    const engine::SymMatrix<N>& metric, double speed) {
  std::vector<engine::DistanceSource<N>> at;
  for (const auto& s : p.sources()) at.push_back({arrival.layout().cellOf(s.index), s.value});
  return scenarios::exactMetricError(arrival, std::span<const engine::DistanceSource<N>>(at), metric, speed);
}

// The metric grid of --metric on the solve's grid kind. A constant metric on a
// tiled grid is its uniform value and allocates nothing; the others are
// generated (or read) dense and, for a tiled solve, converted.
template <int N, class Grid>
typename solvers::Problem<Grid>::MetricGrid metricGrid(const MetricSpec<N>& spec,
                                                       const engine::GridGeometry<N>& geometry) {
  using MetricGrid = typename solvers::Problem<Grid>::MetricGrid;
  if constexpr (engine::isDenseGrid<Grid>) {
    return makeMetricGrid<N>(spec, geometry);
  } else {
    if (spec.kind == MetricSpec<N>::Kind::Constant) return MetricGrid(geometry, spec.constant);
    return engine::convertGrid<MetricGrid>(makeMetricGrid<N>(spec, geometry));
  }
}

// The 2-D slice through axes 0 and 1 at @p through (the other coordinates fixed).
template <int N, class GridT>
void writeSlicePng(const std::string& path, const GridT& arrival, const GridT& speed, engine::Coord<N> through) {
  const auto& layout = arrival.layout();
  const std::int64_t rows = layout.shape()[0];
  const std::int64_t cols = layout.shape()[1];
  std::vector<double> t(static_cast<std::size_t>(rows * cols));
  std::vector<double> f(t.size());
  for (std::int64_t i = 0; i < rows; ++i) {
    for (std::int64_t j = 0; j < cols; ++j) {
      through[0] = i;
      through[1] = j;
      const engine::Index k = layout.indexOf(through);
      t[i * cols + j] = arrival.get(k);
      f[i * cols + j] = speed.get(k);
    }
  }
  writePng(path, renderArrival(t, f, rows, cols));
}

template <int N, class GridT>
GridT speedGrid(SpeedField<N>&& field) {
  if constexpr (std::is_same_v<GridT, engine::DenseGrid<double, N>>) {
    return std::move(field.grid);
  } else {
    // Float fields: the values rounded. Tiles hold only what differs from the
    // first cell's speed (all of a uniform field). The generated grid is
    // released once converted, before arrival is allocated.
    const engine::DenseGrid<double, N> generated = std::move(field.grid);
    return engine::convertGrid<GridT>(generated);
  }
}

// The values of --extend FILE on the solve's grid kind (read dense; a tiled solve converts them).
template <int N, class Grid>
Grid extensionValues(const std::string& path, const engine::GridGeometry<N>& geometry) {
  const std::vector<std::int64_t> shape(geometry.shape().begin(), geometry.shape().end());
  fml_io::NpyArray a = fml_io::readNpyOfShape(path, shape, "--extend file");
  engine::DenseGrid<double, N> values(geometry);
  std::copy(a.values.begin(), a.values.end(), values.values().begin());
  if constexpr (engine::isDenseGrid<Grid>) {
    return values;
  } else {
    return engine::toTiled(values);
  }
}

template <int N, class Grid>
int solveIn(const SolveArgs& args, const std::vector<std::int64_t>& shapeVec) {
  std::array<double, N> spacing = engine::GridGeometry<N>::unitSpacing();
  if (!args.spacing.empty()) {
    const auto h = parseSpacing(args.spacing, N);
    std::copy(h.begin(), h.end(), spacing.begin());
  }
  engine::Periodicity<N> periodic{};
  if (!args.periodic.empty()) {
    const auto axes = parsePeriodicAxes(args.periodic, N, "--periodic");
    std::copy(axes.begin(), axes.end(), periodic.begin());
  }
  const engine::GridGeometry<N> geometry(toCoord<N>(shapeVec), spacing, engine::WorldPoint<N>::Zero(), periodic);

  // Cheap checks first, so that bad input fails before large allocations.
  solvers::ParamSet params = parseParams(args.params);
  const auto info = solvers::Registry::global().info(args.solver);
  solvers::requestOrder(info, params, args.order);
  std::vector<engine::Coord<N>> sources;
  for (const auto& s : args.sources) sources.push_back(toCoord<N>(parseCell(s, N, "--source")));
  std::vector<engine::Coord<N>> targets;
  for (const auto& s : args.stopAt) targets.push_back(toCoord<N>(parseCell(s, N, "--stop-at")));
  solvers::checkThreads(args.threads, "--threads");
  for (const auto& c : sources) {
    if (!geometry.contains(c)) {
      throw InvalidArgument("source " + engine::toString<N>(c) + " is outside the " +
                            engine::shapeString<N>(geometry.shape()) + " grid");
    }
  }
  auto solver = solvers::Registry::global().create<Grid>(args.solver, params);
  if (!args.png.empty()) checkPngSize(geometry.shape()[1], geometry.shape()[0]);
  std::optional<double> timeBudget;
  if (!args.timeBudget.empty()) timeBudget = parseDouble(args.timeBudget, "--time-budget");
  std::optional<MetricSpec<N>> metricSpec;
  if (!args.metric.empty()) metricSpec = parseMetricSpec<N>(args.metric);
  if (args.extend.empty() != args.outExtension.empty()) {
    throw InvalidArgument("--extend VALUES.npy and --out-extension E.npy go together");
  }
  const bool extend = !args.extend.empty();
  using Value = typename Grid::value_type;
  constexpr bool floatFields = std::is_same_v<Value, float>;
  if (extend && floatFields) {
    throw InvalidArgument("--extend: extension velocities are computed on double fields; use --precision double");
  }
  if (extend && metricSpec) {
    throw InvalidArgument("--extend: extension velocities are computed for isotropic problems, not with --metric");
  }
  using MetricKind = typename MetricSpec<N>::Kind;

  // Outputs are staged (and refused if they name a directory, a link, a
  // device) before the solve, and the whole job is weighed before any grid exists.
  StagedOutputs outputs;
  if (!args.outDir.empty()) outputs.ensureDirectory(args.outDir);
  const std::string npyPath = args.out.empty() ? std::string() : outputs.stage(args.out);
  const std::string pngPath = args.png.empty() ? std::string() : outputs.stage(args.png);
  const std::string extensionPath = extend ? outputs.stage(args.outExtension) : std::string();
  constexpr bool tiled = !engine::isDenseGrid<Grid>;
  const double cells = static_cast<double>(geometry.cellCount());
  // The speed is generated dense (a tiled run converts it), and .npy output
  // copies the field. So is a metric that is not constant; a metric file's
  // values are read whole before they are copied into the grid.
  // Float fields: the double speed generated, then its float copy.
  constexpr double valueBytes = sizeof(Value);
  double extra = (tiled ? 16.0 : floatFields ? 8.0 : 0.0) * cells + (args.out.empty() ? 0.0 : valueBytes * cells);
  if (metricSpec) {
    const double metricCell = static_cast<double>(sizeof(engine::SymMatrix<N>));
    if (tiled && metricSpec->kind != MetricKind::Constant) extra += metricCell * cells;
    if (metricSpec->kind == MetricKind::File) extra += metricCell * cells;
  }
  // The values file read whole, then its grid (tiled: a dense copy too),
  // the extension's scratch, and the copy its output writes from.
  if (extend) extra += (tiled ? 32.0 : 24.0) * cells + solvers::extensionScratchBytesPerCell * cells;
  const solvers::MetricBytes metricBytes = metricSpec ? solvers::MetricBytes::WithGrid : solvers::MetricBytes::None;
  const char* parts = metricSpec ? " (speed, metric, arrival, the solver's and the stencils' scratch and the outputs)"
                     : extend    ? " (speed, arrival, the values to extend, the solver's and the extension's scratch and the outputs)"
                                 : " (speed, arrival, the solver's scratch and the outputs)";
  // A constant metric has one value: one stencil, no list of dependents.
  const double distinctMetrics = metricSpec && metricSpec->kind == MetricKind::Constant ? 1.0 : -1.0;
  engine::checkAllocation(solvers::estimateSolveBytes(info, geometry, metricBytes, sizeof(Value), distinctMetrics) + extra,
                          "solving the " + engine::shapeString<N>(geometry.shape()) + " grid with " + info.name + parts);
  SpeedField<N> field = makeSpeed<N>(args.speed, geometry);
  const std::optional<double> uniformSpeed = field.uniform;
  const Grid speed = speedGrid<N, Grid>(std::move(field));
  solvers::Problem<Grid> problem(speed);
  std::optional<typename solvers::Problem<Grid>::MetricGrid> metric;
  if (metricSpec) problem.setMetric(metric.emplace(metricGrid<N, Grid>(*metricSpec, geometry)));
  for (const auto& c : sources) problem.addSource(c);
  std::optional<Grid> extension;
  if constexpr (!floatFields) {
    if (extend) {
      extension.emplace(extensionValues<N, Grid>(args.extend, geometry));
      solvers::checkExtensionInput(problem, *extension);
    }
  }
  for (const auto& c : targets) problem.stopWhenAccepted(c);
  if (timeBudget) problem.setTimeBudget(*timeBudget);

  Grid arrival(geometry, std::numeric_limits<Value>::infinity());
  solvers::SolveOptions options;
  options.threads = args.threads;
  const solvers::SolveReport report = solver->solve(problem, arrival, options);
  const int order = static_cast<int>(params.getInt("order", 1, 1, 9));
  std::optional<solvers::ExtensionReport> extended;
  if constexpr (!floatFields) {
    if (extend) extended = solvers::extendFromSources(problem, arrival, *extension, order);
  }

  std::optional<engine::FieldError> err;
  if (uniformSpeed && !problem.sources().empty()) {
    if (!metricSpec) {
      err = exactError<N>(arrival, problem, *uniformSpeed);
    } else if (metricSpec->kind == MetricKind::Constant && !geometry.anyPeriodic()) {
      // On a torus the metric distance is a minimum over lattice images
      // (a closest-vector problem in the metric): not computed.
      err = exactMetricError<N>(arrival, problem, metricSpec->constant, *uniformSpeed);
    }
  }

  if (!args.out.empty()) fml_io::writeNpy(npyPath, shapeVec, engine::toDense(arrival).data());
  if constexpr (!floatFields) {
    if (extend) fml_io::writeNpy(extensionPath, shapeVec, engine::toDense(*extension).data());
  }
  if (!args.png.empty()) {
    engine::Coord<N> through{};
    for (int a = 0; a < N; ++a) through[a] = geometry.shape()[a] / 2;
    if (!sources.empty()) through = sources.front();
    writeSlicePng<N>(pngPath, arrival, speed, through);
  }
  outputs.commit();

  if (args.json) {
    nlohmann::json j = scenarios::toJson(report);
    j.update({{"solver", info.name},
              {"dims", N},
              {"grid", shapeVec},
              {"spacing", spacing},
              {"cells", geometry.cellCount()},
              {"order", order},
              {"precision", floatFields ? "float" : "double"},
              {"speed", args.speed},
              {"grid_bytes", speed.bytes() + arrival.bytes() + (metric ? metric->bytes() : 0)},
              {"rss_peak_bytes", engine::peakRssBytes()}});
    if (metricSpec) j["metric"] = args.metric;
    if (extended) j["extension"] = {{"cells", extended->extendedCells}, {"seconds", extended->seconds}};
    if (geometry.anyPeriodic()) j["periodic"] = periodic;
    if constexpr (tiled) {
      j["tiled"] = true;
      j["allocated_tiles"] = arrival.allocatedTiles();
      j["total_tiles"] = arrival.tileCount();
      j["speed_allocated_tiles"] = speed.allocatedTiles();
    }
    if (err) {
      j["max_err"] = err->maxErr;
      j["mean_err"] = err->meanErr;
    }
    std::cout << j.dump() << "\n";
  } else {
    std::printf("solver      %s (%s)\n", info.name.c_str(), info.summary.c_str());
    if (!report.choice.empty()) std::printf("chose       %s\n", report.choice.c_str());
    std::printf("grid        %s, %lld cells, order %d, speed %s%s\n", engine::shapeString<N>(geometry.shape()).c_str(),
                static_cast<long long>(geometry.cellCount()), order, args.speed.c_str(),
                floatFields ? ", float fields" : "");
    if (metricSpec) std::printf("metric      %s\n", args.metric.c_str());
    if (geometry.anyPeriodic()) std::printf("periodic    %s\n", engine::geometryString<N>(geometry).c_str());
    std::printf("status      %s", std::string(solvers::toString(report.status)).c_str());
    if (report.stopReason != solvers::StopReason::None) {
      std::printf(" (%s)", std::string(solvers::toString(report.stopReason)).c_str());
    }
    std::printf("\naccepted    %lld cells, %lld unreachable\n", static_cast<long long>(report.acceptedCells),
                static_cast<long long>(report.unreachableCells));
    std::printf("time        %.4f s on %d thread(s), %s scratch\n", report.seconds, report.threads,
                engine::formatBytes(static_cast<double>(report.peakBytes)).c_str());
    if (err) std::printf("error       max %.4g, mean %.4g (against the exact distance)\n", err->maxErr, err->meanErr);
    if (extended) {
      std::printf("extension   %lld cells in %.4f s\n", static_cast<long long>(extended->extendedCells), extended->seconds);
    }
    if (!args.out.empty()) std::printf("wrote       %s\n", args.out.c_str());
    if (extend) std::printf("wrote       %s\n", args.outExtension.c_str());
    if (!args.png.empty()) std::printf("wrote       %s\n", args.png.c_str());
  }
  return 0;
}

}  // namespace

int runSolve(const SolveArgs& args) {
  if (args.grid.empty()) throw InvalidArgument("--grid is required, e.g. --grid 1001x1001");
  const auto shape = parseShape(args.grid);
  if (args.precision != "double" && args.precision != "float") {
    throw InvalidArgument("--precision must be double or float, got '" + args.precision + "'");
  }
  const bool single = args.precision == "float";
  return engine::withDims(static_cast<std::int64_t>(shape.size()), "--grid " + args.grid, [&]<int N>() {
    if (single) {
#if EIKON_FLOAT_FIELDS
      return args.tiled ? solveIn<N, engine::TiledGrid<float, N>>(args, shape)
                        : solveIn<N, engine::DenseGrid<float, N>>(args, shape);
#else
      throw InvalidArgument("--precision float: this build has no float fields (configured with EIKON_FLOAT_FIELDS=OFF)");
#endif
    }
    return args.tiled ? solveIn<N, engine::TiledGrid<double, N>>(args, shape)
                      : solveIn<N, engine::DenseGrid<double, N>>(args, shape);
  });
}

int runDemo(const std::string& outDir) {
  SolveArgs args;
  args.grid = "801x801";
  args.spacing = "0.00125";  // the unit square
  args.sources = {"700,60"};
  args.speed = "walls:3";
  args.out = outDir + "/arrival.npy";
  args.png = outDir + "/arrival.png";
  args.outDir = outDir;
  std::printf("eikon demo: fast marching on an 801x801 grid with three walls, each with a gap\n\n");
  return runSolve(args);
}

}  // namespace eikon::apps
