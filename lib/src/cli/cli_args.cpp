#include "cli_args.hpp"

#include <filesystem>

namespace agtrack::cli {

std::string CommandArgs::value(const std::string& name, const std::string& fallback) const {
  const auto it = values.find(name);
  return it == values.end() || it->second.empty() ? fallback : it->second.back();
}

CommandArgs parseCommandArgs(const std::vector<std::string>& args, const std::string& command,
                             const std::set<std::string>& value_options,
                             const std::set<std::string>& switch_options) {
  CommandArgs r;
  for (size_t i = 1; i < args.size(); ++i) {
    std::string a = args[i], inline_value;
    bool has_inline = false;
    if (a.rfind("--", 0) == 0 && a.find('=') != std::string::npos) {
      inline_value = a.substr(a.find('=') + 1);
      a = a.substr(0, a.find('='));
      has_inline = true;
    }
    auto take = [&]() {
      if (has_inline) return inline_value;
      if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
      return args[++i];
    };
    if (a == "--set") {
      r.overrides.push_back(take());
    } else if (a == "--out") {
      r.out_dir = take();
      if (trimBlanks(r.out_dir).empty()) throw UsageError("--out needs a folder name, got ''");
    } else if (a == "--quiet" || a == "-q") {
      r.quiet = true;
    } else if (value_options.count(a)) {
      r.values[a].push_back(take());
    } else if (switch_options.count(a) && !has_inline) {
      r.switches.insert(a);
    } else if (!a.empty() && a[0] == '-') {
      throw UsageError("unknown option '" + args[i] + "' for '" + command +
                       "' (see agtrack --help)");
    } else {
      r.positional.push_back(a);
    }
  }
  return r;
}

Config loadConfig(const CommandArgs& a, const std::string& command) {
  if (a.positional.size() > 1) {
    throw UsageError("'" + command + "' takes one CONFIG file, got '" + a.positional[0] +
                     "' and '" + a.positional[1] + "'");
  }
  Config config =
      a.positional.empty() ? Config::embeddedDefault() : Config::fromFile(a.positional[0]);
  for (const auto& o : a.overrides) config.set(o);
  return config;
}

std::string defaultOutDir(const std::string& config, const std::string& prefix) {
  const std::string stem =
      config.empty() ? "default" : std::filesystem::path(config).stem().string();
  return (std::filesystem::path("results") / (prefix + stem)).string();
}

int parseIntArg(const std::string& text, const std::string& option) {
  try {
    return parseInteger(text, option);
  } catch (const ConfigError& e) {
    throw UsageError(e.what());
  }
}

double parseDoubleArg(const std::string& text, const std::string& option) {
  try {
    return parseNumber(text, option);
  } catch (const ConfigError& e) {
    throw UsageError(e.what());
  }
}

}  // namespace agtrack::cli
