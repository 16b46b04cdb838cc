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
  o.aoi = args.aoi;
  o.sat = args.sat;
  o.solver = args.solver;
  o.firstWave = fml::parseFirstWave(args.firstWave, "--first-wave");
  return o;
}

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

}  // namespace

int runLasa(const LasaArgs& args) {
  const std::vector<fs::path> files = shapeFiles(args);
  if (args.out.empty()) throw InvalidArgument("--out DIR is required");
  fml::ShapeEvaluationOptions protocol;
  protocol.reps = fml::checkRepetitions(args.reps, "--reps");
  const auto shape = parseShape(args.grid);
  if (shape.size() != 2) throw InvalidArgument("--grid must be 2-D for LASA, got " + args.grid);
  fml::WorkspaceSpec<2> spec;
  spec.cells = engine::Coord<2>{shape[0], shape[1]};
  ProgressLine progress(ProgressLine::wanted(args.json));
  fml::LearnOptions o = learnOptions(args);
  o.solveOptions.observer = progress.observer();

  StagedOutputs outputs;
  outputs.ensureDirectory(args.out);
  const std::string summaryPath = outputs.stage(args.out + "/summary.csv");
  nlohmann::json shapesJson = nlohmann::json::array();
  std::ostringstream summary;
  summary << "shape,demos,reached,lattice_reached,lattice,frechet_mean,dtw_sum_mean,dtw_per_point_mean,sea_mean,"
             "final_distance_max,learn_seconds,reproduce_seconds\n";
  fml::EvaluationTotals totals;
  if (!args.json) {
    std::printf("%-18s %7s %8s %9s %10s %9s %9s %10s %11s\n", "shape", "reached", "lattice", "frechet", "dtw/point",
                "dtw_sum", "sea", "learn_ms", "repro_ms");
  }
  std::size_t index = 0;
  for (const fs::path& file : files) {
    const std::string name = file.stem().string();
    progress.stage("lasa: shape " + std::to_string(++index) + "/" + std::to_string(files.size()) + ": " + name);
    const fml::Experience<2> experience = fml_io::readDemonstrations<2>(file.string());
    const fml::ShapeEvaluation e = fml::evaluateShape(experience, spec, o, protocol);
    std::vector<std::vector<engine::WorldPoint<2>>> paths;
    for (const fml::DemoScore& s : e.demos) paths.push_back(s.path);
    fmlFigure(e.model, &experience, paths).save(outputs.stage(args.out + "/" + name + ".png"));
    nlohmann::json j = nlohmann::json::parse(fml_io::shapeEvaluationJson(name, e));
    writeFileChecked(outputs.stage(args.out + "/" + name + ".csv"), demoRowsCsv(e));
    writeFileChecked(outputs.stage(args.out + "/" + name + ".json"), j.dump(2) + "\n");
    j.erase("demonstrations");
    shapesJson.push_back(j);
    summary << name << "," << e.demos.size() << "," << e.reached << "," << e.latticeReached << "," << e.latticeStarts
            << "," << e.frechetMean << "," << e.dtwSumMean << "," << e.dtwPerPointMean << "," << e.seaMean << ","
            << e.finalDistanceMax << "," << e.learnSeconds << "," << e.reproduceSeconds << "\n";
    totals.add(e);
    if (!args.json) {
      std::printf("%-18s %3zu/%-3zu %3zu/%-4zu %9.3f %10.3f %9.1f %9.1f %10.2f %11.3f\n", name.c_str(), e.reached,
                  e.demos.size(), e.latticeReached, e.latticeStarts, e.frechetMean, e.dtwPerPointMean, e.dtwSumMean,
                  e.seaMean, e.learnSeconds * 1e3, e.reproduceSeconds * 1e3);
    }
  }
  const fml::EvaluationSummary all = totals.summary();
  const nlohmann::json overall = nlohmann::json::parse(fml_io::evaluationSummaryJson(all, spec, o, protocol));
  writeFileChecked(outputs.stage(args.out + "/summary.json"),
                   nlohmann::json{{"overall", overall}, {"shapes", shapesJson}}.dump(2) + "\n");
  writeFileChecked(summaryPath, summary.str());
  outputs.commit();
  if (args.json) {
    std::cout << overall.dump() << "\n";
  } else {
    std::printf("\nall: %zu/%zu reproductions and %zu/%zu lattice starts reached the goal; mean Frechet %.3f mm, "
                "DTW %.3f mm/point; learn %.2f ms, reproduce %.3f ms (medians)\n",
                all.reached, all.demos, all.latticeReached, all.latticeStarts, all.frechetMean, all.dtwPerPointMean,
                all.learnSecondsMedian * 1e3, all.reproduceSecondsMedian * 1e3);
  }
  return all.reached == all.demos && all.latticeReached == all.latticeStarts ? 0 : 1;
}

}  // namespace eikon::apps
