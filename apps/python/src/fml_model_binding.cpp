#include "fml_model_binding.hpp"

#include "eikon/engine/memory.hpp"
#include "eikon/engine/with_dims.hpp"
#include "eikon/fml/workspace.hpp"
#include "eikon/fml_io/model_io.hpp"
#include "eikon/fml_io/report_json.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <mutex>
#include <shared_mutex>
#include <sstream>

namespace eikon::python {

namespace {

// The values of @p grid (dense or tiled) in C order into @p dst.
template <class T, class GridT>
void copyField(const GridT& grid, T* dst) {
  using V = typename GridT::value_type;
  if constexpr (engine::isDenseGrid<GridT> && sizeof(T) == sizeof(V) && std::is_same_v<T, V>) {
    std::memcpy(dst, grid.data(), grid.bytes());
  } else {
    const engine::DenseLayout<GridT::dims> dense(grid.geometry());
    for (engine::Index i = 0; i < dense.indexSpace(); ++i) {
      dst[i] = static_cast<T>(grid.get(grid.layout().indexOf(dense.cellOf(i))));
    }
  }
}

template <int N>
PyReproduction reproductionToPython(const fml::Reproduction<N>& r,
                        const std::optional<std::vector<std::pair<double, engine::WorldPoint<N>>>>& samples) {
  PyReproduction out;
  if (samples) {
    std::vector<engine::WorldPoint<N>> pts;
    std::vector<double> t;
    for (const auto& [time, p] : *samples) {
      t.push_back(time);
      pts.push_back(p);
    }
    out.points = pointsArray<N>(pts);
    out.times = vectorArray(t);
  } else {
    out.points = pointsArray<N>(r.path);
    out.times = py::none();
  }
  out.status = std::string(fml::toString(r.status));
  out.reached = r.reached();
  out.steps = r.steps;
  out.fallbacks = r.fallbacks;
  out.length = r.length;
  out.finalDistance = r.finalDistance;
  return out;
}

template <int N, class GridT>
class ModelImpl final : public PyModel {
 public:
  using Model = fml::FmlModel<N, GridT>;
  using Mask = typename Model::Mask;
  using Samples = std::optional<std::vector<std::pair<double, engine::WorldPoint<N>>>>;

  ModelImpl(Model model, std::vector<std::string> names, std::optional<fml::SpeedProfile<N>> speed)
      : model_(std::move(model)), names_(std::move(names)), speed_(std::move(speed)), geometry_(model_.geometry()) {}

  int dims() const override { return N; }
  bool tiled() const override { return !engine::isDenseGrid<GridT>; }
  bool timed() const override { return speed_.has_value(); }
  PyGeometry geometry() const override { return PyGeometry(geometry_); }
  py::array_t<double> goal() const override {
    const auto g = shared([&] { return model_.goal(); });
    return vectorArray(std::vector<double>(g.data(), g.data() + N));
  }
  std::vector<std::string> names() const override { return names_.empty() ? defaultNames(N) : names_; }

  py::object field(ModelField f) const override {
    // A tiled model's field becomes a dense array: weighed before it is made.
    engine::checkAllocation(static_cast<double>(geometry_.cellCount()) * (f == ModelField::Obstacles ? 1.0 : 8.0),
                            "the field as a dense " + engine::shapeString<N>(geometry_.shape()) + " array");
    if (f == ModelField::Speed) {
      if (!speed_) return py::none();
      auto out = newArray<double, N>(geometry_.shape());
      double* dst = out.mutable_data();
      runReleased([&] { copyField(speed_->cellSpeeds(), dst); });
      return out;
    }
    if (f == ModelField::Obstacles) {
      if (!shared([&] { return model_.obstacles().has_value(); })) return py::none();
      auto out = newArray<bool, N>(geometry_.shape());
      bool* dst = out.mutable_data();
      const bool had = shared([&] {
        if (!model_.obstacles()) return false;
        copyField(*model_.obstacles(), dst);
        return true;
      });
      if (!had) return py::none();  // cleared meanwhile by another thread
      return out;
    }
    auto out = newArray<double, N>(geometry_.shape());
    double* dst = out.mutable_data();
    shared([&] {
      copyField(f == ModelField::DemoVelocity ? model_.demoVelocity()
                                              : (f == ModelField::Velocity ? model_.velocity() : model_.arrival()),
                dst);
    });
    return out;
  }

  py::dict options() const override {
    const auto [o, distance] = shared([&] { return std::pair(model_.options(), model_.obstacleDistance()); });
    py::dict params;
    for (const auto& [k, v] : o.solverParams.values()) params[py::str(k)] = v;
    py::dict d;
    d["aoi"] = o.aoi;
    d["sat"] = o.sat;
    d["solver"] = o.solver;
    d["params"] = params;
    d["first_wave"] = std::string(fml::toString(o.firstWave));
    d["variant"] = std::string(fml::toString(o.variant));
    d["metric"] = std::string(fml::toString(o.metric));
    if (o.metric == fml::MetricKind::Anisotropic) d["anisotropy"] = o.anisotropy;
    d["obstacle_distance"] = distance;
    d["full_arrival"] = o.fullArrival;
    d["threads"] = o.solveOptions.threads;
    return d;
  }

