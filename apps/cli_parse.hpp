#pragma once
// Parsing of the command line's small value syntaxes ("1001x1001", "3,4", "a:b:c").

#include "eikon/fml_io/demonstrations_io.hpp"
#include "eikon/solvers/param_set.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace eikon::apps {

/// Splits on @p sep; "a,,b" gives an empty middle field.
std::vector<std::string> split(std::string_view text, char sep);

/// A whole-string integer; throws eikon::InvalidArgument naming @p what.
std::int64_t parseInt(std::string_view text, std::string_view what);
/// A whole-string number: the readers' syntax (eikon/fml_io/demonstrations_io.hpp).
using fml_io::parseDouble;

/// "1001x1001[x...]": 2 to 4 positive extents.
std::vector<std::int64_t> parseShape(std::string_view text, std::string_view what = "--grid");

/// "i,j[,...]": exactly @p dims integers.
std::vector<std::int64_t> parseCell(std::string_view text, std::size_t dims, std::string_view what);

/// "all", "none" or axis numbers "0,2": per axis of @p dims, whether it is
/// periodic (`--periodic`). An axis outside [0, dims) or given twice is an error.
std::vector<bool> parsePeriodicAxes(std::string_view text, std::size_t dims, std::string_view what);

/// "H" (every axis) or "H0,H1,...": @p dims spacings.
std::vector<double> parseSpacing(std::string_view text, std::size_t dims);

/// @brief The solver parameters of repeated `--param` flags, merged into one set.
/// Each entry is "key=value[,key=value...]" (ParamSet::parse); an empty entry adds nothing.
/// A key may be given once: a second value, in the same or another entry, is a
/// mistake on the command line, not an override.
/// @throw eikon::InvalidArgument on a malformed entry, or "--param 'KEY' is
///        given twice (KEY=A and KEY=B)" for a repeated key.
solvers::ParamSet parseParams(const std::vector<std::string>& entries);

}  // namespace eikon::apps
