#pragma once
/// @file
/// @brief Direction-aware FML: a Riemannian metric over the demonstrations'
/// tube that makes the second wave travel along the demonstrated direction.
///
/// The FML paper (Gómez et al. 2017, §6) names the anisotropic Fast Marching
/// Method as the way to improve the method. With an isotropic speed F the
/// second wave's geodesics head for the tube's ridge of highest F wherever
/// they are not on it, and cut across wide tubes. Here a cost of a step dx of
/// √(dxᵀ M dx)/F, with M = u uᵀ + R² (I − u uᵀ) (engine::alongDirection), moves
/// along the demonstrated direction u at the learned speed F and across it at
/// F/R, so that crossing the tube costs R times more.
///
/// The direction field:
/// - every segment between consecutive samples adds its unit tangent to the
///   cells it crosses (the cells rasteriseInto marks);
/// - a demonstration cell's vector is the mean of its tangents: its length,
///   the mean resultant length of circular statistics, is 1 where every
///   tangent agrees, about 0.7 where two cross at a right angle and 0 where
///   they are opposite;
/// - the vectors are carried over the tube (F_demo > sat) along the
///   characteristics of a wave from the demonstration cells
///   (solvers::extendFromSources: each tube cell gets a weighted mean of the
///   vectors of the cells its wave came from, so each cell takes its nearest
///   demonstrations' direction);
/// - a cell whose vector w has length |w| ≥ agreementFull gets the full ratio
///   R, below agreementNone none (M = I), linearly between: where
///   demonstrations cross or disagree the motion stays isotropic.
/// Outside the tube M = I (sat, isotropic, as the paper).
///
/// Cost: one pass over the grid to find the tube; then, on the box that
/// holds the tube and the demonstrations' cells (engine::BoxFrame: an arc
/// along a periodic axis), one isotropic wave over the tube's cells (O(t log t)
/// for a marcher, t tube cells), N extensions and a metric per tube cell:
/// passes over that box, not the whole grid.

#include "eikon/engine/sym_matrix.hpp"
#include "eikon/fml/experience.hpp"
#include "eikon/solvers/eikonal_solver.hpp"
#include "eikon/solvers/param_set.hpp"

#include <cstdint>
#include <string>
#include <string_view>

namespace eikon::fml {

/// How the second wave measures a step.
enum class MetricKind {
  Isotropic,    ///< the paper: |dx| / F
  Anisotropic,  ///< along the demonstrated direction at F, across it at F / R
};

/// The kind's name ("isotropic", "anisotropic"): on the command line, in Python, in model files.
constexpr std::string_view toString(MetricKind m) { return m == MetricKind::Anisotropic ? "anisotropic" : "isotropic"; }

/// @brief The kind named @p name.
/// @throw eikon::InvalidArgument "WHAT must be 'isotropic' or 'anisotropic', got 'NAME'".
MetricKind parseMetricKind(std::string_view name, std::string_view what = "metric");

/// Mean resultant lengths: at or above the first full anisotropy, at or below the
/// second none. Two directions at a right angle give 0.707: isotropic.
inline constexpr double agreementFull = 0.95;
inline constexpr double agreementNone = 0.75;

/// Options of the direction-aware metric.
struct DirectionOptions {
  double anisotropy = 10.0;      ///< R, in [1, engine::maxAnisotropyRatio]
  std::string solver = "auto";   ///< registered solver for the wave that carries the directions (its defaults)
  solvers::SolveOptions solveOptions;
};

/// @brief The metric field over @p demoVelocity's grid for @p experience (see the file comment).
/// @tparam GridT the field grid (DenseGrid or TiledGrid of double).
/// @param demoVelocity F_demo: in (sat, 1] in the tube, sat outside.
/// @param sat the learn's sat: cells with F_demo <= sat are outside the tube.
/// @throw eikon::InvalidArgument if the anisotropy is out of range, or as the solver registry and solve.
template <class GridT>
typename GridT::template Rebind<engine::SymMatrix<GridT::dims>> demonstrationMetric(
    const Experience<GridT::dims>& experience, const GridT& demoVelocity, double sat, const DirectionOptions& options);

/// @brief Why @p m is not a metric demonstrationMetric can learn with ratio
/// @p anisotropy ("" if it is): its eigenvalues must lie in [1, R²] (to a
/// relative 1e-9), as u uᵀ + r² (I − u uᵀ) with 1 <= r <= R has them. The
/// model loader's check of a stored metric; M must be symmetric positive
/// definite already (solvers::metricDefect).
template <int N>
std::string learnedMetricDefect(const engine::SymMatrix<N>& m, double anisotropy);

/// @brief @p metric with M = I at every cell whose scheme stencil (the cells
/// c ± e_k of Mirebeau's decomposition, solvers/metric_stencil.hpp) reaches
/// across or into an obstacle cell of @p obstacles: the Riemannian scheme
/// would read T across a wall there, and a descent could not follow.
/// Cells where @p metric is the identity are left as they are.
/// Cost: one decomposition and 2·terms segment walks per anisotropic cell.
/// @throw eikon::InvalidArgument if the layouts differ.
template <class GridT>
typename GridT::template Rebind<engine::SymMatrix<GridT::dims>> metricAvoidingObstacles(
    const typename GridT::template Rebind<engine::SymMatrix<GridT::dims>>& metric,
    const typename GridT::template Rebind<std::uint8_t>& obstacles);

}  // namespace eikon::fml
