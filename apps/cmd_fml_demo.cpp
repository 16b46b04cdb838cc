// eikon demo (the FML part): learn from generated demonstrations, add an
// obstacle without relearning, draw both.

#include "commands.hpp"
#include "fml_cli.hpp"
#include "staged_outputs.hpp"

#include "eikon/engine/stopwatch.hpp"
#include "eikon/fml/synthetic.hpp"
#include "eikon/fml/workspace.hpp"

#include <cstdio>

namespace eikon::apps {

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
  std::printf("eikon demo: Fast Marching Learning from 5 generated demonstrations on a 250x185 grid (%s, aoi %g, sat %g)\n\n",
              std::string(fml::toString(o.metric)).c_str(), o.aoi, o.sat);
  std::printf("  learn            %.2f ms (rasterise, dilate, both waves; solver %s)\n", learnSeconds * 1e3, o.solver.c_str());
  std::printf("  reproduce        %.3f ms per start\n", reproduceSeconds * 1e3);
  std::printf("  obstacle added   T updated in %.2f ms without the demonstrations\n",
              (model.report().obstacleSeconds + model.report().secondWaveSeconds) * 1e3);
  std::printf("  reached the goal %zu of %zu reproductions\n\n", reached, total);
  std::printf("wrote %s/fml.png and %s/fml_obstacle.png\n", outDir.c_str(), outDir.c_str());
  return reached == total ? 0 : 1;
}

}  // namespace eikon::apps
