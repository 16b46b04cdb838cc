// eikon learn: Fast Marching Learning from a demonstrations file into a model directory.

#include "cli_parse.hpp"
#include "commands.hpp"
#include "fml_cli.hpp"
#include "progress_line.hpp"
#include "staged_outputs.hpp"

#include "eikon/engine/grid_convert.hpp"
#include "eikon/engine/memory.hpp"
#include "eikon/engine/ranges.hpp"
#include "eikon/engine/with_dims.hpp"
#include "eikon/engine/metric_fields.hpp"
#include "eikon/error.hpp"
#include "eikon/fml/workspace.hpp"
#include "eikon/fml_io/demonstrations_io.hpp"
#include "eikon/fml_io/model_io.hpp"
#include "eikon/fml_io/report_json.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>

namespace eikon::apps {

namespace {

// The --grid text as cells per axis (the library checks them against the dimension).
std::optional<std::vector<std::int64_t>> gridCells(const std::string& grid) {
  if (grid.empty()) return std::nullopt;
  return parseShape(grid);
}

// --period LO,HI: one turn of the periodic axes.
std::optional<fml::PeriodRange> parsePeriod(const std::string& period) {
  if (period.empty()) return std::nullopt;
  const auto parts = split(period, ',');
  if (parts.size() != 2) throw InvalidArgument("--period '" + period + "' must be LO,HI");
  return fml::PeriodRange{parseDouble(parts[0], "--period start"), parseDouble(parts[1], "--period end")};
}

template <int N, class GridT = engine::DenseGrid<double, N>>
int learnImpl(const LearnArgs& args, const fml_io::DemoSet& set) {
  constexpr bool tiled = !engine::isDenseGrid<GridT>;
  using Model = fml::FmlModel<N, GridT>;
  // The output is checked before the work: a directory that is not a model
  // (nor empty) is refused, and the new model is built beside it.
  StagedOutputs outputs;
  outputs.stageDirectory(args.out, fml_io::isModelEntry, fml_io::isModelDirectory);
  ProgressLine progress(ProgressLine::wanted(args.json));  // outlives the model, which refers to it
  fml::LearnOptions o = chosenLearnOptions(args.choice);
  if (args.obstacles.distance) fml::checkObstacleDistance(*args.obstacles.distance, "--obstacle-distance");
  if (!args.obstacles.any() && args.obstacles.distance) {
    throw InvalidArgument("--obstacle-distance needs obstacles (--obstacles, --box or --ball)");
  }
  const fml::Experience<N> experience = fml_io::toExperience<N>(set);
  const std::vector<bool> periodic =
      args.periodic.empty() ? std::vector<bool>{} : parsePeriodicAxes(args.periodic, N, "--periodic");
  const auto g = fml::makeWorkspace<N>(
      experience.bounds(), fml::workspaceSpec<N>(gridCells(args.grid), args.cellSize, args.margin,
                                                 {"--grid", "--cell-size", "--margin", "--periodic", "--period"},
                                                 periodic, parsePeriod(args.period)));
  o.firstWave = fml::parseFirstWave(args.firstWave, "--first-wave");
  o.variant = fml::parseVariant(args.variant, "--variant");
  o.solver = args.solver;
  o.solverParams = parseParams(args.params);
  o.solveOptions.threads = solvers::checkThreads(args.threads, "--threads");
  o.obstacleDistance = args.obstacles.distance.value_or(0.0);
  // The whole job before any grid: the learn, and the copies written out.
  engine::checkAllocation(Model::estimateLearnBytes(g, o, args.obstacles.any(), &experience) +
                              (tiled ? 0.0 : 8.0 * static_cast<double>(g.cellCount())),
                          "learning on the " + engine::shapeString<N>(g.shape()) +
                              " grid (masks, F_demo, F, T, the waves' scratch and the model's files)");
  std::optional<typename Model::Mask> obstacles;
  if (args.obstacles.any()) {
    obstacles = engine::convertGrid<typename Model::Mask>(obstacleMask<N>(args.obstacles, g), 0);
  }
  o.solveOptions.observer = progress.observer();
  progress.stage(std::string(o.autoParameters ? "choosing the parameters and learning" : "learning") + " on the " +
                 engine::shapeString<N>(g.shape()) + " grid");
  const Model model = Model::learn(experience, g, o, obstacles ? &*obstacles : nullptr);
  progress.stage("writing the model");
  std::optional<fml::SpeedProfile<N>> speed;
  // The learned speed is a dense per-cell table: kept for dense models only.
  if (!tiled && experience.timed()) speed = fml::SpeedProfile<N>::fromExperience(experience, g);

  // The library writes each file where the staging says: the model appears whole or not at all.
  fml_io::saveModel(model, args.out, set.names, speed ? &*speed : nullptr,
                    [&](const std::string& path) { return outputs.stage(path); });
  if constexpr (N == 2) {
    std::vector<std::vector<engine::WorldPoint<2>>> reproductions;
    for (const auto& d : experience.demonstrations()) reproductions.push_back(model.reproduce(d.points.front()).path);
    fmlFigure(model, &experience, reproductions).save(outputs.stage(args.out + "/figure.png"));
  }
  outputs.commit();
  const auto& r = model.report();
  if (args.json) {
    nlohmann::json j = nlohmann::json::parse(fml_io::learnReportJson(model));
    j["out"] = args.out;
    std::cout << j.dump() << "\n";
  } else {
    std::printf("learned %zu demonstrations on %s cells (%lld in the tube) in %.2f ms; model in %s\n", experience.size(),
                engine::shapeString<N>(g.shape()).c_str(), static_cast<long long>(r.tubeCells), r.seconds * 1e3,
                args.out.c_str());
    if (r.search) {
      std::printf("chosen by leave-one-out over %zu settings (%zu learns): aoi %g, sat %g%s; held-out Frechet %.3g "
                  "(start %.3g)\n",
                  r.search->tried.size(), r.search->learns, r.search->aoi, r.search->sat,
                  model.options().metric == fml::MetricKind::Anisotropic
                      ? (", anisotropy " + engine::exactString(r.search->anisotropy)).c_str()
                      : "",
                  r.search->score, r.search->startScore);
    }
  }
  return 0;
}

}  // namespace

int runLearn(const LearnArgs& args) {
  if (args.demos.empty()) throw InvalidArgument("--demos FILE is required");
  const fml_io::DemoSet set = fml_io::readDemonstrations(args.demos);
  return engine::withDims(set.dims, args.demos, [&]<int N>() {
    return args.tiled ? learnImpl<N, engine::TiledGrid<double, N>>(args, set) : learnImpl<N>(args, set);
  });
}

}  // namespace eikon::apps
