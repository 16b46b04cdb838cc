#include "eikon/solvers/param_set.hpp"

#include "eikon/engine/ranges.hpp"
#include "eikon/error.hpp"

#include <charconv>
#include <cmath>
#include <string>

namespace eikon::solvers {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace

ParamSet ParamSet::parse(std::string_view text) {
  ParamSet out;
  while (!trim(text).empty()) {
    const std::size_t comma = text.find(',');
    const std::string_view entry = trim(text.substr(0, comma));
    text = comma == std::string_view::npos ? std::string_view{} : text.substr(comma + 1);
    const std::size_t eq = entry.find('=');
    if (eq == std::string_view::npos || trim(entry.substr(0, eq)).empty()) {
      throw InvalidArgument("solver parameter '" + std::string(entry) +
                            "' is not of the form key=value");
    }
    out.set(std::string(trim(entry.substr(0, eq))), std::string(trim(entry.substr(eq + 1))));
  }
  return out;
}

ParamSet& ParamSet::set(std::string key, std::string value) {
  values_[std::move(key)] = std::move(value);
  return *this;
}

bool ParamSet::has(std::string_view key) const { return values_.find(key) != values_.end(); }

void ParamSet::checkKnown(std::string_view solverName, std::span<const ParamSpec> specs) const {
  for (const auto& [key, value] : values_) {
    bool known = false;
    for (const ParamSpec& spec : specs) known = known || spec.name == key;
    if (known) continue;
    std::string list;
    for (const ParamSpec& spec : specs) list += (list.empty() ? "" : ", ") + spec.name;
    throw InvalidArgument("solver '" + std::string(solverName) + "' has no parameter '" + key +
                          "'" + (list.empty() ? " (it takes none)" : "; it takes: " + list));
  }
}

long long ParamSet::getInt(std::string_view key, long long fallback, long long lo, long long hi) const {
  const auto it = values_.find(key);
  if (it == values_.end()) return fallback;
  const std::string& text = it->second;
  long long v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc{} || end != text.data() + text.size()) {
    throw InvalidArgument("solver parameter " + std::string(key) + "='" + text + "' is not an integer");
  }
  if (v < lo || v > hi) {
    throw InvalidArgument("solver parameter " + std::string(key) + "=" + text + " is outside [" +
                          std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return v;
}

double ParamSet::getDouble(std::string_view key, double fallback, double lo, double hi) const {
  const auto it = values_.find(key);
  if (it == values_.end()) return fallback;
  const std::string& text = it->second;
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc{} || end != text.data() + text.size() || !std::isfinite(v)) {
    throw InvalidArgument("solver parameter " + std::string(key) + "='" + text + "' is not a finite number");
  }
  if (v < lo || v > hi) {
    throw InvalidArgument("solver parameter " + std::string(key) + "=" + text + " is outside " +
                          engine::rangeString(lo, hi));
  }
  return v;
}

std::string ParamSpec::defaultText() const {
  if (!defaultNote.empty()) return defaultNote;
  return type == ParamType::Integer ? std::to_string(static_cast<long long>(defaultValue))
                                    : engine::exactString(defaultValue);
}

std::string ParamSpec::rangeText() const {
  if (type == ParamType::Integer) {
    std::string out = "[";  // append, not + chains: GCC 12's -Wrestrict false positive (bug 105329)
    out.append(std::to_string(static_cast<long long>(min))).append(", ");
    out.append(std::to_string(static_cast<long long>(max))).append("]");
    return out;
  }
  return engine::rangeString(min, max);
}

double ParamSet::get(const ParamSpec& spec) const {
  if (!has(spec.name)) return spec.defaultValue;
  if (spec.type == ParamType::Integer) {
    return static_cast<double>(getInt(spec.name, 0, static_cast<long long>(spec.min), static_cast<long long>(spec.max)));
  }
  return getDouble(spec.name, 0.0, spec.min, spec.max);
}

}  // namespace eikon::solvers
