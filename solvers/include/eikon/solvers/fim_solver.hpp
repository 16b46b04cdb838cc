#pragma once
/// @file
/// @brief The fast iterative method, parallel with OpenMP.
///
/// Jeong, Whitaker, "A fast iterative method for Eikonal equations", SIAM J.
/// Sci. Comput. 30(5), 2008.
///
/// Contract: an active list holds the cells whose values may still change.
/// Each iteration updates every active cell from its neighbours; a cell whose
/// value changed by at most the tolerance leaves the list, and each of its
/// neighbours that the update would lower joins it. The iteration is
/// Jacobi-style (every new value computed from the values at the iteration's
/// start, then all written), which makes the field the same for any number of
/// threads. It converges to the exact solution of the first-order scheme up to
/// the tolerance (trait `exact`); values are final only then, so stop
/// conditions are not supported. Parameters: `tolerance` (relative change
/// under which a cell leaves the list, default 1e-12).
///
/// With a metric (Problem::setMetric) it iterates the Riemannian scheme of
/// metric_scheme.hpp, as Jeong & Whitaker built FIM for anisotropic media:
/// each cell updated from its own stencil, a converged cell waking the cells
/// whose stencil reads it. The scheme is monotone, so the Jacobi iteration
/// converges to the same discrete solution fmm marches to (up to the
/// tolerance), and the field is again the same for any thread count. The
/// iteration is not causal: long stencil vectors wake cells far ahead of the
/// converged region, which are then lowered once an iteration until the wave
/// arrives. Its updates a cell grow with the anisotropy and the grid: about 3
/// isotropic, 15 at ratio 10 (1024²), and at ratio 100 in proportion to the
/// side (344 on 128², 680 on 256²), where `fmm` is two orders of magnitude
/// faster (benchmarks/results/NOTES.md).

#include "eikon/engine/stencil.hpp"
#include "eikon/solvers/eikonal_solver.hpp"
#include "eikon/solvers/local_update.hpp"
#include "eikon/solvers/metric_scheme.hpp"
#include "eikon/solvers/solver_kind.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace eikon::solvers {

template <engine::FieldGrid GridT>
class FimSolver;

/// `fim` as the registry lists it.
struct FimKind {
  template <class GridT>
  using Solver = FimSolver<GridT>;
  static ParamSpec toleranceSpec() {
    return {.name = "tolerance", .type = ParamType::Real, .defaultValue = 1e-12, .min = 0.0, .max = 0.1,
            .description = "relative change under which a cell leaves the active list"};
  }
  static SolverInfo info() {
    // Scratch: a flag byte a cell and the active list, which peaks near 9 B a cell in 4-D.
    return {"fim", "fast iterative method (Jeong, Whitaker 2008), Jacobi updates of an active list",
            SolverTraits{.parallel = true, .exact = true, .order = 1, .earlyStop = false, .riemannian = true,
                         .periodic = true, .scratchBytesPerCell = 16},
            {toleranceSpec()}};
  }
};

/// @brief Fast iterative method (Jeong & Whitaker 2008) on any grid.
template <engine::FieldGrid GridT>
class FimSolver final : public EikonalSolver<GridT> {
  static constexpr int n = GridT::dims;

 public:
  /// @throw eikon::InvalidArgument if `tolerance` is outside [0, 0.1].
  FimSolver(SolverInfo info, const ParamSet& params)
      : info_(std::move(info)), tolerance_(params.get(FimKind::toleranceSpec())) {}

  const SolverInfo& info() const override { return info_; }

 protected:
  SolveReport doSolve(const Problem<GridT>& problem, GridT& arrival, const SolveContext& context) override {
    Iteration it{problem.speed(), arrival, problem.speed().layout(), inverseSquaredSpacing(problem.speed().layout()),
                 tolerance_, context.threads, nullptr, {}, {}, {}, {}, {}, {}, {}, 0};
    if (problem.metric() != nullptr) {
      std::vector<engine::Index> sources;
      for (const Source& src : problem.sources()) sources.push_back(src.index);
      scheme_.build(problem.speed(), *problem.metric(), sources);
      it.metric = &scheme_;
    }
    it.initialise(problem);
    SolveReport report;
    std::size_t peakActive = it.active.size();
    while (!it.active.empty()) {
      if (context.pollCancelled(0, report.iterations)) {
        report.stopReason = StopReason::Cancelled;
        break;
      }
      ++report.iterations;
      it.updateActive();
      it.retireConverged();
      it.admitCandidates();
      peakActive = std::max(peakActive, it.active.size());
    }
    report.updates = it.updates;
    std::int64_t reached = 0;
    it.layout.forEachIndex([&](Index i) { reached += std::isfinite(static_cast<double>(arrival.get(i))); });
    report.acceptedCells = reached;
    report.peakBytes = (it.metric != nullptr ? scheme_.bytes() : 0) + it.flag.size() + peakActive * (2 * sizeof(Index) + sizeof(double) + 1) * 2;
    return report;
  }

 private:
  using Value = typename GridT::value_type;
  enum : std::uint8_t { Idle = 0, Active = 1, Fixed = 2 };
  // Below this many cells a parallel loop costs more than it saves.
  static constexpr std::ptrdiff_t parallelFrom = 4096;

