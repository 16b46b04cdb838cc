#pragma once
// What the eikon.fml bindings share: the observer every model's solves report
// to, the GIL-free runner with Ctrl-C, and the conversions of Python values
// (demonstrations, points, obstacles, options) into eikon's. Each conversion
// defers the range checks to the library's own check functions.

#include "py_common.hpp"

#include "eikon/engine/dense_grid.hpp"
#include "eikon/engine/grid_convert.hpp"
#include "eikon/fml/fml_model.hpp"
#include "eikon/fml/rasterise.hpp"
#include "eikon/fml_io/demonstrations_io.hpp"

#include <exception>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace eikon::python {

/// @brief The observer every model's LearnOptions point to: it forwards to the
/// observer of the calling thread's current Python call (a ScopedObserver),
/// none outside one. A model outlives the call that learned it, and its later
/// solves (set_obstacles, a query's own wave) poll through the options it
/// keeps, so the pointer they hold must stay valid: this object lives for the
/// whole process. Worker threads of a parallel solve see no observer, which
/// is what InterruptObserver does for them anyway.
class CallObserver final : public solvers::SolveObserver {
 public:
  static CallObserver& instance();
  void progress(const solvers::SolveProgress& p) override;
  bool cancelled() override;

  /// Makes @p observer the calling thread's current observer while it lives.
  class Scope {
   public:
    explicit Scope(solvers::SolveObserver& observer);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    solvers::SolveObserver* previous_;
  };
};

/// @brief Runs @p fn (which must not touch Python objects) with the GIL
/// released and Ctrl-C stopping its solves; returns what it returns. Raises
/// KeyboardInterrupt (or what a signal handler raised) if one fired, in
/// preference to the exception the interrupted work may have thrown.
template <class FnT>
auto runReleased(FnT&& fn) {
  using R = std::invoke_result_t<FnT&>;
  InterruptObserver interrupt;
  std::exception_ptr error;
  std::conditional_t<std::is_void_v<R>, bool, std::optional<R>> result{};
  {
    py::gil_scoped_release release;
    const CallObserver::Scope scope(interrupt);
    try {
      if constexpr (std::is_void_v<R>) {
        fn();
      } else {
        result.emplace(fn());
      }
    } catch (...) {
      error = std::current_exception();
    }
  }
  interrupt.raiseIfInterrupted();
  if (error) std::rethrow_exception(error);
  if constexpr (!std::is_void_v<R>) return std::move(*result);
}

/// A file path from a str or an os.PathLike.
/// @throw eikon::InvalidArgument naming @p what otherwise.
std::string toPath(py::handle v, const std::string& what);
/// Whether @p v is a str or an os.PathLike.
bool isPath(py::handle v);


/// A number, or nullopt for None.
std::optional<double> toOptionalDouble(py::handle v, const std::string& what);



/// Cells per axis from an int (every axis) or a sequence of ints; None: nullopt.
/// The count of axes is checked by fml::workspaceSpec.
std::optional<std::vector<std::int64_t>> toGridCells(py::handle v, int dims);

/// @brief An obstacle box or ball as given in Python (before the dimension is
/// known): eikon.fml.Box and eikon.fml.Ball.
struct PyBox {
  std::vector<double> lo, hi;
};
struct PyBall {
  std::vector<double> centre;
  double radius = 0;
};

/// A coordinate list of a box or ball: a sequence of 2 to 4 numbers.
std::vector<double> toCoordinates(py::handle v, const std::string& what);

/// @brief A demonstration set from Python: a path (.csv, .mat), an
/// eikon.fml.Demonstrations, one (n x d) array, a (k x n x d) array, or a
/// sequence of (n_i x d) arrays, with optional per-demonstration times and
/// coordinate names (for arrays only).
/// @throw eikon::InvalidArgument naming the offending demonstration and value.
fml_io::DemoSet toDemoSet(py::handle demos, py::handle times, py::handle names);

/// @brief @p v as an N-D world point (a sequence or array of N numbers),
/// every coordinate checked by engine::requireCoordinate.
template <int N>
engine::WorldPoint<N> toWorldPoint(py::handle v, const std::string& what) {
  const auto c = toCoordinates(v, what);
  if (c.size() != static_cast<std::size_t>(N)) {
    throw InvalidArgument(what + " has " + std::to_string(c.size()) + " coordinates; the model is " + std::to_string(N) +
                          "-D");
  }
  engine::WorldPoint<N> p;
  for (int a = 0; a < N; ++a) {
    p[a] = engine::requireCoordinate(c[static_cast<std::size_t>(a)], what + " coordinate " + std::to_string(a));
  }
  return p;
}

/// @brief Points as rows of @p n numbers, flat, row after row: a (k, n)
/// array (read at once) or a sequence of k points.
/// @throw eikon::InvalidArgument naming @p what and the row at fault.
std::vector<double> toPointRows(py::handle v, int n, const std::string& what);

/// @brief @p v as N-D points (see toPointRows), each coordinate checked by
/// engine::requireCoordinate. Callers bound the count first (py::len).
template <int N>
std::vector<engine::WorldPoint<N>> toWorldPoints(py::handle v, const std::string& what) {
  const std::vector<double> flat = toPointRows(v, N, what);
  std::vector<engine::WorldPoint<N>> out(flat.size() / N);
  for (std::size_t k = 0; k < out.size(); ++k) {
    for (int a = 0; a < N; ++a) {
      const double x = flat[k * N + static_cast<std::size_t>(a)];
      if (!engine::isCoordinate(x)) {
        engine::requireCoordinate(x, what + "[" + std::to_string(k) + "] coordinate " + std::to_string(a));
      }
      out[k][a] = x;
    }
  }
  return out;
}

