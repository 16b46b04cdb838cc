#pragma once
// eikon.fml.Model: a learned FML model of any dimension (2 to 4) and storage
// (dense or tiled) behind one Python class, and the calls that make one
// (learn, load, the LASA protocol).

#include "fml_common.hpp"

#include "eikon/fml/fml_model.hpp"
#include "eikon/fml/shape_evaluation.hpp"
#include "eikon/fml/speed_profile.hpp"

#include <memory>
#include <string>
#include <vector>

namespace eikon::python {

/// eikon.fml.Reproduction: one reproduced path, as Python values.
struct PyReproduction {
  py::array_t<double> points;  ///< (n, d)
  py::object times;            ///< None, or (n,) when time-parametrised
  std::string status;
  bool reached = false;
  std::int64_t steps = 0, fallbacks = 0;
  double length = 0, finalDistance = 0;
  std::string repr() const;
};

/// The fields a model exposes as arrays.
enum class ModelField { DemoVelocity, Velocity, Arrival, Speed, Obstacles };

/// @brief A learned model behind eikon.fml.Model. Every method is called with
/// the GIL held; the work runs with it released, under the model's lock
/// (shared for reads and reproductions, exclusive for set_obstacles), so
/// Python threads can share a model.
class PyModel {
 public:
  virtual ~PyModel() = default;
  virtual int dims() const = 0;
  virtual bool tiled() const = 0;
  virtual bool timed() const = 0;
  virtual PyGeometry geometry() const = 0;
  virtual py::array_t<double> goal() const = 0;
  virtual std::vector<std::string> names() const = 0;
  /// A new array of the grid's shape, or None (speed of an untimed model, obstacles of a model without).
  virtual py::object field(ModelField f) const = 0;
  virtual py::dict options() const = 0;
  virtual py::dict report() const = 0;
  virtual PyReproduction reproduce(py::handle start, py::handle dt) const = 0;
  virtual py::list reproduceMany(py::handle starts, py::handle dt) const = 0;
  virtual void setObstacles(py::handle obstacles, py::handle distance, py::handle threads) = 0;
  virtual void save(const std::string& dir) const = 0;
  virtual std::string repr() const = 0;
};

/// What a learn call asks for, besides the demonstrations.
struct LearnCall {
  py::object grid, cellSize, margin, obstacles;
  fml::LearnOptions options;  ///< checked by the caller with the library's checks
  bool tiled = false;
  py::object periodic, period;  ///< a bool or a flag per axis; None or (lo, hi)
};

/// How the workspace is asked for, as Python gives it (learn's and workspace()'s keywords).
struct WorkspaceRequest {
  py::handle grid, cellSize, margin, periodic, period;
};

/// @brief Learns as `eikon learn` does: workspace, obstacles, learn, and the
/// learned speed of timed demonstrations (dense models).
std::unique_ptr<PyModel> learnModel(const fml_io::DemoSet& set, const LearnCall& call);

/// The grid learnModel would use.
PyGeometry workspaceOf(const fml_io::DemoSet& set, const WorkspaceRequest& request);

/// @brief Reads a model directory (`eikon learn`'s or Model.save's), dense or tiled.
std::unique_ptr<PyModel> loadModel(const std::string& dir);

/// A model the LASA protocol learned (2-D, dense).
std::unique_ptr<PyModel> wrapModel(fml::FmlModel<2> model, std::vector<std::string> names);

}  // namespace eikon::python
