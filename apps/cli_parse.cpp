#include "cli_parse.hpp"

#include "eikon/error.hpp"

#include <charconv>
#include <cmath>

namespace eikon::apps {

std::vector<std::string> split(std::string_view text, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t pos = text.find(sep, start);
    out.emplace_back(text.substr(start, pos == std::string_view::npos ? std::string_view::npos : pos - start));
    if (pos == std::string_view::npos) break;
    start = pos + 1;
  }
  return out;
}

std::int64_t parseInt(std::string_view text, std::string_view what) {
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc{} || end != text.data() + text.size()) {
    throw InvalidArgument(std::string(what) + ": '" + std::string(text) + "' is not an integer");
  }
  return v;
}

std::vector<std::int64_t> parseShape(std::string_view text, std::string_view what) {
  const auto parts = split(text, 'x');
  if (parts.size() < 2 || parts.size() > 4) {
    throw InvalidArgument(std::string(what) + " '" + std::string(text) + "' must give 2 to 4 extents, e.g. 1001x1001");
  }
  std::vector<std::int64_t> shape;
  for (const auto& p : parts) {
    const std::int64_t e = parseInt(p, what);
    if (e < 1) throw InvalidArgument(std::string(what) + " '" + std::string(text) + "' has an extent below 1");
    shape.push_back(e);
  }
  return shape;
}

std::vector<std::int64_t> parseCell(std::string_view text, std::size_t dims, std::string_view what) {
  const auto parts = split(text, ',');
  if (parts.size() != dims) {
    throw InvalidArgument(std::string(what) + " '" + std::string(text) + "' has " +
                          std::to_string(parts.size()) + " coordinates; the grid has " +
                          std::to_string(dims) + " dimensions");
  }
  std::vector<std::int64_t> cell;
  for (const auto& p : parts) cell.push_back(parseInt(p, what));
  return cell;
}

std::vector<bool> parsePeriodicAxes(std::string_view text, std::size_t dims, std::string_view what) {
  std::vector<bool> periodic(dims, false);
  if (text == "none") return periodic;
  if (text == "all") return std::vector<bool>(dims, true);
  for (const auto& part : split(text, ',')) {
    const std::int64_t a = parseInt(part, what);
    if (a < 0 || a >= static_cast<std::int64_t>(dims)) {
      throw InvalidArgument(std::string(what) + " '" + std::string(text) + "' names axis " + std::to_string(a) +
                            "; the grid's axes are 0 to " + std::to_string(dims - 1));
    }
    if (periodic[static_cast<std::size_t>(a)]) {
      throw InvalidArgument(std::string(what) + " '" + std::string(text) + "' names axis " + std::to_string(a) +
                            " twice");
    }
    periodic[static_cast<std::size_t>(a)] = true;
  }
  return periodic;
}

std::vector<double> parseSpacing(std::string_view text, std::size_t dims) {
  const auto parts = split(text, ',');
  if (parts.size() != 1 && parts.size() != dims) {
    throw InvalidArgument("--spacing '" + std::string(text) + "' must give 1 or " + std::to_string(dims) +
                          " values");
  }
  std::vector<double> h;
  for (const auto& p : parts) {
    const double v = parseDouble(p, "--spacing");
    if (!(std::isfinite(v) && v > 0)) {
      throw InvalidArgument("--spacing '" + std::string(text) + "' must be finite and positive");
    }
    h.push_back(v);
  }
  if (h.size() == 1) h.assign(dims, h[0]);
  return h;
}

solvers::ParamSet parseParams(const std::vector<std::string>& entries) {
  solvers::ParamSet merged;
  for (const auto& entry : entries) {
    // ParamSet::parse checks the entry's form but keeps the last of repeated
    // keys; its items are then merged one by one, so a repeat inside one entry
    // is caught as well as one across entries.
    if (solvers::ParamSet::parse(entry).empty()) continue;
    for (const auto& item : split(entry, ',')) {
      const solvers::ParamSet one = solvers::ParamSet::parse(item);
      for (const auto& [key, value] : one.values()) {
        if (merged.has(key)) {
          std::string message = "--param '";
          message.append(key).append("' is given twice (").append(key).append("=");
          message.append(merged.values().find(key)->second).append(" and ").append(key).append("=").append(value);
          throw InvalidArgument(message.append(")"));
        }
        merged.set(key, value);
      }
    }
  }
  return merged;
}

}  // namespace eikon::apps
