#pragma once
/// @file
/// @brief Run-time creation of solvers by name.

#include "eikon/engine/dense_grid.hpp"
#include "eikon/engine/tiled_grid.hpp"
#include "eikon/solvers/eikonal_solver.hpp"
#include "eikon/solvers/solver_kind.hpp"

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <vector>

namespace eikon::solvers {

/// A list of grid types.
template <class... GridTs>
struct GridList {};

/// The grid types every registered solver is instantiated for: dense and
/// tiled, 2-D to 4-D, of double and of float (single-precision fields: half
/// the memory of speed and arrival; every solver computes its updates in
/// double and rounds them to the field's type before comparing, so a float
/// solve converges to the float-rounded discrete solution).
/// A build configured with EIKON_FLOAT_FIELDS=OFF (the sanitizer builds) has the
/// double grids only.
#ifndef EIKON_FLOAT_FIELDS
#define EIKON_FLOAT_FIELDS 1
#endif
#if EIKON_FLOAT_FIELDS
using SupportedGrids = GridList<engine::DenseGrid2d, engine::DenseGrid3d, engine::DenseGrid4d, engine::TiledGrid2d,
                                engine::TiledGrid3d, engine::TiledGrid4d, engine::DenseGrid2f, engine::DenseGrid3f,
                                engine::DenseGrid4f, engine::TiledGrid2f, engine::TiledGrid3f, engine::TiledGrid4f>;
#else
using SupportedGrids = GridList<engine::DenseGrid2d, engine::DenseGrid3d, engine::DenseGrid4d, engine::TiledGrid2d,
                                engine::TiledGrid3d, engine::TiledGrid4d>;
#endif

/// A tuple holding one `TemplateT<G>` per grid G of a GridList.
template <template <class> class TemplateT, class ListT>
struct PerGrid;
template <template <class> class TemplateT, class... GridTs>
struct PerGrid<TemplateT, GridList<GridTs...>> {
  using type = std::tuple<TemplateT<GridTs>...>;
};

/// Creates a configured solver for one grid type.
template <class GridT>
using SolverFactory =
    std::function<std::unique_ptr<EikonalSolver<GridT>>(const SolverInfo&, const ParamSet&)>;

/// @brief The factory of every kind of a KindList for one grid type, in the
/// list's order: instantiates each kind's solver for @p GridT only.
template <class GridT, SolverKind... KindTs>
std::vector<SolverFactory<GridT>> kindFactories(KindList<KindTs...> /*kinds*/) {
  return {SolverFactory<GridT>([](const SolverInfo& info, const ParamSet& params) {
    return std::unique_ptr<EikonalSolver<GridT>>(std::make_unique<typename KindTs::template Solver<GridT>>(info, params));
  })...};
}

/// @brief Solvers by name, each available for every grid in SupportedGrids.
///
/// `Registry::global()` holds the solvers users choose between: `fmm`,
/// `fmm-binary`, `ufmm`, `pufmm`, `fsm`, `lsm`, `fim`, `auto` (registered explicitly by
/// registerBuiltinSolvers on first use, not by static initialisers, which
/// vanish when linked from a static library). Users add their own with
/// add<KindT>() or add<SolverT>(info), into the global registry or one of
/// their own. All member functions are thread-safe.
class Registry {
 public:
  /// One factory per grid in SupportedGrids, in its order.
  using FactorySet = typename PerGrid<SolverFactory, SupportedGrids>::type;

  /// An empty registry (for tests, or a user's own selection of solvers).
  Registry() = default;
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;

  /// The process-wide registry, holding the built-in solvers.
  static Registry& global();

  /// @brief Registers `SolverT<G>` for every grid G under `info.name`.
  /// `SolverT<G>` must be constructible from (SolverInfo, const ParamSet&).
  /// @throw eikon::InvalidArgument if the name is empty or already registered.
  template <template <class> class SolverT>
  void add(SolverInfo info) {
    addEntry(Entry{std::move(info), makeFactories<SolverT>(SupportedGrids{})});
  }

  /// @brief Registers the kind @p KindT (solver_kind.hpp) under its own info().
  /// @throw eikon::InvalidArgument as add<SolverT>().
  template <SolverKind KindT>
  void add() {
    add<KindT::template Solver>(KindT::info());
  }

  /// @brief Registers factories made elsewhere (the built-ins make theirs in
  /// one translation unit per dimension).
  /// @throw eikon::InvalidArgument as add<SolverT>().
  void add(SolverInfo info, FactorySet factories) { addEntry(Entry{std::move(info), std::move(factories)}); }

  /// @brief Creates the solver @p name for grids of type @p GridT.
  /// @throw eikon::InvalidArgument for an unknown name (listing the known
  ///        ones), an undeclared parameter, or a parameter value out of range.
  template <class GridT>
  std::unique_ptr<EikonalSolver<GridT>> create(std::string_view name, const ParamSet& params = {}) const {
    static_assert(supports<GridT>(SupportedGrids{}),
                  "solvers are registered for the grids in SupportedGrids only (DenseGrid and TiledGrid of double or float, 2..4-D)");
    const Entry entry = find(name);
    params.checkKnown(entry.info.name, entry.info.params);
    return std::get<SolverFactory<GridT>>(entry.factories)(entry.info, params);
  }

  /// @throw eikon::InvalidArgument for an unknown name, listing the known ones.
  SolverInfo info(std::string_view name) const;
  bool contains(std::string_view name) const;
  /// All solvers, in registration order.
  std::vector<SolverInfo> list() const;
  std::vector<std::string> names() const;

 private:
  struct Entry {
    SolverInfo info;
    FactorySet factories;
  };

  template <template <class> class SolverT, class... GridTs>
  static FactorySet makeFactories(GridList<GridTs...>) {
    return FactorySet{SolverFactory<GridTs>([](const SolverInfo& info, const ParamSet& params) {
      return std::unique_ptr<EikonalSolver<GridTs>>(std::make_unique<SolverT<GridTs>>(info, params));
    })...};
  }

  template <class GridT, class... GridTs>
  static constexpr bool supports(GridList<GridTs...>) {
    return (std::is_same_v<GridT, GridTs> || ...);
  }

  void addEntry(Entry entry);
  Entry find(std::string_view name) const;

  mutable std::mutex mutex_;
  std::vector<Entry> entries_;
};

/// Registers eikon's built-in solvers into @p registry.
void registerBuiltinSolvers(Registry& registry);

}  // namespace eikon::solvers