  /// One solve's active list and the three steps of an iteration. Only the
  /// serial bookkeeping writes flags; the parallel loops compute values.
  struct Iteration {
    const GridT& speed;
    GridT& arrival;
    const typename GridT::LayoutType& layout;
    std::array<double, n> invH2;
    double tol;
    int threads;
    const MetricScheme<GridT>* metric;  ///< null for an isotropic problem
    std::vector<std::uint8_t> flag;
    std::vector<Index> active, candidates, kept;
    std::vector<double> next, candidateValue;
    std::vector<std::uint8_t> converged;
    std::int64_t updates;

    double value(Index j) const { return static_cast<double>(arrival.get(j)); }
    double update(Index i) const {
      auto always = [](Index) { return true; };
      auto read = [this](Index j) { return value(j); };
      const double f = static_cast<double>(speed.get(i));
      // Rounded to the field's type: see roundToField.
      if (metric != nullptr) return roundToField<Value>(metric->update(i, layout.cellOf(i), 1.0 / (f * f), read, always));
      return roundToField<Value>(upwindUpdate(layout, i, layout.cellOf(i), f, invH2, 1, read, always));
    }
    bool claim(Index j) {
      std::uint8_t& f = flag[static_cast<std::size_t>(j)];
      if (f != Idle) return false;
      f = Active;
      return true;
    }
    /// The cells whose update reads i: face neighbours, or the dependents of a metric's stencils.
    template <class FnT>
    void forEachNeighbour(Index i, FnT&& fn) const {
      if (metric != nullptr) {
        metric->forEachDependent(layout.cellOf(i), [&](Index j, const auto&) { fn(j); });
        return;
      }
      engine::forEachFaceNeighbour(layout, i, layout.cellOf(i), [&](Index j, const auto&, int, int) { fn(j); });
    }

    /// Flags (padding of a tiled layout stays Fixed: no step leads there);
    /// the first active cells are the sources' updatable neighbours.
    void initialise(const Problem<GridT>& problem) {
      flag.assign(static_cast<std::size_t>(layout.indexSpace()), std::uint8_t{Fixed});
      layout.forEachIndex([&](Index i) { flag[static_cast<std::size_t>(i)] = speed.get(i) > 0 ? Idle : Fixed; });
      for (const Source& s : problem.sources()) flag[static_cast<std::size_t>(s.index)] = Fixed;  // seeded by solve()
      for (const Source& s : problem.sources()) {
        forEachNeighbour(s.index, [&](Index j) {
          if (claim(j)) active.push_back(j);
        });
      }
    }

    /// 1. New values of the active cells, from the values at the iteration's start.
    void updateActive() {
      const auto count = static_cast<std::ptrdiff_t>(active.size());
      next.resize(active.size());
      converged.resize(active.size());
      std::int64_t done = 0;
#pragma omp parallel for num_threads(threads) schedule(static) reduction(+ : done) if (count >= parallelFrom)
      for (std::ptrdiff_t k = 0; k < count; ++k) {
        const Index i = active[static_cast<std::size_t>(k)];
        const double old = value(i);
        const double t = std::min(old, update(i));
        next[static_cast<std::size_t>(k)] = t;
        converged[static_cast<std::size_t>(k)] = !(old - t > tol * std::abs(t));  // |t|: source values may be negative
        ++done;
      }
      updates += done;
      for (std::ptrdiff_t k = 0; k < count; ++k) {
        arrival.set(active[static_cast<std::size_t>(k)], static_cast<Value>(next[static_cast<std::size_t>(k)]));
      }
    }

    /// 2. Converged cells leave; their idle neighbours become candidates,
    /// claimed as Active now so that each is listed once.
    void retireConverged() {
      candidates.clear();
      kept.clear();
      for (std::size_t k = 0; k < active.size(); ++k) {
        if (!converged[k]) {
          kept.push_back(active[k]);
        } else {
          flag[static_cast<std::size_t>(active[k])] = Idle;
        }
      }
      for (std::size_t k = 0; k < active.size(); ++k) {
        if (!converged[k]) continue;
        forEachNeighbour(active[k], [&](Index j) {
          if (claim(j)) candidates.push_back(j);
        });
      }
    }

    /// 3. Candidates the update lowers join the list (values read before any
    /// is written); the others are released.
    void admitCandidates() {
      const auto count = static_cast<std::ptrdiff_t>(candidates.size());
      candidateValue.resize(candidates.size());
      std::int64_t done = 0;
#pragma omp parallel for num_threads(threads) schedule(static) reduction(+ : done) if (count >= parallelFrom)
      for (std::ptrdiff_t k = 0; k < count; ++k) {
        candidateValue[static_cast<std::size_t>(k)] = update(candidates[static_cast<std::size_t>(k)]);
        ++done;
      }
      updates += done;
      for (std::size_t k = 0; k < candidates.size(); ++k) {
        const Index j = candidates[k];
        const double t = candidateValue[k];
        const double old = value(j);
        if (t < old && old - t > tol * std::abs(t)) {
          arrival.set(j, static_cast<Value>(t));
          kept.push_back(j);
        } else {
          flag[static_cast<std::size_t>(j)] = Idle;
        }
      }
      active.swap(kept);
    }
  };

  SolverInfo info_;
  double tolerance_;
  MetricScheme<GridT> scheme_;
};

}  // namespace eikon::solvers
