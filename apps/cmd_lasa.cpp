// eikon lasa: FML on every shape of a LASA handwriting folder, with the
// trajectory metrics used in the literature (see fml/metrics.hpp).

#include "cli_parse.hpp"
#include "commands.hpp"
#include "demo_io.hpp"
#include "fml_io.hpp"
#include "staged_outputs.hpp"

#include "eikon/engine/median.hpp"
#include "eikon/engine/ranges.hpp"
#include "eikon/engine/stopwatch.hpp"
#include "eikon/error.hpp"
#include "eikon/fml/metrics.hpp"
#include "eikon/fml/workspace.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <iostream>
#include <set>

namespace eikon::apps {

namespace {

using engine::median;

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

// Demonstrations and reproductions are compared after resampling both to
// this many points equally spaced in arc length.
constexpr std::size_t resampled = 1000;

}  // namespace

int runLasa(const LasaArgs& args) {
  namespace fs = std::filesystem;
  if (args.data.empty()) throw InvalidArgument("--data DIR is required");
  if (!fs::is_directory(args.data)) throw IoError("LASA data folder " + args.data + " not found");
  if (args.out.empty()) throw InvalidArgument("--out DIR is required");
  engine::requireInRange(args.reps, 1, 1000, "--reps");
  std::set<std::string> wanted;
  if (!args.shapes.empty()) {
    for (const auto& s : split(args.shapes, ',')) {
      if (s.empty()) throw InvalidArgument("--shapes '" + args.shapes + "' has an empty name");
      if (!fs::is_regular_file(fs::path(args.data) / (s + ".mat"))) {
        throw InvalidArgument("--shapes names '" + s + "', but " + (fs::path(args.data) / (s + ".mat")).string() +
                              " is not a file");
      }
      wanted.insert(s);
    }
  }
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(args.data)) {
    if (e.path().extension() == ".mat" && (wanted.empty() || wanted.count(e.path().stem().string()))) {
      files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw IoError("no LASA .mat file found in " + args.data);

  const auto shape = parseShape(args.grid);
  if (shape.size() != 2) throw InvalidArgument("--grid must be 2-D for LASA, got " + args.grid);
  fml::WorkspaceSpec<2> spec;
  spec.cells = engine::Coord<2>{shape[0], shape[1]};
  fml::LearnOptions o;
  o.aoi = args.aoi;
  o.sat = args.sat;
  o.solver = args.solver;
  o.firstWave = args.firstWave == "exact" ? fml::FirstWave::Exact : fml::FirstWave::Solver;
  if (args.firstWave != "exact" && args.firstWave != "solver") {
    throw InvalidArgument("--first-wave must be 'solver' or 'exact', got '" + args.firstWave + "'");
  }

  StagedOutputs outputs;
  outputs.ensureDirectory(args.out);
  const std::string summaryPath = outputs.stage(args.out + "/summary.csv");
  nlohmann::json shapesJson = nlohmann::json::array();
  std::ostringstream summary;
  summary << "shape,demos,reached,lattice_reached,lattice,frechet_mean,dtw_sum_mean,dtw_per_point_mean,sea_mean,"
             "final_distance_max,learn_seconds,reproduce_seconds\n";
  std::vector<double> allFrechet, allDtw, allDtwPoint, allSea, allLearn, allReproduce;
  std::size_t allReached = 0, allDemos = 0, allLattice = 0, allLatticeReached = 0;
  if (!args.json) {
    std::printf("%-18s %7s %8s %9s %10s %9s %9s %10s %11s\n", "shape", "reached", "lattice", "frechet", "dtw/point",
                "dtw_sum", "sea", "learn_ms", "repro_ms");
  }
  for (const fs::path& file : files) {
    const std::string name = file.stem().string();
    const fml::Experience<2> experience = toExperience<2>(readDemosMat(file.string()));
    const auto g = fml::makeWorkspace<2>(experience.bounds(), spec);
    std::vector<double> learnTimes;
    std::optional<fml::FmlModel<2>> model;
    for (int r = 0; r < args.reps; ++r) {
      model.emplace(fml::FmlModel<2>::learn(experience, g, o));
      learnTimes.push_back(model->report().seconds);
    }
    const std::string rowsPath = outputs.stage(args.out + "/" + name + ".csv");
    std::ostringstream rows;
    rows << "demo,reached,frechet,dtw_sum,dtw_per_point,sea,final_distance,length,steps,reproduce_seconds\n";
    nlohmann::json demosJson = nlohmann::json::array();
    std::vector<double> frechet, dtwSum, dtwPoint, sea, finals, reproduceTimes;
    std::vector<std::vector<engine::WorldPoint<2>>> paths;
    std::size_t reached = 0;
    for (std::size_t d = 0; d < experience.size(); ++d) {
      const auto& demo = experience.demonstrations()[d].points;
      std::vector<double> times;
      fml::Reproduction<2> rep;
      for (int r = 0; r < args.reps; ++r) {
        const engine::Stopwatch watch;
        rep = model->reproduce(demo.front());
        times.push_back(watch.seconds());
      }
      const double seconds = median(times);
      reproduceTimes.push_back(seconds);
      paths.push_back(rep.path);
      reached += rep.reached() ? 1 : 0;
      const auto a = fml::resampleByArcLength<2>(demo, resampled);
      const auto b = fml::resampleByArcLength<2>(rep.path, resampled);
      const double fd = fml::discreteFrechet<2>(a, b);
      const auto dtw = fml::dtwDistance<2>(a, b);
      const double area = fml::sweptErrorArea(a, b);
      const double fin = rep.reached() ? rep.finalDistance : (rep.path.back() - model->goal()).norm();
      frechet.push_back(fd);
      dtwSum.push_back(dtw.sum);
      dtwPoint.push_back(dtw.perPoint);
      sea.push_back(area);
      finals.push_back(fin);
      rows << d << "," << (rep.reached() ? 1 : 0) << "," << fd << "," << dtw.sum << "," << dtw.perPoint << "," << area
           << "," << fin << "," << rep.length << "," << rep.steps << "," << seconds << "\n";
      demosJson.push_back({{"demo", d}, {"reached", rep.reached()}, {"frechet", fd}, {"dtw_sum", dtw.sum},
                           {"dtw_per_point", dtw.perPoint}, {"sea", area}, {"final_distance", fin},
                           {"length", rep.length}, {"steps", rep.steps}, {"reproduce_seconds", seconds}});
    }
    // Global stability: a 7 x 7 lattice of starts over the whole workspace.
    std::size_t latticeReached = 0;
    constexpr int lattice = 7;
    for (int i = 0; i < lattice; ++i) {
      for (int j = 0; j < lattice; ++j) {
        const engine::Coord<2> c{(g.extent(0) - 1) * i / (lattice - 1), (g.extent(1) - 1) * j / (lattice - 1)};
        latticeReached += model->reproduce(g.worldOf(c)).reached() ? 1 : 0;
      }
    }
    fmlFigure(*model, &experience, paths).save(outputs.stage(args.out + "/" + name + ".png"));
    const double learnSeconds = median(learnTimes), reproduceSeconds = median(reproduceTimes);
    nlohmann::json shapeJson = {{"shape", name},
                                {"demos", experience.size()},
                                {"reached", reached},
                                {"lattice", lattice * lattice},
                                {"lattice_reached", latticeReached},
                                {"frechet_mean", mean(frechet)},
                                {"dtw_sum_mean", mean(dtwSum)},
                                {"dtw_per_point_mean", mean(dtwPoint)},
                                {"sea_mean", mean(sea)},
                                {"final_distance_max", *std::max_element(finals.begin(), finals.end())},
                                {"learn_seconds", learnSeconds},
                                {"reproduce_seconds", reproduceSeconds},
                                {"grid", shape},
                                {"demonstrations", demosJson}};
    writeFileChecked(rowsPath, rows.str());
    writeFileChecked(outputs.stage(args.out + "/" + name + ".json"), shapeJson.dump(2) + "\n");
    shapeJson.erase("demonstrations");
    shapesJson.push_back(shapeJson);
    summary << name << "," << experience.size() << "," << reached << "," << latticeReached << "," << lattice * lattice
            << "," << mean(frechet) << "," << mean(dtwSum) << "," << mean(dtwPoint) << "," << mean(sea) << ","
            << shapeJson["final_distance_max"].get<double>() << "," << learnSeconds << "," << reproduceSeconds << "\n";
    allFrechet.insert(allFrechet.end(), frechet.begin(), frechet.end());
    allDtw.insert(allDtw.end(), dtwSum.begin(), dtwSum.end());
    allDtwPoint.insert(allDtwPoint.end(), dtwPoint.begin(), dtwPoint.end());
    allSea.insert(allSea.end(), sea.begin(), sea.end());
    allLearn.push_back(learnSeconds);
    allReproduce.insert(allReproduce.end(), reproduceTimes.begin(), reproduceTimes.end());
    allReached += reached;
    allDemos += experience.size();
    allLattice += lattice * lattice;
    allLatticeReached += latticeReached;
    if (!args.json) {
      std::printf("%-18s %3zu/%-3zu %3zu/%-4d %9.3f %10.3f %9.1f %9.1f %10.2f %11.3f\n", name.c_str(), reached,
                  experience.size(), latticeReached, lattice * lattice, mean(frechet), mean(dtwPoint), mean(dtwSum),
                  mean(sea), learnSeconds * 1e3, reproduceSeconds * 1e3);
    }
  }
  const nlohmann::json overall = {{"shapes", files.size()},
                                  {"demos", allDemos},
                                  {"reached", allReached},
                                  {"lattice", allLattice},
                                  {"lattice_reached", allLatticeReached},
                                  {"frechet_mean", mean(allFrechet)},
                                  {"dtw_sum_mean", mean(allDtw)},
                                  {"dtw_per_point_mean", mean(allDtwPoint)},
                                  {"sea_mean", mean(allSea)},
                                  {"learn_seconds_mean", mean(allLearn)},
                                  {"learn_seconds_median", median(allLearn)},
                                  {"reproduce_seconds_mean", mean(allReproduce)},
                                  {"reproduce_seconds_median", median(allReproduce)},
                                  {"grid", shape},
                                  {"aoi", args.aoi},
                                  {"sat", args.sat},
                                  {"solver", args.solver},
                                  {"first_wave", args.firstWave},
                                  {"resampled_points", resampled}};
  writeFileChecked(outputs.stage(args.out + "/summary.json"),
                   nlohmann::json{{"overall", overall}, {"shapes", shapesJson}}.dump(2) + "\n");
  writeFileChecked(summaryPath, summary.str());
  outputs.commit();
  if (args.json) {
    std::cout << overall.dump() << "\n";
  } else {
    std::printf("\nall: %zu/%zu reproductions and %zu/%zu lattice starts reached the goal; mean Frechet %.3f mm, "
                "DTW %.3f mm/point; learn %.2f ms, reproduce %.3f ms (medians)\n",
                allReached, allDemos, allLatticeReached, allLattice, mean(allFrechet), mean(allDtwPoint),
                median(allLearn) * 1e3, median(allReproduce) * 1e3);
  }
  return allReached == allDemos && allLatticeReached == allLattice ? 0 : 1;
}

}  // namespace eikon::apps
