#pragma once
/// @file
/// @brief Demonstrations the project generates itself, for demos and tests
/// that need no data files: smooth S-shaped reaching motions from nearby
/// starts to a common goal at the origin, with a smooth wobble of their own.

#include "eikon/fml/experience.hpp"

#include <cstdint>

namespace eikon::fml {

/// @brief @p count demonstrations of @p samples points each (time stamps 0.01 s
/// apart), starting near (−40, 30, ...) and ending exactly at the origin;
/// deterministic for a given @p seed on every platform.
/// @throw eikon::InvalidArgument unless count ≥ 1 and samples ≥ 2.
template <int N>
Experience<N> syntheticDemonstrations(int count = 5, int samples = 400, std::uint64_t seed = 1);

extern template Experience<2> syntheticDemonstrations<2>(int, int, std::uint64_t);
extern template Experience<3> syntheticDemonstrations<3>(int, int, std::uint64_t);
extern template Experience<4> syntheticDemonstrations<4>(int, int, std::uint64_t);

}  // namespace eikon::fml
