// libFuzzer target: the command line's value syntaxes (apps/cli_parse.cpp, --periodic included, and
// parsePoint in fml_io/src/demonstrations_io.cpp). The first byte picks the parser, the rest
// is the text.
#include "cli_parse.hpp"
#include "fuzz_support.hpp"

#include "eikon/error.hpp"
#include "eikon/fml_io/demonstrations_io.hpp"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view text = eikon::fuzz::asText(data + 1, size - 1);
  const std::size_t dims = 2 + data[0] % 3;
  try {
    switch ((data[0] >> 2) % 7) {
      case 0:
        eikon::apps::parseInt(text, "fuzz");
        break;
      case 1:
        eikon::apps::parseDouble(text, "fuzz");
        break;
      case 2: {
        const auto shape = eikon::apps::parseShape(text);
        if (shape.size() < 2 || shape.size() > 4) std::abort();
        for (std::int64_t e : shape) {
          if (e < 1) std::abort();
        }
        break;
      }
      case 3:
        if (eikon::apps::parseCell(text, dims, "fuzz").size() != dims) std::abort();
        break;
      case 4: {
        const auto h = eikon::apps::parseSpacing(text, dims);
        if (h.size() != dims) std::abort();
        for (double v : h) {
          if (!(std::isfinite(v) && v > 0)) std::abort();
        }
        break;
      }
      case 5:
        if (eikon::apps::parsePeriodicAxes(text, dims, "fuzz").size() != dims) std::abort();
        break;
      default:
        for (double v : eikon::fml_io::parsePoint(std::string(text), "fuzz")) {
          if (!std::isfinite(v)) std::abort();
        }
    }
  } catch (const eikon::Error&) {
  }
  return 0;
}
