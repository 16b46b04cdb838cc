// eikon.fml: Fast Marching Learning from Python. The classes and functions
// of eikon._eikon.fml; eikon/fml/__init__.py re-exports them.

#include "fml_bindings.hpp"
#include "fml_common.hpp"
#include "fml_model_binding.hpp"
#include "py_common.hpp"

#include "eikon/engine/ranges.hpp"
#include "eikon/fml/shape_evaluation.hpp"
#include "eikon/fml/workspace.hpp"
#include "eikon/fml_io/report_json.hpp"
#include "eikon/solvers/registry.hpp"

#include <nlohmann/json.hpp>

#include <pybind11/operators.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <climits>
#include <filesystem>
#include <limits>
#include <memory>

namespace eikon::python {

namespace {

// An int for a library check that takes one (which then checks its range).
int toCheckedInt(py::handle v, const std::string& what) {
  const std::int64_t x = toInteger(v, what);
  return static_cast<int>(engine::requireInRange(x, INT_MIN, INT_MAX, what));
}

py::list arraysOf(const fml_io::DemoSet& set) {
  py::list out;
  for (const auto& d : set.demos) {
    py::array_t<double> a(std::vector<py::ssize_t>{static_cast<py::ssize_t>(d.points.size()), set.dims});
    double* dst = a.mutable_data();
    for (const auto& p : d.points) dst = std::copy(p.begin(), p.end(), dst);
    out.append(a);
  }
  return out;
}

// aoi, sat, metric, anisotropy, paper and auto as the library chooses them
// (fml::chooseLearnOptions): None keeps the default.
struct PyLearnChoice {
  py::handle aoi, sat, metric, anisotropy;
  bool paper = false;
  bool autoParameters = false;
};

fml::LearnOptions chosenOptions(const PyLearnChoice& c) {
  fml::LearnChoice choice{toOptionalDouble(c.aoi, "aoi"), toOptionalDouble(c.sat, "sat"), std::nullopt,
                          toOptionalDouble(c.anisotropy, "anisotropy"), c.paper};
  if (!c.metric.is_none()) {
    if (!py::isinstance<py::str>(c.metric)) throw InvalidArgument("metric must be a str, got " + reprText(c.metric));
    choice.metric = fml::parseMetricKind(c.metric.cast<std::string>(), "metric");
  }
  if (c.paper && c.autoParameters) throw InvalidArgument("paper sets the paper's aoi and sat; auto chooses them: give one");
  fml::LearnOptions o = fml::chooseLearnOptions(choice);
  o.autoParameters = c.autoParameters;
  return o;
}

// The learn options of a learn call, each checked by the library's own check.
fml::LearnOptions learnOptions(const PyLearnChoice& choice, const std::string& solver, py::handle params,
                               const std::string& firstWave, const std::string& variant, py::handle obstacleDistance,
                               py::handle threads, bool fullArrival) {
  fml::LearnOptions o = chosenOptions(choice);
  o.solver = solver;
  o.solverParams = toSolverParams(params);
  // A known solver with known parameters before any work (as the model loader checks).
  (void)solvers::Registry::global().create<engine::DenseGrid2d>(o.solver, o.solverParams);
  o.firstWave = fml::parseFirstWave(firstWave, "first_wave");
  o.variant = fml::parseVariant(variant, "variant");
  if (const auto d = toOptionalDouble(obstacleDistance, "obstacle_distance")) {
    o.obstacleDistance = fml::checkObstacleDistance(*d, "obstacle_distance");
  }
  o.solveOptions.threads = toThreads(threads);
  o.fullArrival = fullArrival;
  return o;
}

// eikon lasa's protocol on each file: (per-shape dicts with their models and paths, the overall dict).
py::tuple evaluateShapes(py::handle files, py::handle grid, py::handle aoi, py::handle sat, py::handle metric,
                         py::handle anisotropy, bool paper, bool autoParameters, const std::string& solver,
                         const std::string& firstWave, py::handle reps, py::handle lattice, py::handle resampled) {
  std::vector<std::string> paths;
  if (isPath(files) || !py::isinstance<py::sequence>(files)) {
    throw InvalidArgument("files must be a list of paths, got " + reprText(files));
  }
  for (const py::handle f : files) paths.push_back(toPath(f, "shape file"));
  if (paths.empty()) throw InvalidArgument("no LASA shape file given");
  fml::WorkspaceSpec<2> spec = fml::workspaceSpec<2>(toGridCells(grid, 2), std::nullopt, std::nullopt);
  fml::LearnOptions o = chosenOptions({aoi, sat, metric, anisotropy, paper, autoParameters});
  o.solver = solver;
  (void)solvers::Registry::global().info(solver);
  o.firstWave = fml::parseFirstWave(firstWave, "first_wave");
  o.solveOptions.observer = &CallObserver::instance();
  fml::ShapeEvaluationOptions protocol;
  protocol.reps = fml::checkRepetitions(toCheckedInt(reps, "reps"), "reps");
  protocol.lattice = fml::checkLattice(toCheckedInt(lattice, "lattice"));
  const std::int64_t points = toInteger(resampled, "resampled");
  if (points < 2) throw InvalidArgument("resampled is " + std::to_string(points) + "; it must be at least 2 points");
  protocol.resampled = static_cast<std::size_t>(points);

  struct Shape {
    std::string json;
    std::vector<std::vector<engine::WorldPoint<2>>> paths;
    std::unique_ptr<PyModel> model;
  };
  auto [shapes, overall] = runReleased([&] {
    std::vector<Shape> out;
    fml::EvaluationTotals totals;
    for (const std::string& file : paths) {
      if (CallObserver::instance().cancelled()) break;
      const fml_io::DemoSet set = fml_io::readDemonstrations(file);
      const fml::Experience<2> experience = fml_io::toExperience<2>(set);
      fml::ShapeEvaluation e = fml::evaluateShape(experience, spec, o, protocol);
      totals.add(e);
      Shape s;
      s.json = fml_io::shapeEvaluationJson(std::filesystem::path(file).stem().string(), e);
      for (fml::DemoScore& d : e.demos) s.paths.push_back(std::move(d.path));
      s.model = wrapModel(std::move(e.model), set.names);
      out.push_back(std::move(s));
    }
    return std::pair(std::move(out), fml_io::evaluationSummaryJson(totals.summary(), spec, o, protocol));
  });
  py::list list;
  for (Shape& s : shapes) {
    py::dict d = py::reinterpret_steal<py::dict>(toPython(nlohmann::json::parse(s.json)).release());
    py::list arrays;
    for (const auto& p : s.paths) arrays.append(pointsArray<2>(p));
    d["paths"] = arrays;
    d["model"] = py::cast(std::move(s.model));
    list.append(d);
  }
  return py::make_tuple(list, toPython(nlohmann::json::parse(overall)));
}

constexpr const char* moduleDoc = R"doc(Fast Marching Learning (Gomez et al. 2017): motions learned from demonstrations.

