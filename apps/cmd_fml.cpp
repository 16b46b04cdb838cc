// eikon learn | reproduce | plan | demo: Fast Marching Learning and FM² on the command line.

#include "cli_parse.hpp"
#include "commands.hpp"
#include "demo_io.hpp"
#include "fml_io.hpp"
#include "npy_io.hpp"
#include "png_image.hpp"
#include "staged_outputs.hpp"

#include "eikon/engine/grid_convert.hpp"
#include "eikon/engine/memory.hpp"
#include "eikon/engine/ranges.hpp"
#include "eikon/engine/stopwatch.hpp"
#include "eikon/engine/with_dims.hpp"
#include "eikon/error.hpp"
#include "eikon/fml/fm2.hpp"
#include "eikon/fml/synthetic.hpp"
#include "eikon/fml/workspace.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>

namespace eikon::apps {

namespace {

// Starts per reproduce call: each runs a descent (and, on a model without the
// full T, a wave of its own); far above any data set's demonstrations.
constexpr std::size_t maxStarts = 100000;

fml::FirstWave parseFirstWave(const std::string& s) {
  if (s == "solver") return fml::FirstWave::Solver;
  if (s == "exact") return fml::FirstWave::Exact;
  throw InvalidArgument("--first-wave must be 'solver' or 'exact', got '" + s + "'");
}

ObstacleArgs obstacleArgs(const ObstacleOptions& o) { return ObstacleArgs{o.file, o.boxes, o.balls}; }

template <int N>
engine::WorldPoint<N> toPoint(const std::vector<double>& v, const std::string& what) {
  if (v.size() != static_cast<std::size_t>(N)) {
    throw InvalidArgument(what + " has " + std::to_string(v.size()) + " coordinates; the model is " + std::to_string(N) +
                          "-D");
  }
  engine::WorldPoint<N> p;
  for (int a = 0; a < N; ++a) p[a] = v[static_cast<std::size_t>(a)];
  return p;
}

std::vector<double> toVector(const auto& p, int n) { return std::vector<double>(p.data(), p.data() + n); }

template <int N>
fml::WorkspaceSpec<N> workspaceSpec(const std::string& grid, std::optional<double> cellSize,
                                    std::optional<double> margin) {
  fml::WorkspaceSpec<N> spec;
  if (!grid.empty() && cellSize) throw InvalidArgument("give --grid or --cell-size, not both");
  if (!grid.empty()) {
    const auto shape = parseShape(grid);
    if (shape.size() != static_cast<std::size_t>(N)) {
      throw InvalidArgument("--grid " + grid + " has " + std::to_string(shape.size()) + " axes; the demonstrations are " +
                            std::to_string(N) + "-D");
    }
    engine::Coord<N> c;
    for (int a = 0; a < N; ++a) c[a] = shape[static_cast<std::size_t>(a)];
    spec.cells = c;
  } else if (cellSize) {
    spec.cellSize = engine::requireSpacing(*cellSize, "--cell-size");
  } else {
    engine::Coord<N> c;
    c.fill(N == 2 ? 250 : (N == 3 ? 96 : 32));
    spec.cells = c;
  }
  if (margin) spec.margin = fml::checkMargin(*margin, "--margin");
  return spec;
}

template <int N, class GridT = engine::DenseGrid<double, N>>
int learnImpl(const LearnArgs& args, const DemoSet& set) {
  constexpr bool tiled = !engine::isDenseGrid<GridT>;
  using Model = fml::FmlModel<N, GridT>;
  // The output is checked before the work: a directory that is not a model
  // (nor empty) is refused, and the new model is built beside it.
  StagedOutputs outputs;
  outputs.stageDirectory(args.out, isModelEntry, isModelDirectory);
  fml::checkAoi(args.aoi, "--aoi");
  fml::checkSaturation(args.sat, "--sat");
  if (args.obstacles.distance) fml::checkObstacleDistance(*args.obstacles.distance, "--obstacle-distance");
  if (!args.obstacles.any() && args.obstacles.distance) {
    throw InvalidArgument("--obstacle-distance needs obstacles (--obstacles, --box or --ball)");
  }
  const fml::Experience<N> experience = toExperience<N>(set);
  const auto g = fml::makeWorkspace<N>(experience.bounds(), workspaceSpec<N>(args.grid, args.cellSize, args.margin));
  fml::LearnOptions o;
  o.aoi = args.aoi;
  o.sat = args.sat;
  o.firstWave = parseFirstWave(args.firstWave);
  if (args.variant != "paper" && args.variant != "authors") {
    throw InvalidArgument("--variant must be 'paper' or 'authors', got '" + args.variant + "'");
  }
  o.variant = args.variant == "authors" ? fml::Variant::Authors : fml::Variant::Paper;
  o.solver = args.solver;
  o.solverParams = parseParams(args.params);
  o.solveOptions.threads = solvers::checkThreads(args.threads, "--threads");
  o.obstacleDistance = args.obstacles.distance.value_or(0.0);
  // The whole job before any grid: the learn, and the copies written out.
  engine::checkAllocation(Model::estimateLearnBytes(g, o, args.obstacles.any()) +
                              (tiled ? 0.0 : 8.0 * static_cast<double>(g.cellCount())),
                          "learning on the " + engine::shapeString<N>(g.shape()) +
                              " grid (masks, F_demo, F, T, the waves' scratch and the model's files)");
  std::optional<typename Model::Mask> obstacles;
  if (args.obstacles.any()) {
    obstacles = engine::convertGrid<typename Model::Mask>(obstacleMask<N>(obstacleArgs(args.obstacles), g), 0);
  }
  const Model model = Model::learn(experience, g, o, obstacles ? &*obstacles : nullptr);
  std::optional<fml::SpeedProfile<N>> speed;
  // The learned speed is a dense per-cell table: kept for dense models only.
  bool timed = !tiled;
  for (const auto& d : experience.demonstrations()) timed = timed && d.times.size() > 1;
  if (timed) speed = fml::SpeedProfile<N>::fromExperience(experience, g);

  saveModel<GridT>(outputs, args.out, model, set.names, speed ? &*speed : nullptr);
  if constexpr (N == 2) {
    std::vector<std::vector<engine::WorldPoint<2>>> reproductions;
    for (const auto& d : experience.demonstrations()) reproductions.push_back(model.reproduce(d.points.front()).path);
    fmlFigure(model, &experience, reproductions).save(outputs.stage(args.out + "/figure.png"));
  }
  outputs.commit();
  const auto& r = model.report();
  if (args.json) {
    nlohmann::json j = {{"dims", N},
                        {"grid", std::vector<std::int64_t>(g.shape().begin(), g.shape().end())},
                        {"cells", r.cells},
                        {"tube_cells", r.tubeCells},
                        {"seconds", r.seconds},
                        {"rasterise_seconds", r.rasteriseSeconds},
                        {"dilate_seconds", r.dilateSeconds},
                        {"first_wave_seconds", r.firstWaveSeconds},
                        {"second_wave_seconds", r.secondWaveSeconds},
                        {"goal", toVector(model.goal(), N)},
                        {"solver", o.solver},
                        {"status", solvers::toString(r.secondWave.status)},
                        {"tiled", tiled},
                        {"out", args.out}};
    addTileCounts(j, model);
    std::cout << j.dump() << "\n";
  } else {
    std::printf("learned %zu demonstrations on %s cells (%lld in the tube) in %.2f ms; model in %s\n", experience.size(),
                engine::shapeString<N>(g.shape()).c_str(), static_cast<long long>(r.tubeCells), r.seconds * 1e3,
                args.out.c_str());
  }
  return 0;
}

template <int N, class GridT = engine::DenseGrid<double, N>>
int reproduceImpl(const ReproduceArgs& args) {
  using Model = fml::FmlModel<N, GridT>;
  if (args.obstacles.distance) fml::checkObstacleDistance(*args.obstacles.distance, "--obstacle-distance");
  if (!args.obstacles.any() && args.obstacles.distance) {
    throw InvalidArgument("--obstacle-distance needs obstacles (--obstacles, --box or --ball)");
  }
  const int threads = solvers::checkThreads(args.threads, "--threads");
  StoredModel<GridT> stored = loadModel<GridT>(args.model);
  Model& model = stored.model;
  if (args.obstacles.any()) {
    const auto dense = obstacleMask<N>(obstacleArgs(args.obstacles), model.geometry());
    auto mask = engine::convertGrid<typename Model::Mask>(dense, 0);
    // The new obstacles join those the model already has.
    if (const auto& old = model.obstacles()) {
      mask.layout().forEachIndex([&](engine::Index j) {
        if (old->get(j)) mask.set(j, 1);
      });
    }
    fml::LearnOptions o = model.options();
    if (args.obstacles.distance) o.obstacleDistance = *args.obstacles.distance;
    o.solveOptions.threads = threads;
    model = Model(model.demoVelocity(), model.goal(), o, std::move(mask));
  }
  std::vector<engine::WorldPoint<N>> starts;
  for (const auto& f : args.from) starts.push_back(toPoint<N>(parsePoint(f, "--from"), "--from " + f));
  if (!args.starts.empty()) {
    std::vector<std::string> names;
    for (const auto& row : readPointsCsv(args.starts, &names)) starts.push_back(toPoint<N>(row, args.starts + " row"));
  }
  if (!args.demos.empty()) {
    const DemoSet set = readDemos(args.demos);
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
  if (starts.size() > maxStarts) {
    throw InvalidArgument("reproduce was given " + std::to_string(starts.size()) + " starts; at most " +
                          std::to_string(maxStarts) + " per call");
  }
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

int runLearn(const LearnArgs& args) {
  if (args.demos.empty()) throw InvalidArgument("--demos FILE is required");
  const DemoSet set = readDemos(args.demos);
  return engine::withDims(set.dims, args.demos, [&]<int N>() {
    return args.tiled ? learnImpl<N, engine::TiledGrid<double, N>>(args, set) : learnImpl<N>(args, set);
  });
}

int runReproduce(const ReproduceArgs& args) {
  if (args.model.empty()) throw InvalidArgument("--model DIR is required");
  const bool tiled = modelTiled(args.model);
  return engine::withDims(modelDims(args.model), args.model, [&]<int N>() {
    return tiled ? reproduceImpl<N, engine::TiledGrid<double, N>>(args) : reproduceImpl<N>(args);
  });
}

int runPlan(const PlanArgs& args) {
  if (args.map.empty()) throw InvalidArgument("--map FILE.png is required");
  if (!(args.cellSize > 0 && std::isfinite(args.cellSize))) throw InvalidArgument("--cell-size must be positive");
  const GreyImage img = readPngGrey(args.map);
  // Pixel (x, y) is cell (x, height-1-y): x to the right, y upwards.
  const engine::GridGeometry<2> g({img.width, img.height}, {args.cellSize, args.cellSize});
  engine::DenseGrid<std::uint8_t, 2> mask(g, 0);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      if (img.pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) + static_cast<std::size_t>(x)] < 128) {
        mask.at({x, img.height - 1 - y}) = 1;
      }
    }
  }
  fml::Fm2Options o;
  o.sat = args.sat;
  o.solver = args.solver;
  const auto start = toPoint<2>(parsePoint(args.start, "--start"), "--start");
  const auto goal = toPoint<2>(parsePoint(args.goal, "--goal"), "--goal");
  const fml::Fm2Plan<2> plan = fml::planFm2<2>(mask, start, goal, o);
  if (!args.out.empty()) {
    StagedOutputs outputs;
    outputs.ensureDirectory(args.out);
    std::vector<std::vector<std::vector<double>>> paths(1);
    for (const auto& p : plan.path.path) paths[0].push_back(toVector(p, 2));
    writePathsCsv(outputs.stage(args.out + "/path.csv"), {"x", "y"}, paths, nullptr);
    const std::vector<std::int64_t> shape{img.width, img.height};
    writeNpy(outputs.stage(args.out + "/F.npy"), shape, plan.velocity.data());
    writeNpy(outputs.stage(args.out + "/T.npy"), shape, plan.arrival.data());
    const int ppc = std::max(1, 900 / std::max(img.width, img.height));
    Figure fig(img.width, img.height, ppc, 0.0, 0.0, args.cellSize, args.cellSize);
    fig.drawScalar(std::vector<double>(plan.velocity.values().begin(), plan.velocity.values().end()), 0.0, 1.0);
    fig.drawObstacles(std::vector<std::uint8_t>(mask.values().begin(), mask.values().end()));
    fig.drawContours(std::vector<double>(plan.arrival.values().begin(), plan.arrival.values().end()), 20, colours::blue);
    std::vector<std::array<double, 2>> line;
    for (const auto& p : plan.path.path) line.push_back({p[0], p[1]});
    fig.drawPolyline(line, colours::magenta, 2);
    fig.drawMarker({start[0], start[1]}, colours::green, 4);
    fig.drawMarker({goal[0], goal[1]}, colours::red, 4);
    fig.save(outputs.stage(args.out + "/figure.png"));
    outputs.commit();
  }
  const auto& r = plan.path;
  if (args.json) {
    std::cout << nlohmann::json{{"status", fml::toString(r.status)}, {"reached", r.reached()}, {"length", r.length},
                                {"steps", r.steps}, {"seconds", plan.seconds}, {"cells", g.cellCount()}}
                     .dump()
              << "\n";
  } else {
    std::printf("FM2 plan on %dx%d: %s, length %.4g, %lld steps, %.2f ms\n", img.width, img.height,
                std::string(fml::toString(r.status)).c_str(), r.length, static_cast<long long>(r.steps), plan.seconds * 1e3);
  }
  return r.reached() ? 0 : 1;
}

