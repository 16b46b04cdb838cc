#pragma once
/// @file
/// @brief Solver parameters given as strings ("order=2,buckets=4096").

#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace eikon::solvers {

/// A parameter a solver declares: its name, default and meaning.
struct ParamSpec {
  std::string name;
  std::string defaultValue;
  std::string description;
};

/// @brief Named solver parameters, set from strings so that a command line, a
/// config file or a benchmark can tune any solver without knowing its type.
///
/// The registry checks the names against the solver's declared ParamSpecs
/// before creating it; the solver reads them with typed, range-checked getters.
class ParamSet {
 public:
  ParamSet() = default;

  /// @brief Parses "key=value[,key=value...]"; an empty string gives an empty set.
  /// @throw eikon::InvalidArgument on an entry without '=' or an empty key.
  static ParamSet parse(std::string_view text);

  ParamSet& set(std::string key, std::string value);
  bool has(std::string_view key) const;
  bool empty() const { return values_.empty(); }
  const std::map<std::string, std::string, std::less<>>& values() const { return values_; }

  /// @throw eikon::InvalidArgument naming the first key of this set that is
  ///        not in @p specs, and listing the known ones.
  void checkKnown(std::string_view solverName, std::span<const ParamSpec> specs) const;

  /// @brief Typed getters: @p fallback when the key is absent.
  /// @throw eikon::InvalidArgument if the value does not parse or lies outside [lo, hi].
  long long getInt(std::string_view key, long long fallback, long long lo, long long hi) const;
  double getDouble(std::string_view key, double fallback, double lo, double hi) const;

 private:
  std::map<std::string, std::string, std::less<>> values_;
};

}  // namespace eikon::solvers
