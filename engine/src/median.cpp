#include "eikon/engine/median.hpp"

#include "eikon/error.hpp"

#include <algorithm>

namespace eikon::engine {

double median(std::vector<double> values) {
  if (values.empty()) throw InvalidArgument("median: the sample is empty");
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  if (values.size() % 2 == 1) return *mid;
  // Even count: *mid is the upper middle value; the lower one is the largest below it.
  const double lower = *std::max_element(values.begin(), mid);
  return 0.5 * (lower + *mid);
}

}  // namespace eikon::engine
