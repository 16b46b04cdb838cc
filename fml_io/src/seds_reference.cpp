#include "eikon/fml_io/seds_reference.hpp"
#include "eikon/fml_io/checked_files.hpp"

#include "csv_rows.hpp"

#include <algorithm>
#include <array>
#include <set>

namespace eikon::fml_io {

namespace {

constexpr std::array<const char*, 7> columnNames = {"shape",          "rmse_train_mean", "rmse_test_mean",
                                                     "edot_train_mean", "edot_test_mean", "dtwd_train_mean",
                                                     "dtwd_test_mean"};

// Where each wanted column is in the header.
std::array<std::size_t, columnNames.size()> columnsOf(const std::vector<std::string>& header, const std::string& where) {
  std::array<std::size_t, columnNames.size()> at{};
  for (std::size_t c = 0; c < columnNames.size(); ++c) {
    bool found = false;
    for (std::size_t h = 0; h < header.size(); ++h) {
      if (header[h] != columnNames[c]) continue;
      if (found) throw InvalidArgument(where + ": the header names '" + header[h] + "' twice");
      at[c] = h;
      found = true;
    }
    if (!found) throw InvalidArgument(where + ": the header has no column '" + std::string(columnNames[c]) + "'");
  }
  return at;
}

}  // namespace

std::vector<SedsShapeStats> readSedsReference(const std::string& path) {
  requireInputFile(path, maxTextInputBytes, "SEDS reference");
  std::ifstream in = detail::openText(path);
  std::string line;
  std::size_t lineNo = 0;
  std::vector<std::string> header;
  while (header.empty() && std::getline(in, line)) {
    ++lineNo;
    header = detail::splitCsv(line);
  }
  if (header.empty()) throw InvalidArgument(path + ": empty file, expected a header");
  const auto at = columnsOf(header, path + ":" + std::to_string(lineNo));
  std::vector<SedsShapeStats> rows;
  std::set<std::string> seen;
  detail::forEachCsvRow(in, lineNo, path, header.size(), [&](const std::vector<std::string>& f, const std::string& where) {
    if (rows.size() == maxReferenceShapes) {
      throw InvalidArgument(where + ": more than " + std::to_string(maxReferenceShapes) + " shapes");
    }
    SedsShapeStats s;
    s.shape = f[at[0]];
    if (s.shape.empty()) throw InvalidArgument(where + ": empty shape name");
    // A shape names the file SHAPE.mat beside the table and the figure SHAPE.png: a plain file name.
    const bool plain = s.shape.front() != '.' && std::none_of(s.shape.begin(), s.shape.end(), [](char c) {
      return c == '/' || c == '\\' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
    });
    if (!plain) {
      throw InvalidArgument(where + ": shape '" + s.shape +
                            "' is not a plain file name (no '/', '\\', control characters or leading '.')");
    }
    if (!seen.insert(s.shape).second) throw InvalidArgument(where + ": shape '" + s.shape + "' appears twice");
    double* values[] = {&s.rmseTrain, &s.rmseTest, &s.edotTrain, &s.edotTest, &s.dtwdTrain, &s.dtwdTest};
    for (std::size_t c = 1; c < columnNames.size(); ++c) {
      const std::string field = where + ", " + columnNames[c];
      *values[c - 1] = detail::parseNumber(f[at[c]], field);
      if (!(*values[c - 1] >= 0)) throw InvalidArgument(field + ": '" + f[at[c]] + "' is negative");
    }
    rows.push_back(std::move(s));
  });
  if (rows.empty()) throw InvalidArgument(path + ": no shape rows after the header");
  return rows;
}

}  // namespace eikon::fml_io
