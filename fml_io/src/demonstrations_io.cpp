#include "eikon/fml_io/demonstrations_io.hpp"
#include "eikon/fml_io/checked_files.hpp"

#include "csv_rows.hpp"

#include "eikon/error.hpp"

#include <matio.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

namespace eikon::fml_io {

namespace {

using detail::forEachCsvRow;
using detail::openText;
using detail::parseNumber;
using detail::splitCsv;


// libmatio reports through a logger; the library must not print, so its
// messages are dropped and the caller's checks produce the error.
void quietLog(int, char*) {}

// Mat_VarGetStructFieldByName and ...ByIndex dereference a struct's data and
// field names without checking them, and a malformed file leaves them NULL (or
// the struct empty, which ByIndex does not catch): the field is looked up here.
matvar_t* structField(matvar_t* s, const char* name) {
  std::size_t members = 1;
  for (int r = 0; r < s->rank; ++r) members *= s->dims[r];
  const unsigned fields = Mat_VarGetNumberOfFields(s);
  char* const* names = Mat_VarGetStructFieldnames(s);
  if (members == 0 || fields == 0 || names == nullptr || s->data == nullptr ||
      s->nbytes / sizeof(matvar_t*) < members * fields) {
    return nullptr;
  }
  for (unsigned f = 0; f < fields; ++f) {
    if (names[f] != nullptr && std::strcmp(names[f], name) == 0) return static_cast<matvar_t**>(s->data)[f];
  }
  return nullptr;
}

// Rows [first, first + count) of a column-major rows × samples matrix, one vector per sample.
std::vector<std::vector<double>> columns(const double* m, std::size_t rows, std::size_t first, std::size_t count,
                                         std::size_t samples) {
  std::vector<std::vector<double>> out(samples, std::vector<double>(count));
  for (std::size_t s = 0; s < samples; ++s) {
    for (std::size_t a = 0; a < count; ++a) out[s][a] = m[first + a + s * rows];
  }
  return out;
}

struct MatCloser {
  void operator()(mat_t* m) const { Mat_Close(m); }
};
struct VarFreer {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};

}  // namespace

double parseDouble(std::string_view text, std::string_view what) {
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc{} || end != text.data() + text.size()) {
    throw InvalidArgument(std::string(what) + ": '" + std::string(text) + "' is not a number");
  }
  return v;
}

std::vector<double> parsePoint(const std::string& text, const std::string& what) {
  std::vector<double> out;
  for (const std::string& f : splitCsv(text)) out.push_back(parseNumber(f, what + " '" + text + "'"));
  if (out.empty()) throw InvalidArgument(what + " is empty");
  return out;
}

DemoSet readDemonstrationsCsv(const std::string& path) {
  requireInputFile(path, maxTextInputBytes, "demonstrations");
  std::ifstream in = openText(path);
  std::string line;
  std::size_t lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (!splitCsv(line).empty()) break;
  }
  const std::vector<std::string> header = splitCsv(line);
  if (header.empty()) throw InvalidArgument(path + ": empty file, expected a header demo,t,<coordinates>");
  if (header.size() < 4 || header[0] != "demo" || header[1] != "t") {
    throw InvalidArgument(path + ": header must be demo,t,<2 to 4 coordinate names>, got '" + line + "'");
  }
  DemoSet set;
  set.names.assign(header.begin() + 2, header.end());
  set.dims = static_cast<int>(set.names.size());
  if (set.dims > 4) throw InvalidArgument(path + ": " + std::to_string(set.dims) + " coordinates; eikon learns in 2 to 4");
  std::map<std::string, std::size_t> index;
  forEachCsvRow(in, lineNo, path, header.size(), [&](const std::vector<std::string>& fields, const std::string& where) {
    if (fields[0].empty()) throw InvalidArgument(where + ": empty demo label");
    auto [it, added] = index.try_emplace(fields[0], set.demos.size());
    if (added) set.demos.emplace_back();
    DemoSet::Demo& demo = set.demos[it->second];
    demo.times.push_back(parseNumber(fields[1], where));
    std::vector<double> p;
    for (int a = 0; a < set.dims; ++a) p.push_back(parseNumber(fields[static_cast<std::size_t>(a) + 2], where));
    demo.points.push_back(std::move(p));
  });
  if (set.demos.empty()) throw InvalidArgument(path + ": no demonstration rows after the header");
  return set;
}

