#pragma once
// What every binding of the Python module shares: the exceptions, the Ctrl-C
// observer, NumPy arrays in and out, and the checks that turn Python values
// into eikon's (each defers to the library's one range check).

#include "eikon/engine/dense_grid.hpp"
#include "eikon/engine/grid_convert.hpp"
#include "eikon/engine/grid_geometry.hpp"
#include "eikon/engine/ranges.hpp"
#include "eikon/error.hpp"
#include "eikon/solvers/eikonal_solver.hpp"

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <array>
#include <chrono>
#include <cstring>
#include <string>
#include <vector>

namespace eikon::python {

namespace py = pybind11;

/// Creates eikon.Error, InvalidArgument (also a ValueError), ResourceError (a
/// MemoryError), IoError (an OSError) and maps the C++ exceptions onto them.
void registerErrors(py::module_& m);

/// @brief Polls Python's signal handlers during a solve or learn, so that
/// Ctrl-C stops it: from the main thread only (where Python runs its handlers),
/// at most every 100 ms, taking the GIL just for the check, so that another
/// Python thread keeps running meanwhile. Create it with the GIL held.
class InterruptObserver final : public solvers::SolveObserver {
 public:
  InterruptObserver();
  ~InterruptObserver() override;
  InterruptObserver(const InterruptObserver&) = delete;
  InterruptObserver& operator=(const InterruptObserver&) = delete;

  bool cancelled() override;
  /// With the GIL held, after the solve: raises what a signal handler raised
  /// (KeyboardInterrupt for Ctrl-C) as a Python exception, if one did.
  void raiseIfInterrupted();

 private:
  bool mainThread_ = false;
  std::chrono::steady_clock::time_point next_;
  PyObject* type_ = nullptr;
  PyObject* value_ = nullptr;
  PyObject* trace_ = nullptr;
};

/// A JSON value as the Python value it reads as (dict, list, str, int, float, bool, None).
py::object toPython(const nlohmann::json& j);

/// repr(v) as text, for messages.
std::string reprText(py::handle v);

/// An integer (Python's or NumPy's, not a bool). @throw eikon::InvalidArgument naming @p what.
std::int64_t toInteger(py::handle v, const std::string& what);

/// Solver parameters from a dict of names to numbers or strings (None: none).
solvers::ParamSet toSolverParams(py::handle v);

/// threads (None: 0, OpenMP's default), checked by solvers::checkThreads.
int toThreads(py::handle v);

/// @brief A real number from Python.
/// @throw eikon::InvalidArgument naming @p what if @p v is not a number.
double toDouble(py::handle v, const std::string& what);

/// @brief @p v as N numbers: one number for every axis, or a sequence of N.
/// @throw eikon::InvalidArgument naming @p what otherwise.
template <int N>
std::array<double, N> perAxis(py::handle v, const std::string& what, bool scalarAllowed = true) {
  std::array<double, N> out{};
  if (scalarAllowed && (py::isinstance<py::float_>(v) || py::isinstance<py::int_>(v) ||
                        (py::isinstance<py::array>(v) && py::reinterpret_borrow<py::array>(v).ndim() == 0))) {
    out.fill(toDouble(v, what));
    return out;
  }
  if (!py::isinstance<py::sequence>(v) && !py::isinstance<py::array>(v)) {
    throw InvalidArgument(what + " must be a number or a sequence of " + std::to_string(N) + " numbers, got " +
                          std::string(py::str(py::type::handle_of(v).attr("__name__"))));
  }
  const py::sequence seq = py::reinterpret_borrow<py::sequence>(py::module_::import("builtins").attr("list")(v));
  if (seq.size() != static_cast<std::size_t>(N)) {
    throw InvalidArgument(what + " has " + std::to_string(seq.size()) + " values; the grid is " + std::to_string(N) +
                          "-D");
  }
  for (int a = 0; a < N; ++a) out[a] = toDouble(seq[static_cast<std::size_t>(a)], what);
  return out;
}

/// One flag of `periodic`: a bool, a NumPy bool or the integers 0 and 1.
/// @throw eikon::InvalidArgument naming @p what for anything else.
bool toFlag(py::handle v, const std::string& what);

/// @brief scikit-fmm's `periodic`: None or a bool for every axis, or a
/// sequence of N of them, one per axis.
/// @throw eikon::InvalidArgument naming `periodic` for another type or length.
template <int N>
engine::Periodicity<N> periodicOf(py::handle v) {
  engine::Periodicity<N> out{};
  if (v.is_none()) return out;
  if (!py::isinstance<py::sequence>(v) && !(py::isinstance<py::array>(v) && py::reinterpret_borrow<py::array>(v).ndim() > 0)) {
    out.fill(toFlag(v, "periodic"));
    return out;
  }
  const py::sequence seq = py::reinterpret_borrow<py::sequence>(py::module_::import("builtins").attr("list")(v));
  if (seq.size() != static_cast<std::size_t>(N)) {
    throw InvalidArgument("periodic has " + std::to_string(seq.size()) + " values; the grid is " + std::to_string(N) +
                          "-D");
  }
  for (int a = 0; a < N; ++a) out[a] = toFlag(seq[static_cast<std::size_t>(a)], "periodic");
  return out;
}

/// @brief The geometry of an array of @p shape with Python's spacing (number or
/// per axis), origin (None: zero) and periodic axes (periodicOf), checked by
/// GridGeometry's own checks.
template <int N>
engine::GridGeometry<N> geometryOf(const engine::Coord<N>& shape, py::handle spacing, py::handle origin,
                                   py::handle periodic = py::none()) {
  const std::array<double, N> h = perAxis<N>(spacing, "spacing");
  engine::WorldPoint<N> o = engine::WorldPoint<N>::Zero();
  if (!origin.is_none()) {
    const auto v = perAxis<N>(origin, "origin");
    for (int a = 0; a < N; ++a) o[a] = v[a];
  }
  return engine::GridGeometry<N>(shape, h, o, periodicOf<N>(periodic));
}

/// @brief A NumPy array of numbers (float, integer or bool dtypes) to be read
/// as @p ValueT (double: float64; float: float32) in C order: the caller's
/// memory when it already is (an ndarray of that dtype, C-contiguous,
/// aligned), else one converted copy, made by materialise() once the memory
/// guard has weighed it. Holds the arrays.
template <class ValueT>
class FieldArray {
 public:
  /// @throw eikon::InvalidArgument naming @p what for an object that is not
  ///        array-like, a masked array, a non-numeric dtype, or a dimension
  ///        outside 2 to 4.
  FieldArray(py::handle v, const std::string& what);

