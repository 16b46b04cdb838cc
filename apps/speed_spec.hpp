#pragma once
// Speed fields named on the command line (--speed SPEC).

#include "eikon/engine/dense_grid.hpp"

#include <optional>
#include <string>

namespace eikon::apps {

/// What `--speed` accepts; printed by --help.
inline constexpr const char* speedSpecHelp =
    "uniform[:F] (default F=1) | FILE.npy (float32/float64 of the grid's shape) | "
    "checker:PERIOD:LOW:HIGH (tiles of PERIOD cells) | random:LOW:HIGH:SEED (uniform per cell) | "
    "sine (F = 1 + 0.5 prod_a sin(2 pi c_a / n_a)) | walls:K (K one-cell walls across axis 1, "
    "each with a gap at alternating ends of axis 0; F=1 elsewhere) | maze:CORRIDOR:SEED (2-D: a perfect maze of "
    "corridors CORRIDOR cells wide, F=1, walls F=0; cell (CORRIDOR/2, CORRIDOR/2) is free)";

template <int N>
struct SpeedField {
  engine::DenseGrid<double, N> grid;
  std::optional<double> uniform;  // the value, when every cell has it
};

/// Builds the speed field; throws eikon::InvalidArgument or eikon::IoError naming the problem.
template <int N>
SpeedField<N> makeSpeed(const std::string& spec, const engine::GridGeometry<N>& geometry);

}  // namespace eikon::apps