  py::dict report() const override {
    const std::string text = shared([&] { return fml_io::learnReportJson(model_); });
    return py::reinterpret_steal<py::dict>(toPython(nlohmann::json::parse(text)).release());
  }

  PyReproduction reproduce(py::handle start, py::handle dt) const override {
    const engine::WorldPoint<N> p = toWorldPoint<N>(start, "start");
    const std::optional<double> step = checkDt(dt);
    auto [r, samples] = shared([&] {
      fml::Reproduction<N> rep = model_.reproduce(p);
      Samples timed = parametrise(rep, step);
      return std::pair(std::move(rep), std::move(timed));
    });
    return reproductionToPython<N>(r, samples);
  }

  py::list reproduceMany(py::handle starts, py::handle dt) const override {
    if (!py::isinstance<py::sequence>(starts) && !py::isinstance<py::array>(starts)) {
      throw InvalidArgument("starts must be a (k, " + std::to_string(N) + ") array or a list of points, got " +
                            reprText(starts));
    }
    fml::checkStartCount(py::len(starts), "reproduce_many");
    const std::vector<engine::WorldPoint<N>> points = toWorldPoints<N>(starts, "starts");
    const std::optional<double> step = checkDt(dt);
    auto results = shared([&] {
      std::vector<std::pair<fml::Reproduction<N>, Samples>> out;
      out.reserve(points.size());
      for (const auto& p : points) {
        if (CallObserver::instance().cancelled()) break;  // Ctrl-C between reproductions
        fml::Reproduction<N> rep = model_.reproduce(p);
        Samples s = parametrise(rep, step);
        out.emplace_back(std::move(rep), std::move(s));
      }
      return out;
    });
    py::list list;
    for (const auto& [r, s] : results) list.append(py::cast(reproductionToPython<N>(r, s)));
    return list;
  }

  void setObstacles(py::handle obstacles, py::handle distance, py::handle threads) override {
    const ObstacleRequest<N> request(obstacles, geometry_, "obstacles");
    const std::optional<double> d = toOptionalDouble(distance, "obstacle_distance");
    if (d) fml::checkObstacleDistance(*d, "obstacle_distance");
    const int t = threads.is_none() ? -1 : toThreads(threads);  // -1: keep the model's (an int: GCC 12 misreads an optional here)
    runReleased([&] {
      std::unique_lock lock(mutex_);
      std::optional<Mask> mask = request.template build<Mask>();
      // The new model is made aside and kept only if complete: a bad mask
      // (the goal in an obstacle) or Ctrl-C leaves the model as it was.
      std::optional<Model> next;
      if (d || t >= 0 || model_.options().solveOptions.observer != &CallObserver::instance()) {
        fml::LearnOptions o = model_.options();
        if (d) o.obstacleDistance = *d;
        if (t >= 0) o.solveOptions.threads = t;
        o.solveOptions.observer = &CallObserver::instance();
        next.emplace(model_.demoVelocity(), model_.goal(), o, std::move(mask), model_.metric());
      } else {
        next.emplace(model_);
        next->setObstacles(std::move(mask));
      }
      if (!CallObserver::instance().cancelled()) model_ = std::move(*next);
    });
  }

  void save(const std::string& dir) const override {
    shared([&] {
      if (!model_.options().fullArrival) {
        throw InvalidArgument("save: the model was learned with full_arrival=False and has no arrival field T to "
                              "store; a model directory holds the full T (learn with full_arrival=True)");
      }
      prepareModelDirectory(dir);
      fml_io::saveModel(model_, dir, names_, speed_ ? &*speed_ : nullptr);
    });
  }

  std::string repr() const override {
    const auto [o, goal, obstacles] =
        shared([&] { return std::tuple(model_.options(), model_.goal(), model_.obstacles().has_value()); });
    std::ostringstream s;
    s << "eikon.fml.Model(" << N << "-D, " << engine::shapeString<N>(geometry_.shape()) << " cells, "
      << (tiled() ? "tiled" : "dense") << ", goal (";
    for (int a = 0; a < N; ++a) s << (a ? ", " : "") << goal[a];
    s << "), aoi " << o.aoi << ", sat " << o.sat << ", solver '" << o.solver << "'" << (obstacles ? ", obstacles" : "")
      << (speed_ ? ", timed" : "") << ")";
    return s.str();
  }

 private:
  // Runs fn under the shared lock with the GIL released.
  template <class FnT>
  auto shared(FnT&& fn) const {
    return runReleased([&] {
      std::shared_lock lock(mutex_);
      return fn();
    });
  }

  std::optional<double> checkDt(py::handle dt) const {
    const std::optional<double> step = toOptionalDouble(dt, "dt");
    if (step && !speed_) {
      throw InvalidArgument("dt needs a learned speed: the model's demonstrations had no time stamps, or the model "
                            "is tiled (its speed is not learned)");
    }
    return step;
  }