DemoSet readDemonstrationsMat(const std::string& path) {
  requireInputFile(path, maxTextInputBytes, "demonstrations");
  Mat_LogInitFunc("eikon", quietLog);
  std::unique_ptr<mat_t, MatCloser> mat(Mat_Open(path.c_str(), MAT_ACC_RDONLY));
  if (!mat) throw IoError("cannot open " + path + " as a MATLAB file");
  std::unique_ptr<matvar_t, VarFreer> demos(Mat_VarRead(mat.get(), "demos"));
  // The ds-opt toolbox's 3-D sets: a cell array `data` of [positions; velocities].
  bool stacked = false;
  if (!demos) {
    demos.reset(Mat_VarRead(mat.get(), "data"));
    stacked = true;
  }
  if (!demos) throw IoError(path + ": no variable 'demos' (LASA, SEDS) or 'data' (ds-opt)");
  if (demos->class_type != MAT_C_CELL) throw IoError(path + ": 'demos' is not a cell array");
  std::size_t count = 1;
  for (int r = 0; r < demos->rank; ++r) count *= demos->dims[r];
  if (count == 0) throw InvalidArgument(path + ": 'demos' is empty");
  // A file-level time step (both formats have one) times bare position matrices.
  double fileDt = 0.0;
  if (std::unique_ptr<matvar_t, VarFreer> dt(Mat_VarRead(mat.get(), "dt")); dt) {
    if (dt->class_type == MAT_C_DOUBLE && dt->data && std::isfinite(*static_cast<const double*>(dt->data))) {
      fileDt = *static_cast<const double*>(dt->data);
    }
  }
  DemoSet set;
  for (std::size_t k = 0; k < count; ++k) {
    const std::string which = path + ": " + (stacked ? "data{" : "demos{") + std::to_string(k + 1) + "}";
    matvar_t* demo = Mat_VarGetCell(demos.get(), static_cast<int>(k));
    // LASA 2.0: structs with pos and t; the older SEDS library: bare position matrices.
    const bool bare = demo && demo->class_type == MAT_C_DOUBLE;
    if (!demo || (!bare && demo->class_type != MAT_C_STRUCT)) {
      throw IoError(which + " is neither a struct with 'pos' nor a position matrix");
    }
    matvar_t* pos = bare ? demo : structField(demo, "pos");
    if (!pos) throw IoError(which + " has no field 'pos'");
    if (pos->class_type != MAT_C_DOUBLE || pos->rank != 2 || pos->isComplex) {
      throw IoError(which + ".pos is not a real double matrix");
    }
    const std::size_t rows = pos->dims[0], samples = pos->dims[1];
    if (stacked && (!bare || rows % 2 != 0)) {
      throw IoError(which + " is not a [positions; velocities] matrix with an even number of rows");
    }
    const std::size_t dims = stacked ? rows / 2 : rows;
    if (dims < 2 || dims > 4) throw InvalidArgument(which + ".pos has " + std::to_string(dims) + " rows; expected 2 to 4");
    if (samples == 0) throw InvalidArgument(which + ".pos has no samples");
    if (set.dims == 0) set.dims = static_cast<int>(dims);
    if (static_cast<std::size_t>(set.dims) != dims) throw InvalidArgument(which + ".pos differs in dimension from demos{1}");
    const auto* p = static_cast<const double*>(pos->data);
    DemoSet::Demo d;
    d.points = columns(p, rows, 0, dims, samples);
    if (stacked) d.velocities = columns(p, rows, dims, dims, samples);
    if (matvar_t* vel = bare ? nullptr : structField(demo, "vel")) {
      if (vel->class_type != MAT_C_DOUBLE || vel->rank != 2 || vel->isComplex || vel->dims[0] != dims ||
          vel->dims[1] != samples || vel->data == nullptr ||
          vel->nbytes < dims * samples * sizeof(double)) {
        std::string got = vel->class_type == MAT_C_DOUBLE && !vel->isComplex ? "a real double" : "another kind of";
        got += " array of rank " + std::to_string(vel->rank);
        if (vel->rank == 2) got += ", " + std::to_string(vel->dims[0]) + " x " + std::to_string(vel->dims[1]);
        throw InvalidArgument(which + ".vel must be a real double " + std::to_string(dims) + " x " +
                              std::to_string(samples) + " matrix, like .pos; it is " + got);
      }
      d.velocities = columns(static_cast<const double*>(vel->data), dims, 0, dims, samples);
    }
    if (bare) {
      if (fileDt > 0) {
        for (std::size_t s = 0; s < samples; ++s) d.times.push_back(fileDt * static_cast<double>(s));
      }
    } else if (matvar_t* t = structField(demo, "t")) {
      std::size_t n = 1;
      for (int r = 0; r < t->rank; ++r) n *= t->dims[r];
      if (t->class_type != MAT_C_DOUBLE || n != samples) {
        throw InvalidArgument(which + ".t must hold one double per sample (" + std::to_string(samples) + ")");
      }
      const auto* tv = static_cast<const double*>(t->data);
      d.times.assign(tv, tv + n);
    }
    set.demos.push_back(std::move(d));
  }
  set.names = set.dims == 2 ? std::vector<std::string>{"x", "y"}
                            : (set.dims == 3 ? std::vector<std::string>{"x", "y", "z"}
                                             : std::vector<std::string>{"x1", "x2", "x3", "x4"});
  return set;
}