  const py::array& source() const { return source_; }
  int ndim() const { return static_cast<int>(source_.ndim()); }
  /// Whether materialise() copies (false: the caller's memory is read as it is).
  bool needsCopy() const { return needsCopy_; }
  /// Makes the copy if one is needed; data() is valid only afterwards.
  void materialise();
  const ValueT* data() const { return static_cast<const ValueT*>(array_.data()); }

 private:
  py::array source_;
  py::array array_;
  bool needsCopy_ = false;
  bool copied_ = false;
};

using Float64Array = FieldArray<double>;
using Float32Array = FieldArray<float>;

/// @brief The array-like @p v as an ndarray (numpy.asanyarray), checked as
/// FieldArray checks it.
/// @throw eikon::InvalidArgument as FieldArray's constructor.
py::array numericArray(py::handle v, const std::string& what);

/// The shape of @p a as a cell count per axis.
template <int N>
engine::Coord<N> shapeOf(const py::array& a) {
  engine::Coord<N> c;
  for (int k = 0; k < N; ++k) c[k] = static_cast<std::int64_t>(a.shape(k));
  return c;
}

/// A new, uninitialised C-order NumPy array of @p shape.
template <class T, int N>
py::array_t<T> newArray(const engine::Coord<N>& shape) {
  std::vector<py::ssize_t> dims(shape.begin(), shape.end());
  return py::array_t<T>(dims);
}

/// A new C-order NumPy array holding the values of @p grid (dense or tiled).
template <class GridT>
py::array_t<typename GridT::value_type> toNumpy(const GridT& grid) {
  using T = typename GridT::value_type;
  constexpr int n = GridT::dims;
  auto out = newArray<T, n>(grid.geometry().shape());
  auto view = engine::DenseGrid<T, n>::borrow(engine::DenseLayout<n>(grid.geometry()), out.mutable_data());
  engine::copyValues(grid, view);
  return out;
}

}  // namespace eikon::python
