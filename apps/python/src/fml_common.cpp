#include "fml_common.hpp"

#include "eikon/engine/with_dims.hpp"
#include "eikon/fml_io/model_io.hpp"

#include <filesystem>
#include <limits>
#include <sstream>

namespace eikon::python {

namespace {

namespace fs = std::filesystem;

// The observer of the current Python call on this thread (none outside one).
thread_local solvers::SolveObserver* currentObserver = nullptr;


std::string typeName(py::handle v) { return std::string(py::str(py::type::handle_of(v).attr("__name__"))); }

std::string shapeText(const py::array& a) { return std::string(py::str(py::getattr(a, "shape"))); }

bool isStringLike(py::handle v) { return py::isinstance<py::str>(v) || py::isinstance<py::bytes>(v); }

// np.asarray(v), or an InvalidArgument naming what for what NumPy refuses (ragged lists...).
py::array asArray(py::handle v, const std::string& what) {
  try {
    return py::module_::import("numpy").attr("asarray")(v);
  } catch (const py::error_already_set& e) {
    throw InvalidArgument(what + " is not array-like: " + std::string(e.what()));
  }
}

void requireNumeric(const py::array& a, const std::string& what, bool boolAllowed) {
  const char kind = a.dtype().kind();
  if (!(kind == 'f' || kind == 'i' || kind == 'u' || (boolAllowed && kind == 'b'))) {
    throw InvalidArgument(what + " has dtype " + std::string(py::str(a.dtype())) + "; give real numbers");
  }
}

py::array_t<double> asFloat64(const py::array& a) {
  return py::module_::import("numpy").attr("ascontiguousarray")(a, py::arg("dtype") = "float64");
}

// One demonstration: an (n, d) array with d in 2..4.
std::vector<std::vector<double>> demoPoints(py::handle v, const std::string& what, int& dims, const std::string& first) {
  const py::array a = asArray(v, what);
  requireNumeric(a, what, false);
  if (a.ndim() != 2) {
    throw InvalidArgument(what + " has shape " + shapeText(a) +
                          "; a demonstration is an (n, d) array of n points in d = 2 to 4 dimensions");
  }
  const auto n = static_cast<std::size_t>(a.shape(0));
  const int d = static_cast<int>(a.shape(1));
  if (d < 2 || d > 4) {
    throw InvalidArgument(what + " has shape " + shapeText(a) + ": " + std::to_string(d) +
                          " coordinates per point; a demonstration is an (n, d) array with d = 2 to 4 (transpose a "
                          "(d, n) array with .T)");
  }
  if (dims != 0 && d != dims) {
    throw InvalidArgument(what + " has " + std::to_string(d) + " coordinates per point; " + first + " has " +
                          std::to_string(dims));
  }
  dims = d;
  const py::array_t<double> f = asFloat64(a);
  const double* src = f.data();
  std::vector<std::vector<double>> points(n, std::vector<double>(static_cast<std::size_t>(d)));
  for (auto& p : points) {
    for (auto& x : p) x = *src++;
  }
  return points;
}

std::vector<double> demoTimes(py::handle v, const std::string& what) {
  if (v.is_none()) return {};
  const py::array a = asArray(v, what);
  requireNumeric(a, what, false);
  if (a.ndim() != 1) throw InvalidArgument(what + " has shape " + shapeText(a) + "; time stamps are a 1-D array");
  const py::array_t<double> f = asFloat64(a);
  return std::vector<double>(f.data(), f.data() + f.size());
}

}  // namespace

CallObserver& CallObserver::instance() {
  static CallObserver observer;
  return observer;
}

void CallObserver::progress(const solvers::SolveProgress& p) {
  if (currentObserver != nullptr) currentObserver->progress(p);
}

bool CallObserver::cancelled() { return currentObserver != nullptr && currentObserver->cancelled(); }

CallObserver::Scope::Scope(solvers::SolveObserver& observer) : previous_(currentObserver) {
  currentObserver = &observer;
}

CallObserver::Scope::~Scope() { currentObserver = previous_; }

bool isPath(py::handle v) { return py::isinstance<py::str>(v) || py::hasattr(v, "__fspath__"); }

std::string toPath(py::handle v, const std::string& what) {
  if (!isPath(v)) throw InvalidArgument(what + " must be a path (str or os.PathLike), got " + reprText(v));
  const py::object p = py::module_::import("os").attr("fspath")(v);
  if (!py::isinstance<py::str>(p)) throw InvalidArgument(what + " must be a text path, got " + reprText(p));
  return p.cast<std::string>();
}

std::optional<double> toOptionalDouble(py::handle v, const std::string& what) {
  if (v.is_none()) return std::nullopt;
  return toDouble(v, what);
}

std::optional<std::vector<std::int64_t>> toGridCells(py::handle v, int dims) {
  if (v.is_none()) return std::nullopt;
  if (py::isinstance<py::int_>(v) || (PyIndex_Check(v.ptr()) && !py::isinstance<py::sequence>(v))) {
    return std::vector<std::int64_t>(static_cast<std::size_t>(dims), toInteger(v, "grid"));
  }
  if (!py::isinstance<py::sequence>(v) && !py::isinstance<py::array>(v)) {
    throw InvalidArgument("grid must be cells per axis (an int or a sequence of ints), got " + reprText(v));
  }
  std::vector<std::int64_t> cells;
  for (const py::handle c : v) cells.push_back(toInteger(c, "grid"));
  return cells;
}

std::vector<double> toCoordinates(py::handle v, const std::string& what) {
  if (isStringLike(v) || (!py::isinstance<py::sequence>(v) && !py::isinstance<py::array>(v))) {
    throw InvalidArgument(what + " must be a point (a sequence of numbers), got " + reprText(v));
  }
  if (py::isinstance<py::array>(v) && py::reinterpret_borrow<py::array>(v).ndim() != 1) {
    throw InvalidArgument(what + " must be a point (a 1-D array), got an array of shape " +
                          shapeText(py::reinterpret_borrow<py::array>(v)));
  }
  std::vector<double> out;
  for (const py::handle x : v) out.push_back(toDouble(x, what));
  return out;
}

std::vector<double> toPointRows(py::handle v, int n, const std::string& what) {
  const std::string form = "a (k, " + std::to_string(n) + ") array or a list of points";
  if (isStringLike(v) || (!py::isinstance<py::sequence>(v) && !py::isinstance<py::array>(v))) {
    throw InvalidArgument(what + " must be " + form + ", got " + reprText(v));
  }
  std::vector<double> flat;
  if (py::isinstance<py::array>(v)) {
    const py::array a = py::reinterpret_borrow<py::array>(v);
    requireNumeric(a, what, false);
    if (a.ndim() != 2 || a.shape(1) != n) throw InvalidArgument(what + " must be " + form + ", got shape " + shapeText(a));
    const py::array_t<double> f = asFloat64(a);
    return std::vector<double>(f.data(), f.data() + f.size());
  }
  std::size_t k = 0;
  for (const py::handle row : v) {
    const std::string name = what + "[" + std::to_string(k++) + "]";
    const auto c = toCoordinates(row, name);
    if (c.size() != static_cast<std::size_t>(n)) {
      throw InvalidArgument(name + " has " + std::to_string(c.size()) + " coordinates; the model is " +
                            std::to_string(n) + "-D");
    }
    flat.insert(flat.end(), c.begin(), c.end());
  }
  return flat;
}

fml_io::DemoSet toDemoSet(py::handle demos, py::handle times, py::handle names) {
  if (isPath(demos) || py::isinstance<PyDemonstrations>(demos)) {
    if (!times.is_none() || !names.is_none()) {
      throw InvalidArgument("times and names are for demonstrations given as arrays; a file or an "
                            "eikon.fml.Demonstrations brings its own");
    }
    if (py::isinstance<PyDemonstrations>(demos)) return demos.cast<const PyDemonstrations&>().set;
    const std::string path = toPath(demos, "demos");
    py::gil_scoped_release release;
    return fml_io::readDemonstrations(path);
  }
  std::vector<py::object> items;
  if (py::isinstance<py::array>(demos)) {
    const py::array a = py::reinterpret_borrow<py::array>(demos);
    if (a.ndim() == 2) {
      items.push_back(a);
    } else if (a.ndim() == 3) {
      for (py::ssize_t k = 0; k < a.shape(0); ++k) items.push_back(a[py::int_(k)]);
    } else {
      throw InvalidArgument("demos as an array must have shape (n, d) (one demonstration) or (k, n, d), got " +
                            shapeText(a));
    }
  } else if (py::isinstance<py::sequence>(demos) && !isStringLike(demos)) {
    for (const py::handle item : demos) items.push_back(py::reinterpret_borrow<py::object>(item));
  } else {
    throw InvalidArgument("demos must be a path (.csv, .mat), an eikon.fml.Demonstrations, an (n, d) array or a "
                          "list of them, got " + typeName(demos));
  }
  if (items.empty()) throw InvalidArgument("demos is empty: give at least one (n, d) array of points");
  fml_io::DemoSet set;
  for (std::size_t k = 0; k < items.size(); ++k) {
    set.demos.push_back({demoPoints(items[k], "demos[" + std::to_string(k) + "]", set.dims, "demos[0]"), {}});
  }
  if (!times.is_none()) {
    if (!py::isinstance<py::sequence>(times) || isStringLike(times)) {
      throw InvalidArgument("times must be a list with a 1-D array (or None) per demonstration, got " + reprText(times));
    }
    if (py::len(times) != items.size()) {
      throw InvalidArgument("times has " + std::to_string(py::len(times)) + " entries; there are " +
                            std::to_string(items.size()) + " demonstrations");
    }
    std::size_t k = 0;
    for (const py::handle t : times) {
      set.demos[k].times = demoTimes(t, "times[" + std::to_string(k) + "]");
      ++k;
    }
  }
  if (!names.is_none()) {
    if (!py::isinstance<py::sequence>(names) || isStringLike(names)) {
      throw InvalidArgument("names must be a list of " + std::to_string(set.dims) + " coordinate names, got " +
                            reprText(names));
    }
    for (const py::handle n : names) {
      if (!py::isinstance<py::str>(n)) throw InvalidArgument("names must hold strings, got " + reprText(n));
      set.names.push_back(n.cast<std::string>());
    }
    if (set.names.size() != static_cast<std::size_t>(set.dims)) {
      throw InvalidArgument("names has " + std::to_string(set.names.size()) + " entries; the demonstrations are " +
                            std::to_string(set.dims) + "-D");
    }
  }
  return set;
}

std::vector<std::string> defaultNames(int dims) {
  std::vector<std::string> names;
  for (int a = 0; a < dims; ++a) names.push_back(std::string("x").append(std::to_string(a + 1)));  // append: GCC 12 -Wrestrict (bug 105329)
  return names;
}

std::vector<std::string> PyDemonstrations::names() const {
  return set.names.empty() ? defaultNames(set.dims) : set.names;
}

py::array_t<double> vectorArray(const std::vector<double>& values) {
  py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

template <int N>
ObstacleRequest<N>::ObstacleRequest(py::handle v, const engine::GridGeometry<N>& g, const std::string& what)
    : geometry_(g) {
  if (v.is_none()) return;
  if (py::isinstance<PyBox>(v) || py::isinstance<PyBall>(v) || py::isinstance<py::array>(v)) {
    add(v, what);
    return;
  }
  if (py::isinstance<py::sequence>(v) && !isStringLike(v)) {
    bool items = true;
    for (const py::handle item : v) {
      items = items && (py::isinstance<PyBox>(item) || py::isinstance<PyBall>(item) || py::isinstance<py::array>(item));
    }
    if (!items) {
      addMask(v, what);  // nested lists: a mask
      return;
    }
    std::size_t k = 0;
    for (const py::handle item : v) add(item, what + "[" + std::to_string(k++) + "]");
    return;
  }
  throw InvalidArgument(what + " must be a mask array of the grid's shape, an eikon.fml.Box or Ball, or a list of "
                               "them, got " + typeName(v));
}

template <int N>
void ObstacleRequest<N>::add(py::handle item, const std::string& what) {
  auto point = [&](const std::vector<double>& c, const std::string& name) {
    if (c.size() != static_cast<std::size_t>(N)) {
      throw InvalidArgument(what + ": " + name + " has " + std::to_string(c.size()) + " coordinates; the grid is " +
                            std::to_string(N) + "-D");
    }
    engine::WorldPoint<N> p;
    for (int a = 0; a < N; ++a) p[a] = c[static_cast<std::size_t>(a)];
    return p;
  };
  if (py::isinstance<PyBox>(item)) {
    const auto& b = item.cast<const PyBox&>();
    boxes_.push_back({point(b.lo, "the box's lo"), point(b.hi, "the box's hi")});
    any_ = true;
  } else if (py::isinstance<PyBall>(item)) {
    const auto& b = item.cast<const PyBall&>();
    balls_.push_back({point(b.centre, "the ball's centre"), b.radius});
    any_ = true;
  } else {
    addMask(item, what);
  }
}

template <int N>
void ObstacleRequest<N>::addMask(py::handle v, const std::string& what) {
  const py::module_ np = py::module_::import("numpy");
  if (np.attr("ma").attr("isMaskedArray")(v).cast<bool>()) {
    throw InvalidArgument(what + " is a masked array; give a plain array (non-zero: obstacle)");
  }
  const py::array a = asArray(v, what);
  requireNumeric(a, what, true);
  const auto& shape = geometry_.shape();
  bool same = a.ndim() == N;
  for (int k = 0; same && k < N; ++k) same = a.shape(k) == shape[k];
  if (!same) {
    throw InvalidArgument(what + " is a mask of shape " + shapeText(a) + "; the grid is " +
                          engine::shapeString<N>(shape) + " cells");
  }
  if (a.dtype().kind() == 'f') {
    const py::object nan = np.attr("isnan")(a);
    if (nan.attr("any")().cast<bool>()) {
      const py::tuple cell = py::tuple(np.attr("argwhere")(nan)[py::int_(0)].attr("tolist")());
      throw InvalidArgument(what + ": the value at cell " + std::string(py::str(py::handle(cell))) +
                            " is nan; a mask holds 0 (free) or non-zero (obstacle)");
    }
  }
  const py::array_t<std::uint8_t> occupied =
      np.attr("ascontiguousarray")(np.attr("not_equal")(a, 0), py::arg("dtype") = "uint8");
  if (!mask_) mask_.emplace(geometry_, 0);
  const std::uint8_t* src = occupied.data();
  for (engine::Index i = 0; i < mask_->size(); ++i) (*mask_)[i] = static_cast<std::uint8_t>((*mask_)[i] | src[i]);
  any_ = true;
}

template class ObstacleRequest<2>;
template class ObstacleRequest<3>;
template class ObstacleRequest<4>;

py::object PyGeometry::cellOf(py::handle points) const {
  return engine::withDims(dims_, "geometry", [&]<int N>() -> py::object {
    const engine::GridGeometry<N> g = as<N>();
    if (py::isinstance<py::array>(points) && py::reinterpret_borrow<py::array>(points).ndim() == 2) {
      const auto pts = toWorldPoints<N>(points, "points");
      py::array_t<std::int64_t> out(std::vector<py::ssize_t>{static_cast<py::ssize_t>(pts.size()), N});
      std::int64_t* dst = out.mutable_data();
      for (const auto& p : pts) {
        const auto c = g.nearestCellOf(p);
        for (int a = 0; a < N; ++a) *dst++ = c[a];
      }
      return out;
    }
    const auto c = g.nearestCellOf(toWorldPoint<N>(points, "point"));
    py::tuple t(N);
    for (int a = 0; a < N; ++a) t[static_cast<std::size_t>(a)] = py::int_(c[a]);
    return t;
  });
}

namespace {

template <int N>
engine::Coord<N> toCellIndex(py::handle v, const std::string& what) {
  if (isStringLike(v) || (!py::isinstance<py::sequence>(v) && !py::isinstance<py::array>(v))) {
    throw InvalidArgument(what + " must be a cell index (a tuple of " + std::to_string(N) + " ints), got " + reprText(v));
  }
  const py::list items = py::module_::import("builtins").attr("list")(v);
  if (items.size() != static_cast<std::size_t>(N)) {
    throw InvalidArgument(what + " " + reprText(v) + " has " + std::to_string(items.size()) + " indices; the grid is " +
                          std::to_string(N) + "-D");
  }
  engine::Coord<N> c;
  for (int a = 0; a < N; ++a) c[a] = toInteger(items[static_cast<std::size_t>(a)], what);
  return c;
}

}  // namespace

py::object PyGeometry::worldOf(py::handle cells) const {
  return engine::withDims(dims_, "geometry", [&]<int N>() -> py::object {
    const engine::GridGeometry<N> g = as<N>();
    if (py::isinstance<py::array>(cells) && py::reinterpret_borrow<py::array>(cells).ndim() == 2) {
      const py::array a = py::reinterpret_borrow<py::array>(cells);
      if (a.shape(1) != N) {
        throw InvalidArgument("cells as an array must have shape (k, " + std::to_string(N) + "), got " + shapeText(a));
      }
      std::vector<engine::WorldPoint<N>> pts;
      std::size_t k = 0;
      for (const py::handle row : a) pts.push_back(g.worldOf(toCellIndex<N>(row, "cells[" + std::to_string(k++) + "]")));
      return pointsArray<N>(pts);
    }
    const auto p = g.worldOf(toCellIndex<N>(cells, "cell"));
    return vectorArray(std::vector<double>(p.data(), p.data() + N));
  });
}

bool PyGeometry::contains(py::handle cell) const {
  return engine::withDims(dims_, "geometry", [&]<int N>() { return as<N>().contains(toCellIndex<N>(cell, "cell")); });
}

py::tuple PyGeometry::axes() const {
  py::tuple out(static_cast<std::size_t>(dims_));
  for (int a = 0; a < dims_; ++a) {
    std::vector<double> x(static_cast<std::size_t>(shape_[static_cast<std::size_t>(a)]));
    for (std::size_t i = 0; i < x.size(); ++i) {
      x[i] = origin_[static_cast<std::size_t>(a)] + static_cast<double>(i) * spacing_[static_cast<std::size_t>(a)];
    }
    out[static_cast<std::size_t>(a)] = vectorArray(x);
  }
  return out;
}

std::string PyGeometry::repr() const {
  std::ostringstream s;
  s.precision(17);
  auto list = [&](const auto& v) {
    s << "(";
    for (std::size_t k = 0; k < v.size(); ++k) s << (k ? ", " : "") << v[k];
    s << (v.size() == 1 ? ",)" : ")");
  };
  s << "eikon.fml.Geometry(shape=";
  list(shape_);
  s << ", spacing=";
  list(spacing_);
  s << ", origin=";
  list(origin_);
  s << ")";
  return s.str();
}

void prepareModelDirectory(const std::string& dir) {
  if (dir.empty()) throw IoError("save: the model directory name is empty");
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (!fs::exists(st)) {
    fs::create_directories(dir, ec);
    if (ec) throw IoError("save: cannot create the model directory '" + dir + "': " + ec.message());
    return;
  }
  if (!fs::is_directory(st)) throw IoError("save: '" + dir + "' exists and is not a directory");
  if (fs::is_empty(dir, ec)) return;
  if (!fml_io::isModelDirectory(dir)) {
    throw IoError("save: directory '" + dir +
                  "' exists, is not empty and is not an eikon model; eikon replaces only its own outputs: choose a "
                  "new or empty directory");
  }
  // The old model's files go (its storage or fields may differ); other files stay.
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.is_regular_file() && fml_io::isModelEntry(e.path().filename().string())) {
      fs::remove(e.path(), ec);
      if (ec) throw IoError("save: cannot replace '" + e.path().string() + "': " + ec.message());
    }
  }
  if (ec) throw IoError("save: cannot list '" + dir + "': " + ec.message());
}

}  // namespace eikon::python
