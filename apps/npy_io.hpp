#pragma once
// NumPy .npy reading and writing for the command line: writing with xtensor's
// xnpy, reading with a reader of our own that bounds every size by the file's.

#include <cstdint>
#include <string>
#include <vector>

namespace eikon::apps {

struct NpyArray {
  std::vector<std::int64_t> shape;
  std::vector<double> values;  // C order
};

/// Reads a float32 or float64 array (either memory order) as doubles in C order.
/// Throws eikon::IoError naming the file on any failure; allocates no more
/// than the file's size (a header claiming more data than follows is an error).
NpyArray readNpy(const std::string& path);

/// Writes float64 values in C order to exactly @p path (stage it with
/// StagedOutputs for all-or-nothing output). Throws eikon::IoError on any failure.
void writeNpy(const std::string& path, const std::vector<std::int64_t>& shape, const double* values);

}  // namespace eikon::apps
