// Tiled vs dense on problems that touch every cell: the price of tiling where
// it cannot save anything. Per solver: the first solve (tiles allocated and
// first touched inside it) and the steady state of repeated solves with one
// solver and one arrival grid (a planner's loop), medians of interleaved reps.
//   tiled_overhead [reps] [size2d] [size4d] [size3d]
#include "eikon/engine/median.hpp"
#include "eikon/engine/tiled_grid.hpp"
#include "eikon/solvers/registry.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

using namespace eikon;

namespace {

using engine::median;

template <class GridT>
struct Run {
  GridT speed;
  solvers::Problem<GridT> problem;
  GridT arrival;
  std::unique_ptr<solvers::EikonalSolver<GridT>> solver;
  Run(const engine::GridGeometry<GridT::dims>& g, const std::string& name)
      : speed(g, 1.0), problem(speed), arrival(g, std::numeric_limits<double>::infinity()),
        solver(solvers::Registry::global().create<GridT>(name)) {
    engine::Coord<GridT::dims> centre;
    for (int a = 0; a < GridT::dims; ++a) centre[a] = g.shape()[a] / 2;
    problem.addSource(centre);
  }
  double solve() {
    arrival.fill(std::numeric_limits<double>::infinity());
    solvers::SolveOptions o;
    o.threads = 2;
    return solver->solve(problem, arrival, o).seconds;
  }
};

template <int N>
void compare(const engine::Coord<N>& shape, int reps) {
  const engine::GridGeometry<N> g(shape);
  for (const char* name : {"fmm", "ufmm", "lsm", "fim"}) {
    Run<engine::DenseGrid<double, N>> dense(g, name);
    Run<engine::TiledGrid<double, N>> tiled(g, name);
    const double firstDense = dense.solve(), firstTiled = tiled.solve();
    std::vector<double> d, t;
    for (int k = 0; k < reps; ++k) {
      d.push_back(dense.solve());
      t.push_back(tiled.solve());
    }
    std::printf("%d-D %-8s %-5s first: dense %.3f s tiled %.3f s (x%.2f)   steady: dense %.3f s tiled %.3f s (x%.2f)\n",
                N, engine::shapeString<N>(shape).c_str(), name, firstDense, firstTiled, firstTiled / firstDense,
                median(d), median(t), median(t) / median(d));
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::stoi(argv[1]) : 5;
  const std::int64_t n2 = argc > 2 ? std::stoll(argv[2]) : 2048;
  const std::int64_t n4 = argc > 3 ? std::stoll(argv[3]) : 40;
  const std::int64_t n3 = argc > 4 ? std::stoll(argv[4]) : 128;
  compare<2>({n2, n2}, reps);
  compare<3>({n3, n3, n3}, reps);
  compare<4>({n4, n4, n4, n4}, reps);
  return 0;
}
