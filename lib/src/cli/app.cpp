#include "agtrack/cli/app.hpp"

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "agtrack/io/config.hpp"
#include "agtrack/io/options.hpp"
#include "agtrack/io/path_loader.hpp"
#include "agtrack/io/run_output.hpp"
#include "agtrack/io/run_plots.hpp"
#include "agtrack/io/run_table.hpp"
#include "agtrack/sim/scenario.hpp"

namespace agtrack {

namespace {

class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct RunArgs {
  std::string config;  // "" = embedded default
  std::vector<std::string> overrides;
  std::string out_dir;
  bool quiet = false;
};

RunArgs parseRunArgs(const std::vector<std::string>& args) {
  RunArgs r;
  for (size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const char* flag) {
      if (i + 1 >= args.size()) throw UsageError(std::string(flag) + " needs a value");
      return args[++i];
    };
    if (a == "--set") {
      r.overrides.push_back(value("--set"));
    } else if (a.rfind("--set=", 0) == 0) {
      r.overrides.push_back(a.substr(6));
    } else if (a == "--out") {
      r.out_dir = value("--out");
    } else if (a.rfind("--out=", 0) == 0) {
      r.out_dir = a.substr(6);
    } else if (a == "--quiet" || a == "-q") {
      r.quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      throw UsageError("unknown option '" + a + "' for 'run' (see agtrack --help)");
    } else if (r.config.empty()) {
      r.config = a;
    } else {
      throw UsageError("'run' takes one CONFIG file, got '" + r.config + "' and '" + a + "'");
    }
  }
  return r;
}

std::string defaultOutDir(const std::string& config) {
  const std::string stem =
      config.empty() ? "default" : std::filesystem::path(config).stem().string();
  return (std::filesystem::path("results") / stem).string();
}

int runCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const RunArgs ra = parseRunArgs(args);
  Config config = ra.config.empty() ? Config::embeddedDefault() : Config::fromFile(ra.config);
  for (const auto& o : ra.overrides) config.set(o);
  const std::string out_dir = ra.out_dir.empty() ? defaultOutDir(ra.config) : ra.out_dir;
  int last_decile = -1;
  auto progress = [&](double f) {
    const int decile = static_cast<int>(f * 10.0 + 1e-9);
    if (ra.quiet || decile == last_decile || decile == 0) return;
    last_decile = decile;
    err << "agtrack: simulating " << std::setw(3) << decile * 10 << " %\n";
  };
  const auto t0 = std::chrono::steady_clock::now();
  auto loading = [&](size_t entries) {
    if (!ra.quiet) err << "agtrack: reading the reference: " << entries << " entries\n";
  };
  RunOutcome run = runScenario(config, progress, loading);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const auto& w : run.warnings) err << "agtrack: warning: " << w << "\n";
  writeRunOutputs(out_dir, run.records, run.metrics, config.effectiveIni(),
                  config.getBool("output", "rawlog"), config.getBool("output", "plots"));
  out << "agtrack: " << run.records.size() << " steps simulated in " << std::fixed
      << std::setprecision(2) << wall << " s wall time\n"
      << "  rms position error " << std::setprecision(4)
      << run.metrics.get("rms_position_error_m") * 1000.0 << " mm, steady state "
      << run.metrics.get("rms_position_error_m_ss") * 1000.0 << " mm\n"
      << "  results written to " << out_dir << "\n";
  return kExitOk;
}

// agtrack plot RUN [RUN...] [--out DIR]: re-plot recorded runs (overlaid when several).
int plotCommand(const std::vector<std::string>& args, std::ostream& out) {
  std::vector<std::string> inputs;
  std::string out_dir;
  for (size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--out") {
      if (i + 1 >= args.size()) throw UsageError("--out needs a value");
      out_dir = args[++i];
    } else if (args[i].rfind("--out=", 0) == 0) {
      out_dir = args[i].substr(6);
    } else if (!args[i].empty() && args[i][0] == '-') {
      throw UsageError("unknown option '" + args[i] + "' for 'plot' (see agtrack --help)");
    } else {
      inputs.push_back(args[i]);
    }
  }
  if (inputs.empty()) throw UsageError("'plot' needs a run folder, run.csv or run.rawlog");
  std::vector<RunTable> runs;
  for (const auto& in : inputs) runs.push_back(readRun(in));
  if (out_dir.empty()) {
    const std::filesystem::path first(inputs.front());
    out_dir =
        ((std::filesystem::is_directory(first) ? first : first.parent_path()) / "plots").string();
  }
  const auto files = writeRunPlots(runs, out_dir);
  out << "agtrack: " << files.size() << " plots of " << runs.size() << " run(s) written to "
      << out_dir << "\n";
  return kExitOk;
}

}  // namespace

std::string helpText() {
  return R"(agtrack - air-ground trajectory tracking: an AMR tracks a UAV's ground projection

Usage:
  agtrack run [CONFIG] [--set section.key=value]... [--out DIR] [--quiet]
      Simulate one closed-loop run. CONFIG is an ini file (default: the embedded
      config/default.ini). --set overrides one option (repeatable), validated like a
      file entry. Outputs go to DIR (default: results/<CONFIG name>): run.csv,
      run.rawlog, metrics.json, config.ini (the effective configuration) and the
      PNG plots in DIR/plots. Progress is printed on stderr unless --quiet.
  agtrack plot RUN [RUN...] [--out DIR]
      Re-create the plots of recorded runs from a run folder, its run.csv or its
      run.rawlog, without simulating. Several runs are overlaid with a legend.
      Default DIR: <first RUN folder>/plots.
  agtrack options
      Print the reference of every configuration option (Markdown).
  agtrack columns
      Print the run.csv column reference (Markdown).
  agtrack --help | -h      This text.
  agtrack --version        Version.

Exit codes: 0 success, 1 runtime failure, 2 usage, configuration or input-data error.
)";
}

int runApp(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  try {
    if (args.empty()) throw UsageError("missing command (see agtrack --help)");
    const std::string& cmd = args[0];
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
      out << helpText();
      return kExitOk;
    }
    if (cmd == "--version") {
      out << "agtrack " << AGTRACK_VERSION << "\n";
      return kExitOk;
    }
    if (cmd == "run") return runCommand(args, out, err);
    if (cmd == "plot") return plotCommand(args, out);
    if (cmd == "options") {
      out << optionsReferenceMarkdown();
      return kExitOk;
    }
    if (cmd == "columns") {
      out << csvColumnsMarkdown();
      return kExitOk;
    }
    throw UsageError("unknown command '" + cmd + "' (see agtrack --help)");
  } catch (const UsageError& e) {
    err << "agtrack: usage error: " << e.what() << "\n";
    return kExitUsage;
  } catch (const ConfigError& e) {
    err << "agtrack: config error: " << e.what() << "\n";
    return kExitUsage;
  } catch (const DataError& e) {
    err << "agtrack: input data error: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::invalid_argument& e) {
    err << "agtrack: invalid setting: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    err << "agtrack: error: " << e.what() << "\n";
    return kExitRuntime;
  }
}

}  // namespace agtrack
