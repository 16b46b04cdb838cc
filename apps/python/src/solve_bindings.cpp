// eikon.solvers(), eikon.solve() and eikon.Solver: the solver registry from Python.

#include "py_common.hpp"
#include "solve_bindings.hpp"

#include "eikon/engine/field_error.hpp"
#include "eikon/engine/grid_convert.hpp"
#include "eikon/engine/memory.hpp"
#include "eikon/engine/tiled_grid.hpp"
#include "eikon/engine/with_dims.hpp"
#include "eikon/scenarios/report_json.hpp"
#include "eikon/solvers/registry.hpp"
#include "eikon/solvers/extension.hpp"
#include "eikon/solvers/solve.hpp"

#include <memory>
#include <mutex>
#include <optional>
#include <tuple>

namespace eikon::python {

namespace {

// Everything of a solve call but the speed and the solver.
struct SolveCall {
  py::object sources;
  py::object sourceValues;
  py::object spacing;
  py::object origin;
  py::object periodic;
  py::object threads;
  py::object stopAt;
  py::object timeBudget;
  py::object arrivalLimit;
  bool tiled = false;
  bool exactError = false;
  py::object extend;  // None, or one value per source to extend
  py::object extendOrder;  // None: the solve's order
  py::object precision;    // None (the speed's dtype decides), "float" or "double"
};

template <int N>
engine::Coord<N> toCell(py::handle v, const std::string& what) {
  if (!py::isinstance<py::sequence>(v) && !py::isinstance<py::array>(v)) {
    throw InvalidArgument(what + " must be an index tuple of " + std::to_string(N) + " integers, got " +
                          reprText(v));
  }
  const py::list items = py::module_::import("builtins").attr("list")(v);
  if (items.size() != static_cast<std::size_t>(N)) {
    throw InvalidArgument(what + " " + reprText(v) + " has " + std::to_string(items.size()) +
                          " indices; the grid is " + std::to_string(N) + "-D");
  }
  engine::Coord<N> c;
  for (int a = 0; a < N; ++a) c[a] = toInteger(items[static_cast<std::size_t>(a)], what);
  return c;
}

// One index (a sequence of integers) or many: a sequence of indices, or a (k, N) array.
template <int N>
std::vector<engine::Coord<N>> toCells(py::handle v, const std::string& what) {
  std::vector<engine::Coord<N>> out;
  if (v.is_none()) return out;
  if (py::isinstance<py::array>(v)) {
    const py::array a = py::reinterpret_borrow<py::array>(v);
    if (a.ndim() == 1) return {toCell<N>(a, what)};
    if (a.ndim() != 2 || a.shape(1) != N) {
      throw InvalidArgument(what + " as an array must have shape (k, " + std::to_string(N) + "), got " +
                            std::string(py::str(py::getattr(a, "shape"))));
    }
    const char kind = a.dtype().kind();
    if (kind != 'i' && kind != 'u') {
      throw InvalidArgument(what + " as an array must hold integers, got dtype " + std::string(py::str(a.dtype())));
    }
    // Read in bulk: an interface band can hold millions of cells.
    const auto rows = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(a);
    if (!rows) throw py::error_already_set();
    const std::int64_t* p = rows.data();
    out.resize(static_cast<std::size_t>(a.shape(0)));
    for (auto& c : out) {
      for (int k = 0; k < N; ++k) c[k] = *p++;
    }
    return out;
  }
  if (!py::isinstance<py::sequence>(v) || py::isinstance<py::str>(v)) {
    throw InvalidArgument(what + " must be an index tuple, a list of them or a (k, " + std::to_string(N) +
                          ") array, got " + reprText(v));
  }
  const py::sequence seq = py::reinterpret_borrow<py::sequence>(v);
  if (seq.size() > 0 && !py::isinstance<py::sequence>(seq[0]) && !py::isinstance<py::array>(seq[0])) {
    return {toCell<N>(v, what)};  // a single index such as (3, 4)
  }
  for (const py::handle item : seq) out.push_back(toCell<N>(item, what));
  return out;
}

// A 1-D array of @p count numbers (one per source), as doubles.
std::vector<double> toValues(py::handle values, std::size_t count, const char* name, const char* per) {
  const py::array given = py::module_::import("numpy").attr("asarray")(values);
  const char kind = given.dtype().kind();
  if ((kind != 'f' && kind != 'i' && kind != 'u') || given.ndim() != 1) {
    throw InvalidArgument(std::string(name) + " must be a 1-D array of numbers, got " + std::to_string(given.ndim()) +
                          "-D of dtype " + std::string(py::str(given.dtype())));
  }
  if (static_cast<std::size_t>(given.shape(0)) != count) {
    throw InvalidArgument(std::string(name) + " has " + std::to_string(given.shape(0)) + " values for " +
                          std::to_string(count) + " " + per);
  }
  const auto vals = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(given);
  return std::vector<double>(vals.data(), vals.data() + count);
}

template <int N>
std::vector<std::pair<engine::Coord<N>, double>> toSources(py::handle v, py::handle values) {
  std::vector<std::pair<engine::Coord<N>, double>> out;
  if (py::isinstance<py::dict>(v) || py::hasattr(v, "items")) {
    if (!values.is_none()) throw InvalidArgument("give source_values with an array of sources, not with a dict");
    for (const py::handle item : v.attr("items")()) {
      const py::tuple kv = py::reinterpret_borrow<py::tuple>(item);
      out.emplace_back(toCell<N>(kv[0], "source"), toDouble(kv[1], "the value of source " + std::string(py::str(kv[0]))));
    }
    return out;
  }
  for (const auto& c : toCells<N>(v, "source")) out.emplace_back(c, 0.0);
  if (values.is_none()) return out;
  const std::vector<double> vals = toValues(values, out.size(), "source_values", "sources");
  for (std::size_t k = 0; k < out.size(); ++k) out[k].second = vals[k];
  return out;
}

// One solver per grid type, made on first use: a planner's repeated solves reuse its scratch.
class CachedSolvers {
 public:
  CachedSolvers(std::string name, solvers::ParamSet params, long long order)
      : name_(std::move(name)), info_(solvers::Registry::global().info(name_)), params_(std::move(params)) {
    solvers::requestOrder(info_, params_, order);
    order_ = static_cast<int>(params_.getInt("order", 1, 1, 9));
    // Created now for the 2-D dense grid, so that bad parameters fail at construction.
    get<engine::DenseGrid2d>();
  }