  Samples parametrise(const fml::Reproduction<N>& r, std::optional<double> dt) const {
    if (!dt) return std::nullopt;
    return speed_->timeParametrise(r.path, *dt);
  }

  Model model_;
  const std::vector<std::string> names_;
  const std::optional<fml::SpeedProfile<N>> speed_;
  const engine::GridGeometry<N> geometry_;  // never changes: read without the lock
  mutable std::shared_mutex mutex_;
};

// The workspace grid of a request, with the library's one reading of it (fml::workspaceSpec).
template <int N>
engine::GridGeometry<N> workspaceGrid(const fml::Experience<N>& experience, const WorkspaceRequest& r) {
  std::vector<bool> periodic;
  if (!(py::isinstance<py::bool_>(r.periodic) && !r.periodic.cast<bool>())) {
    const engine::Periodicity<N> flags = periodicOf<N>(r.periodic);
    periodic.assign(flags.begin(), flags.end());
  }
  std::optional<fml::PeriodRange> period;
  if (!r.period.is_none()) {
    const py::object items = py::module_::import("builtins").attr("list")(r.period);
    if (py::len(items) != 2) throw InvalidArgument("period must be (lo, hi), got " + reprText(r.period));
    period = fml::PeriodRange{toDouble(items[py::int_(0)], "period start"), toDouble(items[py::int_(1)], "period end")};
  }
  return fml::makeWorkspace<N>(
      experience.bounds(),
      fml::workspaceSpec<N>(toGridCells(r.grid, N), toOptionalDouble(r.cellSize, "cell_size"),
                            toOptionalDouble(r.margin, "margin"), {"grid", "cell_size", "margin", "periodic", "period"},
                            periodic, period));
}

template <int N, class GridT>
std::unique_ptr<PyModel> learnAs(const fml_io::DemoSet& set, const LearnCall& call) {
  using Model = fml::FmlModel<N, GridT>;
  const fml::Experience<N> experience = fml_io::toExperience<N>(set);
  const auto g = workspaceGrid<N>(experience, {call.grid, call.cellSize, call.margin, call.periodic, call.period});
  const ObstacleRequest<N> obstacles(call.obstacles, g, "obstacles");
  fml::LearnOptions o = call.options;
  o.solveOptions.observer = &CallObserver::instance();
  return runReleased([&]() -> std::unique_ptr<PyModel> {
    const std::optional<typename Model::Mask> mask = obstacles.template build<typename Model::Mask>();
    Model model = Model::learn(experience, g, o, mask ? &*mask : nullptr);
    // As `eikon learn`: the learned speed is a dense per-cell table, kept for dense models only.
    std::optional<fml::SpeedProfile<N>> speed;
    if (engine::isDenseGrid<GridT> && experience.timed()) speed = fml::SpeedProfile<N>::fromExperience(experience, g);
    return std::make_unique<ModelImpl<N, GridT>>(std::move(model), set.names, std::move(speed));
  });
}

}  // namespace

std::string PyReproduction::repr() const {
  std::ostringstream s;
  s << "eikon.fml.Reproduction(" << status << ", " << points.shape(0) << " points, " << steps << " steps, length "
    << length << (times.is_none() ? "" : ", timed") << ")";
  return s.str();
}

std::unique_ptr<PyModel> learnModel(const fml_io::DemoSet& set, const LearnCall& call) {
  return engine::withDims(set.dims, "demos", [&]<int N>() {
    return call.tiled ? learnAs<N, engine::TiledGrid<double, N>>(set, call)
                      : learnAs<N, engine::DenseGrid<double, N>>(set, call);
  });
}

PyGeometry workspaceOf(const fml_io::DemoSet& set, const WorkspaceRequest& request) {
  return engine::withDims(set.dims, "demos", [&]<int N>() {
    return PyGeometry(workspaceGrid<N>(fml_io::toExperience<N>(set), request));
  });
}

std::unique_ptr<PyModel> loadModel(const std::string& dir) {
  return runReleased([&]() -> std::unique_ptr<PyModel> {
    const bool tiled = fml_io::modelTiled(dir);
    return engine::withDims(fml_io::modelDims(dir), dir, [&]<int N>() -> std::unique_ptr<PyModel> {
      auto load = [&]<class GridT>() -> std::unique_ptr<PyModel> {
        fml_io::StoredModel<GridT> stored = fml_io::loadModel<GridT>(dir);
        return std::make_unique<ModelImpl<N, GridT>>(std::move(stored.model), std::move(stored.names),
                                                     std::move(stored.speed));
      };
      return tiled ? load.template operator()<engine::TiledGrid<double, N>>()
                   : load.template operator()<engine::DenseGrid<double, N>>();
    });
  });
}

std::unique_ptr<PyModel> wrapModel(fml::FmlModel<2> model, std::vector<std::string> names) {
  return std::make_unique<ModelImpl<2, engine::DenseGrid2d>>(std::move(model), std::move(names), std::nullopt);
}

}  // namespace eikon::python
