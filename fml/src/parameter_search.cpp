#include "eikon/fml/parameter_search.hpp"

#include "eikon/engine/memory.hpp"
#include "eikon/engine/metric_fields.hpp"
#include "eikon/engine/ranges.hpp"
#include "eikon/engine/stopwatch.hpp"
#include "eikon/engine/tiled_grid.hpp"
#include "eikon/error.hpp"
#include "eikon/fml/fml_model.hpp"
#include "eikon/fml/metrics.hpp"

#include <omp.h>

#include <array>
#include <cmath>
#include <exception>
#include <limits>
#include <map>

namespace eikon::fml {

namespace {

constexpr double infeasible = std::numeric_limits<double>::infinity();

// Rungs of the three ladders: aoi, sat, anisotropy.
using Rungs = std::array<std::size_t, 3>;

void checkLadder(const std::vector<double>& ladder, const std::string& what, auto&& checkValue) {
  if (ladder.empty()) throw InvalidArgument(what + " is empty; it needs at least one value");
  for (std::size_t i = 0; i < ladder.size(); ++i) {
    checkValue(ladder[i], what + " value " + std::to_string(i));
    if (i > 0 && !(ladder[i] > ladder[i - 1])) {
      throw InvalidArgument(what + " must ascend: value " + std::to_string(i) + " is " +
                            engine::exactString(ladder[i]) + " after " + engine::exactString(ladder[i - 1]));
    }
  }
}

// The rung nearest to v in ratio (the ladders are geometric in spirit).
std::size_t nearestRung(const std::vector<double>& ladder, double v) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < ladder.size(); ++i) {
    if (std::abs(std::log(ladder[i] / v)) < std::abs(std::log(ladder[best] / v))) best = i;
  }
  return best;
}

template <int N>
struct Fold {
  Experience<N> learnFrom;
  const Demonstration<N>* leftOut;
};

struct FoldResult {
  bool reached = false;
  double frechet = 0;
  double seconds = 0;
  std::string failure;
};

template <int N, class GridT>
class Search {
 public:
  using Mask = typename GridT::template Rebind<std::uint8_t>;

  Search(const Experience<N>& experience, const engine::GridGeometry<N>& geometry, const LearnOptions& options,
         const Mask* obstacles)
      : geometry_(geometry), options_(options), search_(options.search), obstacles_(obstacles) {
    const auto& demos = experience.demonstrations();
    for (std::size_t k = 0; k < demos.size(); ++k) {
      std::vector<Demonstration<N>> others;
      for (std::size_t j = 0; j < demos.size(); ++j) {
        if (j != k) others.push_back(demos[j]);
      }
      folds_.push_back(Fold<N>{Experience<N>(std::move(others)), &demos[k]});
    }
    anisotropies_ = options.metric == MetricKind::Anisotropic ? search_.anisotropies
                                                              : std::vector<double>{options.anisotropy};
    threads_ = searchThreads(options);
  }

  ParameterSearch run() {
    const engine::Stopwatch watch;
    Rungs current{nearestRung(search_.aois, options_.aoi), nearestRung(search_.sats, options_.sat),
                  nearestRung(anisotropies_, options_.anisotropy)};
    SearchCandidate best = score(current);
    result_.startScore = best.score;
    result_.stop = SearchStop::Converged;
    for (bool moved = true; moved;) {
      moved = false;
      for (std::size_t axis = 0; axis < 3; ++axis) {
        for (int step : {-1, 1}) {
          Rungs next = current;
          if ((step < 0 && next[axis] == 0) || (step > 0 && next[axis] + 1 >= ladder(axis).size())) continue;
          next[axis] += static_cast<std::size_t>(step);
          if (scored_.count(next)) continue;
          if (const auto stop = whyStop(watch.seconds())) {
            result_.stop = *stop;
            return finish(best, watch.seconds());
          }
          SearchCandidate c = score(next);
          if (c.score < best.score) {
            best = std::move(c);
            current = next;
            moved = true;
          }
        }
      }
    }
    return finish(best, watch.seconds());
  }

 private:
  const std::vector<double>& ladder(std::size_t axis) const {
    return axis == 0 ? search_.aois : axis == 1 ? search_.sats : anisotropies_;
  }

  std::optional<SearchStop> whyStop(double elapsed) const {
    if (result_.tried.size() >= static_cast<std::size_t>(search_.maxCandidates)) return SearchStop::MaxCandidates;
    if (search_.budgetSeconds > 0 && elapsed >= search_.budgetSeconds) return SearchStop::Budget;
    auto* observer = options_.solveOptions.observer;
    if (observer && observer->cancelled()) return SearchStop::Cancelled;
    return std::nullopt;
  }

