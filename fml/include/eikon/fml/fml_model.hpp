#pragma once
/// @file
/// @brief Fast Marching Learning: a motion model learned from demonstrations.
///
/// Gómez, Álvarez, Garrido, Moreno, "Fast Marching-based globally stable
/// motion learning", Soft Computing 21(10), 2017, Algorithm 1:
/// demonstrations → cells set to 1 → dilation by a ball of radius aoi →
/// first wave from the cells outside the tube → velocity F rescaled to
/// [sat, 1] → obstacles merged by F := min(F_o,sat, F) (§3.2, Eq. 5) → second
/// wave T from the goal, the centroid of the demonstrations' final points →
/// reproductions descend T and reach the goal from every reachable start.
///
/// Both waves run through the solver registry: any registered solver can be
/// named, the model never depends on a concrete one.

#include "eikon/engine/dense_grid.hpp"
#include "eikon/engine/tiled_grid.hpp"
#include "eikon/fml/direction_field.hpp"
#include "eikon/fml/experience.hpp"
#include "eikon/fml/learn_options.hpp"
#include "eikon/fml/parameter_search.hpp"
#include "eikon/fml/reproduce.hpp"
#include "eikon/fml/velocity_map.hpp"

#include "eikon/engine/ranges.hpp"

#include <optional>
#include <string>
#include <string_view>

namespace eikon::fml {

/// @brief The one range check of a model's field, shared by learning and the
/// model loader: every value of @p field lies in [@p lo, @p hi] (NaN never does).
/// @param what names the field and where it came from ("F", "M/F.npy").
/// @throw eikon::InvalidArgument naming @p what, the first cell outside (in
///        index order) and its exact value.
template <class GridT>
void requireFieldInRange(const GridT& field, double lo, double hi, std::string_view what) {
  field.layout().forEachIndex([&](engine::Index i) {
    const double v = static_cast<double>(field.get(i));
    if (!(v >= lo && v <= hi)) {
      throw InvalidArgument(std::string(what) + ": the value at cell " +
                            engine::toString<GridT::dims>(field.layout().cellOf(i)) + " is " + engine::exactString(v) +
                            "; it must lie in " + engine::rangeString(lo, hi));
    }
  });
}

/// The most starts one batch of reproductions takes (a command, a Python
/// call): each runs a descent and, on a model without the full T, a wave of
/// its own; far above any data set's demonstrations.
inline constexpr std::size_t maxStartsPerBatch = 100000;

/// @brief The one bound on a batch of reproductions: at most maxStartsPerBatch starts.
/// @throw eikon::InvalidArgument "WHAT was given N starts; at most M per call".
inline std::size_t checkStartCount(std::size_t starts, std::string_view what = "reproduce") {
  if (starts > maxStartsPerBatch) {
    throw InvalidArgument(std::string(what) + " was given " + std::to_string(starts) + " starts; at most " +
                          std::to_string(maxStartsPerBatch) + " per call");
  }
  return starts;
}

/// What a query's own second wave did.
struct QueryReport {
  solvers::SolveReport wave;
  double touchedFraction = 0.0;  ///< allocated tiles / tiles (tiled grids), or accepted / cells (dense)
};

/// Where the time of a learn went, and what it touched.
struct LearnReport {
  double rasteriseSeconds = 0.0;
  double dilateSeconds = 0.0;
  double firstWaveSeconds = 0.0;
  double directionSeconds = 0.0;  ///< the direction field and metric (MetricKind::Anisotropic)
  double obstacleSeconds = 0.0;
  double secondWaveSeconds = 0.0;
  double searchSeconds = 0.0;  ///< the parameter search (LearnOptions::autoParameters)
  /// The whole learn: the search, rasterise, dilate, both waves (and obstacles, directions).
  double seconds = 0.0;
  std::int64_t cells = 0;
  std::int64_t tubeCells = 0;
  solvers::SolveReport firstWave;
  solvers::SolveReport secondWave;
  /// What the parameter search chose (LearnOptions::autoParameters), or none.
  std::optional<ParameterSearch> search;
};

/// @brief A learned motion: velocity map F, arrival field T and the goal.
/// @tparam N workspace dimension, 2 to 4.
/// @tparam GridT the field grid: DenseGrid, or TiledGrid to store F only
///         where the demonstrations and obstacles make it differ from sat.
template <int N, class GridT = engine::DenseGrid<double, N>>
class FmlModel {
 public:
  using Grid = GridT;
  using Mask = typename GridT::template Rebind<std::uint8_t>;
  using MetricGrid = typename GridT::template Rebind<engine::SymMatrix<N>>;

