#include "speed_spec.hpp"

#include "cli_parse.hpp"

#include "eikon/fml_io/npy_io.hpp"
#include "eikon/engine/speed_fields.hpp"
#include "eikon/error.hpp"

#include <cmath>

namespace eikon::apps {

namespace {

bool endsWith(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Built with append: GCC 12 warns falsely (-Wrestrict, bug 105329) on some
// literal + std::string chains.
[[noreturn]] void badSpec(const std::string& spec, std::string_view problem) {
  std::string message = "--speed '";
  message.append(spec).append("' ").append(problem);
  throw InvalidArgument(message);
}

void expectFields(const std::vector<std::string>& f, std::size_t n, const std::string& spec, const char* form) {
  if (f.size() != n) badSpec(spec, std::string("must be of the form ") + form);
}

}  // namespace

template <int N>
SpeedField<N> makeSpeed(const std::string& spec, const engine::GridGeometry<N>& geometry) {
  const auto f = split(spec, ':');
  const std::string& kind = f[0];
  if (kind == "uniform") {
    if (f.size() > 2) badSpec(spec, "must be of the form uniform[:F]");
    const double v = f.size() == 2 ? parseDouble(f[1], "--speed uniform") : 1.0;
    return {engine::DenseGrid<double, N>(geometry, v), v};
  }
  if (kind == "checker") {
    expectFields(f, 4, spec, "checker:PERIOD:LOW:HIGH");
    const std::int64_t period = parseInt(f[1], "--speed checker period");
    if (period < 1) badSpec(spec, "has a period below 1; the period must be at least 1 cell");
    SpeedField<N> s{engine::DenseGrid<double, N>(geometry), std::nullopt};
    engine::fillChecker<N>(s.grid, period, parseDouble(f[2], "--speed checker low"),
                               parseDouble(f[3], "--speed checker high"));
    return s;
  }
  if (kind == "random") {
    expectFields(f, 4, spec, "random:LOW:HIGH:SEED");
    const double lo = parseDouble(f[1], "--speed random low");
    const double hi = parseDouble(f[2], "--speed random high");
    const std::int64_t seed = parseInt(f[3], "--speed random seed");
    if (!(std::isfinite(lo) && std::isfinite(hi))) badSpec(spec, "needs finite LOW and HIGH");
    if (!(lo <= hi)) badSpec(spec, "has LOW above HIGH; LOW must not exceed HIGH");
    SpeedField<N> s{engine::DenseGrid<double, N>(geometry), std::nullopt};
    engine::fillRandom<N>(s.grid, lo, hi, static_cast<std::uint64_t>(seed));
    return s;
  }
  if (kind == "sine") {
    expectFields(f, 1, spec, "sine");
    SpeedField<N> s{engine::DenseGrid<double, N>(geometry), std::nullopt};
    engine::fillSine<N>(s.grid);
    return s;
  }
  if (kind == "walls") {
    expectFields(f, 2, spec, "walls:K");
    const std::int64_t walls = parseInt(f[1], "--speed walls count");
    SpeedField<N> s{engine::DenseGrid<double, N>(geometry, 1.0), std::nullopt};
    try {
      engine::addWalls<N>(s.grid, walls);
    } catch (const InvalidArgument& e) {
      badSpec(spec, e.what());
    }
    if (walls == 0) s.uniform = 1.0;
    return s;
  }
  if (kind == "maze") {
    expectFields(f, 3, spec, "maze:CORRIDOR:SEED");
    if constexpr (N != 2) {
      badSpec(spec, "is 2-D only");
    } else {
      SpeedField<N> s{engine::DenseGrid<double, N>(geometry), std::nullopt};
      try {
        engine::fillMaze(s.grid, parseInt(f[1], "--speed maze corridor"),
                             static_cast<std::uint64_t>(parseInt(f[2], "--speed maze seed")));
      } catch (const InvalidArgument& e) {
        badSpec(spec, e.what());
      }
      return s;
    }
  }
  if (endsWith(spec, ".npy")) {
    const std::vector<std::int64_t> shape(geometry.shape().begin(), geometry.shape().end());
    const fml_io::NpyArray a = fml_io::readNpyOfShape(spec, shape, "speed file");
    SpeedField<N> s{engine::DenseGrid<double, N>(geometry), std::nullopt};
    std::copy(a.values.begin(), a.values.end(), s.grid.values().begin());
    return s;
  }
  std::string message = "unknown --speed '";
  message.append(spec).append("'; expected ").append(speedSpecHelp);
  throw InvalidArgument(message);
}

template SpeedField<2> makeSpeed<2>(const std::string&, const engine::GridGeometry<2>&);
template SpeedField<3> makeSpeed<3>(const std::string&, const engine::GridGeometry<3>&);
template SpeedField<4> makeSpeed<4>(const std::string&, const engine::GridGeometry<4>&);

}  // namespace eikon::apps