  // One setting over every fold, the folds in parallel; a fold's own solves
  // are serial and see no observer (it is polled between settings).
  SearchCandidate score(const Rungs& r) {
    LearnOptions o = options_;
    o.aoi = search_.aois[r[0]];
    o.sat = search_.sats[r[1]];
    o.anisotropy = anisotropies_[r[2]];
    o.autoParameters = false;
    o.fullArrival = false;
    o.solveOptions.threads = 1;
    o.solveOptions.observer = nullptr;
    std::vector<FoldResult> results(folds_.size());
    std::vector<std::exception_ptr> errors(folds_.size());
    const auto count = static_cast<std::int64_t>(folds_.size());
#pragma omp parallel for num_threads(threads_) schedule(dynamic, 1)
    for (std::int64_t k = 0; k < count; ++k) {
      try {
        results[static_cast<std::size_t>(k)] = runFold(folds_[static_cast<std::size_t>(k)], o);
      } catch (...) {
        errors[static_cast<std::size_t>(k)] = std::current_exception();
      }
    }
    for (const auto& e : errors) {
      if (e) std::rethrow_exception(e);
    }
    SearchCandidate c{o.aoi, o.sat, o.anisotropy, 0.0, 0, {}};
    for (std::size_t k = 0; k < results.size(); ++k) {
      const FoldResult& f = results[k];
      result_.foldSeconds += f.seconds;
      c.reached += f.reached ? 1 : 0;
      c.score += f.frechet;
      if (c.failure.empty() && !f.failure.empty()) c.failure = "left out demonstration " + std::to_string(k) + ": " + f.failure;
      if (c.failure.empty() && !f.reached) {
        c.failure = "the reproduction from left-out demonstration " + std::to_string(k) + "'s start does not reach the goal";
      }
    }
    c.score = c.failure.empty() ? c.score / static_cast<double>(results.size()) : infeasible;
    result_.learns += folds_.size();
    scored_[r] = c.score;
    result_.tried.push_back(c);
    return c;
  }

  FoldResult runFold(const Fold<N>& fold, const LearnOptions& o) const {
    const engine::Stopwatch watch;
    FoldResult f;
    try {
      const auto model = FmlModel<N, GridT>::learn(fold.learnFrom, geometry_, o, obstacles_);
      const Reproduction<N> rep = model.reproduce(fold.leftOut->points.front());
      f.reached = rep.reached();
      if (f.reached) {
        f.frechet = discreteFrechet<N>(resampleByArcLength<N>(fold.leftOut->points, search_.resampled),
                                       resampleByArcLength<N>(rep.path, search_.resampled));
      }
    } catch (const InvalidArgument& e) {
      f.failure = e.what();  // this setting cannot learn these demonstrations (a tube over the whole grid...)
    }
    f.seconds = watch.seconds();
    return f;
  }

  ParameterSearch finish(SearchCandidate best, double seconds) {
    // Cancelled before any setting was feasible: the start's values, so that the
    // learn that follows ends as a cancelled learn does, not as a failed search.
    auto* observer = options_.solveOptions.observer;
    if (!(best.score < infeasible) && observer && observer->cancelled()) result_.stop = SearchStop::Cancelled;
    if (!(best.score < infeasible) && result_.stop == SearchStop::Cancelled) best = result_.tried.front();
    if (!(best.score < infeasible) && result_.stop != SearchStop::Cancelled) {
      throw InvalidArgument("the parameter search found no setting that learns every fold and reaches the goal; "
                            "the start setting (aoi " + engine::exactString(result_.tried.front().aoi) + ", sat " +
                            engine::exactString(result_.tried.front().sat) + "): " + result_.tried.front().failure);
    }
    result_.aoi = best.aoi;
    result_.sat = best.sat;
    result_.anisotropy = best.anisotropy;
    result_.score = best.score;
    result_.folds = folds_.size();
    result_.seconds = seconds;
    result_.foldSeconds /= static_cast<double>(std::max<std::size_t>(result_.learns, 1));
    return std::move(result_);
  }

  const engine::GridGeometry<N>& geometry_;
  const LearnOptions& options_;
  const ParameterSearchOptions& search_;
  const Mask* obstacles_;
  std::vector<Fold<N>> folds_;
  std::vector<double> anisotropies_;
  int threads_ = 1;
  std::map<Rungs, double> scored_;
  ParameterSearch result_;
};

}  // namespace

