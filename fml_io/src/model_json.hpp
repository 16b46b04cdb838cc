#pragma once
// model.json read field by field (private to eikon::fml_io).

#include "eikon/engine/ranges.hpp"
#include "eikon/error.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

namespace eikon::fml_io::detail {

// Typed access to model.json: every missing field or wrong type is an
// IoError naming the file and the field (never a raw nlohmann exception).
class ModelJson {
 public:
  ModelJson(const nlohmann::json& j, std::string file) : j_(j), file_(std::move(file)) {
    if (!j_.is_object()) fail("", "is not a JSON object");
  }
  const std::string& file() const { return file_; }
  std::string field(const std::string& key) const { return file_ + " field '" + key + "'"; }
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw IoError(key.empty() ? file_ + ": " + problem : field(key) + " " + problem);
  }
  bool has(const std::string& key) const { return j_.contains(key); }
  const nlohmann::json& at(const std::string& key) const {
    if (!j_.contains(key)) fail(key, "is missing");
    return j_[key];
  }
  double number(const std::string& key) const {
    const auto& v = at(key);
    if (!v.is_number()) fail(key, "must be a number, not " + v.dump());
    return v.get<double>();
  }
  std::string string(const std::string& key, const std::string& fallback) const {
    if (!has(key)) return fallback;
    const auto& v = at(key);
    if (!v.is_string()) fail(key, "must be a string, not " + v.dump());
    return v.get<std::string>();
  }
  std::string choice(const std::string& key, const std::string& fallback, std::initializer_list<const char*> allowed) const {
    const std::string v = string(key, fallback);
    std::string list;
    for (const char* a : allowed) {
      if (v == a) return v;
      list += list.empty() ? "" : ", ";
      list += a;
    }
    fail(key, "is '" + v + "'; it must be one of " + list);
  }
  bool boolean(const std::string& key, bool fallback) const {
    if (!has(key)) return fallback;
    const auto& v = at(key);
    if (!v.is_boolean()) fail(key, "must be true or false, not " + v.dump());
    return v.get<bool>();
  }
  /// An array of @p n booleans; @p n false ones if the key is missing.
  std::vector<bool> booleans(const std::string& key, std::size_t n) const {
    if (!has(key)) return std::vector<bool>(n, false);
    const auto& v = at(key);
    if (!v.is_array() || v.size() != n) fail(key, "must be an array of " + std::to_string(n) + " booleans, not " + v.dump());
    std::vector<bool> out;
    for (const auto& x : v) {
      if (!x.is_boolean()) fail(key, "must hold true or false, not " + x.dump());
      out.push_back(x.get<bool>());
    }
    return out;
  }
  std::int64_t integer(const std::string& key, std::int64_t lo, std::int64_t hi) const {
    return integerValue(at(key), key, lo, hi);
  }
  std::vector<double> numbers(const std::string& key, std::size_t n) const {
    const auto& v = at(key);
    if (!v.is_array() || v.size() != n) fail(key, "must be an array of " + std::to_string(n) + " numbers, not " + v.dump());
    std::vector<double> out;
    for (const auto& x : v) {
      if (!x.is_number()) fail(key, "must hold numbers, not " + x.dump());
      out.push_back(x.get<double>());
    }
    return out;
  }
  std::vector<std::int64_t> integers(const std::string& key, std::size_t n, std::int64_t lo, std::int64_t hi) const {
    const auto& v = at(key);
    if (!v.is_array() || v.size() != n) fail(key, "must be an array of " + std::to_string(n) + " integers, not " + v.dump());
    std::vector<std::int64_t> out;
    for (const auto& x : v) out.push_back(integerValue(x, key, lo, hi));
    return out;
  }

 private:
  std::int64_t integerValue(const nlohmann::json& v, const std::string& key, std::int64_t lo, std::int64_t hi) const {
    if (!v.is_number_integer()) fail(key, "must hold integers, not " + v.dump());
    const auto x = v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(hi)
                       ? hi + 1
                       : v.get<std::int64_t>();
    return engine::requireInRange(x, lo, hi, field(key));
  }
  const nlohmann::json& j_;
  std::string file_;
};

}  // namespace eikon::fml_io::detail
