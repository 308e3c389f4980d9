// Fuzz target: the text path loader ('t x y phi' or 'x y phi' rows), with and without a row
// rate. Accepted paths must be strictly increasing in time and within the documented bounds.
#include <cmath>
#include <stdexcept>
#include <string>

#include "agtrack/io/path_loader.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const double rate : {0.0, 10.0}) {
    agtrack::PathLoadOptions o;
    o.text_rate_hz = rate;
    try {
      const agtrack::LoadedPath p = agtrack::parseTextPath(text, "fuzz.txt", o);
      for (size_t i = 1; i < p.samples.size(); ++i) {
        if (!(p.samples[i].t > p.samples[i - 1].t)) throw std::logic_error("time not increasing");
        if (!(std::abs(p.samples[i].x) <= 1e7)) throw std::logic_error("coordinate out of range");
      }
    } catch (const agtrack::DataError&) {
    }
  }
  return 0;
}