    >>> import eikon
    >>> model = eikon.fml.learn("lasa/Angle.mat", grid=(250, 185), paper=True)
    >>> r = model.reproduce(model.goal + [-20.0, 5.0])
    >>> r.reached, r.points.shape
    (True, (164, 2))

A model is the velocity map F learned from the demonstrations (1 on them,
falling to sat at aoi cells away), with obstacles merged in, and the arrival
field T of one wave from the goal: every reproduction descends T and, since T
has no local minimum, reaches the goal from every reachable start.
Models are the directories ``eikon learn`` writes and ``eikon reproduce``
reads (``Model.save``, ``eikon.fml.load``). Learns, reproductions, loads and
saves release the GIL; Ctrl-C stops a learn.)doc";

constexpr const char* learnDoc = R"doc(learn(demos, *, times=None, names=None, grid=None, cell_size=None, margin=None, aoi=None, sat=None, metric=None, anisotropy=None, paper=False, auto=False, solver="auto", params=None, first_wave="solver", variant="paper", obstacles=None, obstacle_distance=None, threads=None, tiled=False, full_arrival=True, periodic=False, period=None) -> Model

Learn a motion from demonstrations, as ``eikon learn`` does.

Parameters
----------
demos : path, Demonstrations, array or list of arrays
    A ``.csv`` (header ``demo,t,<2 to 4 coordinate names>``) or a LASA-format
    ``.mat`` file; an ``eikon.fml.Demonstrations``; one (n, d) array of n
    points in d = 2 to 4 dimensions; a (k, n, d) array; or a list of (n_i, d)
    arrays, one per demonstration. The goal is the centroid of their last points.
times : list of 1-D arrays (or None), optional
    For array demonstrations: each one's time stamps (non-decreasing), which
    give the model a learned speed (``Model.speed``, ``reproduce(dt=...)``).
names : list of str, optional
    For array demonstrations: the coordinate names (saved in model.json).
grid : int or sequence of ints, optional
    Cells per axis; the demonstrations' box plus margin is fitted in it with
    square cells. Default (neither grid nor cell_size): 250 x 185 in 2-D,
    96 in 3-D, 32 in 4-D, as ``eikon learn``. The paper uses (250, 185) for LASA.
cell_size : float, optional
    Or the cell size in world units (cells per axis follow from the box).
margin : float, optional
    Margin around the demonstrations, world units; default 10 % of the box's
    largest extent.
periodic : bool or sequence of bools
    Axes that wrap around (joint angles): True for all, or a flag per axis.
    Their cells tile one turn exactly; demonstrations crossing the seam are
    joined the short way, the tube and both waves wrap, the goal is the mean
    near the seam, and reproductions are returned unwrapped (continuous).
period : (lo, hi), optional
    The turn of the periodic axes in world units; default (-pi, pi).
aoi : float, optional
    Area of influence: the tube's radius in cells, 0 to 10000 (default 3; the
    paper's 25).
sat : float, optional
    Velocity away from the demonstrations, in [1e-6, 1) (default 0.005; the
    paper's 0.1).
metric : {"anisotropic", "isotropic"}, optional
    "anisotropic" (the default): the second wave travels along the
    demonstrated direction at F and across it at F / anisotropy, and
    reproductions descend along -M^-1 grad T; needs a riemannian solver.
    "isotropic": the paper's.
anisotropy : float, optional
    R of the anisotropic metric, 1 to 1e4 (default 10).
paper : bool
    The paper's settings (isotropic, aoi 25, sat 0.1), as ``eikon learn
    --paper``; not with aoi, sat, metric, anisotropy or auto.
auto : bool
    Choose aoi, sat (and anisotropy) by leave-one-demonstration-out from the
    values given, as ``eikon learn --auto``; ``Model.report["auto"]`` says what
    was chosen and its held-out score. Needs two demonstrations or more.
solver : str
    A registered solver (``eikon.solvers()``) for both waves (default "auto": chosen per wave from the problem, see ``eikon.solvers()``).
params : dict, optional
    Solver parameters by name.
first_wave : {"solver", "exact"}
    The distance from the tube's outside by the solver (the paper's FMM) or by
    an exact Euclidean distance transform.
variant : {"paper", "authors"}
    Obstacles merged as in the paper (F := min(sat F_o, F)) or as in the
    authors' MATLAB code (samples joined around obstacles by FM2 paths; dense only).
obstacles : mask array, Box, Ball, or a list of them, optional
    A mask of the grid's shape (non-zero: obstacle; see ``eikon.fml.workspace``
    for the grid before learning), boxes and balls in world coordinates, or
    their union as a list.
