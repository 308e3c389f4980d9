// Fuzz target: the ini parser with the option table (Config::fromText), then the effective
// config it writes, which must load back to the same text.
#include <stdexcept>
#include <string>

#include "agtrack/io/config.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string effective;
  try {
    effective = agtrack::Config::fromText(text, "fuzz.ini").effectiveIni();
  } catch (const agtrack::ConfigError&) {
    return 0;
  }
  const std::string again = agtrack::Config::fromText(effective, "fuzz.ini").effectiveIni();
  if (again != effective) throw std::logic_error("effective config does not load back to itself");
  return 0;
}
