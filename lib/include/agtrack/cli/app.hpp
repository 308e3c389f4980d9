#pragma once
// The agtrack command-line application. main() only forwards argv here, so the whole CLI is
// testable in-process.

#include <ostream>
#include <string>
#include <vector>

namespace agtrack {

/// Exit codes: 0 success, 1 runtime failure, 2 usage or configuration error.
inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntime = 1;
inline constexpr int kExitUsage = 2;

/// Runs the CLI with `args` (without the program name). Never throws; messages go to `err`,
/// results and help to `out`.
int runApp(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// The text of `agtrack --help`.
std::string helpText();

}  // namespace agtrack
