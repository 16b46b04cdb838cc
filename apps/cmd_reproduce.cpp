// eikon reproduce: paths from a learned model directory, from given starts.

#include "commands.hpp"
#include "fml_cli.hpp"
#include "staged_outputs.hpp"

#include "eikon/engine/grid_convert.hpp"
#include "eikon/engine/stopwatch.hpp"
#include "eikon/engine/with_dims.hpp"
#include "eikon/error.hpp"
#include "eikon/fml_io/demonstrations_io.hpp"
#include "eikon/fml_io/model_io.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>

namespace eikon::apps {

namespace {

template <int N, class GridT = engine::DenseGrid<double, N>>
int reproduceImpl(const ReproduceArgs& args) {
  using Model = fml::FmlModel<N, GridT>;
  if (args.obstacles.distance) fml::checkObstacleDistance(*args.obstacles.distance, "--obstacle-distance");
  if (!args.obstacles.any() && args.obstacles.distance) {
    throw InvalidArgument("--obstacle-distance needs obstacles (--obstacles, --box or --ball)");
  }
  const int threads = solvers::checkThreads(args.threads, "--threads");
  fml_io::StoredModel<GridT> stored = fml_io::loadModel<GridT>(args.model);
  Model& model = stored.model;
  if (args.obstacles.any()) {
    auto mask = engine::convertGrid<typename Model::Mask>(obstacleMask<N>(args.obstacles, model.geometry()), 0);
    // The new obstacles join those the model already has.
    if (const auto& old = model.obstacles()) {
      mask.layout().forEachIndex([&](engine::Index j) {
        if (old->get(j)) mask.set(j, 1);
      });
    }
    fml::LearnOptions o = model.options();
    if (args.obstacles.distance) o.obstacleDistance = *args.obstacles.distance;
    o.solveOptions.threads = threads;
    model = Model(model.demoVelocity(), model.goal(), o, std::move(mask), model.metric());
  }
  std::vector<engine::WorldPoint<N>> starts;
  for (const auto& f : args.from) starts.push_back(toPoint<N>(fml_io::parsePoint(f, "--from"), "--from " + f));
  if (!args.starts.empty()) {
    std::vector<std::string> names;
    for (const auto& row : fml_io::readPointsCsv(args.starts, &names)) starts.push_back(toPoint<N>(row, args.starts + " row"));
  }
  if (!args.demos.empty()) {
    const fml_io::DemoSet set = fml_io::readDemonstrations(args.demos);
    if (set.dims != N) {
      throw InvalidArgument(args.demos + ": " + std::to_string(set.dims) + "-D demonstrations; the model is " +
                            std::to_string(N) + "-D");
    }
    for (const auto& d : set.demos) {
      if (!d.points.empty()) starts.push_back(toPoint<N>(d.points.front(), args.demos + " demonstration start"));
    }
  }
  if (starts.empty()) {
    throw InvalidArgument("give a start with --from x,y[,...], --starts FILE.csv or --demos FILE");
  }
  fml::checkStartCount(starts.size(), "reproduce");
  if (args.dt != 0.0 && !stored.speed) {
    throw InvalidArgument("--dt needs a learned speed: the model's demonstrations had no time stamps, or the model "
                          "is tiled (its speed is not stored)");
  }
  const engine::Stopwatch watch;
  std::vector<fml::Reproduction<N>> results;
  for (const auto& s : starts) results.push_back(model.reproduce(s));
  const double seconds = watch.seconds();

  std::vector<std::vector<std::vector<double>>> paths;
  std::vector<std::vector<double>> times;
  for (const auto& r : results) {
    std::vector<std::vector<double>> path;
    std::vector<double> t;
    if (args.dt != 0.0) {
      for (const auto& [time, p] : stored.speed->timeParametrise(r.path, args.dt)) {
        path.push_back(toVector(p, N));
        t.push_back(time);
      }
    } else {
      for (const auto& p : r.path) path.push_back(toVector(p, N));
    }
    paths.push_back(std::move(path));
    times.push_back(std::move(t));
  }
  if (!args.out.empty()) {
    StagedOutputs outputs;
    writePathsCsv(outputs.stage(args.out), stored.names, paths, args.dt != 0.0 ? &times : nullptr);
    outputs.commit();
  }
  std::size_t reached = 0;
  for (const auto& r : results) reached += r.reached() ? 1 : 0;
  if (args.json) {
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t k = 0; k < results.size(); ++k) {
      const auto& r = results[k];
      nlohmann::json e = {{"start", k},
                          {"status", fml::toString(r.status)},
                          {"reached", r.reached()},
                          {"final_distance", std::isfinite(r.finalDistance) ? nlohmann::json(r.finalDistance) : nlohmann::json()},
                          {"length", r.length},
                          {"steps", r.steps},
                          {"fallbacks", r.fallbacks}};
      if (args.dt != 0.0) e["duration"] = times[k].empty() ? 0.0 : times[k].back();
      list.push_back(e);
    }
    std::cout << nlohmann::json{{"paths", list}, {"reached", reached}, {"count", results.size()}, {"seconds", seconds}}.dump()
              << "\n";
  } else {
    for (std::size_t k = 0; k < results.size(); ++k) {
      const auto& r = results[k];
      std::printf("start %zu: %s, %lld steps, length %.4g\n", k, std::string(fml::toString(r.status)).c_str(),
                  static_cast<long long>(r.steps), r.length);
    }
    std::printf("%zu of %zu reached the goal (%.3f ms)\n", reached, results.size(), seconds * 1e3);
  }
  return reached == results.size() ? 0 : 1;
}

}  // namespace

int runReproduce(const ReproduceArgs& args) {
  if (args.model.empty()) throw InvalidArgument("--model DIR is required");
  const bool tiled = fml_io::modelTiled(args.model);
  return engine::withDims(fml_io::modelDims(args.model), args.model, [&]<int N>() {
    return tiled ? reproduceImpl<N, engine::TiledGrid<double, N>>(args) : reproduceImpl<N>(args);
  });
}

}  // namespace eikon::apps
