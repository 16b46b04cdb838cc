#include "eikon/engine/speed_fields.hpp"

#include "eikon/error.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace eikon::engine {

namespace {

// Visits every cell with its coordinates, without a division per cell.
template <int N, class FnT>
void forEachCell(const GridGeometry<N>& g, FnT&& fn) {
  Coord<N> c{};
  for (Index i = 0; i < g.cellCount(); ++i) {
    fn(i, c);
    for (int a = N - 1; a >= 0; --a) {
      if (++c[a] < g.shape()[a]) break;
      c[a] = 0;
    }
  }
}

}  // namespace

template <int N>
void fillChecker(DenseGrid<double, N>& speed, std::int64_t period, double low, double high) {
  if (period < 1) throw InvalidArgument("checker period " + std::to_string(period) + " is below 1 cell");
  if (!std::isfinite(low) || !std::isfinite(high)) throw InvalidArgument("checker speeds must be finite");
  forEachCell<N>(speed.geometry(), [&](Index i, const Coord<N>& c) {
    std::int64_t parity = 0;
    for (int a = 0; a < N; ++a) parity += c[a] / period;
    speed[i] = parity % 2 == 0 ? low : high;
  });
}

template <int N>
void fillRandom(DenseGrid<double, N>& speed, double low, double high, std::uint64_t seed) {
  if (!(std::isfinite(low) && std::isfinite(high))) throw InvalidArgument("random speeds need finite bounds");
  if (!(low <= high)) throw InvalidArgument("random speeds need LOW <= HIGH");
  std::mt19937_64 rng(seed);
  for (double& v : speed.values()) {
    // 53 random bits -> [0, 1): the same doubles on every platform.
    const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    v = low + (high - low) * u;
  }
}

template <int N>
void fillSine(DenseGrid<double, N>& speed) {
  const auto& shape = speed.geometry().shape();
  forEachCell<N>(speed.geometry(), [&](Index i, const Coord<N>& c) {
    double p = 0.5;
    for (int a = 0; a < N; ++a) {
      p *= std::sin(2.0 * std::numbers::pi * static_cast<double>(c[a]) / static_cast<double>(shape[a]));
    }
    speed[i] = 1.0 + p;
  });
}

template <int N>
void addWalls(DenseGrid<double, N>& speed, std::int64_t walls) {
  const auto& shape = speed.geometry().shape();
  const std::int64_t across = shape[1];
  const std::int64_t along = shape[0];
  if (walls < 0) throw InvalidArgument("a negative number of walls was asked for");
  if (walls > 0 && walls >= across / 2) {
    throw InvalidArgument("at most " + std::to_string(std::max<std::int64_t>(0, across / 2 - 1)) +
                          " walls fit across axis 1 of this grid, not " + std::to_string(walls));
  }
  const std::int64_t gap = std::max<std::int64_t>(1, along / 8);
  forEachCell<N>(speed.geometry(), [&](Index i, const Coord<N>& c) {
    for (std::int64_t w = 1; w <= walls; ++w) {
      if (c[1] != w * across / (walls + 1)) continue;
      const bool gapAtStart = w % 2 == 0;
      const bool inGap = gapAtStart ? c[0] < gap : c[0] >= along - gap;
      if (!inGap) speed[i] = 0.0;
    }
  });
}

void fillMaze(DenseGrid<double, 2>& speed, std::int64_t corridor, std::uint64_t seed) {
  const auto& shape = speed.geometry().shape();
  if (corridor < 1) throw InvalidArgument("maze corridors must be at least 1 cell wide");
  // Rooms of corridor x corridor cells on a lattice of pitch 2 corridor; the
  // walls between them are knocked down along a random spanning tree. 2x2
  // rooms need 4 corridors a side: checked before 2 * corridor can overflow.
  if (corridor > std::min(shape[0], shape[1]) / 4) {
    throw InvalidArgument("a " + shapeString<2>(shape) + " grid holds fewer than 2x2 maze rooms of pitch 2x" +
                          std::to_string(corridor));
  }
  const std::int64_t pitch = 2 * corridor;
  const std::int64_t rows = shape[0] / pitch;
  const std::int64_t cols = shape[1] / pitch;
  speed.fill(0.0);
  auto carve = [&](std::int64_t r0, std::int64_t c0, std::int64_t h, std::int64_t w) {
    for (std::int64_t r = r0; r < r0 + h; ++r) {
      for (std::int64_t c = c0; c < c0 + w; ++c) speed.at({r, c}) = 1.0;
    }
  };
  std::vector<char> seen(static_cast<std::size_t>(rows * cols), 0);
  std::vector<std::int64_t> stack{0};
  seen[0] = 1;
  carve(0, 0, corridor, corridor);
  std::mt19937_64 rng(seed);
  while (!stack.empty()) {
    const std::int64_t room = stack.back();
    const std::int64_t r = room / cols, c = room % cols;
    std::int64_t options[4];
    int count = 0;
    const std::int64_t dr[4] = {-1, 1, 0, 0}, dc[4] = {0, 0, -1, 1};
    for (int k = 0; k < 4; ++k) {
      const std::int64_t nr = r + dr[k], nc = c + dc[k];
      if (nr >= 0 && nr < rows && nc >= 0 && nc < cols && !seen[static_cast<std::size_t>(nr * cols + nc)]) {
        options[count++] = k;
      }
    }
    if (count == 0) {
      stack.pop_back();
      continue;
    }
    const std::int64_t k = options[rng() % static_cast<std::uint64_t>(count)];
    const std::int64_t nr = r + dr[k], nc = c + dc[k];
    seen[static_cast<std::size_t>(nr * cols + nc)] = 1;
    carve(nr * pitch, nc * pitch, corridor, corridor);
    // The passage between the two rooms.
    carve(std::min(r, nr) * pitch + (dr[k] != 0 ? corridor : 0), std::min(c, nc) * pitch + (dc[k] != 0 ? corridor : 0),
          corridor, corridor);
    stack.push_back(nr * cols + nc);
  }
}

#define EIKON_SPEED_FIELDS(N)                                                                         \
  template void fillChecker<N>(DenseGrid<double, N>&, std::int64_t, double, double);          \
  template void fillRandom<N>(DenseGrid<double, N>&, double, double, std::uint64_t);          \
  template void fillSine<N>(DenseGrid<double, N>&);                                           \
  template void addWalls<N>(DenseGrid<double, N>&, std::int64_t);
EIKON_SPEED_FIELDS(2)
EIKON_SPEED_FIELDS(3)
EIKON_SPEED_FIELDS(4)
#undef EIKON_SPEED_FIELDS

}  // namespace eikon::engine
