#pragma once
/// @file
/// @brief Demonstration and point files: CSV, and LASA/SEDS-format MATLAB .mat
/// files (read with libmatio).
///
/// Every reader checks the file first (eikon/fml_io/checked_files.hpp) and
/// throws, naming the file, the line or variable and the offending text; none
/// prints. Numbers are read with one syntax everywhere (parseDouble: decimal,
/// no hexadecimal, no locale), the command line's included.

#include "eikon/fml/experience.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace eikon::fml_io {

/// @brief Demonstrations of any dimension as read from a file, before the
/// dimension becomes a template parameter (toExperience).
struct DemoSet {
  int dims = 0;
  std::vector<std::string> names;  ///< coordinate names (x, y[, z] for .mat files)
  struct Demo {
    std::vector<std::vector<double>> points;  ///< dims values each
    std::vector<double> times;                ///< one per point, or empty (untimed)
    std::vector<std::vector<double>> velocities = {};  ///< dims values per point, or empty (none recorded)
  };
  std::vector<Demo> demos;
};

/// @brief CSV with header `demo,t,<2 to 4 coordinate names>`, one row per
/// sample; rows of one demonstration (same label) need not be consecutive and
/// are kept in file order. O(file size).
/// @throw eikon::IoError if the file cannot be read; eikon::InvalidArgument
///        naming the file and line for a malformed header, row or number.
DemoSet readDemonstrationsCsv(const std::string& path);

/// @brief A LASA-format .mat file: a cell array `demos` of structs with fields
/// `pos` (dims × T), `t` (1 × T) and optionally `vel` (dims × T, read as the
/// recorded velocities); or (the older SEDS library) of bare dims × T position
/// matrices timed by the file's scalar `dt`; or (the ds-opt 3-D sets) a cell
/// array `data` of [positions; velocities] matrices.
/// @throw eikon::IoError / eikon::InvalidArgument naming the file, the cell and
///        what is missing or malformed.
DemoSet readDemonstrationsMat(const std::string& path);

/// By extension: `.mat` is read by readDemonstrationsMat, anything else by
/// readDemonstrationsCsv (same errors).
DemoSet readDemonstrations(const std::string& path);

/// @brief The demonstrations of @p set, validated by fml::Experience (finite,
/// non-empty, times increasing).
/// @throw eikon::InvalidArgument unless set.dims == N, or if Experience rejects them.
template <int N>
fml::Experience<N> toExperience(const DemoSet& set);

/// toExperience<N>(readDemonstrations(path)): a file of N-D demonstrations.
template <int N>
fml::Experience<N> readDemonstrations(const std::string& path) {
  return toExperience<N>(readDemonstrations(path));
}

/// @brief A CSV with a header of coordinate names and one point per row (a
/// file of start points). O(file size).
/// @param names if given, receives the header's names.
/// @throw eikon::IoError / eikon::InvalidArgument naming the file and line.
std::vector<std::vector<double>> readPointsCsv(const std::string& path, std::vector<std::string>* names = nullptr);

/// @brief Splits "x,y[,...]" into finite numbers.
/// @throw eikon::InvalidArgument naming @p what and the text.
std::vector<double> parsePoint(const std::string& text, const std::string& what);

/// @brief A whole-string decimal number (std::from_chars: no hexadecimal, no
/// locale, no surrounding space; "inf" and "nan" are numbers here, callers
/// check finiteness where they need it).
/// @throw eikon::InvalidArgument "WHAT: 'TEXT' is not a number".
double parseDouble(std::string_view text, std::string_view what);

extern template fml::Experience<2> toExperience<2>(const DemoSet&);
extern template fml::Experience<3> toExperience<3>(const DemoSet&);
extern template fml::Experience<4> toExperience<4>(const DemoSet&);

}  // namespace eikon::fml_io
