#pragma once
/// @file
/// @brief Solver parameters given as strings ("order=2,buckets=4096").

#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace eikon::solvers {

/// Whether a parameter takes integers or real numbers.
enum class ParamType { Integer, Real };

/// @brief A parameter a solver declares, written once: its name, type,
/// default, inclusive range and meaning. The solver reads it with
/// ParamSet::get(spec), which applies the default and checks type and range;
/// `eikon solvers` and the Python bindings list it.
struct ParamSpec {
  std::string name = {};
  ParamType type = ParamType::Real;
  double defaultValue = 0.0;  ///< what get() returns when the parameter is absent
  double min = 0.0;           ///< smallest value accepted
  double max = 0.0;           ///< largest value accepted
  std::string description = {};
  /// Where the solver picks the default from the problem: how (then
  /// defaultValue is a placeholder the solver recognises, outside [min, max]).
  std::string defaultNote = {};

  /// The default as `eikon solvers` prints it: the note, or the exact number.
  std::string defaultText() const;
  /// "[min, max]", integers as integers.
  std::string rangeText() const;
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

  /// @brief The value of @p spec: its default when absent.
  /// @throw eikon::InvalidArgument if the value does not parse as the spec's
  ///        type or lies outside [spec.min, spec.max], naming key, value and range.
  double get(const ParamSpec& spec) const;

  /// @brief Typed getters: @p fallback when the key is absent.
  /// @throw eikon::InvalidArgument if the value does not parse or lies outside [lo, hi].
  long long getInt(std::string_view key, long long fallback, long long lo, long long hi) const;
  double getDouble(std::string_view key, double fallback, double lo, double hi) const;

 private:
  std::map<std::string, std::string, std::less<>> values_;
};

}  // namespace eikon::solvers
