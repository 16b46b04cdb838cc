// eikon lasa: FML on every shape of a LASA handwriting folder, with the
// trajectory metrics used in the literature (the protocol is
// fml::evaluateShape; this file finds the files, prints and writes tables).

#include "progress_line.hpp"
#include "cli_parse.hpp"
#include "commands.hpp"
#include "fml_cli.hpp"
#include "lasa_common.hpp"
#include "staged_outputs.hpp"

#include "eikon/error.hpp"
#include "eikon/fml/shape_evaluation.hpp"
#include "eikon/engine/metric_fields.hpp"
#include "eikon/fml/velocity_map.hpp"
#include "eikon/fml/workspace.hpp"
#include "eikon/fml_io/demonstrations_io.hpp"
#include "eikon/fml_io/report_json.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <iostream>
#include <optional>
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

// One grid of a run: where its files go (staged before any work, so that a
// target that cannot be written fails first) and what it pooled.
struct GridRun {
  std::string grid;
  fml::WorkspaceSpec<2> spec;
  std::string dir, summaryPath;
  fml::EvaluationSummary all;
  nlohmann::json overall;
  std::vector<std::string> shapeRows;  // cell_mm,aoi_cells,aoi_mm,shape,... for resolution.csv
};

// The cells' smallest side on @p spec for @p experience: the unit of aoi.
double tubeUnit(const fml::Experience<2>& experience, const fml::WorkspaceSpec<2>& spec) {
  const auto h = fml::makeWorkspace<2>(experience.bounds(), spec).spacing();
  return std::min(h[0], h[1]);
}