/// @brief The obstacles of a learn or set_obstacles call: a mask array of the
/// grid's shape (non-zero: obstacle), Box and Ball shapes, or a list of them
/// (their union). Read with the GIL held; build() runs without it.
template <int N>
class ObstacleRequest {
 public:
  /// @throw eikon::InvalidArgument naming @p what: a mask of another shape, a
  ///        NaN in it, a non-numeric dtype, a shape of another dimension.
  ObstacleRequest(py::handle v, const engine::GridGeometry<N>& g, const std::string& what);

  bool any() const { return any_; }
  /// The occupancy of the grid (nullopt if no obstacle was given), as @p MaskT.
  template <class MaskT>
  std::optional<MaskT> build() const {
    if (!any_) return std::nullopt;
    engine::DenseGrid<std::uint8_t, N> mask = mask_ ? *mask_ : engine::DenseGrid<std::uint8_t, N>(geometry_, 0);
    fml::rasteriseObstaclesInto<N>(mask, boxes_, balls_);
    if constexpr (std::is_same_v<MaskT, engine::DenseGrid<std::uint8_t, N>>) {
      return mask;
    } else {
      return engine::convertGrid<MaskT>(mask, 0);
    }
  }

 private:
  void add(py::handle item, const std::string& what);
  void addMask(py::handle v, const std::string& what);

  engine::GridGeometry<N> geometry_;
  std::optional<engine::DenseGrid<std::uint8_t, N>> mask_;
  std::vector<fml::Box<N>> boxes_;
  std::vector<fml::Ball<N>> balls_;
  bool any_ = false;
};

extern template class ObstacleRequest<2>;
extern template class ObstacleRequest<3>;
extern template class ObstacleRequest<4>;

/// An (n, d) float64 array of points.
template <int N>
py::array_t<double> pointsArray(const std::vector<engine::WorldPoint<N>>& points) {
  py::array_t<double> out(std::vector<py::ssize_t>{static_cast<py::ssize_t>(points.size()), N});
  double* dst = out.mutable_data();
  for (const auto& p : points) {
    for (int a = 0; a < N; ++a) *dst++ = p[a];
  }
  return out;
}

/// A 1-D float64 array of @p values.
py::array_t<double> vectorArray(const std::vector<double>& values);

/// eikon.fml.Demonstrations: a demonstration set as read or given, immutable.
struct PyDemonstrations {
  fml_io::DemoSet set;
  /// The coordinate names: as given or read, else x1..xd.
  std::vector<std::string> names() const;
};

/// The coordinate names x1..xN a model without stored names gets (as fml_io's loader does).
std::vector<std::string> defaultNames(int dims);

/// @brief eikon.fml.Geometry: the placement of a model's grid in the world,
/// with the conversions between world points and cells.
class PyGeometry {
 public:
  template <int N>
  explicit PyGeometry(const engine::GridGeometry<N>& g)
      : dims_(N),
        shape_(g.shape().begin(), g.shape().end()),
        spacing_(g.spacing().begin(), g.spacing().end()),
        origin_(g.origin().data(), g.origin().data() + N),
        periodic_(g.periodicity().begin(), g.periodicity().end()) {}

  int dims() const { return dims_; }
  const std::vector<std::int64_t>& shape() const { return shape_; }
  const std::vector<double>& spacing() const { return spacing_; }
  const std::vector<double>& origin() const { return origin_; }
  /// Per axis, whether it wraps around.
  const std::vector<bool>& periodic() const { return periodic_; }
  /// The nearest cell: a tuple for one point, a (k, d) int64 array for a (k, d) array.
  py::object cellOf(py::handle points) const;
  /// Cell centres: a (d,) array for one cell, a (k, d) array for a (k, d) array of cells.
  py::object worldOf(py::handle cells) const;
  bool contains(py::handle cell) const;
  /// The cell centres' coordinates along each axis.
  py::tuple axes() const;
  std::string repr() const;
  bool operator==(const PyGeometry& o) const {
    return shape_ == o.shape_ && spacing_ == o.spacing_ && origin_ == o.origin_ && periodic_ == o.periodic_;
  }

  template <int N>
  engine::GridGeometry<N> as() const {
    engine::Coord<N> shape;
    std::array<double, N> h;
    engine::WorldPoint<N> o;
    engine::Periodicity<N> periodic{};
    for (int a = 0; a < N; ++a) {
      shape[a] = shape_[static_cast<std::size_t>(a)];
      h[a] = spacing_[static_cast<std::size_t>(a)];
      o[a] = origin_[static_cast<std::size_t>(a)];
      periodic[a] = periodic_[static_cast<std::size_t>(a)];
    }
    return engine::GridGeometry<N>(shape, h, o, periodic);
  }

 private:
  int dims_;
  std::vector<std::int64_t> shape_;
  std::vector<double> spacing_, origin_;
  std::vector<bool> periodic_;
};

/// @brief Readies @p dir for a model: missing (made), empty, or an eikon model
/// (its model files are removed, other files kept).
/// @throw eikon::IoError if it is a file, or a non-empty directory that is not a model.
void prepareModelDirectory(const std::string& dir);

}  // namespace eikon::python
