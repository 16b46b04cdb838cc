#include "eikon/fml/velocity_map.hpp"

#include "eikon/error.hpp"

#include <string>

namespace eikon::fml {

void checkSaturation(double sat) {
  if (!(sat > 0.0 && sat < 1.0)) {
    throw InvalidArgument("sat must lie in (0, 1), got " + std::to_string(sat));
  }
}

}  // namespace eikon::fml