obstacle_distance : float, optional
    Distance (world units) over which obstacles slow the motion; default aoi
    cells. Kept for later ``set_obstacles`` calls.
threads : int, optional
    Threads for parallel solvers, 0 to 256; None: OpenMP's default.
tiled : bool
    Store the fields in tiles (memory only where F differs from sat); no
    learned speed is kept for tiled models, as in ``eikon learn --tiled``.
full_arrival : bool
    Solve T over the whole grid now (default). If False, every reproduction
    runs its own wave, stopped at its start; such a model cannot be saved.

Returns
-------
Model

Raises
------
eikon.InvalidArgument (a ValueError)
    Bad demonstrations (wrong shape, NaN, no points), options out of range, an
    unknown solver, a mask of the wrong shape, the goal in an obstacle.
eikon.IoError (an OSError)
    The demonstrations file cannot be read.
eikon.ResourceError (a MemoryError)
    The learn would not fit in memory (checked before allocating).
KeyboardInterrupt
    Ctrl-C during the learn, which stops it.)doc";

constexpr const char* modelDoc = R"doc(A learned motion: the velocity map F, the arrival field T and the goal.

Made by ``eikon.fml.learn`` or ``eikon.fml.load``. Fields are float64 arrays
of the grid's ``shape`` (axis k is world coordinate k: ``arrival[i, j]`` is T
at ``world_of((i, j))``), each access a new copy. A model can be shared by
Python threads: reproductions run concurrently, ``set_obstacles`` waits for
them and they for it.

Attributes
----------
dims : int
    2, 3 or 4.
tiled : bool
    Whether the fields are stored in tiles.
geometry : Geometry
    The grid in the world; ``shape``, ``origin``, ``spacing``, ``axes``,
    ``cell_of`` and ``world_of`` are also the model's own.
goal : ndarray (d,)
    Where every reproduction ends: the demonstrations' mean end point.
