#pragma once
/// @file
/// @brief The median of a sample, as every timing table of the project reports it.

#include <vector>

namespace eikon::engine {

/// @brief The median of @p values: the middle value for an odd count, the mean
/// of the two middle values for an even count (the textbook definition, as in
/// numpy.median). NaNs are not supported (their order is undefined).
/// @param values the sample, taken by value (it is partially reordered).
/// @return the median.
/// @throw eikon::InvalidArgument if @p values is empty: an empty sample has no median.
/// Complexity: O(n) (selection, not a full sort).
double median(std::vector<double> values);

}  // namespace eikon::engine
