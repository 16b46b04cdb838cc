#pragma once
// The .npy reader and writer are the library's (eikon/fml_io/npy_io.hpp); the
// command line's files name them unqualified.

#include "eikon/fml_io/npy_io.hpp"

namespace eikon::apps {

using fml_io::NpyArray;
using fml_io::readNpy;
using fml_io::writeNpy;

}  // namespace eikon::apps