names : list of str
    Coordinate names (x1..xd when none were given).
demo_velocity : ndarray
    F from the demonstrations alone, in [sat, 1].
velocity : ndarray
    F with the obstacles merged: what T was solved on (0 in obstacles).
arrival : ndarray
    T, the arrival time of the wave from the goal (+inf where unreachable;
    all +inf for a model learned with full_arrival=False).
speed : ndarray or None
    The learned speed per cell (mean of the demonstrations' |dx|/dt there,
    NaN where no sample passed), if the demonstrations were timed.
obstacles : ndarray of bool or None
    The obstacle cells, if the model has obstacles.
options : dict
    The learn options: aoi, sat, solver, params, first_wave, variant,
    obstacle_distance (the one in use), full_arrival, threads.
report : dict
    What ``eikon learn --json`` prints: dims, grid, cells, tube_cells, seconds,
    rasterise_seconds, dilate_seconds, first_wave_seconds,
    second_wave_seconds, goal, solver, status, tiled (and tile counts). Timings
    are 0 for a loaded model.
timed : bool
    Whether the model has a learned speed (``reproduce(dt=...)`` needs it).)doc";

constexpr const char* reproduceDoc = R"doc(reproduce(start, *, dt=None) -> Reproduction

Reproduce the motion from ``start``: descend T to the goal.

Parameters
----------
start : sequence of d floats
    World coordinates.
dt : float, optional
    Time-parametrise the path with the learned speed: ``points`` are then
    samples every dt seconds (the last at the goal) and ``times`` their times.
    Needs a timed model.

Returns
-------
Reproduction
    A start outside the grid, in an obstacle or unreachable is a status
    (``reached`` False), not an error.

Raises
------
eikon.InvalidArgument
    A start with other than d coordinates or a non-finite one; dt not
    positive or giving more than 1e6 samples; dt on an untimed model.)doc";

constexpr const char* reproduceManyDoc = R"doc(reproduce_many(starts, *, dt=None) -> list of Reproduction

Reproduce from every start, in order, with the GIL released for the whole
batch (as ``eikon reproduce`` with many starts).

Parameters
----------
starts : (k, d) array or list of points
    At most 100000 starts per call.
dt : float, optional
    As in ``reproduce``.

Raises
------
eikon.InvalidArgument
    More than 100000 starts, or a bad start (named by its index).
KeyboardInterrupt
    Ctrl-C, which stops the batch.)doc";

constexpr const char* setObstaclesDoc = R"doc(set_obstacles(obstacles, *, obstacle_distance=None, threads=None)

Replace the model's obstacles (None: remove them) and solve T again; the
demonstrations are not needed (the model keeps F_demo). To add to the
obstacles it has, give their union: ``[model.obstacles, eikon.fml.Ball(c, r)]``.

Parameters
----------
obstacles : mask array, Box, Ball, a list of them, or None
    As in ``learn``; a mask has the model's ``shape``.
obstacle_distance : float, optional
    A new influence distance (world units); default: the model's.
threads : int, optional
    Threads for the solve (parallel solvers).

Raises
------
eikon.InvalidArgument
    A mask of the wrong shape, a NaN in it, a shape of another dimension, the
    goal inside an obstacle. The model is left as it was.
KeyboardInterrupt
    Ctrl-C during the solve; the model is left as it was.)doc";

constexpr const char* saveDoc = R"doc(save(path)

Write the model directory that ``eikon reproduce --model`` and
``eikon.fml.load`` read: model.json, F.npy, F_demo.npy, T.npy, and
obstacles.npy and speed.npy when the model has them (tiled models: the
allocated tiles, NAME.tiles.npy and NAME.tile_index.npy).

Parameters
----------
path : str or os.PathLike
    A new or empty directory, or an eikon model directory (its model files
    are replaced, other files kept).

Raises
------
eikon.IoError
    The path is a file or a non-empty directory that is not a model; a write
    fails (a full disk included).
eikon.InvalidArgument
    The model was learned with full_arrival=False (it has no T to store).)doc";

constexpr const char* geometryDoc = R"doc(The placement of a grid in the world.

Cell c has its centre at ``origin + c * spacing``; a world point belongs to
the cell whose centre is nearest.

Attributes
----------
dims : int
shape : tuple of int
    Cells per axis (the fields' array shape).
spacing : tuple of float
    Cell size per axis (square cells: all equal for learned models).
origin : tuple of float
    World position of the centre of cell (0, ..., 0).
axes : tuple of ndarray
    The cell centres' coordinates along each axis (for plotting:
    ``plt.contour(*model.axes, model.arrival.T)`` in 2-D).
