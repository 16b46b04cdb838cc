// eikon plan: an FM² path through a PNG map.

#include "commands.hpp"
#include "fml_cli.hpp"
#include "png_image.hpp"
#include "staged_outputs.hpp"

#include "eikon/error.hpp"
#include "eikon/fml/fm2.hpp"
#include "eikon/fml_io/demonstrations_io.hpp"
#include "eikon/fml_io/npy_io.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>

namespace eikon::apps {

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

}  // namespace eikon::apps
