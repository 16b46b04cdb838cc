// eikon learn | reproduce | plan | demo: Fast Marching Learning and FM² on the command line.

#include "cli_parse.hpp"
#include "commands.hpp"
#include "fml_cli.hpp"
#include "png_image.hpp"
#include "staged_outputs.hpp"

#include "eikon/engine/memory.hpp"
#include "eikon/engine/ranges.hpp"
#include "eikon/error.hpp"
#include "eikon/fml/fm2.hpp"
#include "eikon/fml/synthetic.hpp"
#include "eikon/fml/workspace.hpp"
#include "eikon/fml_io/demonstrations_io.hpp"
#include "eikon/fml_io/model_io.hpp"
#include "eikon/fml_io/npy_io.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <type_traits>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace eikon::apps {

namespace {

using Clock = std::chrono::steady_clock;

// Starts per reproduce call: each runs a descent (and, on a model without the
// full T, a wave of its own); far above any data set's demonstrations.
constexpr std::size_t maxStarts = 100000;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

fml::FirstWave parseFirstWave(const std::string& s) {
  if (s == "solver") return fml::FirstWave::Solver;
  if (s == "exact") return fml::FirstWave::Exact;
  throw InvalidArgument("--first-wave must be 'solver' or 'exact', got '" + s + "'");
}

solvers::ParamSet joinParams(const std::vector<std::string>& params) {
  std::string text;
  for (const auto& p : params) {
    if (!text.empty()) text += ',';
    text += p;
  }
  return solvers::ParamSet::parse(text);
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
int learnImpl(const LearnArgs& args, const fml_io::DemoSet& set) {
  constexpr bool tiled = !std::is_same_v<GridT, engine::DenseGrid<double, N>>;
  using Model = fml::FmlModel<N, GridT>;
  // The output is checked before the work: a directory that is not a model
  // (nor empty) is refused, and the new model is built beside it.
  StagedOutputs outputs;
  outputs.stageDirectory(args.out, fml_io::isModelEntry, fml_io::isModelDirectory);
  fml::checkAoi(args.aoi, "--aoi");
  fml::checkSaturation(args.sat, "--sat");
  if (args.obstacles.distance) fml::checkObstacleDistance(*args.obstacles.distance, "--obstacle-distance");
  if (!args.obstacles.any() && args.obstacles.distance) {
    throw InvalidArgument("--obstacle-distance needs obstacles (--obstacles, --box or --ball)");
  }
  const fml::Experience<N> experience = fml_io::toExperience<N>(set);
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
  o.solverParams = joinParams(args.params);
  o.solveOptions.threads = solvers::checkThreads(args.threads, "--threads");
  o.obstacleDistance = args.obstacles.distance.value_or(0.0);
  // The whole job before any grid: the learn, and the copies written out.
  engine::checkAllocation(Model::estimateLearnBytes(g, o, args.obstacles.any()) +
                              (tiled ? 0.0 : 8.0 * static_cast<double>(g.cellCount())),
                          "learning on the " + engine::shapeString<N>(g.shape()) +
                              " grid (masks, F_demo, F, T, the waves' scratch and the model's files)");
  std::optional<typename Model::Mask> obstacles;
  if (args.obstacles.any()) {
    const auto dense = obstacleMask<N>(obstacleArgs(args.obstacles), g);
    typename Model::Mask m(g, 0);
    for (engine::Index i = 0; i < dense.size(); ++i) {
      if (dense[i]) m.set(m.layout().indexOf(dense.layout().cellOf(i)), 1);
    }
    obstacles = std::move(m);
  }
  const Model model = Model::learn(experience, g, o, obstacles ? &*obstacles : nullptr);
  std::optional<fml::SpeedProfile<N>> speed;
  // The learned speed is a dense per-cell table: kept for dense models only.
  bool timed = !tiled;
  for (const auto& d : experience.demonstrations()) timed = timed && d.times.size() > 1;
  if (timed) speed = fml::SpeedProfile<N>::fromExperience(experience, g);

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
  fml_io::StoredModel<GridT> stored = fml_io::loadModel<GridT>(args.model);
  Model& model = stored.model;
  if (args.obstacles.any()) {
    const auto dense = obstacleMask<N>(obstacleArgs(args.obstacles), model.geometry());
    typename Model::Mask mask(model.geometry(), 0);
    for (engine::Index i = 0; i < dense.size(); ++i) {
      const engine::Index j = mask.layout().indexOf(dense.layout().cellOf(i));
      if (dense[i] || (model.obstacles() && model.obstacles()->get(j))) mask.set(j, 1);
    }
    fml::LearnOptions o = model.options();
    if (args.obstacles.distance) o.obstacleDistance = *args.obstacles.distance;
    o.solveOptions.threads = threads;
    model = Model(model.demoVelocity(), model.goal(), o, std::move(mask));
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
  if (starts.size() > maxStarts) {
    throw InvalidArgument("reproduce was given " + std::to_string(starts.size()) + " starts; at most " +
                          std::to_string(maxStarts) + " per call");
  }
  if (args.dt != 0.0 && !stored.speed) {
    throw InvalidArgument("--dt needs a learned speed: the model's demonstrations had no time stamps, or the model "
                          "is tiled (its speed is not stored)");
  }
  const auto t0 = Clock::now();
  std::vector<fml::Reproduction<N>> results;
  for (const auto& s : starts) results.push_back(model.reproduce(s));
  const double seconds = secondsSince(t0);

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
  const fml_io::DemoSet set = fml_io::readDemonstrations(args.demos);
  if (args.tiled) {
    switch (set.dims) {
      case 2: return learnImpl<2, engine::TiledGrid2d>(args, set);
      case 3: return learnImpl<3, engine::TiledGrid3d>(args, set);
      case 4: return learnImpl<4, engine::TiledGrid4d>(args, set);
      default: break;
    }
  }
  switch (set.dims) {
    case 2: return learnImpl<2>(args, set);
    case 3: return learnImpl<3>(args, set);
    case 4: return learnImpl<4>(args, set);
    default: throw InvalidArgument(args.demos + ": " + std::to_string(set.dims) + "-D demonstrations; eikon learns in 2 to 4");
  }
}

int runReproduce(const ReproduceArgs& args) {
  if (args.model.empty()) throw InvalidArgument("--model DIR is required");
  const int dims = fml_io::modelDims(args.model);
  if (fml_io::modelTiled(args.model)) {
    switch (dims) {
      case 2: return reproduceImpl<2, engine::TiledGrid2d>(args);
      case 3: return reproduceImpl<3, engine::TiledGrid3d>(args);
      default: return reproduceImpl<4, engine::TiledGrid4d>(args);
    }
  }
  switch (dims) {
    case 2: return reproduceImpl<2>(args);
    case 3: return reproduceImpl<3>(args);
    default: return reproduceImpl<4>(args);
  }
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
  const auto start = toPoint<2>(fml_io::parsePoint(args.start, "--start"), "--start");
  const auto goal = toPoint<2>(fml_io::parsePoint(args.goal, "--goal"), "--goal");
  const fml::Fm2Plan<2> plan = fml::planFm2<2>(mask, start, goal, o);
  if (!args.out.empty()) {
    StagedOutputs outputs;
    outputs.ensureDirectory(args.out);
    std::vector<std::vector<std::vector<double>>> paths(1);
    for (const auto& p : plan.path.path) paths[0].push_back(toVector(p, 2));
    writePathsCsv(outputs.stage(args.out + "/path.csv"), {"x", "y"}, paths, nullptr);
    const std::vector<std::int64_t> shape{img.width, img.height};
    fml_io::writeNpy(outputs.stage(args.out + "/F.npy"), shape, plan.velocity.data());
    fml_io::writeNpy(outputs.stage(args.out + "/T.npy"), shape, plan.arrival.data());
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
  const auto t0 = Clock::now();
  for (const auto& d : experience.demonstrations()) {
    const auto r = model.reproduce(d.points.front());
    reached += r.reached() ? 1 : 0;
    ++total;
    paths.push_back(r.path);
  }
  const double reproduceSeconds = secondsSince(t0) / static_cast<double>(total);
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
