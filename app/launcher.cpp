// agtrack: answers --version and --help itself and hands every other command to agtrack-engine
// (app/main.cpp) in the same folder, by exec: same process, arguments, streams and exit code.
// The engine links MRPT, whose kinematics and observation modules load OpenCV's image codecs
// and through them GDAL (about 170 shared libraries, 0.3 s of dynamic linking); this program
// links the C++ runtime only, so the commands that need none of that start at once.
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>
#include <iostream>
#include <string>

#include "agtrack/cli/app.hpp"

namespace {

// The folder of this executable (/proc/self/exe, else argv[0]).
std::string ownFolder(const char* argv0) {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  const std::string self = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : argv0;
  const auto slash = self.rfind('/');
  return slash == std::string::npos ? "." : self.substr(0, slash);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2) {
    const std::string cmd = argv[1];
    if (cmd == "--version") {
      std::cout << "agtrack " << AGTRACK_VERSION << "\n";
      return agtrack::kExitOk;
    }
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
      std::cout << agtrack::helpText();
      return agtrack::kExitOk;
    }
  }
  const std::string engine = ownFolder(argv[0]) + "/agtrack-engine";
  ::execv(engine.c_str(), argv);
  std::cerr << "agtrack: error: cannot start " << engine << ": " << std::strerror(errno) << "\n";
  return agtrack::kExitRuntime;
}