// Every shape on one grid: its figures and tables under run.dir, staged. With
// @p tubeFrom (--fixed-tube) each shape's aoi is scaled so that its tube is
// as wide in the data's units as aoi cells are on that grid.
void evaluateGrid(const std::vector<fs::path>& files, GridRun& run, const fml::LearnOptions& o,
                  const std::optional<fml::WorkspaceSpec<2>>& tubeFrom, const fml::ShapeEvaluationOptions& protocol,
                  bool json, ProgressLine& progress, StagedOutputs& outputs) {
  nlohmann::json shapesJson = nlohmann::json::array();
  std::ostringstream summary;
  summary << "shape,demos,reached,lattice_reached,lattice,frechet_mean,dtw_sum_mean,dtw_per_point_mean,sea_mean,"
             "final_distance_max,learn_seconds,reproduce_seconds,aoi,sat,anisotropy,cv_frechet\n";
  fml::EvaluationTotals totals;
  double cvSum = 0;  // the searches' held-out scores (--auto)
  if (!json) {
    std::printf("%-18s %7s %8s %9s %10s %9s %9s %10s %11s\n", ("grid " + run.grid).c_str(), "reached", "lattice",
                "frechet", "dtw/point", "dtw_sum", "sea", "learn_ms", "repro_ms");
  }
  std::size_t index = 0;
  for (const fs::path& file : files) {
    const std::string name = file.stem().string();
    progress.stage("lasa: " + run.grid + ": shape " + std::to_string(++index) + "/" + std::to_string(files.size()) +
                   ": " + name);
    const fml::Experience<2> experience = fml_io::readDemonstrations<2>(file.string());
    fml::LearnOptions shapeOptions = o;
    const double unit = tubeUnit(experience, run.spec);
    if (tubeFrom) {
      shapeOptions.aoi = fml::checkAoi(o.aoi * tubeUnit(experience, *tubeFrom) / unit, "--aoi scaled by --fixed-tube");
    }
    const fml::ShapeEvaluation e = fml::evaluateShape(experience, run.spec, shapeOptions, protocol);
    std::vector<std::vector<engine::WorldPoint<2>>> paths;
    for (const fml::DemoScore& s : e.demos) paths.push_back(s.path);
    fmlFigure(e.model, &experience, paths).save(outputs.stage(run.dir + "/" + name + ".png"));
    nlohmann::json j = nlohmann::json::parse(fml_io::shapeEvaluationJson(name, e));
    writeFileChecked(outputs.stage(run.dir + "/" + name + ".csv"), demoRowsCsv(e));
    writeFileChecked(outputs.stage(run.dir + "/" + name + ".json"), j.dump(2) + "\n");
    j.erase("demonstrations");
    shapesJson.push_back(j);
    std::ostringstream row;
    row << "," << e.demos.size() << "," << e.reached << "," << e.latticeReached << "," << e.latticeStarts << ","
        << e.frechetMean << "," << e.dtwSumMean << "," << e.dtwPerPointMean << "," << e.seaMean << ","
        << e.finalDistanceMax << "," << e.learnSeconds << "," << e.reproduceSeconds;
    const auto& chosen = e.model.options();
    const auto& search = e.model.report().search;
    summary << name << row.str() << "," << engine::exactString(chosen.aoi) << "," << engine::exactString(chosen.sat) << ","
            << (chosen.metric == fml::MetricKind::Anisotropic ? engine::exactString(chosen.anisotropy) : "") << ","
            << (search ? engine::exactString(search->score) : "") << "\n";
    if (search) cvSum += search->score;
    std::ostringstream sized;  // the cell's and the tube's size in the data's units (mm for LASA)
    sized << unit << "," << engine::exactString(chosen.aoi) << "," << chosen.aoi * unit << "," << name << row.str();
    run.shapeRows.push_back(sized.str());
    totals.add(e);
    if (!json) {
      std::printf("%-18s %3zu/%-3zu %3zu/%-4zu %9.3f %10.3f %9.1f %9.1f %10.2f %11.3f\n", name.c_str(), e.reached,
                  e.demos.size(), e.latticeReached, e.latticeStarts, e.frechetMean, e.dtwPerPointMean, e.dtwSumMean,
                  e.seaMean, e.learnSeconds * 1e3, e.reproduceSeconds * 1e3);
    }
  }
  run.all = totals.summary();
  run.overall = nlohmann::json::parse(fml_io::evaluationSummaryJson(run.all, run.spec, o, protocol));
  if (tubeFrom) run.overall["fixed_tube"] = true;  // aoi counts cells of the first grid
  if (o.autoParameters) {
    run.overall["auto"] = true;  // aoi, sat (and anisotropy) are each shape's own, the start values above
    run.overall["cv_frechet_mean"] = files.empty() ? 0.0 : cvSum / static_cast<double>(files.size());
  }
  writeFileChecked(outputs.stage(run.dir + "/summary.json"),
                   nlohmann::json{{"overall", run.overall}, {"shapes", shapesJson}}.dump(2) + "\n");
  writeFileChecked(run.summaryPath, summary.str());
  if (!json) {
    const fml::EvaluationSummary& all = run.all;
    std::printf("\nall: %zu/%zu reproductions and %zu/%zu lattice starts reached the goal; mean Frechet %.3f mm, "
                "DTW %.3f mm/point; learn %.2f ms, reproduce %.3f ms (medians)\n",
                all.reached, all.demos, all.latticeReached, all.latticeStarts, all.frechetMean, all.dtwPerPointMean,
                all.learnSecondsMedian * 1e3, all.reproduceSecondsMedian * 1e3);
  }
}

// The runs: --grid alone, or each grid of --grids (none twice, at most maxLasaGrids).
std::vector<GridRun> gridRuns(const LasaArgs& args) {
  std::vector<GridRun> runs;
  if (args.grids.empty()) {
    runs.push_back(GridRun{args.grid, lasaGrid(args.grid, "--grid"), args.out, {}, {}, {}, {}});
    return runs;
  }
  for (const auto& g : split(args.grids, ',')) {
    if (g.empty()) throw InvalidArgument("--grids '" + args.grids + "' has an empty grid");
    GridRun run{g, lasaGrid(g, "--grids"), args.out + "/" + g, {}, {}, {}, {}};
    for (const GridRun& r : runs) {
      if (*r.spec.cells != *run.spec.cells) continue;
      throw InvalidArgument(r.grid == g ? "--grids names '" + g + "' twice"
                                        : "--grids names '" + r.grid + "' and '" + g + "', the same grid");
    }
    runs.push_back(std::move(run));
    if (runs.size() > maxLasaGrids) {
      throw InvalidArgument("--grids lists more than " + std::to_string(maxLasaGrids) + " grids");
    }
  }
  return runs;
}