int runFmlDemo(const std::string& outDir) {
  const fml::Experience<2> experience = fml::syntheticDemonstrations<2>(5, 400, 1);
  fml::WorkspaceSpec<2> spec;
  spec.cells = engine::Coord<2>{250, 185};
  const auto g = fml::makeWorkspace<2>(experience.bounds(), spec);
  fml::LearnOptions o;
  fml::FmlModel<2> model = fml::FmlModel<2>::learn(experience, g, o);
  const double learnSeconds = model.report().seconds;
  // An obstacle across the demonstrations, added without relearning.
  engine::DenseGrid<std::uint8_t, 2> disc(g, 0);
  const auto mid = experience.demonstrations()[0].points[200];
  for (engine::Index i = 0; i < disc.size(); ++i) {
    if ((g.worldOf(disc.layout().cellOf(i)) - mid).norm() < 4.0) disc[i] = 1;
  }
  StagedOutputs outputs;
  outputs.ensureDirectory(outDir);
  std::vector<std::vector<engine::WorldPoint<2>>> paths;
  std::size_t reached = 0, total = 0;
  const engine::Stopwatch watch;
  for (const auto& d : experience.demonstrations()) {
    const auto r = model.reproduce(d.points.front());
    reached += r.reached() ? 1 : 0;
    ++total;
    paths.push_back(r.path);
  }
  const double reproduceSeconds = watch.seconds() / static_cast<double>(total);
  fmlFigure(model, &experience, paths).save(outputs.stage(outDir + "/fml.png"));
  model.setObstacles(disc);
  paths.clear();
  for (const auto& d : experience.demonstrations()) {
    const auto r = model.reproduce(d.points.front());
    reached += r.reached() ? 1 : 0;
    ++total;
    paths.push_back(r.path);
  }
  fmlFigure(model, &experience, paths).save(outputs.stage(outDir + "/fml_obstacle.png"));
  outputs.commit();
  std::printf("eikon demo: Fast Marching Learning from 5 generated demonstrations on a 250x185 grid (aoi 25, sat 0.1)\n\n");
  std::printf("  learn            %.2f ms (rasterise, dilate, both waves; solver %s)\n", learnSeconds * 1e3, o.solver.c_str());
  std::printf("  reproduce        %.3f ms per start\n", reproduceSeconds * 1e3);
  std::printf("  obstacle added   T updated in %.2f ms without the demonstrations\n",
              (model.report().obstacleSeconds + model.report().secondWaveSeconds) * 1e3);
  std::printf("  reached the goal %zu of %zu reproductions\n\n", reached, total);
  std::printf("wrote %s/fml.png and %s/fml_obstacle.png\n", outDir.c_str(), outDir.c_str());
  return reached == total ? 0 : 1;
}

}  // namespace eikon::apps
