// eikon lasa --protocol ds-opt: FML on the ds-opt protocol (fml::evaluateDsOpt)
// at the paper's settings and at the given ones, beside the stored SEDS
// results (fml_io::readSedsReference). This file picks the shapes, prints and
// writes the side-by-side tables and the figures.

#include "cli_parse.hpp"
#include "commands.hpp"
#include "fml_cli.hpp"
#include "lasa_common.hpp"
#include "progress_line.hpp"
#include "staged_outputs.hpp"

#include "eikon/engine/median.hpp"
#include "eikon/error.hpp"
#include "eikon/fml/ds_opt_protocol.hpp"
#include "eikon/fml/shape_evaluation.hpp"
#include "eikon/fml_io/demonstrations_io.hpp"
#include "eikon/fml_io/seds_reference.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>

namespace eikon::apps {

namespace {

namespace fs = std::filesystem;

// One method's figures for one shape: what the tables print.
struct ShapeScores {
  std::string shape;
  double rmseTrain = 0, rmseTest = 0, edotTrain = 0, edotTest = 0, dtwdTrain = 0, dtwdTest = 0;
  std::size_t reached = 0, reproductions = 0, truncated = 0;
  double learnSeconds = 0;
  std::optional<fml::ParameterSearch> search;  // FML with --auto: what the shape's search chose
};

// A column of the comparison: FML at some settings, or the stored SEDS results.
struct Method {
  std::string name;
  fml::LearnOptions options;  // FML only
  bool fml = true;
  std::vector<ShapeScores> shapes;
  std::optional<Figure> figure;  // the current shape's (FML only)
};

// An earlier FML method that learns exactly as @p m does (the given settings are the paper's), or null.
const Method* sameSettingsBefore(const std::vector<Method>& methods, const Method& m) {
  for (const Method& other : methods) {
    if (&other == &m) return nullptr;
    const fml::LearnOptions& a = other.options;
    const fml::LearnOptions& b = m.options;
    if (other.fml && a.aoi == b.aoi && a.sat == b.sat && a.metric == b.metric &&
        (a.metric == fml::MetricKind::Isotropic || a.anisotropy == b.anisotropy) && a.firstWave == b.firstWave &&
        a.solver == b.solver && a.variant == b.variant && a.autoParameters == b.autoParameters) {
      return &other;
    }
  }
  return nullptr;
}

// evaluateDsOpt, its errors naming the shape's file (a file of too few or unusable demonstrations).
fml::DsOptEvaluation evaluateShape(const std::string& file, const fml::Experience<2>& experience,
                                   const fml::WorkspaceSpec<2>& spec, const fml::LearnOptions& o,
                                   const fml::DsOptProtocol& protocol) {
  try {
    return fml::evaluateDsOpt(experience, spec, o, protocol);
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(file + ": " + e.what());
  }
}

// The shapes of the reference, in its order; --shapes picks some of them.
std::vector<fml_io::SedsShapeStats> chosenShapes(const LasaArgs& args, std::vector<fml_io::SedsShapeStats> all,
                                                 const std::string& referencePath) {
  if (args.shapes.empty()) return all;
  std::set<std::string> wanted;
  for (const auto& s : split(args.shapes, ',')) {
    if (s.empty()) throw InvalidArgument("--shapes '" + args.shapes + "' has an empty name");
    bool known = false;
    for (const auto& r : all) known = known || r.shape == s;
    if (!known) throw InvalidArgument("--shapes names '" + s + "', which " + referencePath + " has no row for");
    wanted.insert(s);
  }
  std::vector<fml_io::SedsShapeStats> out;
  for (auto& r : all) {
    if (wanted.count(r.shape)) out.push_back(std::move(r));
  }
  return out;
}

ShapeScores scoresOf(const std::string& shape, const fml::DsOptEvaluation& e) {
  ShapeScores s{shape,
                e.train.rmse,
                e.test.rmse,
                e.train.edot,
                e.test.edot,
                e.train.dtwdMean,
                e.test.dtwdMean,
                e.train.reached + e.test.reached,
                e.train.dtwd.size() + e.test.dtwd.size(),
                e.train.truncated + e.test.truncated,
                e.learnSeconds,
                e.model.report().search};
  return s;
}

ShapeScores scoresOf(const fml_io::SedsShapeStats& r) {
  return ShapeScores{r.shape, r.rmseTrain, r.rmseTest, r.edotTrain, r.edotTest, r.dtwdTrain, r.dtwdTest, 0, 0, 0, 0,
                     std::nullopt};
}

// Means over the shapes (every shape has as many demonstrations, so these are the pooled means too).
ShapeScores overall(const Method& m) {
  ShapeScores a{"all", 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, std::nullopt};
  std::vector<double> learn;
  for (const ShapeScores& s : m.shapes) {
    a.rmseTrain += s.rmseTrain;
    a.rmseTest += s.rmseTest;
    a.edotTrain += s.edotTrain;
    a.edotTest += s.edotTest;
    a.dtwdTrain += s.dtwdTrain;
    a.dtwdTest += s.dtwdTest;
    a.reached += s.reached;
    a.reproductions += s.reproductions;
    a.truncated += s.truncated;
    learn.push_back(s.learnSeconds);
  }
  const double n = static_cast<double>(m.shapes.size());
  for (double* v : {&a.rmseTrain, &a.rmseTest, &a.edotTrain, &a.edotTest, &a.dtwdTrain, &a.dtwdTest}) *v /= n;
  a.learnSeconds = engine::median(std::move(learn));  // the learn time's median over the shapes
  return a;
}

nlohmann::json toJson(const ShapeScores& s, bool fml) {
  nlohmann::json j{{"shape", s.shape},         {"rmse_train", s.rmseTrain}, {"rmse_test", s.rmseTest},
                   {"edot_train", s.edotTrain}, {"edot_test", s.edotTest}, {"dtwd_train", s.dtwdTrain},
                   {"dtwd_test", s.dtwdTest}};
  if (fml) {
    j["reached"] = s.reached;
    j["reproductions"] = s.reproductions;
    j["truncated"] = s.truncated;
    j["learn_seconds"] = s.learnSeconds;
  }
  if (s.search) {  // the setting this shape learned with, and its held-out score
    j["aoi"] = s.search->aoi;
    j["sat"] = s.search->sat;
    j["anisotropy"] = s.search->anisotropy;
    j["cv_frechet"] = s.search->score;
  }
  return j;
}

std::string csvRow(const std::string& method, const ShapeScores& s, bool fml) {
  std::ostringstream row;
  row << method << "," << s.shape << "," << s.rmseTrain << "," << s.rmseTest << "," << s.edotTrain << ","
      << s.edotTest << "," << s.dtwdTrain << "," << s.dtwdTest << ",";
  if (fml) row << s.reached << "," << s.reproductions << "," << s.truncated << "," << s.learnSeconds;
  else row << ",,,";
  return row.str() + "\n";
}

// The side-by-side table: a row per figure, a column per method.
std::string markdownTable(const std::vector<Method>& methods, const std::string& grid) {
  std::vector<ShapeScores> all;
  for (const Method& m : methods) all.push_back(overall(m));
  std::ostringstream md;
  md << "ds-opt protocol, " << methods.front().shapes.size() << " LASA shapes, grid " << grid
     << "; means over the shapes (SEDS: the stored results, 10 repetitions each)\n\n| figure |";
  for (const Method& m : methods) md << " " << m.name << " |";
  md << "\n| --- |";
  for (std::size_t k = 0; k < methods.size(); ++k) md << " --- |";
  md << "\n";
  auto row = [&](const char* label, auto value, const char* format) {
    md << "| " << label << " |";
    for (const ShapeScores& a : all) {
      char cell[64];
      std::snprintf(cell, sizeof cell, format, value(a));
      md << " " << cell << " |";
    }
    md << "\n";
  };
  row("velocity RMSE, train [mm/s]", [](const ShapeScores& a) { return a.rmseTrain; }, "%.2f");
  row("velocity RMSE, test [mm/s]", [](const ShapeScores& a) { return a.rmseTest; }, "%.2f");
  row("e-dot, train", [](const ShapeScores& a) { return a.edotTrain; }, "%.4f");
  row("e-dot, test", [](const ShapeScores& a) { return a.edotTest; }, "%.4f");
  row("DTWD (raw sum), train [mm]", [](const ShapeScores& a) { return a.dtwdTrain; }, "%.0f");
  row("DTWD (raw sum), test [mm]", [](const ShapeScores& a) { return a.dtwdTest; }, "%.0f");
  md << "\n";
  for (std::size_t k = 0; k + 1 < methods.size(); ++k) {
    std::size_t below = 0;
    for (std::size_t s = 0; s < methods[k].shapes.size(); ++s) {
      below += methods[k].shapes[s].dtwdTest < methods.back().shapes[s].dtwdTest ? 1 : 0;
    }
    md << methods[k].name << ": " << all[k].reached << "/" << all[k].reproductions
       << " reproductions reached the goal; test DTWD below SEDS's on " << below << "/" << methods[k].shapes.size()
       << " shapes; learn " << all[k].learnSeconds * 1e3 << " ms (median)\n";
  }
  return md.str();
}

// FML at the paper's settings (isotropic, aoi 25, sat 0.1) and at the given ones, then SEDS.
std::vector<Method> methodsOf(const LasaArgs& args) {
  Method paper{"fml-paper", lasaLearnOptions(args), true, {}, {}};
  const fml::LearnOptions paperSettings = fml::LearnOptions::paper();
  paper.options.aoi = paperSettings.aoi;
  paper.options.sat = paperSettings.sat;
  paper.options.metric = paperSettings.metric;
  paper.options.autoParameters = false;  // the paper's values as they are
  return {paper, Method{"fml", lasaLearnOptions(args), true, {}, {}}, Method{"seds", {}, false, {}, {}}};
}

}  // namespace

int runLasaDsOpt(const LasaArgs& args) {
  if (args.data.empty()) throw InvalidArgument("--data DIR is required");
  if (args.out.empty()) throw InvalidArgument("--out DIR is required");
  if (!args.grids.empty()) throw InvalidArgument("--protocol ds-opt takes one --grid, not --grids");
  if (args.fixedTube) throw InvalidArgument("--fixed-tube needs --grids, which --protocol ds-opt does not take");
  if (args.lattice) throw InvalidArgument("--lattice is the fml protocol's; --protocol ds-opt reproduces from the demonstrations");
  const std::string referencePath =
      args.reference.empty() ? (fs::path(args.data) / "reference" / "seds_ds-opt_stats.csv").string() : args.reference;
  const auto reference = chosenShapes(args, fml_io::readSedsReference(referencePath), referencePath);
  for (const auto& r : reference) {
    const fs::path file = fs::path(args.data) / (r.shape + ".mat");
    if (!fs::is_regular_file(file)) {
      throw InvalidArgument(referencePath + " names shape '" + r.shape + "', but " + file.string() + " is not a file");
    }
  }
  const fml::WorkspaceSpec<2> spec = lasaGrid(args.grid, "--grid");
  fml::DsOptProtocol protocol;
  protocol.reps = fml::checkRepetitions(args.reps, "--reps");
  std::vector<Method> methods = methodsOf(args);
  ProgressLine progress(ProgressLine::wanted(args.json));

  StagedOutputs outputs;
  outputs.ensureDirectory(args.out);
  for (const Method& m : methods) {
    if (m.fml) outputs.ensureDirectory(args.out + "/" + m.name);
  }
  const std::string csvPath = outputs.stage(args.out + "/ds-opt.csv");
  const std::string jsonPath = outputs.stage(args.out + "/ds-opt.json");
  const std::string mdPath = outputs.stage(args.out + "/ds-opt.md");
  if (!args.json) {
    std::printf("%-18s %-10s %9s %9s %8s %8s %9s %9s %7s\n", "shape", "method", "rmse_trn", "rmse_tst", "edot_trn",
                "edot_tst", "dtwd_trn", "dtwd_tst", "reached");
  }
  std::size_t index = 0;
  for (const fml_io::SedsShapeStats& r : reference) {
    progress.stage("lasa ds-opt: shape " + std::to_string(++index) + "/" + std::to_string(reference.size()) + ": " +
                   r.shape);
    const std::string file = (fs::path(args.data) / (r.shape + ".mat")).string();
    const fml::Experience<2> experience = fml_io::readDemonstrations<2>(file);
    for (Method& m : methods) {
      if (!m.fml) {
        m.shapes.push_back(scoresOf(r));
      } else if (const Method* same = sameSettingsBefore(methods, m); same) {
        m.shapes.push_back(same->shapes.back());  // the same learn, the same bits: not run twice
        m.figure = same->figure;
      } else {
        fml::LearnOptions o = m.options;
        o.solveOptions.observer = progress.observer();
        const fml::DsOptEvaluation e = evaluateShape(file, experience, spec, o, protocol);
        m.shapes.push_back(scoresOf(r.shape, e));
        std::vector<std::vector<engine::WorldPoint<2>>> paths = e.train.reproductions;
        paths.insert(paths.end(), e.test.reproductions.begin(), e.test.reproductions.end());
        m.figure = fmlFigure(e.model, &e.trainDemos, paths);
      }
      if (m.fml) m.figure->save(outputs.stage(args.out + "/" + m.name + "/" + r.shape + ".png"));
      if (args.json) continue;
      const ShapeScores& s = m.shapes.back();
      std::printf("%-18s %-10s %9.2f %9.2f %8.4f %8.4f %9.0f %9.0f %3zu/%-3zu\n", r.shape.c_str(), m.name.c_str(),
                  s.rmseTrain, s.rmseTest, s.edotTrain, s.edotTest, s.dtwdTrain, s.dtwdTest, s.reached,
                  s.reproductions);
    }
  }
  std::ostringstream csv;
  csv << "method,shape,rmse_train,rmse_test,edot_train,edot_test,dtwd_train,dtwd_test,reached,reproductions,"
         "truncated,learn_seconds\n";
  nlohmann::json report{{"protocol", "ds-opt"}, {"grid", args.grid}, {"reference", referencePath},
                        {"methods", nlohmann::json::array()}};
  bool allReached = true;
  for (const Method& m : methods) {
    nlohmann::json shapes = nlohmann::json::array();
    for (const ShapeScores& s : m.shapes) {
      csv << csvRow(m.name, s, m.fml);
      shapes.push_back(toJson(s, m.fml));
    }
    const ShapeScores a = overall(m);
    csv << csvRow(m.name, a, m.fml);
    nlohmann::json j{{"name", m.name}, {"overall", toJson(a, m.fml)}, {"shapes", shapes}};
    if (m.fml) {
      j["aoi"] = m.options.aoi;
      j["sat"] = m.options.sat;
      j["metric"] = std::string(fml::toString(m.options.metric));
      if (m.options.metric == fml::MetricKind::Anisotropic) j["anisotropy"] = m.options.anisotropy;
      if (m.options.autoParameters) j["auto"] = true;  // aoi, sat above are where each shape's search started
      allReached = allReached && a.reached == a.reproductions;
    }
    report["methods"].push_back(j);
  }
  const std::string table = markdownTable(methods, args.grid);
  writeFileChecked(csvPath, csv.str());
  writeFileChecked(jsonPath, report.dump(2) + "\n");
  writeFileChecked(mdPath, table);
  outputs.commit();
  if (args.json) std::cout << report.dump() << "\n";
  else std::printf("\n%s", table.c_str());
  return allReached ? 0 : 1;
}

}  // namespace eikon::apps
