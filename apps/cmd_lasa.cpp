// eikon lasa: FML on every shape of a LASA handwriting folder, with the
// trajectory metrics used in the literature (the protocol is
// fml::evaluateShape; this file finds the files, prints and writes tables).

#include "progress_line.hpp"
#include "cli_parse.hpp"
#include "commands.hpp"
#include "fml_cli.hpp"
#include "staged_outputs.hpp"

#include "eikon/error.hpp"
#include "eikon/fml/shape_evaluation.hpp"
#include "eikon/fml/velocity_map.hpp"
#include "eikon/fml_io/demonstrations_io.hpp"
#include "eikon/fml_io/report_json.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <iostream>
#include <set>

namespace eikon::apps {

namespace {

namespace fs = std::filesystem;

// The .mat files of --data, those --shapes names or all of them, sorted.
std::vector<fs::path> shapeFiles(const LasaArgs& args) {
  if (args.data.empty()) throw InvalidArgument("--data DIR is required");
  if (!fs::is_directory(args.data)) throw IoError("LASA data folder " + args.data + " not found");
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
  return files;
}

fml::LearnOptions learnOptions(const LasaArgs& args) {
  fml::LearnOptions o;
  o.aoi = fml::checkAoi(args.aoi, "--aoi");
  fml::checkSaturation(args.sat, "--sat");
  o.sat = args.sat;
  o.solver = args.solver;
  o.firstWave = fml::parseFirstWave(args.firstWave, "--first-wave");
  return o;
}

// A resolution study's grids at most (each is a whole evaluation of every shape).
constexpr std::size_t maxLasaGrids = 16;

// One row per demonstration, as CSV and as JSON.
std::string demoRowsCsv(const fml::ShapeEvaluation& e) {
  std::ostringstream rows;
  rows << "demo,reached,frechet,dtw_sum,dtw_per_point,sea,final_distance,length,steps,reproduce_seconds\n";
  for (std::size_t d = 0; d < e.demos.size(); ++d) {
    const fml::DemoScore& s = e.demos[d];
    rows << d << "," << (s.reached ? 1 : 0) << "," << s.frechet << "," << s.dtw.sum << "," << s.dtw.perPoint << ","
         << s.sea << "," << s.finalDistance << "," << s.length << "," << s.steps << "," << s.reproduceSeconds << "\n";
  }
  return rows.str();
}

// What one grid's evaluation pooled, and its console line.
struct GridResult {
  std::string grid;
  fml::WorkspaceSpec<2> spec;
  fml::EvaluationSummary all;
  nlohmann::json overall;
  std::vector<std::string> shapeRows;  // name,cells,frechet_mean,... for resolution.csv
};

// Every shape on one grid: its figures and tables under @p dir, staged.
GridResult evaluateGrid(const std::vector<fs::path>& files, const std::string& grid, const fml::LearnOptions& o,
                        const fml::ShapeEvaluationOptions& protocol, bool json, ProgressLine& progress,
                        StagedOutputs& outputs, const std::string& dir) {
  const auto shape = parseShape(grid);
  if (shape.size() != 2) throw InvalidArgument("--grid must be 2-D for LASA, got " + grid);
  GridResult result;
  result.grid = grid;
  result.spec.cells = engine::Coord<2>{shape[0], shape[1]};
  outputs.ensureDirectory(dir);
  const std::string summaryPath = outputs.stage(dir + "/summary.csv");
  nlohmann::json shapesJson = nlohmann::json::array();
  std::ostringstream summary;
  summary << "shape,demos,reached,lattice_reached,lattice,frechet_mean,dtw_sum_mean,dtw_per_point_mean,sea_mean,"
             "final_distance_max,learn_seconds,reproduce_seconds\n";
  fml::EvaluationTotals totals;
  if (!json) {
    std::printf("%-18s %7s %8s %9s %10s %9s %9s %10s %11s\n", ("grid " + grid).c_str(), "reached", "lattice",
                "frechet", "dtw/point", "dtw_sum", "sea", "learn_ms", "repro_ms");
  }
  std::size_t index = 0;
  for (const fs::path& file : files) {
    const std::string name = file.stem().string();
    progress.stage("lasa: " + grid + ": shape " + std::to_string(++index) + "/" + std::to_string(files.size()) +
                   ": " + name);
    const fml::Experience<2> experience = fml_io::readDemonstrations<2>(file.string());
    const fml::ShapeEvaluation e = fml::evaluateShape(experience, result.spec, o, protocol);
    std::vector<std::vector<engine::WorldPoint<2>>> paths;
    for (const fml::DemoScore& s : e.demos) paths.push_back(s.path);
    fmlFigure(e.model, &experience, paths).save(outputs.stage(dir + "/" + name + ".png"));
    nlohmann::json j = nlohmann::json::parse(fml_io::shapeEvaluationJson(name, e));
    writeFileChecked(outputs.stage(dir + "/" + name + ".csv"), demoRowsCsv(e));
    writeFileChecked(outputs.stage(dir + "/" + name + ".json"), j.dump(2) + "\n");
    j.erase("demonstrations");
    shapesJson.push_back(j);
    std::ostringstream row;
    row << "," << e.demos.size() << "," << e.reached << "," << e.latticeReached << "," << e.latticeStarts << ","
        << e.frechetMean << "," << e.dtwSumMean << "," << e.dtwPerPointMean << "," << e.seaMean << ","
        << e.finalDistanceMax << "," << e.learnSeconds << "," << e.reproduceSeconds;
    summary << name << row.str() << "\n";
    const auto& h = e.model.geometry().spacing();
    std::ostringstream sized;  // the cell's and the tube's size in the data's units (mm for LASA)
    sized << std::max(h[0], h[1]) << "," << o.aoi * std::max(h[0], h[1]) << "," << name << row.str();
    result.shapeRows.push_back(sized.str());
    totals.add(e);
    if (!json) {
      std::printf("%-18s %3zu/%-3zu %3zu/%-4zu %9.3f %10.3f %9.1f %9.1f %10.2f %11.3f\n", name.c_str(), e.reached,
                  e.demos.size(), e.latticeReached, e.latticeStarts, e.frechetMean, e.dtwPerPointMean, e.dtwSumMean,
                  e.seaMean, e.learnSeconds * 1e3, e.reproduceSeconds * 1e3);
    }
  }
  result.all = totals.summary();
  result.overall = nlohmann::json::parse(fml_io::evaluationSummaryJson(result.all, result.spec, o, protocol));
  writeFileChecked(outputs.stage(dir + "/summary.json"),
                   nlohmann::json{{"overall", result.overall}, {"shapes", shapesJson}}.dump(2) + "\n");
  writeFileChecked(summaryPath, summary.str());
  if (!json) {
    const fml::EvaluationSummary& all = result.all;
    std::printf("\nall: %zu/%zu reproductions and %zu/%zu lattice starts reached the goal; mean Frechet %.3f mm, "
                "DTW %.3f mm/point; learn %.2f ms, reproduce %.3f ms (medians)\n",
                all.reached, all.demos, all.latticeReached, all.latticeStarts, all.frechetMean, all.dtwPerPointMean,
                all.learnSecondsMedian * 1e3, all.reproduceSecondsMedian * 1e3);
  }
  return result;
}

// --grids: the grids, each 2-D, none twice.
std::vector<std::string> gridList(const LasaArgs& args) {
  if (args.grids.empty()) return {args.grid};
  std::vector<std::string> grids;
  for (const auto& g : split(args.grids, ',')) {
    if (g.empty()) throw InvalidArgument("--grids '" + args.grids + "' has an empty grid");
    if (parseShape(g).size() != 2) throw InvalidArgument("--grids must list 2-D grids for LASA, got '" + g + "'");
    if (std::find(grids.begin(), grids.end(), g) != grids.end()) {
      throw InvalidArgument("--grids names '" + g + "' twice");
    }
    grids.push_back(g);
  }
  if (grids.size() > maxLasaGrids) {
    throw InvalidArgument("--grids lists " + std::to_string(grids.size()) + " grids; at most " +
                          std::to_string(maxLasaGrids) + " are allowed");
  }
  return grids;
}

// The resolution study's tables: a row per grid and shape, and one per grid over all shapes.
void writeResolution(const std::vector<GridResult>& results, StagedOutputs& outputs, const std::string& out) {
  std::ostringstream csv;
  csv << "grid,cells,cell_mm,aoi_mm,shape,demos,reached,lattice_reached,lattice,frechet_mean,dtw_sum_mean,"
         "dtw_per_point_mean,sea_mean,final_distance_max,learn_seconds,reproduce_seconds\n";
  nlohmann::json grids = nlohmann::json::array();
  for (const GridResult& r : results) {
    const std::string prefix = r.grid + "," + std::to_string((*r.spec.cells)[0] * (*r.spec.cells)[1]) + ",";
    for (const std::string& row : r.shapeRows) csv << prefix << row << "\n";
    const fml::EvaluationSummary& a = r.all;
    csv << prefix << ",,all," << a.demos << "," << a.reached << "," << a.latticeReached << "," << a.latticeStarts
        << "," << a.frechetMean << "," << a.dtwSumMean << "," << a.dtwPerPointMean << "," << a.seaMean << ",,"
        << a.learnSecondsMedian << "," << a.reproduceSecondsMedian << "\n";
    grids.push_back(nlohmann::json{{"grid", r.grid}, {"overall", r.overall}});
  }
  writeFileChecked(outputs.stage(out + "/resolution.csv"), csv.str());
  writeFileChecked(outputs.stage(out + "/resolution.json"), nlohmann::json{{"grids", grids}}.dump(2) + "\n");
}

}  // namespace

int runLasa(const LasaArgs& args) {
  const std::vector<fs::path> files = shapeFiles(args);
  if (args.out.empty()) throw InvalidArgument("--out DIR is required");
  const std::vector<std::string> grids = gridList(args);
  if (args.fixedTube && args.grids.empty()) throw InvalidArgument("--fixed-tube needs --grids");
  fml::ShapeEvaluationOptions protocol;
  protocol.reps = fml::checkRepetitions(args.reps, "--reps");
  ProgressLine progress(ProgressLine::wanted(args.json));
  fml::LearnOptions o = learnOptions(args);
  o.solveOptions.observer = progress.observer();

  StagedOutputs outputs;
  outputs.ensureDirectory(args.out);
  std::vector<GridResult> results;
  bool allReached = true;
  const double firstCells = static_cast<double>(parseShape(grids.front())[0]);
  for (const std::string& grid : grids) {
    if (!args.json && grids.size() > 1 && !results.empty()) std::printf("\n");
    // --fixed-tube: the aoi counts cells of the first grid, so the tube is as wide in mm at every grid.
    if (args.fixedTube) o.aoi = args.aoi * static_cast<double>(parseShape(grid)[0]) / firstCells;
    // One grid writes into --out itself; a study writes one folder per grid.
    const std::string dir = args.grids.empty() ? args.out : args.out + "/" + grid;
    results.push_back(evaluateGrid(files, grid, o, protocol, args.json, progress, outputs, dir));
    const fml::EvaluationSummary& all = results.back().all;
    allReached = allReached && all.reached == all.demos && all.latticeReached == all.latticeStarts;
  }
  if (!args.grids.empty()) writeResolution(results, outputs, args.out);
  outputs.commit();
  if (args.json) {
    if (args.grids.empty()) {
      std::cout << results.front().overall.dump() << "\n";
    } else {
      nlohmann::json study = nlohmann::json::array();
      for (const GridResult& r : results) study.push_back(r.overall);
      std::cout << nlohmann::json{{"grids", study}}.dump() << "\n";
    }
  }
  return allReached ? 0 : 1;
}

}  // namespace eikon::apps
