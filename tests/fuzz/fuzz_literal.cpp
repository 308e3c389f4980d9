// Fuzz target: the value parsers (numbers, integers, booleans, vector and matrix literals). The
// first byte picks the parser; a parsed matrix must be rectangular and finite.
#include <cmath>
#include <stdexcept>
#include <string>

#include "agtrack/io/config.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (data[0] % 5) {
      case 0:
        if (!std::isfinite(agtrack::parseNumber(text, "x"))) throw std::logic_error("non-finite");
        break;
      case 1:
        agtrack::parseInteger(text, "x");
        break;
      case 2:
        agtrack::parseBool(text, "x");
        break;
      case 3:
        if (agtrack::parseVector(text, "x").size() == 0) throw std::logic_error("empty vector");
        break;
      default: {
        const Eigen::MatrixXd m = agtrack::parseMatrix(text, "x");
        if (m.size() == 0 || !m.allFinite()) throw std::logic_error("empty or non-finite matrix");
      }
    }
  } catch (const agtrack::ConfigError&) {
  }
  return 0;
}
