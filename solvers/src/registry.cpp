#include "eikon/solvers/registry.hpp"

#include "eikon/error.hpp"

namespace eikon::solvers {

Registry& Registry::global() {
  static Registry* registry = [] {
    auto* r = new Registry;  // never destroyed: solvers may be created during static destruction
    registerBuiltinSolvers(*r);
    return r;
  }();
  return *registry;
}

void Registry::addEntry(Entry entry) {
  if (entry.info.name.empty()) throw InvalidArgument("a solver needs a non-empty name");
  const std::lock_guard lock(mutex_);
  for (const Entry& e : entries_) {
    if (e.info.name == entry.info.name) {
      throw InvalidArgument("a solver named '" + entry.info.name + "' is already registered");
    }
  }
  entries_.push_back(std::move(entry));
}

Registry::Entry Registry::find(std::string_view name) const {
  const std::lock_guard lock(mutex_);
  for (const Entry& e : entries_) {
    if (e.info.name == name) return e;
  }
  std::string known;
  for (const Entry& e : entries_) known += (known.empty() ? "" : ", ") + e.info.name;
  throw InvalidArgument("unknown solver '" + std::string(name) + "'; known solvers: " +
                        (known.empty() ? "(none)" : known));
}

std::string solverNamesWith(bool SolverTraits::*trait) {
  std::string out;
  for (const SolverInfo& info : Registry::global().list()) {
    if (info.traits.*trait) out.append(out.empty() ? "" : ", ").append(info.name);
  }
  return out.empty() ? "(none)" : out;
}

std::string riemannianSolverNames(int dims) {
  std::string out;
  for (const SolverInfo& info : Registry::global().list()) {
    if (solvesMetricIn(info.traits, dims)) out.append(out.empty() ? "" : ", ").append(info.name);
  }
  return out.empty() ? "(none)" : out;
}

std::string metricRefusal(const SolverInfo& info, int dims) {
  const std::string what = info.traits.riemannian
                               ? "' solves Riemannian problems in up to " + std::to_string(info.traits.riemannianDims) + " dimensions"
                               : "' solves isotropic problems only";
  return "'" + info.name + what + "; solvers for a Riemannian metric in " + std::to_string(dims) +
         "-D: " + riemannianSolverNames(dims);
}

SolverInfo Registry::info(std::string_view name) const { return find(name).info; }

bool Registry::contains(std::string_view name) const {
  const std::lock_guard lock(mutex_);
  for (const Entry& e : entries_) {
    if (e.info.name == name) return true;
  }
  return false;
}

std::vector<SolverInfo> Registry::list() const {
  const std::lock_guard lock(mutex_);
  std::vector<SolverInfo> out;
  for (const Entry& e : entries_) out.push_back(e.info);
  return out;
}

std::vector<std::string> Registry::names() const {
  const std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  for (const Entry& e : entries_) out.push_back(e.info.name);
  return out;
}

}  // namespace eikon::solvers
