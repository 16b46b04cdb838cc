#pragma once
/// @file
/// @brief Distances between paths, for scoring a reproduced motion against a demonstration.
///
/// The motion-learning literature reports several incompatible metrics; each
/// function below states which definition (and which normalisation) it follows
/// so that numbers can be compared with the paper or toolbox they come from.
/// Every point distance is Euclidean in world coordinates.

#include "eikon/engine/coord.hpp"

#include <cstddef>
#include <vector>

namespace eikon::fml {

/// A polyline: points in world coordinates, in order of travel.
template <int N>
using Path = std::vector<engine::WorldPoint<N>>;

/// Sum of the lengths of the path's segments; 0 for a path of 0 or 1 point.
template <int N>
double pathLength(const Path<N>& path);

/// @brief `count` points equally spaced in arc length along the polyline.
///
/// Lets paths sampled at different rates (or with pauses, i.e. repeated points)
/// be compared point by point. The first and last points are the path's own
/// first and last points, copied exactly; zero-length segments are skipped. A path
/// of zero length (one point, or all points equal) gives `count` copies of its
/// first point.
/// @param path  the polyline, at least one point.
/// @param count number of output points, at least 2.
/// @throw eikon::InvalidArgument if the path is empty or `count` < 2.
template <int N>
Path<N> resampleByArcLength(const Path<N>& path, std::size_t count);

/// @brief Discrete Fréchet distance.
///
/// Eiter & Mannila, "Computing discrete Fréchet distance", Tech. Rep.
/// CD-TR 94/64, TU Wien, 1994: the smallest, over monotone couplings of the two
/// point sequences that pair first with first and last with last, of the largest
/// paired distance. O(|a| |b|) time, O(min(|a|, |b|)) memory. Symmetric. Being
/// discrete, it exceeds the continuous Fréchet distance by up to the sampling gap.
/// @throw eikon::InvalidArgument if either path is empty.
template <int N>
double discreteFrechet(const Path<N>& a, const Path<N>& b);

/// Dynamic-time-warping cost under two normalisations.
struct DtwDistance {
  double sum;       ///< D(n, m): the raw sum over the optimal warping path (ds-opt toolbox convention).
  double perPoint;  ///< sum / reference.size() (CONDOR convention: per evaluated reference point).
};

/// @brief Dynamic time warping with Euclidean point cost.
///
/// The plain recurrence, without window, slope constraint or diagonal weight:
/// D(i, j) = ‖x_i − y_j‖ + min(D(i−1, j), D(i, j−1), D(i−1, j−1)), D(1, 1) = ‖x_1 − y_1‖.
/// `sum` is symmetric in its arguments; `perPoint` is not, since it divides by
/// the reference's size. O(|reference| |query|) time, O(|query|) memory.
/// @param reference the demonstration, x_1..x_n.
/// @param query     the reproduction, y_1..y_m.
/// @throw eikon::InvalidArgument if either path is empty.
template <int N>
DtwDistance dtwDistance(const Path<N>& reference, const Path<N>& query);

/// @brief Swept error area between two equally long, time-aligned 2-D paths.
///
/// Khansari-Zadeh & Billard, "Learning control Lyapunov function to ensure
/// stability of dynamical system-based robot reaching motions", Robotics and
/// Autonomous Systems 62(6), 2014, Eq. 14: the sum over t = 1..T−1 of the area
/// of the quadrilateral [a_t, a_{t+1}, b_{t+1}, b_t]. Each area is the absolute
/// shoelace sum over 2, as MATLAB's polyarea computes it, so a quadrilateral
/// whose sides cross (the paths swap sides within one step) counts the
/// difference of its two lobes, not their total.
/// @throw eikon::InvalidArgument naming both sizes unless a.size() == b.size() >= 1.
double sweptErrorArea(const Path<2>& a, const Path<2>& b);

/// @brief Symmetric discrete Hausdorff distance between the two point sets.
///
/// max(max_i min_j ‖a_i − b_j‖, max_j min_i ‖a_i − b_j‖); ignores the order of
/// the points, so it never exceeds discreteFrechet(a, b). O(|a| |b|) time.
/// @throw eikon::InvalidArgument if either path is empty.
template <int N>
double hausdorffDistance(const Path<N>& a, const Path<N>& b);

extern template double pathLength<2>(const Path<2>&);
extern template double pathLength<3>(const Path<3>&);
extern template double pathLength<4>(const Path<4>&);
extern template Path<2> resampleByArcLength<2>(const Path<2>&, std::size_t);
extern template Path<3> resampleByArcLength<3>(const Path<3>&, std::size_t);
extern template Path<4> resampleByArcLength<4>(const Path<4>&, std::size_t);
extern template double discreteFrechet<2>(const Path<2>&, const Path<2>&);
extern template double discreteFrechet<3>(const Path<3>&, const Path<3>&);
extern template double discreteFrechet<4>(const Path<4>&, const Path<4>&);
extern template DtwDistance dtwDistance<2>(const Path<2>&, const Path<2>&);
extern template DtwDistance dtwDistance<3>(const Path<3>&, const Path<3>&);
extern template DtwDistance dtwDistance<4>(const Path<4>&, const Path<4>&);
extern template double hausdorffDistance<2>(const Path<2>&, const Path<2>&);
extern template double hausdorffDistance<3>(const Path<3>&, const Path<3>&);
extern template double hausdorffDistance<4>(const Path<4>&, const Path<4>&);

}  // namespace eikon::fml
