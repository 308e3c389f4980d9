// Fuzz target: the rawlog readers (a recorded reference path, and a run.rawlog read back for
// plotting) on arbitrary bytes, plain or gzip-compressed, through a scratch file as a user's
// rawlog would come.
#include <unistd.h>

#include <fstream>
#include <string>

#include "agtrack/io/path_loader.hpp"
#include "agtrack/io/run_table.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/agtrack_fuzz_" + std::to_string(::getpid()) + ".rawlog";
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    agtrack::loadRawlogPath(path, {});
  } catch (const agtrack::DataError&) {
  }
  try {
    agtrack::readRunRawlog(path);
  } catch (const agtrack::DataError&) {
  }
  ::unlink(path.c_str());
  return 0;
}
