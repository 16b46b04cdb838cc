#include "eikon/fml/velocity_map.hpp"

#include "eikon/engine/ranges.hpp"
#include "eikon/error.hpp"

#include <string>

namespace eikon::fml {

FirstWave parseFirstWave(std::string_view name, std::string_view what) {
  if (name == "solver") return FirstWave::Solver;
  if (name == "exact") return FirstWave::Exact;
  throw InvalidArgument(std::string(what) + " must be 'solver' or 'exact', got '" + std::string(name) + "'");
}

double checkAoi(double aoi, std::string_view what) { return engine::requireInRange(aoi, 0.0, maxAoi, what); }

double checkObstacleDistance(double distance, std::string_view what) {
  if (!(distance > 0.0 && distance <= engine::maxCoordinate)) {
    throw InvalidArgument(std::string(what) + " is " + engine::exactString(distance) + "; it must lie in (0, " +
                          engine::exactString(engine::maxCoordinate) + "]");
  }
  return distance;
}

void checkSaturation(double sat, std::string_view what) {
  if (!(sat >= minSaturation && sat < 1.0)) {
    throw InvalidArgument(std::string(what) + " is " + engine::exactString(sat) + "; it must lie in [" +
                          engine::exactString(minSaturation) + ", 1)");
  }
}

}  // namespace eikon::fml