bounds : (ndarray, ndarray)
    The first and last cell centres: the grid's world box.)doc";

constexpr const char* cellOfDoc = R"doc(cell_of(point) -> tuple of int, or cell_of(points) -> ndarray (k, d)

The cell whose centre is nearest to a world point, as an index tuple (so
``model.arrival[model.cell_of(p)]`` is T there); for a (k, d) array of
points, a (k, d) int64 array. Points outside the grid give cells outside it
(see ``contains``).)doc";

constexpr const char* worldOfDoc = R"doc(world_of(cell) -> ndarray (d,), or world_of(cells) -> ndarray (k, d)

The world position of a cell's centre; for a (k, d) integer array of cells,
a (k, d) array. ``cell_of(world_of(c)) == c`` for every cell.)doc";

constexpr const char* reproductionDoc = R"doc(One reproduced path.

Attributes
----------
points : ndarray (n, d)
    The path from the start to the goal (it ends exactly at the goal when
    reached); with ``dt``, samples every dt along it.
times : ndarray (n,) or None
    The samples' times, with ``dt``.
duration : float or None
    The last time, with ``dt``.
status : str
    "reached", "unreachable" (T is +inf at the start), "in_obstacle",
    "outside_workspace" or "step_limit".
reached : bool
steps : int
    Descent steps taken.
fallbacks : int
    Steps that moved to a neighbour cell instead of along -grad T.
length : float
    Length of the descended path (world units).
final_distance : float
    Distance from the last descended point to the goal before the final
    snap (inf if there was none).)doc";

constexpr const char* demonstrationsDoc = R"doc(Demonstrations as read from a file or given as arrays.

``Demonstrations(points, times=None, names=None)`` checks and holds them
(points: as ``learn``'s demos); ``read_demonstrations(path)`` reads a file.
Pass one to ``learn``, ``workspace`` or ``lasa.evaluate``.

Attributes
----------
points : list of ndarray (n_i, d)
    One array per demonstration (new copies on each access).
times : list of (ndarray (n_i,) or None)
    Each demonstration's time stamps, None where untimed.
names : list of str
    Coordinate names (x1..xd when none were given).
dims : int
timed : bool
    Whether every demonstration has at least two time stamps.)doc";

}  // namespace