  /// @brief Learns from @p experience on @p geometry (see makeWorkspace).
  /// @throw eikon::InvalidArgument on bad options (aoi, sat, anisotropy, solver
  ///        name or parameters; an anisotropic metric with a solver that is not
  ///        riemannian, before any wave), when no demonstration point lies in the
  ///        grid, the goal is outside it or in an obstacle, or the tube covers
  ///        the whole grid.
  ///        eikon::ResourceError if estimateLearnBytes exceeds the memory available.
  static FmlModel learn(const Experience<N>& experience, const engine::GridGeometry<N>& geometry,
                        const LearnOptions& options = {}, const Mask* obstacles = nullptr);

  /// @brief Bytes a learn on @p geometry needs at most, for a dense grid (with
  /// LearnOptions::autoParameters, times the search's threads: one learn per
  /// fold run at once; learn checks times min(threads, demonstrations)): the
  /// demonstration and tube masks, F_demo, F and T, the first wave's speed and
  /// arrival, the solver's scratch, and the obstacle maps when obstacles are
  /// given, and for an anisotropic metric the metric, the direction field's
  /// grids and the Riemannian scheme's scratch. Tiled grids allocate tiles as the waves reach them (each tile
  /// table is checked as it is made): 0.
  /// @param experience if given, bounds the learned metric's distinct values by
  ///        the tube's cells (tubeCellsBound, at the largest aoi the options
  ///        may use) plus one, M = I outside; else every cell's. The authors'
  ///        variant with obstacles joins samples by paths found later: every cell's.
  /// @throw eikon::InvalidArgument for an unknown solver name.
  static double estimateLearnBytes(const engine::GridGeometry<N>& geometry, const LearnOptions& options,
                                   bool withObstacles, const Experience<N>* experience = nullptr);

  /// @brief Rebuilds a model from a stored demonstration velocity map
  /// (F before obstacles): merges @p obstacles, if any, and solves T.
  /// @param metric the metric of an anisotropic model (LearnOptions::metric),
  ///        as learned; none for an isotropic one.
  /// @throw eikon::InvalidArgument as learn, if a speed is outside [sat, 1], or
  ///        a metric is given to an isotropic model or missing from an anisotropic one.
  FmlModel(Grid demoVelocity, const engine::WorldPoint<N>& goal, const LearnOptions& options,
           std::optional<Mask> obstacles = std::nullopt, std::optional<MetricGrid> metric = std::nullopt);

  /// @brief A model from stored fields, as written after a learn: no solve.
  /// @throw eikon::InvalidArgument if the geometries differ, F_demo is outside
  ///        [sat, 1], F outside [0, 1], T negative or NaN, or T is not 0 at the
  ///        goal's cell.
  static FmlModel fromFields(Grid demoVelocity, Grid velocity, Grid arrival, const engine::WorldPoint<N>& goal,
                             const LearnOptions& options, std::optional<Mask> obstacles = std::nullopt,
                             std::optional<MetricGrid> metric = std::nullopt);

  /// @brief Replaces the obstacles (nullopt: none) and updates F and T; the
  /// demonstrations are not needed again. All or nothing: when it throws, the
  /// model is as it was (it holds a copy of F and T meanwhile).
  /// @throw eikon::InvalidArgument if the mask's geometry differs or the goal
  ///        falls in an obstacle.
  void setObstacles(std::optional<Mask> obstacles);

