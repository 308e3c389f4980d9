// agtrack command-line entry point; the application lives in the library (agtrack/cli/app.hpp).
#include <iostream>
#include <string>
#include <vector>

#include "agtrack/cli/app.hpp"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  return agtrack::runApp(args, std::cout, std::cerr);
}
