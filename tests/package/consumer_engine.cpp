// A consumer of the engine alone: grids without solvers.
#include <eikon/engine/dense_grid.hpp>
#include <eikon/error.hpp>

int main() {
  eikon::engine::DenseGrid3d grid(eikon::engine::GridGeometry<3>({4, 5, 6}, {0.5, 1.0, 2.0}), 1.0);
  grid.at({3, 4, 5}) = 2.0;
  try {
    grid.at({4, 0, 0});
    return 1;
  } catch (const eikon::InvalidArgument&) {
  }
  return grid[grid.size() - 1] == 2.0 && grid.geometry().worldOf({1, 1, 1})[2] == 2.0 ? 0 : 1;
}
