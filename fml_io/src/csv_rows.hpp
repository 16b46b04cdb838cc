#pragma once
// CSV rows for the readers of fml_io (demonstrations, points, the SEDS
// reference table): one way to split a line, read a number and check a row's
// field count, so every CSV file reads the same text the same way.

#include "eikon/error.hpp"
#include "eikon/fml_io/demonstrations_io.hpp"

#include <cmath>
#include <fstream>
#include <istream>
#include <sstream>
#include <string>
#include <vector>

namespace eikon::fml_io::detail {

inline std::ifstream openText(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IoError("cannot open " + path);
  return in;
}

inline std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) {
    while (!field.empty() && (field.back() == '\r' || field.back() == ' ')) field.pop_back();
    while (!field.empty() && field.front() == ' ') field.erase(0, 1);
    fields.push_back(field);
  }
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

inline double parseNumber(const std::string& text, const std::string& where) {
  if (text.empty()) throw InvalidArgument(where + ": empty field where a number was expected");
  // The command line's number syntax, so that a CSV field and an option read
  // the same text the same way.
  const double v = parseDouble(text, where);
  if (!std::isfinite(v)) throw InvalidArgument(where + ": '" + text + "' is not finite");
  return v;
}

// Calls fn(fields, where) for every non-empty row after the header, each
// checked to have as many fields as the header.
template <class FnT>
void forEachCsvRow(std::istream& in, std::size_t& lineNo, const std::string& path, std::size_t columns, FnT&& fn) {
  std::string line;
  while (std::getline(in, line)) {
    ++lineNo;
    // A line of nothing but spaces and a CR (a blank line of a CRLF file) is no row.
    if (line.find_first_not_of(" \r") == std::string::npos) continue;
    const std::vector<std::string> fields = splitCsv(line);
    const std::string where = path + ":" + std::to_string(lineNo);
    if (fields.size() != columns) {
      throw InvalidArgument(where + ": " + std::to_string(fields.size()) + " fields, the header has " +
                            std::to_string(columns));
    }
    fn(fields, where);
  }
}

}  // namespace eikon::fml_io::detail