DemoSet readDemonstrations(const std::string& path) {
  if (path.size() >= 4 && path.compare(path.size() - 4, 4, ".mat") == 0) return readDemonstrationsMat(path);
  return readDemonstrationsCsv(path);
}

template <int N>
fml::Experience<N> toExperience(const DemoSet& set) {
  if (set.dims != N) {
    throw InvalidArgument("demonstrations are " + std::to_string(set.dims) + "-D, expected " + std::to_string(N) + "-D");
  }
  std::vector<fml::Demonstration<N>> demos;
  for (const DemoSet::Demo& d : set.demos) {
    fml::Demonstration<N> out;
    for (const auto& p : d.points) {
      engine::WorldPoint<N> w;
      for (int a = 0; a < N; ++a) w[a] = p[static_cast<std::size_t>(a)];
      out.points.push_back(w);
    }
    out.times = d.times;
    for (const auto& v : d.velocities) {
      engine::WorldPoint<N> w;
      for (int a = 0; a < N; ++a) w[a] = v[static_cast<std::size_t>(a)];
      out.velocities.push_back(w);
    }
    demos.push_back(std::move(out));
  }
  return fml::Experience<N>(std::move(demos));
}

template fml::Experience<2> toExperience<2>(const DemoSet&);
template fml::Experience<3> toExperience<3>(const DemoSet&);
template fml::Experience<4> toExperience<4>(const DemoSet&);

std::vector<std::vector<double>> readPointsCsv(const std::string& path, std::vector<std::string>* names) {
  requireInputFile(path, maxTextInputBytes, "points");
  std::ifstream in = openText(path);
  std::string line;
  std::size_t lineNo = 0;
  std::vector<std::string> header;
  while (header.empty() && std::getline(in, line)) {
    ++lineNo;
    header = splitCsv(line);
  }
  if (header.empty()) throw InvalidArgument(path + ": empty file, expected a header of coordinate names");
  for (const std::string& h : header) {
    char* end = nullptr;
    std::strtod(h.c_str(), &end);
    if (!h.empty() && end == h.c_str() + h.size()) {
      throw InvalidArgument(path + ": the first line must name the coordinates, got '" + line + "'");
    }
  }
  if (names) *names = header;
  std::vector<std::vector<double>> rows;
  forEachCsvRow(in, lineNo, path, header.size(), [&](const std::vector<std::string>& fields, const std::string& where) {
    std::vector<double> row;
    for (const std::string& f : fields) row.push_back(parseNumber(f, where));
    rows.push_back(std::move(row));
  });
  if (rows.empty()) throw InvalidArgument(path + ": no points after the header");
  return rows;
}

}  // namespace eikon::fml_io