void bindFml(py::module_& m) {
  m.doc() = moduleDoc;
  // Every docstring opens with its Python signature; pybind11's (with C++ types) would repeat it.
  py::options options;
  options.disable_function_signatures();

  py::class_<PyBox>(m, "Box", "An axis-aligned box obstacle: Box(lo, hi), corners in world coordinates (any order).\n"
                              "Cells whose centres lie in the closed box are obstacles.")
      .def(py::init([](py::handle lo, py::handle hi) {
             PyBox b{toCoordinates(lo, "Box lo"), toCoordinates(hi, "Box hi")};
             if (b.lo.size() < 2 || b.lo.size() > 4 || b.lo.size() != b.hi.size()) {
               throw InvalidArgument("Box lo and hi must both have 2 to 4 coordinates, got " +
                                     std::to_string(b.lo.size()) + " and " + std::to_string(b.hi.size()));
             }
             for (double x : b.lo) engine::requireCoordinate(x, "Box lo coordinate");
             for (double x : b.hi) engine::requireCoordinate(x, "Box hi coordinate");
             return b;
           }),
           py::arg("lo"), py::arg("hi"), "Box(lo, hi): lo and hi are the corners, 2 to 4 finite coordinates each.")
      .def_property_readonly("lo", [](const PyBox& b) { return vectorArray(b.lo); })
      .def_property_readonly("hi", [](const PyBox& b) { return vectorArray(b.hi); })
      .def("__repr__", [](const PyBox& b) {
        return "eikon.fml.Box(" + std::string(py::str(py::tuple(py::cast(b.lo)))) + ", " +
               std::string(py::str(py::tuple(py::cast(b.hi)))) + ")";
      });

  py::class_<PyBall>(m, "Ball", "A ball obstacle: Ball(centre, radius), in world coordinates. Cells whose centres\n"
                                "lie in the closed ball are obstacles.")
      .def(py::init([](py::handle centre, py::handle radius) {
             PyBall b{toCoordinates(centre, "Ball centre"), toDouble(radius, "Ball radius")};
             if (b.centre.size() < 2 || b.centre.size() > 4) {
               throw InvalidArgument("Ball centre must have 2 to 4 coordinates, got " + std::to_string(b.centre.size()));
             }
             for (double x : b.centre) engine::requireCoordinate(x, "Ball centre coordinate");
             engine::requireInRange(b.radius, std::numeric_limits<double>::min(), engine::maxCoordinate, "Ball radius");
             return b;
           }),
           py::arg("centre"), py::arg("radius"),
           "Ball(centre, radius): centre has 2 to 4 finite coordinates, radius is positive and finite.")
      .def_property_readonly("centre", [](const PyBall& b) { return vectorArray(b.centre); })
      .def_readonly("radius", &PyBall::radius)
      .def("__repr__", [](const PyBall& b) {
        return "eikon.fml.Ball(" + std::string(py::str(py::tuple(py::cast(b.centre)))) + ", " +
               std::string(py::repr(py::float_(b.radius))) + ")";
      });

  py::class_<PyDemonstrations>(m, "Demonstrations", demonstrationsDoc)
      .def(py::init([](py::handle points, py::handle times, py::handle names) {
             return PyDemonstrations{toDemoSet(points, times, names)};
           }),
           py::arg("points"), py::arg("times") = py::none(), py::arg("names") = py::none(),
           "Demonstrations(points, times=None, names=None): points as learn's demos (a path, an (n, d)\n"
           "array, a (k, n, d) array or a list of (n_i, d) arrays), checked as learn checks them.")
      .def_property_readonly("points", [](const PyDemonstrations& d) { return arraysOf(d.set); })
      .def_property_readonly("times",
                             [](const PyDemonstrations& d) {
                               py::list out;
                               for (const auto& demo : d.set.demos) {
                                 out.append(demo.times.empty() ? py::object(py::none()) : py::object(vectorArray(demo.times)));
                               }
                               return out;
                             })
      .def_property_readonly("names", &PyDemonstrations::names)
      .def_property_readonly("dims", [](const PyDemonstrations& d) { return d.set.dims; })
      .def_property_readonly("timed",
                             [](const PyDemonstrations& d) {
                               for (const auto& demo : d.set.demos) {
                                 if (demo.times.size() < 2) return false;
                               }
                               return true;
                             })
      .def("__len__", [](const PyDemonstrations& d) { return d.set.demos.size(); })
      .def("__getitem__",
           [](const PyDemonstrations& d, py::handle index) { return arraysOf(d.set)[index]; })
      .def("__iter__", [](const PyDemonstrations& d) { return py::iter(arraysOf(d.set)); })
      .def("__repr__", [](const PyDemonstrations& d) {
        std::size_t points = 0;
        for (const auto& demo : d.set.demos) points += demo.points.size();
        return "eikon.fml.Demonstrations(" + std::to_string(d.set.demos.size()) + " demonstrations, " +
               std::to_string(points) + " points, " + std::to_string(d.set.dims) + "-D)";
      });

  py::class_<PyGeometry>(m, "Geometry", geometryDoc)
      .def_property_readonly("dims", &PyGeometry::dims)
      .def_property_readonly("shape", [](const PyGeometry& g) { return py::tuple(py::cast(g.shape())); })
      .def_property_readonly("spacing", [](const PyGeometry& g) { return py::tuple(py::cast(g.spacing())); })
      .def_property_readonly("origin", [](const PyGeometry& g) { return py::tuple(py::cast(g.origin())); })
      .def_property_readonly("periodic", [](const PyGeometry& g) { return py::tuple(py::cast(g.periodic())); },
                             "Per axis, whether it wraps around (learn's periodic=).")
      .def_property_readonly("axes", &PyGeometry::axes)
      .def_property_readonly("bounds",
                             [](const PyGeometry& g) {
                               std::vector<double> hi = g.origin();
                               for (std::size_t a = 0; a < hi.size(); ++a) {
                                 hi[a] += static_cast<double>(g.shape()[a] - 1) * g.spacing()[a];
                               }
                               return py::make_tuple(vectorArray(g.origin()), vectorArray(hi));
                             })
      .def("cell_of", &PyGeometry::cellOf, py::arg("point"), cellOfDoc)
      .def("world_of", &PyGeometry::worldOf, py::arg("cell"), worldOfDoc)
      .def("contains", &PyGeometry::contains, py::arg("cell"), "contains(cell) -> bool: whether the cell index is in the grid.")
      .def(py::self == py::self)
      .def("__repr__", &PyGeometry::repr);

  py::class_<PyReproduction>(m, "Reproduction", reproductionDoc)
      .def_readonly("points", &PyReproduction::points)
      .def_readonly("times", &PyReproduction::times)
      .def_property_readonly("duration",
                             [](const PyReproduction& r) -> py::object {
                               if (r.times.is_none()) return py::none();
                               const auto t = r.times.cast<py::array_t<double>>();
                               return t.size() == 0 ? py::object(py::float_(0.0)) : py::object(py::float_(t.at(t.size() - 1)));
                             })
      .def_readonly("status", &PyReproduction::status)
      .def_readonly("reached", &PyReproduction::reached)
      .def_readonly("steps", &PyReproduction::steps)
      .def_readonly("fallbacks", &PyReproduction::fallbacks)
      .def_readonly("length", &PyReproduction::length)
      .def_readonly("final_distance", &PyReproduction::finalDistance)
      .def("__repr__", &PyReproduction::repr);

  py::class_<PyModel>(m, "Model", modelDoc)
      .def_property_readonly("dims", &PyModel::dims, "The dimension, 2 to 4.")
      .def_property_readonly("tiled", &PyModel::tiled, "Whether the fields are stored in tiles.")
      .def_property_readonly("timed", &PyModel::timed, "Whether the model has a learned speed (reproduce(dt=...) needs it).")
      .def_property_readonly("geometry", &PyModel::geometry, "The grid in the world (eikon.fml.Geometry).")
      .def_property_readonly("shape", [](const PyModel& s) { return py::tuple(py::cast(s.geometry().shape())); },
                             "Cells per axis: the fields' shape.")
      .def_property_readonly("spacing", [](const PyModel& s) { return py::tuple(py::cast(s.geometry().spacing())); },
                             "Cell size per axis (world units).")
      .def_property_readonly("origin", [](const PyModel& s) { return py::tuple(py::cast(s.geometry().origin())); },
                             "World position of the centre of cell (0, ..., 0).")
      .def_property_readonly("axes", [](const PyModel& s) { return s.geometry().axes(); },
                             "The cell centres' coordinates along each axis (for contour plots).")
      .def(
          "cell_of", [](const PyModel& s, py::handle p) { return s.geometry().cellOf(p); }, py::arg("point"), cellOfDoc)
      .def(
          "world_of", [](const PyModel& s, py::handle c) { return s.geometry().worldOf(c); }, py::arg("cell"),
          worldOfDoc)
      .def_property_readonly("goal", &PyModel::goal, "The goal, a (d,) array: the demonstrations' mean end point, where every reproduction ends.")
      .def_property_readonly("names", &PyModel::names, "The coordinate names (x1..xd when none were given).")
      .def_property_readonly("demo_velocity", [](const PyModel& s) { return s.field(ModelField::DemoVelocity); },
                             "F from the demonstrations alone, in [sat, 1] (a new array of the grid's shape).")
      .def_property_readonly("velocity", [](const PyModel& s) { return s.field(ModelField::Velocity); },
                             "F with the obstacles merged, 0 in obstacles: what T was solved on (a new array).")
      .def_property_readonly("arrival", [](const PyModel& s) { return s.field(ModelField::Arrival); },
                             "T, the arrival time of the wave from the goal, +inf where unreachable (a new array).")
      .def_property_readonly("speed", [](const PyModel& s) { return s.field(ModelField::Speed); },
                             "The learned speed per cell (NaN where no sample passed), or None if untimed (a new array).")
      .def_property_readonly("obstacles", [](const PyModel& s) { return s.field(ModelField::Obstacles); },
                             "The obstacle cells as a bool array, or None (a new array).")
      .def_property_readonly("options", &PyModel::options, "The learn options: aoi, sat, solver, params, first_wave, variant, metric (and anisotropy), obstacle_distance, full_arrival, threads.")
      .def_property_readonly("report", &PyModel::report, "What eikon learn --json prints for this model (timings 0 for a loaded one).")
      .def("reproduce", &PyModel::reproduce, py::arg("start"), py::kw_only(), py::arg("dt") = py::none(), reproduceDoc)
      .def("reproduce_many", &PyModel::reproduceMany, py::arg("starts"), py::kw_only(), py::arg("dt") = py::none(),
           reproduceManyDoc)
      .def("set_obstacles", &PyModel::setObstacles, py::arg("obstacles"), py::kw_only(),
           py::arg("obstacle_distance") = py::none(), py::arg("threads") = py::none(), setObstaclesDoc)
      .def(
          "save", [](const PyModel& s, py::handle path) { s.save(toPath(path, "path")); }, py::arg("path"), saveDoc)
      .def("__repr__", &PyModel::repr);

  m.def(
      "learn",
      [](py::handle demos, py::handle times, py::handle names, py::object grid, py::object cellSize, py::object margin,
         py::handle aoi, py::handle sat, py::handle metric, py::handle anisotropy, bool paper, bool autoParameters,
         const std::string& solver, py::handle params, const std::string& firstWave,
         const std::string& variant, py::object obstacles, py::handle obstacleDistance, py::handle threads, bool tiled,
         bool fullArrival, py::object periodic, py::object period) {
        LearnCall call{std::move(grid), std::move(cellSize), std::move(margin), std::move(obstacles),
                       learnOptions({aoi, sat, metric, anisotropy, paper, autoParameters}, solver, params, firstWave,
                                    variant, obstacleDistance, threads, fullArrival),
                       tiled, std::move(periodic), std::move(period)};
        return learnModel(toDemoSet(demos, times, names), call);
      },
      py::arg("demos"), py::kw_only(), py::arg("times") = py::none(), py::arg("names") = py::none(),
      py::arg("grid") = py::none(), py::arg("cell_size") = py::none(), py::arg("margin") = py::none(),
      py::arg("aoi") = py::none(), py::arg("sat") = py::none(), py::arg("metric") = py::none(),
      py::arg("anisotropy") = py::none(), py::arg("paper") = false, py::arg("auto") = false, py::arg("solver") = "auto",
      py::arg("params") = py::none(),
      py::arg("first_wave") = "solver", py::arg("variant") = "paper", py::arg("obstacles") = py::none(),
      py::arg("obstacle_distance") = py::none(), py::arg("threads") = py::none(), py::arg("tiled") = false,
      py::arg("full_arrival") = true, py::arg("periodic") = false, py::arg("period") = py::none(), learnDoc);

  m.def(
      "load", [](py::handle path) { return loadModel(toPath(path, "path")); }, py::arg("path"),
      R"doc(load(path) -> Model

Read a model directory written by ``eikon learn`` or ``Model.save`` (dense or
tiled, 2-D to 4-D). Every field is checked as the command line checks it.

Raises
------
eikon.IoError (an OSError)
    No model there, or a file is missing, malformed or out of range (the
    message names the file, the field and the value).)doc");

  m.def(
      "read_demonstrations",
      [](py::handle path) {
        return PyDemonstrations{toDemoSet(py::str(toPath(path, "path")), py::none(), py::none())};
      },
      py::arg("path"),
      R"doc(read_demonstrations(path) -> Demonstrations

Read a demonstrations file as ``eikon learn --demos`` does: a CSV with header
``demo,t,<2 to 4 coordinate names>`` (one row per sample), or a LASA/SEDS
format ``.mat`` file.

Raises
------
eikon.IoError
    The file cannot be read.
eikon.InvalidArgument
    A malformed header, row, number or variable (named in the message).)doc");

  m.def(
      "workspace",
      [](py::handle demos, py::object grid, py::object cellSize, py::object margin, py::object periodic,
         py::object period) {
        return workspaceOf(toDemoSet(demos, py::none(), py::none()), {grid, cellSize, margin, periodic, period});
      },
      py::arg("demos"), py::kw_only(), py::arg("grid") = py::none(), py::arg("cell_size") = py::none(),
      py::arg("margin") = py::none(), py::arg("periodic") = false, py::arg("period") = py::none(),
      R"doc(workspace(demos, *, grid=None, cell_size=None, margin=None, periodic=False, period=None) -> Geometry

The grid ``learn`` lays over these demonstrations with these options: build
an obstacle mask of its ``shape`` before learning.)doc");

  m.def("_evaluate_shapes", &evaluateShapes, py::arg("files"), py::kw_only(), py::arg("grid"), py::arg("aoi"),
        py::arg("sat"), py::arg("metric"), py::arg("anisotropy"), py::arg("paper"), py::arg("auto"), py::arg("solver"),
        py::arg("first_wave"), py::arg("reps"), py::arg("lattice"), py::arg("resampled"),
        "_evaluate_shapes(files, *, grid, aoi, sat, metric, anisotropy, paper, auto, solver, first_wave, reps, lattice, "
        "resampled)\n\n"
        "The LASA protocol (fml::evaluateShape) on each file: (shapes, overall). Use eikon.fml.lasa.evaluate.");
}

}  // namespace eikon::python
