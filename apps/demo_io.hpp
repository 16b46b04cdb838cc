#pragma once
// Demonstration, start and path files: CSV, and LASA-format MATLAB .mat
// files (read with libmatio).

#include "eikon/fml/experience.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace eikon::apps {

/// Demonstrations of any dimension, as read from a file, before the
/// dimension becomes a template parameter.
struct DemoSet {
  int dims = 0;
  std::vector<std::string> names;  ///< coordinate names (x, y for .mat files)
  struct Demo {
    std::vector<std::vector<double>> points;
    std::vector<double> times;
  };
  std::vector<Demo> demos;
};

/// CSV with header `demo,t,<coordinate names...>`, one row per sample; rows of
/// one demonstration are consecutive or not, in time order. Throws
/// eikon::IoError / eikon::InvalidArgument naming the file and line.
DemoSet readDemosCsv(const std::string& path);

/// A LASA-format .mat file: a cell array `demos` of structs with fields `pos`
/// (dims × T) and `t` (1 × T), or (the older SEDS library) of bare dims × T
/// position matrices timed by the file's scalar `dt`, or (the ds-opt 3-D sets) a
/// cell array `data` of [positions; velocities] matrices. Throws eikon::IoError
/// naming the file and what is missing.
DemoSet readDemosMat(const std::string& path);

/// By extension: .mat or (anything else) CSV.
DemoSet readDemos(const std::string& path);

/// Throws eikon::InvalidArgument unless set.dims == N.
template <int N>
fml::Experience<N> toExperience(const DemoSet& set);

/// A CSV with a header of coordinate names and one point per row.
std::vector<std::vector<double>> readPointsCsv(const std::string& path, std::vector<std::string>* names = nullptr);

/// Splits "x,y[,...]" into numbers; throws eikon::InvalidArgument naming @p what.
std::vector<double> parsePoint(const std::string& text, const std::string& what);

}  // namespace eikon::apps
