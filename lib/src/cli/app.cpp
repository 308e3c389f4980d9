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
#include "cli_args.hpp"
#include "experiments.hpp"
#include "io/error_text.hpp"
#include "io/option_bindings.hpp"
#include "live_commands.hpp"

namespace agtrack {

namespace {

using cli::UsageError;

int runCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const cli::CommandArgs ra = cli::parseCommandArgs(args, "run");
  const Config config = cli::loadConfig(ra, "run");
  const std::string out_dir =
      ra.out_dir.empty() ? cli::defaultOutDir(ra.positional.empty() ? "" : ra.positional.front())
                         : ra.out_dir;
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
  // Held until the outputs are complete: a second run into the folder fails at once, and an
  // older finished run there loses its marker before this one starts.
  const RunFolderLock folder(out_dir);
  // The run streams into the folder as it goes; its outputs are in place once finish() returns.
  const OutputOptions written = outputOptions(config);
  RunOutputWriter outputs(out_dir, config.effectiveIni(), written.rawlog, written.plots);
  RunOutcome run =
      runScenario(config, progress, loading, [&outputs](const StepRecord& r) { outputs.add(r); });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const auto& w : run.warnings) err << "agtrack: warning: " << w << "\n";
  outputs.finish(run.metrics);
  out << "agtrack: " << static_cast<long>(run.metrics.get("steps")) << " steps simulated in "
      << std::fixed << std::setprecision(2) << wall << " s wall time\n"
      << "  rms position error " << std::setprecision(4)
      << run.metrics.get("rms_position_error_m") * 1000.0 << " mm, steady state "
      << run.metrics.get("rms_position_error_m_ss") * 1000.0 << " mm\n"
      << "  results written to " << out_dir << "\n";
  return kExitOk;
}

// agtrack plot RUN [RUN...] [--out DIR]: re-plot recorded runs (overlaid when several).
int plotCommand(const std::vector<std::string>& args, std::ostream& out) {
  const cli::CommandArgs pa = cli::parseCommandArgs(args, "plot");
  if (!pa.overrides.empty()) throw UsageError("'plot' takes no --set");
  const std::vector<std::string>& inputs = pa.positional;
  std::string out_dir = pa.out_dir;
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

int runApp(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  try {
    if (args.empty()) throw UsageError("missing command (see agtrack --help)");
    const std::string& cmd = args[0];
    const bool bare = cmd == "--help" || cmd == "-h" || cmd == "help" || cmd == "--version" ||
                      cmd == "options" || cmd == "columns";
    if (bare && args.size() > 1) {
      throw UsageError("'" + cmd + "' takes no arguments, got '" + args[1] + "'");
    }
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
    if (cmd == "compare") return cli::compareCommand(args, out, err);
    if (cmd == "sweep") return cli::sweepCommand(args, out, err);
    if (cmd == "montecarlo") return cli::monteCarloCommand(args, out, err);
    if (cmd == "robustness") return cli::robustnessCommand(args, out, err);
    if (cmd == "merge") return cli::mergeCommand(args, out);
    if (cmd == "live") return cli::liveCommand(args, out, err);
    if (cmd == "plant") return cli::plantCommand(args, out, err);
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
  } catch (const OutputFolderBusy& e) {
    err << "agtrack: output folder in use: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::invalid_argument& e) {
    err << "agtrack: invalid setting: " << errorMessageOnly(e.what()) << "\n";
    return kExitUsage;
  } catch (const std::bad_alloc&) {
    err << "agtrack: error: out of memory\n";
    return kExitRuntime;
  } catch (const std::exception& e) {
    // Third-party (MRPT) exceptions end here too: their message, without the call-stack dump.
    err << "agtrack: error: " << errorMessageOnly(e.what()) << "\n";
    return kExitRuntime;
  }
}

}  // namespace agtrack