// The resolution study's tables: a row per grid and shape, and one per grid over all shapes.
std::string resolutionCsv(const std::vector<GridRun>& runs) {
  std::ostringstream csv;
  csv << "grid,cells,cell_mm,aoi_cells,aoi_mm,shape,demos,reached,lattice_reached,lattice,frechet_mean,dtw_sum_mean,"
         "dtw_per_point_mean,sea_mean,final_distance_max,learn_seconds,reproduce_seconds\n";
  for (const GridRun& r : runs) {
    const std::string prefix = r.grid + "," + std::to_string((*r.spec.cells)[0] * (*r.spec.cells)[1]) + ",";
    for (const std::string& row : r.shapeRows) csv << prefix << row << "\n";
    const fml::EvaluationSummary& a = r.all;
    csv << prefix << ",,,all," << a.demos << "," << a.reached << "," << a.latticeReached << "," << a.latticeStarts
        << "," << a.frechetMean << "," << a.dtwSumMean << "," << a.dtwPerPointMean << "," << a.seaMean << ",,"
        << a.learnSecondsMedian << "," << a.reproduceSecondsMedian << "\n";
  }
  return csv.str();
}

}  // namespace

fml::LearnOptions lasaLearnOptions(const LasaArgs& args) {
  fml::LearnOptions o = chosenLearnOptions(args.choice);
  o.solver = args.solver;
  o.firstWave = fml::parseFirstWave(args.firstWave, "--first-wave");
  if (o.autoParameters && args.fixedTube) {
    throw InvalidArgument("--fixed-tube sets each grid's aoi, --auto chooses it: give one of them");
  }
  return o;
}

fml::WorkspaceSpec<2> lasaGrid(const std::string& grid, std::string_view what) {
  const auto shape = parseShape(grid, what);
  if (shape.size() != 2) throw InvalidArgument(std::string(what) + " must be 2-D for LASA, got '" + grid + "'");
  if (shape[0] < 2 || shape[1] < 2) {
    throw InvalidArgument(std::string(what) + " '" + grid + "' has an axis below 2 cells");
  }
  fml::WorkspaceSpec<2> spec;
  spec.cells = engine::Coord<2>{shape[0], shape[1]};
  return spec;
}

int runLasa(const LasaArgs& args) {
  if (args.protocol == "ds-opt") return runLasaDsOpt(args);
  if (args.protocol != "fml") {
    throw InvalidArgument("--protocol must be 'fml' or 'ds-opt', got '" + args.protocol + "'");
  }
  if (!args.reference.empty()) throw InvalidArgument("--reference needs --protocol ds-opt");
  const std::vector<fs::path> files = shapeFiles(args);
  if (args.out.empty()) throw InvalidArgument("--out DIR is required");
  if (args.fixedTube && args.grids.empty()) throw InvalidArgument("--fixed-tube needs --grids");
  std::vector<GridRun> runs = gridRuns(args);
  fml::ShapeEvaluationOptions protocol;
  protocol.reps = fml::checkRepetitions(args.reps, "--reps");
  if (args.lattice) protocol.lattice = fml::checkLattice(*args.lattice, "--lattice");
  ProgressLine progress(ProgressLine::wanted(args.json));
  fml::LearnOptions o = lasaLearnOptions(args);
  o.solveOptions.observer = progress.observer();
  std::optional<fml::WorkspaceSpec<2>> tubeFrom;
  if (args.fixedTube) tubeFrom = runs.front().spec;

  StagedOutputs outputs;
  outputs.ensureDirectory(args.out);
  for (GridRun& run : runs) {
    outputs.ensureDirectory(run.dir);
    run.summaryPath = outputs.stage(run.dir + "/summary.csv");
  }
  const bool study = !args.grids.empty();
  const std::string csvPath = study ? outputs.stage(args.out + "/resolution.csv") : "";
  const std::string jsonPath = study ? outputs.stage(args.out + "/resolution.json") : "";
  bool allReached = true;
  nlohmann::json grids = nlohmann::json::array();
  for (GridRun& run : runs) {
    if (!args.json && &run != &runs.front()) std::printf("\n");
    evaluateGrid(files, run, o, tubeFrom, protocol, args.json, progress, outputs);
    allReached = allReached && run.all.reached == run.all.demos && run.all.latticeReached == run.all.latticeStarts;
    grids.push_back(run.overall);
  }
  if (study) {
    writeFileChecked(csvPath, resolutionCsv(runs));
    writeFileChecked(jsonPath, nlohmann::json{{"grids", grids}}.dump(2) + "\n");
  }
  outputs.commit();
  if (args.json) std::cout << (study ? nlohmann::json{{"grids", grids}} : grids.front()).dump() << "\n";
  return allReached ? 0 : 1;
}

}  // namespace eikon::apps
