#include "eikon/scenarios/scenario.hpp"

#include "eikon/engine/speed_fields.hpp"
#include "eikon/error.hpp"

#include <algorithm>
#include <charconv>
#include <random>

namespace eikon::scenarios {

namespace {

// "barriers:K" -> ("barriers", K); other names have no argument.
std::pair<std::string_view, long> splitName(std::string_view name) {
  const auto colon = name.find(':');
  if (colon == std::string_view::npos) return {name, -1};
  long k = -1;
  const auto arg = name.substr(colon + 1);
  const auto [end, ec] = std::from_chars(arg.data(), arg.data() + arg.size(), k);
  if (ec != std::errc{} || end != arg.data() + arg.size() || k < 0 || k > 9) {
    throw InvalidArgument("scenario '" + std::string(name) + "': the number of barriers must be 0 to 9");
  }
  return {name.substr(0, colon), k};
}

template <int N>
engine::Coord<N> centre(std::int64_t size) {
  engine::Coord<N> c;
  c.fill(size / 2);
  return c;
}

}  // namespace

const std::vector<ScenarioInfo>& scenarioCatalogue() {
  static const std::vector<ScenarioInfo> catalogue = {
      {"empty", "unit speed, one central source", {2, 3, 4}, true},
      {"checker", "checkerboard speed 1:10, tiles of n/16 cells, central source", {2, 3, 4}, false},
      {"checker100", "checkerboard speed 1:100, tiles of n/16 cells, central source", {2, 3, 4}, false},
      {"random", "speed uniform in [1, 10] per cell (seed 1), central source", {2, 3, 4}, false},
      {"sine", "F = 1 + 0.5 prod sin(2 pi c_a / n), central source", {2, 3, 4}, false},
      {"barriers", "5 one-cell walls with gaps at alternating ends (barriers:K for K = 0..9), source before the first",
       {2, 3, 4}, false},
      {"maze", "a perfect maze of corridors n/32 cells wide (an occupancy map), source in a corner room", {2}, false},
      {"multi", "unit speed, 8 sources at fixed pseudo-random cells", {2, 3, 4}, true},
  };
  return catalogue;
}

const ScenarioInfo& scenarioInfo(std::string_view name) {
  const auto base = splitName(name).first;
  for (const auto& s : scenarioCatalogue()) {
    if (s.name == base) return s;
  }
  std::string known;
  for (const auto& s : scenarioCatalogue()) known += (known.empty() ? "" : ", ") + s.name;
  throw InvalidArgument("unknown scenario '" + std::string(name) + "'; known scenarios: " + known);
}

template <int N>
ScenarioInstance<N> makeScenario(std::string_view name, std::int64_t size) {
  const ScenarioInfo& info = scenarioInfo(name);
  if (std::find(info.dims.begin(), info.dims.end(), N) == info.dims.end()) {
    throw InvalidArgument("scenario '" + info.name + "' is not defined in " + std::to_string(N) + "-D");
  }
  if (size < 16) throw InvalidArgument("scenario sizes start at 16 cells a side, not " + std::to_string(size));
  engine::Coord<N> shape;
  shape.fill(size);
  ScenarioInstance<N> s{engine::DenseGrid<double, N>(engine::GridGeometry<N>(shape), 1.0), {}, std::nullopt};
  const std::string_view base = splitName(name).first;
  if (base == "empty") {
    s.sources.push_back(centre<N>(size));
    s.uniformSpeed = 1.0;
  } else if (base == "checker" || base == "checker100") {
    engine::fillChecker<N>(s.speed, std::max<std::int64_t>(1, size / 16), 1.0, base == "checker" ? 10.0 : 100.0);
    s.sources.push_back(centre<N>(size));
  } else if (base == "random") {
    engine::fillRandom<N>(s.speed, 1.0, 10.0, 1);
    s.sources.push_back(centre<N>(size));
  } else if (base == "sine") {
    engine::fillSine<N>(s.speed);
    s.sources.push_back(centre<N>(size));
  } else if (base == "barriers") {
    const long k = splitName(name).second;
    const std::int64_t walls = k < 0 ? 5 : k;
    engine::addWalls<N>(s.speed, walls);
    engine::Coord<N> src = centre<N>(size);
    src[1] = std::max<std::int64_t>(0, size / (2 * (walls + 1)));
    s.sources.push_back(src);
  } else if (base == "maze") {
    if constexpr (N == 2) {
      const std::int64_t corridor = std::max<std::int64_t>(1, size / 32);
      engine::fillMaze(s.speed, corridor, 1);
      s.sources.push_back({corridor / 2, corridor / 2});
    }
  } else if (base == "multi") {
    std::mt19937_64 rng(2);
    for (int k = 0; k < 8; ++k) {
      engine::Coord<N> c;
      for (int a = 0; a < N; ++a) c[a] = static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(size));
      s.sources.push_back(c);
    }
    s.uniformSpeed = 1.0;
  }
  return s;
}

template ScenarioInstance<2> makeScenario<2>(std::string_view, std::int64_t);
template ScenarioInstance<3> makeScenario<3>(std::string_view, std::int64_t);
template ScenarioInstance<4> makeScenario<4>(std::string_view, std::int64_t);

}  // namespace eikon::scenarios
