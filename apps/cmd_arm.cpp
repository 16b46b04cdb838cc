// eikon arm: FML in the 4-D joint space of a planar 4-link arm among disc
// obstacles, on a dense or tiled grid (--storage); reproductions from new
// starts, checked for collisions link by link, and a picture of the arm
// following one of them.

#include "progress_line.hpp"
#include "commands.hpp"
#include "figure.hpp"
#include "planar_arm.hpp"
#include "staged_outputs.hpp"

#include "eikon/engine/memory.hpp"
#include "eikon/engine/ranges.hpp"
#include "eikon/engine/stopwatch.hpp"
#include "eikon/solvers/eikonal_solver.hpp"
#include "eikon/engine/metric_fields.hpp"
#include "eikon/error.hpp"
#include "eikon/fml/fml_model.hpp"
#include "eikon/fml/split_mix.hpp"
#include "eikon/fml/workspace.hpp"
#include "fml_cli.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <numbers>

namespace eikon::apps {

namespace {

// Bounds on the generated work: each start and demonstration costs a
// reproduction or a planned path, and the command should end in minutes.
constexpr std::int64_t maxArmStarts = 10000;
constexpr std::int64_t maxArmDemos = 100;

// A reproducible sequence of collision-free start configurations. With
// joints that wrap, the first joint anywhere in [-pi, pi).
std::vector<PlanarArm::Joints> randomStarts(const PlanarArm& arm, int count, double margin, bool wrapping) {
  std::vector<PlanarArm::Joints> out;
  fml::SplitMix64 rnd(12345);
  const auto lo = PlanarArm::lower(), hi = PlanarArm::upper();
  while (static_cast<int>(out.size()) < count) {
    PlanarArm::Joints q;
    // Inside the box by a cell or two, where the interpolation is defined.
    for (int a = 0; a < 4; ++a) {
      const double u = rnd.unit();
      q[a] = lo[a] + (0.05 + 0.9 * u) * (hi[a] - lo[a]);
      if (a == 0 && wrapping) q[a] = -std::numbers::pi + 2 * std::numbers::pi * u;
    }
    if (!arm.collides(q, margin)) out.push_back(q);
  }
  return out;
}

// The joint grid: revolute joints wrapping around [-pi, pi), cells tiling it
// (makeWorkspace), or the joint limits' box with cell centres on its faces.
engine::GridGeometry<4> jointGrid(int cells, bool limits) {
  const auto lo = PlanarArm::lower(), hi = PlanarArm::upper();
  if (!limits) {
    fml::WorkspaceSpec<4> spec;
    spec.cells = engine::Coord<4>{cells, cells, cells, cells};
    spec.periodic.fill(fml::PeriodRange{-std::numbers::pi, std::numbers::pi});
    return fml::makeWorkspace<4>({lo, hi}, spec);
  }
  std::array<double, 4> spacing;
  for (int a = 0; a < 4; ++a) spacing[a] = (hi[a] - lo[a]) / static_cast<double>(cells - 1);
  engine::Coord<4> shape;
  shape.fill(cells);
  return engine::GridGeometry<4>(shape, spacing, lo);
}

// Joint-space length of a path, each step the short way round where the grid wraps.
double jointLength(const engine::GridGeometry<4>& g, const std::vector<PlanarArm::Joints>& path) {
  double length = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) length += g.worldDelta(path[k - 1], path[k]).norm();
  return length;
}

void drawArm(Figure& fig, const PlanarArm& arm, const PlanarArm::Joints& q, Rgb colour) {
  const auto p = arm.joints(q);
  std::vector<std::array<double, 2>> line(p.begin(), p.end());
  fig.drawPolyline(line, colour, 3);
  for (const auto& j : p) fig.drawMarker(j, colour, 3);
}

template <class GridT>
int armIn(const ArmArgs& args) {
  using Model = fml::FmlModel<4, GridT>;
  constexpr bool tiled = !engine::isDenseGrid<GridT>;
  engine::requireInRange(args.grid, 8, 256, "--grid (cells per joint)");
  engine::requireInRange(args.starts, 1, maxArmStarts, "--starts");
  engine::requireInRange(args.demos, 1, maxArmDemos, "--demos");
  const int threads = solvers::checkThreads(args.threads, "--threads");
  // The output is checked before the work.
  StagedOutputs outputs;
  std::string picture;
  if (!args.out.empty()) {
    outputs.ensureDirectory(args.out);
    picture = outputs.stage(args.out + "/arm.png");
  }
  ProgressLine progress(ProgressLine::wanted(args.json));  // outlives the model, which refers to it
  progress.stage("arm: scene and obstacles");
  const engine::Stopwatch total;
  const bool wrapping = !args.jointLimits;
  const ArmScene scene = makeArmScene(args.demos, 3, wrapping ? std::numbers::pi : 0.0);
  const PlanarArm& arm = scene.arm;
  const engine::GridGeometry<4> g = jointGrid(args.grid, args.jointLimits);
  const std::array<double, 4>& spacing = g.spacing();

  // Joint-space obstacles: configurations whose links come near a disc. The
  // margin makes the grid's obstacle set cover the true one between cell centres.
  const engine::Stopwatch obstacleWatch;
  double hmax = 0;
  for (double h : spacing) hmax = std::max(hmax, h);
  // A half-cell error in every joint moves the last link's tip at most half a
  // cell times the arm's total length (each joint turns all links after it).
  double armLength = 0;
  for (const double l : arm.lengths()) armLength += l;
  const double margin = 0.5 * hmax * armLength;
  typename Model::Mask obstacles(g, 0);
  const engine::DenseLayout<4> cells(g);
  std::int64_t occupied = 0;
#pragma omp parallel for schedule(static) reduction(+ : occupied) num_threads(threads > 0 ? threads : 2)
  for (engine::Index i = 0; i < cells.indexSpace(); ++i) {
    const engine::Coord<4> c = cells.cellOf(i);
    if (arm.collides(g.worldOf(c), margin)) {
      obstacles.set(obstacles.layout().indexOf(c), 1);
      ++occupied;
    }
  }
  const double obstacleSeconds = obstacleWatch.seconds();

  // The arm keeps the paper's isotropic settings by default: 64^4 cells' metric
  // would need 10 doubles a cell, and no parallel solver is riemannian yet.
  fml::LearnOptions o = fml::LearnOptions::paper();
  o.aoi = args.aoi;
  o.metric = fml::parseMetricKind(args.metric, "--metric");
  o.anisotropy = engine::checkAnisotropyRatio(args.anisotropy, "--anisotropy");
  o.solver = args.solver;
  o.solveOptions.threads = args.threads;
  o.fullArrival = !args.perQuery;
  o.solveOptions.observer = progress.observer();
  progress.stage("arm: learning on " + engine::shapeString<4>(g.shape()) + " joint cells");
  const Model model = Model::learn(scene.demonstrations, g, o, &obstacles);
  progress.stage("arm: reproducing from " + std::to_string(args.starts) + " starts");

  // New starts: random configurations whose cells are free; with the full T
  // known, those in a free region cut off from the goal (joint limits and
  // obstacles can split joint space) are counted and replaced.
  std::vector<PlanarArm::Joints> starts;
  int cutOff = 0;
  for (const auto& q : randomStarts(arm, 50 * args.starts, margin, wrapping)) {
    if (static_cast<int>(starts.size()) == args.starts) break;
    const engine::Coord<4> c = g.nearestCellOf(q);
    if (!args.perQuery && !std::isfinite(model.arrival().get(model.arrival().layout().indexOf(c)))) {
      ++cutOff;
      continue;
    }
    starts.push_back(q);
  }
  const engine::Stopwatch reproduceWatch;
  std::vector<fml::Reproduction<4>> paths;
  double touched = 0.0;  // per-query mode: mean fraction of tiles (cells, dense) a query's wave touched
  for (const auto& q : starts) {
    if (args.perQuery) {
      fml::QueryReport qr;
      paths.push_back(model.query(q, {}, &qr));
      touched += qr.touchedFraction / static_cast<double>(starts.size());
    } else {
      paths.push_back(model.reproduce(q));
    }
  }
  const double reproduceSeconds = reproduceWatch.seconds();
  // Check a path densely: every 1/4 of a step along each segment (paths are
  // unwrapped, so a segment is the motion itself, across ±pi too).
  auto collisionFreePath = [&](const fml::Reproduction<4>& r) {
    for (std::size_t k = 1; k < r.path.size(); ++k) {
      const int sub = 4;
      for (int s = 0; s <= sub; ++s) {
        if (arm.collides(r.path[k - 1] + (r.path[k] - r.path[k - 1]) * (s / double(sub)))) return false;
      }
    }
    return true;
  };
  int reached = 0, collisionFree = 0;
  for (const auto& r : paths) {
    reached += r.reached() ? 1 : 0;
    collisionFree += collisionFreePath(r) ? 1 : 0;
  }
  // From each demonstration's start: reached, collision-free, and as long in
  // joint space as the demonstration, within a factor (with joints that wrap
  // the demonstrations cross ±pi: the long way round is over 2pi longer).
  int demoReached = 0;
  double lengthRatio = 0.0;
  for (const auto& demo : scene.demonstrations.demonstrations()) {
    const fml::Reproduction<4> r = model.reproduce(demo.points.front());
    demoReached += r.reached() && collisionFreePath(r) ? 1 : 0;
    lengthRatio = std::max(lengthRatio, jointLength(g, r.path) / jointLength(g, demo.points));
  }
  const double totalSeconds = total.seconds();

  if (!args.out.empty()) {

    // Workspace picture: discs, the demonstrations' end-effector traces, and
    // the arm at 8 instants of the first reproduction, light to dark.
    const int px = 500;
    Figure fig(px, px, 1, -1.05, -1.05, 2.1 / (px - 1), 2.1 / (px - 1));
    for (const Disc& d : arm.obstacles()) fig.drawMarker({d.x, d.y}, colours::black, static_cast<int>(d.r / (2.1 / px)));
    for (const auto& demo : scene.demonstrations.demonstrations()) {
      std::vector<std::array<double, 2>> trace;
      for (const auto& q : demo.points) trace.push_back(arm.endEffector(q));
      fig.drawPolyline(trace, colours::orange, 2);
    }
    std::size_t shown = 0;
    while (shown + 1 < paths.size() && !paths[shown].reached()) ++shown;
    const auto& r = paths[shown];
    std::vector<std::array<double, 2>> trace;
    for (const auto& q : r.path) trace.push_back(arm.endEffector(q));
    for (int k = 0; k < 8; ++k) {
      const std::size_t idx = (r.path.size() - 1) * static_cast<std::size_t>(k) / 7;
      const auto shade = static_cast<std::uint8_t>(200 - 25 * k);
      drawArm(fig, arm, r.path[idx], Rgb{shade, shade, 255});
    }
    fig.drawPolyline(trace, colours::magenta, 2);
    fig.drawMarker(arm.endEffector(scene.goal), colours::red, 5);
    fig.save(picture);
    outputs.commit();
  }

  const auto& rep = model.report();
  const double learnSeconds = rep.seconds;
  if (args.json) {
    nlohmann::json j = {{"grid", args.grid},
                        {"cells", g.cellCount()},
                        {"solver", args.solver},
                        {"second_wave_solver", rep.secondWave.solver},
                        {"metric", std::string(fml::toString(o.metric))},
                        {"direction_seconds", rep.directionSeconds},
                        {"threads", args.threads},
                        {"per_query", args.perQuery},
                        {"obstacle_fraction", static_cast<double>(occupied) / static_cast<double>(g.cellCount())},
                        {"obstacle_seconds", obstacleSeconds},
                        {"learn_seconds", learnSeconds},
                        {"tube_cells", rep.tubeCells},
                        {"rasterise_seconds", rep.rasteriseSeconds},
                        {"dilate_seconds", rep.dilateSeconds},
                        {"first_wave_seconds", rep.firstWaveSeconds},
                        {"obstacle_merge_seconds", rep.obstacleSeconds},
                        {"second_wave_seconds", rep.secondWaveSeconds},
                        {"second_wave_iterations", rep.secondWave.iterations},
                        {"second_wave_updates", rep.secondWave.updates},
                        {"tiled", tiled},
                        {"starts", args.starts},
                        {"starts_cut_off", cutOff},
                        {"query_touched_fraction", touched},
                        {"reached", reached},
                        {"collision_free", collisionFree},
                        {"periodic", wrapping},
                        {"demo_starts_reached", demoReached},
                        {"demo_length_ratio_max", lengthRatio},
                        {"reproduce_seconds", reproduceSeconds},
                        {"total_seconds", totalSeconds},
                        {"rss_peak_bytes", engine::peakRssBytes()},
                        {"learn_estimate_bytes", Model::estimateLearnBytes(g, o, true, &scene.demonstrations)}};
    addTileCounts(j, model);
    std::cout << j.dump() << "\n";
  } else {
    std::printf("4-link arm, joint space %d^4 = %lld cells (%s), %.1f %% of it in collision\n", args.grid,
                static_cast<long long>(g.cellCount()), tiled ? "tiled" : "dense", 100.0 * static_cast<double>(occupied) / static_cast<double>(g.cellCount()));
    std::printf("  obstacles   %.2f s (collision checks of every cell's links)\n", obstacleSeconds);
    std::printf("  learn       %.2f s with %s (first wave %.2f s, obstacles %.2f s, second wave %.2f s by %s)\n",
                learnSeconds, args.solver.c_str(), rep.firstWaveSeconds, rep.obstacleSeconds, rep.secondWaveSeconds,
                rep.secondWave.solver.empty() ? "per-query waves" : rep.secondWave.solver.c_str());
    if constexpr (tiled) {
      std::printf("  tiles       F in %lld, T in %lld of %lld\n", static_cast<long long>(model.velocity().allocatedTiles()),
                  static_cast<long long>(model.arrival().allocatedTiles()), static_cast<long long>(model.velocity().tileCount()));
    }
    std::printf("  reproduce   %d of %d new starts reached the goal, %d collision-free, in %.2f s\n", reached, args.starts,
                collisionFree, reproduceSeconds);
    std::printf("              from the %d demonstrations' starts: %d reached without collision, at most %.2fx "
                "their joint-space length%s\n", args.demos, demoReached, lengthRatio,
                wrapping ? " (joints wrap; the demonstrations cross +-pi)" : "");
    if (args.perQuery) std::printf("              each query's own wave touched %.1f %% of the grid on average\n", 100 * touched);
    if (cutOff > 0) std::printf("              (%d random starts in free regions cut off from the goal were replaced)\n", cutOff);
    for (std::size_t k = 0; k < paths.size(); ++k) {
      if (!paths[k].reached()) std::printf("              start %zu: %s\n", k, std::string(fml::toString(paths[k].status)).c_str());
    }
    std::printf("  total       %.2f s, peak memory %s\n", totalSeconds, engine::formatBytes(static_cast<double>(engine::peakRssBytes())).c_str());
    if (!args.out.empty()) std::printf("wrote %s/arm.png\n", args.out.c_str());
  }
  return reached == args.starts && collisionFree == args.starts && demoReached == args.demos ? 0 : 1;
}

}  // namespace

int runArm(const ArmArgs& args) {
  // Dense marching reads one padded cell array (fastest, ~60 bytes a cell in
  // all); tiles keep memory to what is touched, which decides beyond 64^4.
  const bool dense = args.storage == "dense" || (args.storage == "auto" && args.grid <= 64);
  return dense ? armIn<engine::DenseGrid4d>(args) : armIn<engine::TiledGrid4d>(args);
}

}  // namespace eikon::apps
