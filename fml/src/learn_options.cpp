#include "eikon/fml/learn_options.hpp"

#include "eikon/engine/metric_fields.hpp"
#include "eikon/error.hpp"
#include "eikon/solvers/registry.hpp"

namespace eikon::fml {

LearnOptions chooseLearnOptions(const LearnChoice& c, std::string_view prefix) {
  const std::string p(prefix);
  if (c.paper && (c.aoi || c.sat || c.metric || c.anisotropy)) {
    throw InvalidArgument(p + "paper sets " + p + "aoi, " + p + "sat and " + p +
                          "metric (isotropic, aoi 25, sat 0.1); give either it or them");
  }
  LearnOptions o = c.paper ? LearnOptions::paper() : LearnOptions{};
  if (c.aoi) o.aoi = checkAoi(*c.aoi, p + "aoi");
  if (c.sat) {
    checkSaturation(*c.sat, p + "sat");
    o.sat = *c.sat;
  }
  if (c.metric) o.metric = *c.metric;
  if (c.anisotropy) o.anisotropy = engine::checkAnisotropyRatio(*c.anisotropy, p + "anisotropy");
  return o;
}

void checkLearnSolver(const LearnOptions& options, int dims) {
  const auto& info = solvers::Registry::global().info(options.solver);
  if (options.metric != MetricKind::Anisotropic) return;
  engine::checkAnisotropyRatio(options.anisotropy, "anisotropy");
  if (!solvers::solvesMetricIn(info.traits, dims)) {
    throw InvalidArgument("an anisotropic metric needs a riemannian solver; " + solvers::metricRefusal(info, dims) +
                          " (or learn with an isotropic metric, as the paper does)");
  }
}

}  // namespace eikon::fml
