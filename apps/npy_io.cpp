#include "npy_io.hpp"
#include "input_file.hpp"

#include "eikon/error.hpp"

#include <xtensor/xadapt.hpp>
#include <xtensor/xarray.hpp>
#include <xtensor/xnpy.hpp>

#include <fstream>

namespace eikon::apps {

namespace {

template <class T>
NpyArray toArray(xt::detail::npy_file& file) {
  const auto view = file.cast<T>();
  // Assigning to a row-major array reorders a Fortran-order file.
  const xt::xarray<double, xt::layout_type::row_major> c = xt::cast<double>(view);
  NpyArray out;
  for (std::size_t extent : c.shape()) out.shape.push_back(static_cast<std::int64_t>(extent));
  out.values.assign(c.data(), c.data() + c.size());
  return out;
}

}  // namespace

NpyArray readNpy(const std::string& path) {
  requireInputFile(path, maxArrayInputBytes, ".npy array");
  std::ifstream stream(path, std::ios::binary);
  if (!stream) throw IoError("cannot open '" + path + "'");
  try {
    // xnpy's npy_file gives the dtype before the cast; the public load_npy<T>
    // would need one read per candidate type.
    xt::detail::npy_file file = xt::detail::load_npy_file(stream);
    if (!stream) throw IoError("'" + path + "' is truncated: its data is shorter than its header says");
    if (file.m_typestring == "<f8") return toArray<double>(file);
    if (file.m_typestring == "<f4") return toArray<float>(file);
    throw IoError("'" + path + "' holds dtype " + file.m_typestring + "; expected float32 or float64");
  } catch (const IoError&) {
    throw;
  } catch (const std::exception& e) {
    throw IoError("'" + path + "' is not a readable .npy file (" + e.what() + ")");
  }
}

void writeNpy(const std::string& path, const std::vector<std::int64_t>& shape, const double* values) {
  std::vector<std::size_t> extents(shape.begin(), shape.end());
  std::size_t count = 1;
  for (std::size_t e : extents) count *= e;
  std::ofstream stream(path, std::ios::binary | std::ios::trunc);
  if (!stream) throw IoError("cannot write '" + path + "'");
  try {
    // xnpy's writer does not check the stream; this function does.
    xt::detail::dump_npy_stream(stream, xt::adapt(values, count, xt::no_ownership(), extents));
  } catch (const std::exception& e) {
    throw IoError("cannot write '" + path + "' (" + e.what() + ")");
  }
  stream.flush();
  if (!stream) throw IoError("cannot write '" + path + "': the write failed (disk full?)");
  stream.close();
  if (!stream) throw IoError("cannot write '" + path + "': closing it failed");
}

}  // namespace eikon::apps
