#include "eikon/fml_io/report_json.hpp"

#include "eikon/solvers/solve_report.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

namespace eikon::fml_io {

namespace {

nlohmann::json scoreJson(double score) { return std::isfinite(score) ? nlohmann::json(score) : nlohmann::json(); }

}  // namespace

std::string parameterSearchJson(const fml::ParameterSearch& s) {
  nlohmann::json tried = nlohmann::json::array();
  for (const fml::SearchCandidate& c : s.tried) {
    tried.push_back({{"aoi", c.aoi}, {"sat", c.sat}, {"anisotropy", c.anisotropy}, {"score", scoreJson(c.score)},
                     {"reached", c.reached}, {"failure", c.failure}});
  }
  const nlohmann::json j = {{"aoi", s.aoi},
                            {"sat", s.sat},
                            {"anisotropy", s.anisotropy},
                            {"score", scoreJson(s.score)},
                            {"start_score", scoreJson(s.startScore)},
                            {"folds", s.folds},
                            {"learns", s.learns},
                            {"seconds", s.seconds},
                            {"fold_seconds", s.foldSeconds},
                            {"stop", std::string(fml::toString(s.stop))},
                            {"tried", tried}};
  return j.dump();
}

template <int N, class GridT>
std::string learnReportJson(const fml::FmlModel<N, GridT>& model) {
  const auto& g = model.geometry();
  const auto& r = model.report();
  nlohmann::json j = {{"dims", N},
                      {"grid", std::vector<std::int64_t>(g.shape().begin(), g.shape().end())},
                      {"cells", r.cells},
                      {"tube_cells", r.tubeCells},
                      {"seconds", r.seconds},
                      {"rasterise_seconds", r.rasteriseSeconds},
                      {"dilate_seconds", r.dilateSeconds},
                      {"first_wave_seconds", r.firstWaveSeconds},
                      {"direction_seconds", r.directionSeconds},
                      {"metric", std::string(fml::toString(model.options().metric))},
                      {"second_wave_seconds", r.secondWaveSeconds},
                      {"goal", std::vector<double>(model.goal().data(), model.goal().data() + N)},
                      {"solver", model.options().solver},
                      {"second_wave_solver", r.secondWave.solver},
                      {"second_wave_iterations", r.secondWave.iterations},
                      {"second_wave_updates", r.secondWave.updates},
                      {"status", solvers::toString(r.secondWave.status)},
                      {"tiled", !engine::isDenseGrid<GridT>},
                      {"aoi", model.options().aoi},
                      {"sat", model.options().sat}};
  if (model.options().metric == fml::MetricKind::Anisotropic) j["anisotropy"] = model.options().anisotropy;
  if (r.search) {
    j["auto"] = nlohmann::json::parse(parameterSearchJson(*r.search));
    j["search_seconds"] = r.searchSeconds;
  }
  if constexpr (!engine::isDenseGrid<GridT>) {
    j["f_allocated_tiles"] = model.velocity().allocatedTiles();
    j["t_allocated_tiles"] = model.arrival().allocatedTiles();
    j["total_tiles"] = model.velocity().tileCount();
  }
  return j.dump();
}

std::string shapeEvaluationJson(const std::string& name, const fml::ShapeEvaluation& e) {
  const auto& shape = e.model.geometry().shape();
  nlohmann::json demos = nlohmann::json::array();
  for (std::size_t d = 0; d < e.demos.size(); ++d) {
    const fml::DemoScore& s = e.demos[d];
    demos.push_back({{"demo", d}, {"reached", s.reached}, {"frechet", s.frechet}, {"dtw_sum", s.dtw.sum},
                     {"dtw_per_point", s.dtw.perPoint}, {"sea", s.sea}, {"final_distance", s.finalDistance},
                     {"length", s.length}, {"steps", s.steps}, {"reproduce_seconds", s.reproduceSeconds}});
  }
  nlohmann::json j = {{"shape", name},
                            {"demos", e.demos.size()},
                            {"reached", e.reached},
                            {"lattice", e.latticeStarts},
                            {"lattice_reached", e.latticeReached},
                            {"frechet_mean", e.frechetMean},
                            {"dtw_sum_mean", e.dtwSumMean},
                            {"dtw_per_point_mean", e.dtwPerPointMean},
                            {"sea_mean", e.seaMean},
                            {"final_distance_max", e.finalDistanceMax},
                            {"learn_seconds", e.learnSeconds},
                            {"reproduce_seconds", e.reproduceSeconds},
                            {"grid", std::vector<std::int64_t>(shape.begin(), shape.end())},
                            {"demonstrations", demos}};
  const auto& o = e.model.options();
  j["aoi"] = o.aoi;
  j["sat"] = o.sat;
  if (o.metric == fml::MetricKind::Anisotropic) j["anisotropy"] = o.anisotropy;
  if (e.model.report().search) j["auto"] = nlohmann::json::parse(parameterSearchJson(*e.model.report().search));
  return j.dump();
}

std::string evaluationSummaryJson(const fml::EvaluationSummary& all, const fml::WorkspaceSpec<2>& spec,
                                  const fml::LearnOptions& o, const fml::ShapeEvaluationOptions& protocol) {
  const nlohmann::json grid = spec.cells ? nlohmann::json(std::vector<std::int64_t>(spec.cells->begin(), spec.cells->end()))
                                         : nlohmann::json();
  nlohmann::json j = {{"shapes", all.shapes},
                            {"demos", all.demos},
                            {"reached", all.reached},
                            {"lattice", all.latticeStarts},
                            {"lattice_reached", all.latticeReached},
                            {"frechet_mean", all.frechetMean},
                            {"dtw_sum_mean", all.dtwSumMean},
                            {"dtw_per_point_mean", all.dtwPerPointMean},
                            {"sea_mean", all.seaMean},
                            {"learn_seconds_mean", all.learnSecondsMean},
                            {"learn_seconds_median", all.learnSecondsMedian},
                            {"reproduce_seconds_mean", all.reproduceSecondsMean},
                            {"reproduce_seconds_median", all.reproduceSecondsMedian},
                            {"grid", grid},
                            {"aoi", o.aoi},
                            {"sat", o.sat},
                            {"solver", o.solver},
                            {"first_wave", std::string(fml::toString(o.firstWave))},
                            {"metric", std::string(fml::toString(o.metric))},
                            {"resampled_points", protocol.resampled}};
  if (o.metric == fml::MetricKind::Anisotropic) j["anisotropy"] = o.anisotropy;
  return j.dump();
}

#define EIKON_FML_IO_REPORT_JSON(N)                                                                      \
  template std::string learnReportJson<N, engine::DenseGrid<double, N>>(                                 \
      const fml::FmlModel<N, engine::DenseGrid<double, N>>&);                                            \
  template std::string learnReportJson<N, engine::TiledGrid<double, N>>(                                 \
      const fml::FmlModel<N, engine::TiledGrid<double, N>>&);
EIKON_FML_IO_REPORT_JSON(2)
EIKON_FML_IO_REPORT_JSON(3)
EIKON_FML_IO_REPORT_JSON(4)
#undef EIKON_FML_IO_REPORT_JSON

}  // namespace eikon::fml_io
