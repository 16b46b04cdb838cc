#pragma once
// What both protocols of `eikon lasa` (cmd_lasa.cpp, cmd_lasa_ds_opt.cpp) read from its options.

#include "commands.hpp"

#include "eikon/fml/fml_model.hpp"
#include "eikon/fml/workspace.hpp"

#include <string>
#include <string_view>

namespace eikon::apps {

/// The learn options `eikon lasa` takes (--aoi, --sat, --solver, --first-wave), each checked.
/// @throw eikon::InvalidArgument naming the option and its value.
fml::LearnOptions lasaLearnOptions(const LasaArgs& args);

/// @brief One grid of --grid or --grids: 2-D, at least 2 cells an axis.
/// @throw eikon::InvalidArgument naming @p what and the text.
fml::WorkspaceSpec<2> lasaGrid(const std::string& grid, std::string_view what);

}  // namespace eikon::apps