  template <class GridT>
  solvers::EikonalSolver<GridT>& get() {
    auto& slot = std::get<std::unique_ptr<solvers::EikonalSolver<GridT>>>(solvers_);
    if (!slot) slot = solvers::Registry::global().create<GridT>(name_, params_);
    return *slot;
  }
  const solvers::SolverInfo& info() const { return info_; }
  const solvers::ParamSet& params() const { return params_; }
  int order() const { return order_; }
  std::mutex& mutex() { return mutex_; }

 private:
  std::string name_;
  solvers::SolverInfo info_;
  solvers::ParamSet params_;
  int order_ = 1;
  template <class GridT>
  using SolverPtr = std::unique_ptr<solvers::EikonalSolver<GridT>>;
  solvers::PerGrid<SolverPtr, solvers::SupportedGrids>::type solvers_;
  std::mutex mutex_;  // one solve at a time per solver object
};

// Whether every cell has the speed of the first (exact distances are known then).
template <class ValueT>
std::optional<double> uniformSpeed(const ValueT* f, engine::Index n) {
  for (engine::Index i = 1; i < n; ++i) {
    if (f[i] != f[0]) return std::nullopt;
  }
  return static_cast<double>(f[0]);
}

template <int N, class GridT>
py::dict reportDict(const solvers::SolveReport& report, CachedSolvers& solvers, const engine::GridGeometry<N>& g,
                    const FieldArray<typename GridT::value_type>& speed, const GridT& speedGrid, const GridT& arrival,
                    const solvers::Problem<GridT>& problem, bool exactError) {
  nlohmann::json j = scenarios::toJson(report);
  const auto& shape = g.shape();
  j.update({{"solver", solvers.info().name},
            {"dims", N},
            {"grid", std::vector<std::int64_t>(shape.begin(), shape.end())},
            {"spacing", g.spacing()},
            {"origin", std::vector<double>(g.origin().data(), g.origin().data() + N)},
            {"periodic", g.periodicity()},
            {"cells", g.cellCount()},
            {"order", solvers.order()},
            {"speed", "array"},
            {"speed_copied", speed.needsCopy()},
            {"tiled", !engine::isDenseGrid<GridT>},
            {"precision", std::is_same_v<typename GridT::value_type, float> ? "float" : "double"},
            {"grid_bytes", speedGrid.bytes() + arrival.bytes()},
            {"rss_peak_bytes", engine::peakRssBytes()}});
  if constexpr (!engine::isDenseGrid<GridT>) {
    j["allocated_tiles"] = arrival.allocatedTiles();
    j["total_tiles"] = arrival.tileCount();
    j["speed_allocated_tiles"] = speedGrid.allocatedTiles();
  }
  if (exactError && !problem.sources().empty()) {
    if (const auto f = uniformSpeed(speed.data(), g.cellCount()); f && *f > 0.0) {
      std::vector<engine::DistanceSource<N>> at;
      for (const auto& s : problem.sources()) at.push_back({arrival.layout().cellOf(s.index), s.value});
      const auto err = engine::exactDistanceError(arrival, std::span<const engine::DistanceSource<N>>(at), *f);
      j["max_err"] = err.maxErr;
      j["mean_err"] = err.meanErr;
    }
  }
  return py::reinterpret_steal<py::dict>(toPython(j).release());
}

template <int N, class GridT>
py::tuple solveOn(CachedSolvers& cached, FieldArray<typename GridT::value_type>& speed, const SolveCall& call) {
  using Value = typename GridT::value_type;
  constexpr double valueBytes = sizeof(Value);
  const engine::GridGeometry<N> g = geometryOf<N>(shapeOf<N>(speed.source()), call.spacing, call.origin, call.periodic);
  const auto sources = toSources<N>(call.sources, call.sourceValues);
  const auto targets = toCells<N>(call.stopAt, "stop_at");
  solvers::SolveOptions options;
  options.threads = toThreads(call.threads);
  std::optional<double> budget, limit;
  if (!call.timeBudget.is_none()) budget = toDouble(call.timeBudget, "time_budget");
  if (!call.arrivalLimit.is_none()) limit = toDouble(call.arrivalLimit, "arrival_limit");
  solvers::EikonalSolver<GridT>& solver = cached.template get<GridT>();

  // The whole job before any allocation: the copy of the speed (if one is
  // needed), a tiled run's conversions, arrival and the solver's scratch.
  constexpr bool tiled = !engine::isDenseGrid<GridT>;
  const double cells = static_cast<double>(g.cellCount());
  const bool extend = !call.extend.is_none();
  std::vector<double> extensionValues;
  if (extend) extensionValues = toValues(call.extend, sources.size(), "extend", "sources");
  if (!extend && !call.extendOrder.is_none()) throw InvalidArgument("extend_order needs extend");
  if (extend && !std::is_same_v<Value, double>) {
    throw InvalidArgument("extend is computed on float64 fields; give precision='double' (or a float64 speed)");
  }
  const int extendOrder = call.extendOrder.is_none()
                              ? cached.order()
                              : static_cast<int>(engine::requireInRange(toInteger(call.extendOrder, "extend_order"), 1, 2,
                                                                        "extend_order"));
  // The extension: its grid (tiled: and the array it becomes) and scratch.
  const double extra = (speed.needsCopy() ? valueBytes : 0.0) * cells + (tiled ? 2.0 * valueBytes : 0.0) * cells +
                       (extend ? (tiled ? 2.0 : 1.0) * valueBytes + solvers::extensionScratchBytesPerCell : 0.0) * cells;
  engine::checkAllocation(solvers::estimateSolveBytes(cached.info(), g, solvers::MetricBytes::None, sizeof(Value)) -
                              valueBytes * cells + extra,
                          "a " + cached.info().name + " solve on the " + engine::shapeString<N>(g.shape()) +
                              " grid (arrival, the solver's scratch and a copy of the speed)");
  speed.materialise();
  const engine::DenseLayout<N> layout(g);
  // The speed is only read: the borrowed grid stays const.
  const engine::DenseGrid<Value, N> dense = engine::DenseGrid<Value, N>::borrow(layout, const_cast<Value*>(speed.data()));
  std::optional<GridT> tiledSpeed;
  if constexpr (tiled) tiledSpeed = engine::toTiled(dense);
  const GridT& speedGrid = [&]() -> const GridT& {
    if constexpr (tiled) {
      return *tiledSpeed;
    } else {
      return dense;
    }
  }();
  solvers::Problem<GridT> problem(speedGrid);
  for (const auto& [cell, value] : sources) problem.addSource(cell, value);
  for (const auto& cell : targets) problem.stopWhenAccepted(cell);
  if (budget) problem.setTimeBudget(*budget);
  if (limit) problem.setArrivalLimit(*limit);

  py::array_t<Value> out;
  py::array_t<Value> extensionOut;
  std::optional<GridT> arrival;
  std::optional<GridT> extension;
  if constexpr (tiled) {
    arrival.emplace(g, std::numeric_limits<Value>::infinity());
    if (extend) extension.emplace(g, 0.0);
  } else {
    out = newArray<Value, N>(g.shape());
    arrival.emplace(GridT::borrow(layout, out.mutable_data()));  // solved straight into the result
    if (extend) {
      extensionOut = newArray<Value, N>(g.shape());
      extension.emplace(GridT::borrow(layout, extensionOut.mutable_data()));
    }
  }
  if constexpr (std::is_same_v<Value, double>) {
    if (extend) {
      solvers::seedExtension(problem, std::span<const double>(extensionValues), *extension);
      solvers::checkExtensionInput(problem, *extension);
    }
  }
  InterruptObserver interrupt;
  options.observer = &interrupt;
  solvers::SolveReport report;
  {
    py::gil_scoped_release release;
    const std::lock_guard<std::mutex> lock(cached.mutex());
    report = solver.solve(problem, *arrival, options);
  }
  interrupt.raiseIfInterrupted();
  std::optional<solvers::ExtensionReport> extended;
  if constexpr (std::is_same_v<Value, double>) {
    if (extend) {
      py::gil_scoped_release release;
      extended = solvers::extendFromSources(problem, *arrival, *extension, extendOrder);
    }
  }
  if constexpr (tiled) out = toNumpy(*arrival);
  py::dict dict = reportDict<N>(report, cached, g, speed, speedGrid, *arrival, problem, call.exactError);
  if (!extend) return py::make_tuple(out, dict);
  if constexpr (tiled) extensionOut = toNumpy(*extension);
  py::dict ext;
  ext["cells"] = extended->extendedCells;
  ext["seconds"] = extended->seconds;
  dict["extension"] = ext;
  return py::make_tuple(out, extensionOut, dict);
}

// Whether the solve runs on float fields: precision="float", or None and a float32 speed.
bool floatFields(py::handle speedArg, py::handle precision) {
  if (precision.is_none()) return numericArray(speedArg, "speed").dtype().is(py::dtype::of<float>());
  if (!py::isinstance<py::str>(precision)) {
    throw InvalidArgument("precision must be 'float', 'double' or None, got " + reprText(precision));
  }
  const std::string p = py::str(precision);
  if (p == "float") return true;
  if (p == "double") return false;
  throw InvalidArgument("precision must be 'float', 'double' or None, got " + reprText(precision));
}

template <class ValueT>
py::tuple solveIn(CachedSolvers& cached, py::handle speedArg, const SolveCall& call) {
  FieldArray<ValueT> speed(speedArg, "speed");
  return engine::withDims(speed.ndim(), "speed", [&]<int N>() {
    return call.tiled ? solveOn<N, engine::TiledGrid<ValueT, N>>(cached, speed, call)
                      : solveOn<N, engine::DenseGrid<ValueT, N>>(cached, speed, call);
  });
}

py::tuple solveAny(CachedSolvers& cached, py::handle speedArg, const SolveCall& call) {
  return floatFields(speedArg, call.precision) ? solveIn<float>(cached, speedArg, call)
                                               : solveIn<double>(cached, speedArg, call);
}

constexpr const char* solveDoc = R"doc(solve(speed, sources, *, source_values=None, spacing=1.0, origin=None, periodic=False, solver="fmm", order=1, threads=None, stop_at=None, time_budget=None, arrival_limit=None, params=None, tiled=False, exact_error=False, extend=None, extend_order=None, precision=None) -> (T, report) or (T, E, report)

Solve the Eikonal equation |grad T| F = 1 on a grid; with ``extend``, also
extend values from the sources along its characteristics.

Parameters
----------
speed : array_like, 2-D to 4-D
    The speed F of every cell: 0 is an obstacle, otherwise within
    [1e-50, 1e50]. C-contiguous arrays of the solve's precision (float64,
    or float32 for precision 'float') are read without a copy; other dtypes,
    Fortran-order and strided arrays are converted once (the report's
    ``speed_copied`` says which happened).
sources : index tuple, list of index tuples, (k, N) integer array, or dict
    The source cells, T = 0 there; a dict maps each index tuple to its
    initial value (Dirichlet data, within +-1e100). None: no source.
source_values : 1-D array of k numbers, optional
    The initial value of each of k sources given as a list or (k, N) array
    (read in bulk: the fast way to pass an interface band). Default 0.
spacing : float or sequence of N floats
    Cell size per axis (default 1.0).
origin : sequence of N floats, optional
    World position of cell (0, ..., 0); reported, not used by the solve.
periodic : bool or sequence of N bools
    Axes that wrap around (a torus; scikit-fmm's ``periodic``): True for
    every axis, or one flag per axis. A periodic axis needs at least 3 cells.
    Every registered solver honours it (trait ``periodic``).
solver : str
    A registered solver (``eikon.solvers()``): fmm, fmm-binary, ufmm,
    pufmm, fsm, lsm, fim.
order : int
    1 or, for solvers that offer it (fmm, fmm-binary), 2.
threads : int, optional
    Threads for the parallel solvers, 0 to 256; None or 0: OpenMP's default.
stop_at : index tuple or list of them, optional
    Stop once every one of these cells has its final value.
time_budget : float, optional
    Stop after this many seconds (marching solvers).
arrival_limit : float, optional
    Accept no cell whose arrival exceeds this (a band of that width).
params : dict, optional
    Solver parameters by name, as ``eikon.solvers()`` lists them.
tiled : bool
    Solve on a sparse tiled grid (memory only where the wave goes).
exact_error : bool
    With a uniform speed, add max_err and mean_err against the exact
    distance from the sources (a pass over every cell per source).
extend : 1-D array of k numbers, optional
    A value per source (within +-1e100) to extend: the extension E solves
    grad E . grad T = 0 with the upwind terms of T's own update
    (Adalsteinsson & Sethian 1999), at the solve's order. A cell given
    twice takes the value of the source whose arrival holds there. Not with
    a metric.
extend_order : int, optional
    The order of the extension's upwind terms, 1 or 2; default the solve's
    (2 reads the second neighbour where T's update did: (4 E1 - E2) / 3).
precision : 'float', 'double' or None
    The fields' type: 'double' (float64 speed and T) or 'float' (float32:
    half the memory; every update is computed in double and rounded to
    float, so T differs from the double solve by float rounding, a relative
    1e-6 or less, far below the scheme's first-order error). None: float
    for a float32 speed, else double. A float solve needs arrival times
    within 1e30 and cell crossing times h/F of at least 1e-30
    (eikon.InvalidArgument otherwise), and no ``extend``.

Returns
-------
(T, report), or (T, E, report) with ``extend``
    E: float64, the speed's shape, NaN where T is +inf; report["extension"]
    holds cells and seconds.
    T: a new float64 (precision 'float': float32) array of the speed's shape, +inf where no wave arrived
    (obstacles, unreachable cells, cells beyond a stop). report: a dict with
    the fields of ``eikon solve --json`` (status, stop_reason, accepted,
    unreachable, iterations, updates, seconds, peak_bytes, threads, solver,
    dims, grid, spacing, cells, order, grid_bytes, rss_peak_bytes, ...).

Raises
------
eikon.InvalidArgument (a ValueError)
    Bad speeds, sources, parameters; the message names the value.
eikon.ResourceError (a MemoryError)
    The solve would not fit in memory (checked before allocating).
KeyboardInterrupt
    Ctrl-C during the solve, which stops it.

The GIL is released while the solver runs.)doc";

}  // namespace

void bindSolve(py::module_& m) {
  m.def(
      "solvers",
      [] {
        py::list out;
        for (const auto& info : solvers::Registry::global().list()) out.append(toPython(scenarios::toJson(info)));
        return out;
      },
      "solvers() -> list of dict\n\n"
      "The registered solvers: a list of dicts with name, summary, parallel, exact, order, early_stop,\n"
      "metric ([\"isotropic\"] or [\"isotropic\", \"riemannian\"]), scratch_bytes_per_cell and params (each with name, type, min, max, default, description).");

  m.def(
      "solve",
      [](py::handle speed, py::object sources, py::object sourceValues, py::object spacing, py::object origin,
         py::object periodic, const std::string& solver,
         long long order, py::object threads, py::object stopAt, py::object timeBudget, py::object arrivalLimit,
         py::object params, bool tiled, bool exactError, py::object extend, py::object extendOrder,
         py::object precision) {
        CachedSolvers cached(solver, toSolverParams(params), order);
        return solveAny(cached, speed,
                        {std::move(sources), std::move(sourceValues), std::move(spacing), std::move(origin),
                         std::move(periodic), std::move(threads),
                         std::move(stopAt), std::move(timeBudget), std::move(arrivalLimit), tiled, exactError,
                         std::move(extend), std::move(extendOrder), std::move(precision)});
      },
      py::arg("speed"), py::arg("sources"), py::kw_only(), py::arg("source_values") = py::none(),
      py::arg("spacing") = 1.0, py::arg("origin") = py::none(), py::arg("periodic") = false, py::arg("solver") = "fmm", py::arg("order") = 1, py::arg("threads") = py::none(),
      py::arg("stop_at") = py::none(), py::arg("time_budget") = py::none(), py::arg("arrival_limit") = py::none(),
      py::arg("params") = py::none(), py::arg("tiled") = false, py::arg("exact_error") = false,
      py::arg("extend") = py::none(), py::arg("extend_order") = py::none(), py::arg("precision") = py::none(), solveDoc);

  py::class_<CachedSolvers>(m, "Solver",
                            "A configured solver, reused over repeated solves (as a planner would): its scratch\n"
                            "is kept between solves of the same dimension and grid kind. One solve runs at a\n"
                            "time on one Solver; a second thread calling solve waits. Make one per thread to\n"
                            "solve concurrently.")
      .def(py::init([](const std::string& name, py::object params, long long order) {
             return std::make_unique<CachedSolvers>(name, toSolverParams(params), order);
           }),
           py::arg("name") = "fmm", py::arg("params") = py::none(), py::kw_only(), py::arg("order") = 1,
           "Solver(name='fmm', params=None, *, order=1)\n\nA registered solver with its parameters (see eikon.solvers()).\n"
           "Raises eikon.InvalidArgument for an unknown name, parameter or value.")
      .def_property_readonly("name", [](const CachedSolvers& s) { return s.info().name; })
      .def_property_readonly("order", &CachedSolvers::order)
      .def_property_readonly(
          "info", [](const CachedSolvers& s) { return toPython(scenarios::toJson(s.info())); },
          "The solver's entry in eikon.solvers().")
      .def_property_readonly(
          "params",
          [](const CachedSolvers& s) {
            py::dict d;
            for (const auto& [k, v] : s.params().values()) d[py::str(k)] = v;
            return d;
          },
          "The parameters it was made with, as given (strings).")
      .def(
          "solve",
          [](CachedSolvers& self, py::handle speed, py::object sources, py::object sourceValues, py::object spacing,
             py::object origin, py::object periodic,
             py::object threads, py::object stopAt, py::object timeBudget, py::object arrivalLimit, bool tiled,
             bool exactError, py::object extend, py::object extendOrder, py::object precision) {
            return solveAny(self, speed,
                            {std::move(sources), std::move(sourceValues), std::move(spacing), std::move(origin),
                             std::move(periodic), std::move(threads), std::move(stopAt), std::move(timeBudget),
                             std::move(arrivalLimit), tiled, exactError, std::move(extend), std::move(extendOrder),
                             std::move(precision)});
          },
          py::arg("speed"), py::arg("sources"), py::kw_only(), py::arg("source_values") = py::none(),
          py::arg("spacing") = 1.0, py::arg("origin") = py::none(), py::arg("periodic") = false, py::arg("threads") = py::none(), py::arg("stop_at") = py::none(), py::arg("time_budget") = py::none(),
          py::arg("arrival_limit") = py::none(), py::arg("tiled") = false, py::arg("exact_error") = false,
          py::arg("extend") = py::none(), py::arg("extend_order") = py::none(), py::arg("precision") = py::none(),
          "solve(speed, sources, *, source_values=None, spacing=1.0, origin=None, periodic=False, threads=None, stop_at=None, time_budget=None,\n"
          "      arrival_limit=None, tiled=False, exact_error=False, extend=None, extend_order=None, precision=None) -> (T, report) or, with extend, (T, E, report)\n\n"
          "As eikon.solve, with this solver.")
      .def("__repr__", [](const CachedSolvers& s) {
        std::string r = "eikon.Solver('" + s.info().name + "'";
        if (!s.params().empty()) {
          r += ", {";
          bool first = true;
          for (const auto& [k, v] : s.params().values()) {
            if (!first) r += ", ";
            first = false;
            r.append("'").append(k).append("': ").append(v);
          }
          r += "}";
        }
        return r + ")";
      });
}

}  // namespace eikon::python
