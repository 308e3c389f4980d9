// agtrack command-line entry point; the application lives in the library (agtrack/cli/app.hpp).
#include <malloc.h>

#include <iostream>
#include <string>
#include <vector>

#include "agtrack/cli/app.hpp"

int main(int argc, char** argv) {
  // Keep freed blocks of up to 32 MiB (plot canvases, PNG buffers) in the heap for the next
  // figure instead of returning them to the kernel and faulting them in again: 0.60 -> 0.57 s
  // wall for a default run, +5 % peak RSS (doc/results.md, "Process cost").
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  const std::vector<std::string> args(argv + 1, argv + argc);
  return agtrack::runApp(args, std::cout, std::cerr);
}
