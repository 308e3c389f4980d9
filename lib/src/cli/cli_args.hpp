#pragma once
// Command-line parsing shared by the agtrack commands (private to the CLI).

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "agtrack/io/config.hpp"

namespace agtrack::cli {

/// A malformed command line: exit code 2.
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// The arguments of one command: [CONFIG] --set k=v... --out DIR --quiet, plus the command's
/// own value options (`--name VALUE` or `--name=VALUE`, repeatable) and switches.
struct CommandArgs {
  std::vector<std::string> positional;
  std::vector<std::string> overrides;  ///< --set
  std::string out_dir;
  bool quiet = false;
  std::map<std::string, std::vector<std::string>> values;  ///< by option name, in order
  std::set<std::string> switches;

  /// The last value of `name`, or `fallback` when absent.
  std::string value(const std::string& name, const std::string& fallback = "") const;
  bool has(const std::string& name) const { return switches.count(name) > 0; }
};

/// Parses args[1..]. `value_options` and `switch_options` list the command's own options
/// (with the leading "--"). Unknown options are usage errors naming `command`.
CommandArgs parseCommandArgs(const std::vector<std::string>& args, const std::string& command,
                             const std::set<std::string>& value_options = {},
                             const std::set<std::string>& switch_options = {});

/// The config of a command: CONFIG (at most one positional) or the embedded default, with the
/// overrides applied.
Config loadConfig(const CommandArgs& a, const std::string& command);

/// results/<prefix><config stem> (stem "default" for the embedded config).
std::string defaultOutDir(const std::string& config, const std::string& prefix = "");

/// Strict numbers for command-line values; UsageError naming the option.
int parseIntArg(const std::string& text, const std::string& option);
double parseDoubleArg(const std::string& text, const std::string& option);

}  // namespace agtrack::cli
