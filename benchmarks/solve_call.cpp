// The C++ side of the Python overhead benchmark (benchmarks/python/overhead.py):
// times solvers::solve — the one call a C++ user makes, arrival allocated and
// filled, scratch made, the solve — on a speed field read from an .npy file,
// so that Python and C++ solve the same field.
//   solve_call SPEED.npy I,J[,K[,L]] SOLVER REPS THREADS
// prints {"seconds": [...], "median": s} (wall time of each solvers::solve call).

#include "eikon/engine/median.hpp"
#include "eikon/engine/stopwatch.hpp"
#include "eikon/engine/with_dims.hpp"
#include "eikon/fml_io/demonstrations_io.hpp"
#include "eikon/fml_io/npy_io.hpp"
#include "eikon/solvers/solve.hpp"

#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

namespace {

using namespace eikon;

template <int N>
std::vector<double> timeSolves(const fml_io::NpyArray& a, const std::vector<double>& source, const std::string& solver,
                               int reps, int threads) {
  engine::Coord<N> shape, cell;
  for (int k = 0; k < N; ++k) {
    shape[k] = a.shape[static_cast<std::size_t>(k)];
    cell[k] = static_cast<std::int64_t>(source[static_cast<std::size_t>(k)]);
  }
  engine::DenseGrid<double, N> speed(engine::GridGeometry<N>{shape});
  std::copy(a.values.begin(), a.values.end(), speed.data());
  solvers::Problem<engine::DenseGrid<double, N>> problem(speed);
  problem.addSource(cell);
  solvers::SolveOptions options;
  options.threads = threads;
  std::vector<double> seconds;
  for (int r = 0; r < reps; ++r) {
    const engine::Stopwatch watch;
    const auto solution = solvers::solve(problem, solver, {}, options);
    seconds.push_back(watch.seconds());
  }
  return seconds;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: solve_call SPEED.npy I,J[,K[,L]] SOLVER REPS THREADS\n");
    return 2;
  }
  try {
    const fml_io::NpyArray a = fml_io::readNpy(argv[1]);
    const std::vector<double> source = fml_io::parsePoint(argv[2], "source");
    const int reps = std::stoi(argv[4]);
    const int threads = std::stoi(argv[5]);
    const auto seconds = engine::withDims(static_cast<std::int64_t>(a.shape.size()), argv[1], [&]<int N>() {
      return timeSolves<N>(a, source, argv[3], reps, threads);
    });
    std::printf("{\"seconds\": [");
    for (std::size_t k = 0; k < seconds.size(); ++k) std::printf("%s%.9g", k ? ", " : "", seconds[k]);
    std::printf("], \"median\": %.9g}\n", engine::median(seconds));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "solve_call: %s\n", e.what());
    return 2;
  }
  return 0;
}