std::string_view toString(SearchStop s) {
  switch (s) {
    case SearchStop::Converged: return "converged";
    case SearchStop::MaxCandidates: return "max-candidates";
    case SearchStop::Budget: return "budget";
    case SearchStop::Cancelled: return "cancelled";
  }
  return "converged";
}

SearchStop parseSearchStop(std::string_view name, std::string_view what) {
  for (SearchStop s : {SearchStop::Converged, SearchStop::MaxCandidates, SearchStop::Budget, SearchStop::Cancelled}) {
    if (name == toString(s)) return s;
  }
  throw InvalidArgument(std::string(what) + " must be one of converged, max-candidates, budget, cancelled; got '" +
                        std::string(name) + "'");
}

int checkSearchCandidates(int candidates, std::string_view what) {
  return engine::requireInRange(candidates, 1, maxSearchCandidates, what);
}

double checkSearchBudget(double seconds, std::string_view what) { return engine::requireInRange(seconds, 0.0, 1e9, what); }

void checkSearchOptions(const ParameterSearchOptions& o, std::string_view what) {
  const std::string w(what);
  checkLadder(o.aois, w + " aois", [](double v, const std::string& n) { checkAoi(v, n); });
  checkLadder(o.sats, w + " sats", [](double v, const std::string& n) { checkSaturation(v, n); });
  checkLadder(o.anisotropies, w + " anisotropies",
              [](double v, const std::string& n) { engine::checkAnisotropyRatio(v, n); });
  checkSearchCandidates(o.maxCandidates, w + " candidates");
  checkSearchBudget(o.budgetSeconds, w + " budget");
  if (o.resampled < 2 || o.resampled > 100000) {
    throw InvalidArgument(w + " resampled points is " + std::to_string(o.resampled) + "; it must lie in [2, 100000]");
  }
}

int searchThreads(const LearnOptions& options) {
  return options.solveOptions.threads > 0 ? options.solveOptions.threads : omp_get_max_threads();
}

LearnOptions withSearchChoice(LearnOptions options, const ParameterSearch& search) {
  options.aoi = search.aoi;
  options.sat = search.sat;
  options.anisotropy = search.anisotropy;
  options.autoParameters = false;
  return options;
}

template <int N, class GridT>
ParameterSearch searchParameters(const Experience<N>& experience, const engine::GridGeometry<N>& geometry,
                                 const LearnOptions& options,
                                 const typename GridT::template Rebind<std::uint8_t>* obstacles) {
  if (experience.size() < 2) {
    throw InvalidArgument("the automatic parameters need at least two demonstrations (each is left out once and "
                          "scored on a model learned from the others); got " + std::to_string(experience.size()));
  }
  checkSearchOptions(options.search);
  checkAoi(options.aoi);
  checkSaturation(options.sat);
  checkLearnSolver(options, N);
  // The folds run side by side, each holding a learn's memory.
  LearnOptions one = options;
  one.autoParameters = false;
  for (const double a : options.search.aois) one.aoi = std::max(one.aoi, a);  // the tube's largest
  const double folds = static_cast<double>(
      std::min<std::size_t>(static_cast<std::size_t>(std::max(1, searchThreads(options))), experience.size()));
  engine::checkAllocation(FmlModel<N, GridT>::estimateLearnBytes(geometry, one, obstacles != nullptr, &experience) * folds,
                          "choosing the parameters on the " + engine::shapeString<N>(geometry.shape()) +
                              " grid (one learn for each fold run at once)");
  return Search<N, GridT>(experience, geometry, options, obstacles).run();
}

#define EIKON_SEARCH(N, G)                                                                                  \
  template ParameterSearch searchParameters<N, G>(const Experience<N>&, const engine::GridGeometry<N>&,     \
                                                  const LearnOptions&, const G::Rebind<std::uint8_t>*);
EIKON_SEARCH(2, engine::DenseGrid2d)
EIKON_SEARCH(3, engine::DenseGrid3d)
EIKON_SEARCH(4, engine::DenseGrid4d)
EIKON_SEARCH(2, engine::TiledGrid2d)
EIKON_SEARCH(3, engine::TiledGrid3d)
EIKON_SEARCH(4, engine::TiledGrid4d)
#undef EIKON_SEARCH

}  // namespace eikon::fml
