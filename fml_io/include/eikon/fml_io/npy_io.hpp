#pragma once
/// @file
/// @brief NumPy .npy arrays: the format of every field a model directory holds.
///
/// Writing goes through xtensor's xnpy (float64, C order, format 1.0); reading
/// is eikon's own, bounding every size by the file's, since .npy files come
/// from users.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace eikon::fml_io {

/// An array as read: its extents and its values in C (row-major) order.
struct NpyArray {
  std::vector<std::int64_t> shape;
  std::vector<double> values;
};

/// @brief Reads a float32 or float64 array (either memory order, format 1.0 to
/// 3.0) as doubles in C order. O(file size) time; allocates no more than the
/// file's size (a header claiming more data than follows is an error).
/// @throw eikon::IoError naming the file and what is wrong with it.
NpyArray readNpy(const std::string& path);

/// @brief readNpy, then a check that the array has @p shape: how a field
/// given for a grid (a speed, the values to extend) is read.
/// @param what the file's role, first in the message ("speed file").
/// @throw eikon::IoError as readNpy; eikon::InvalidArgument
///        "WHAT 'PATH' has shape 3x4 but the grid is 4x3".
NpyArray readNpyOfShape(const std::string& path, const std::vector<std::int64_t>& shape, std::string_view what);

/// @brief Writes float64 values in C order to exactly @p path (created or
/// truncated; for all-or-nothing output pass a staged path).
/// @param values prod(shape) doubles in C order.
/// @throw eikon::IoError naming @p path on any failure (a full disk included).
void writeNpy(const std::string& path, const std::vector<std::int64_t>& shape, const double* values);
/// As above, for float values: a float32 ('<f4') file.
void writeNpy(const std::string& path, const std::vector<std::int64_t>& shape, const float* values);

}  // namespace eikon::fml_io