  /// @brief A reproduction from @p start (world coordinates) to the goal: a
  /// descent of the learned T, or of a query's own early-stopped wave when
  /// the model was learned without the full T (LearnOptions::fullArrival).
  Reproduction<N> reproduce(const engine::WorldPoint<N>& start, const DescentOptions& options = {}) const;

  /// @brief The unit direction a reproduction from @p p sets off in: along
  /// −∇T (−M⁻¹∇T on an anisotropic model) where the descent takes a gradient
  /// step, else towards the cell its
  /// fallback moves to (reproduce.hpp), so it is the motion the model makes
  /// from there. Zero where no reproduction starts (unreachable, obstacle,
  /// outside) or @p p is the goal. With the learned speed it is the model's
  /// velocity field (the ds-opt protocol's f(x)). One descent step; a model
  /// without the full T (LearnOptions::fullArrival) runs a query wave per call.
  engine::WorldPoint<N> descentDirection(const engine::WorldPoint<N>& p) const;

  /// @brief A reproduction on a second wave of its own, stopped once the
  /// start's cell is accepted (every cell with a smaller T is final then).
  Reproduction<N> query(const engine::WorldPoint<N>& start, const DescentOptions& options = {},
                        QueryReport* report = nullptr) const;

  const engine::GridGeometry<N>& geometry() const { return demoVelocity_.geometry(); }
  const engine::WorldPoint<N>& goal() const { return goal_; }
  engine::Coord<N> goalCell() const { return geometry().nearestCellOf(goal_); }
  const LearnOptions& options() const { return options_; }
  /// F from the demonstrations alone, in [sat, 1].
  const Grid& demoVelocity() const { return demoVelocity_; }
  /// F with the obstacles merged: what T was solved on.
  const Grid& velocity() const { return velocity_; }
  const Grid& arrival() const { return arrival_; }
  const std::optional<Mask>& obstacles() const { return obstacles_; }
  /// The learned metric (MetricKind::Anisotropic), or none.
  const std::optional<MetricGrid>& metric() const { return metric_; }
  /// The metric the second wave and the descent use: the learned one, with
  /// M = I where a cell's stencil reaches across an obstacle
  /// (metricAvoidingObstacles); null for an isotropic model.
  const MetricGrid* waveMetric() const { return waveMetric_ ? &*waveMetric_ : (metric_ ? &*metric_ : nullptr); }
  const LearnReport& report() const { return report_; }
  /// @brief Attaches the record of the parameter search that chose this model's
  /// aoi, sat and R (report().search; learn sets it, a loader restores it), or
  /// removes it (nullopt).
  /// @throw eikon::InvalidArgument if the record names another setting than
  ///        options(), printing both values.
  void setSearchRecord(std::optional<ParameterSearch> search);
  double obstacleDistance() const;

 private:
  FmlModel(Grid demoVelocity, const engine::WorldPoint<N>& goal, const LearnOptions& options, LearnReport report);
  void update();  // velocity_ and arrival_ from demoVelocity_, obstacles_ and metric_
  void requireMetricMatchesOptions() const;
  void refreshWaveMetric();
  DescentOptions descentOptions(const DescentOptions& given) const;

  Grid demoVelocity_;
  Grid velocity_;
  Grid arrival_;
  std::optional<Mask> obstacles_;
  std::optional<MetricGrid> metric_;
  std::optional<MetricGrid> waveMetric_;  // with obstacles: metric_ without stencils across them
  engine::WorldPoint<N> goal_;
  LearnOptions options_;
  LearnReport report_;
};

extern template class FmlModel<2>;
extern template class FmlModel<3>;
extern template class FmlModel<4>;
extern template class FmlModel<2, engine::TiledGrid2d>;
extern template class FmlModel<3, engine::TiledGrid3d>;
extern template class FmlModel<4, engine::TiledGrid4d>;

}  // namespace eikon::fml
