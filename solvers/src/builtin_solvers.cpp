#include "builtin_solvers.hpp"

#include <tuple>
#include <utility>

namespace eikon::solvers {

namespace {

template <class... GridTs>
auto factoryTables(GridList<GridTs...> /*grids*/) {
  return std::make_tuple(builtinFactories<GridTs>()...);
}

// The k-th factory of every grid's table: kind k's factory set.
template <std::size_t K, class TablesT, class... GridTs>
Registry::FactorySet factorySetAt(const TablesT& tables, GridList<GridTs...> /*grids*/) {
  return Registry::FactorySet{std::get<std::vector<SolverFactory<GridTs>>>(tables)[K]...};
}

template <class TablesT, SolverKind... KindTs, std::size_t... Ks>
void registerKinds(Registry& registry, const TablesT& tables, KindList<KindTs...> /*kinds*/,
                   std::index_sequence<Ks...> /*indices*/) {
  (registry.add(KindTs::info(), factorySetAt<Ks>(tables, SupportedGrids{})), ...);
}

}  // namespace

void registerBuiltinSolvers(Registry& registry) {
  const auto tables = factoryTables(SupportedGrids{});
  registerKinds(registry, tables, BuiltinKinds{}, std::make_index_sequence<BuiltinKinds::size>{});
}

}  // namespace eikon::solvers
