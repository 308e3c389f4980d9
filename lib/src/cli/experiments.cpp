// agtrack compare / sweep / montecarlo: many runs of one config, in parallel.
#include "experiments.hpp"

#include <filesystem>
#include <mutex>

#include "agtrack/cli/app.hpp"
#include "agtrack/io/run_output.hpp"
#include "agtrack/io/run_plots.hpp"
#include "agtrack/io/run_table.hpp"
#include "agtrack/sim/batch.hpp"
#include "agtrack/sim/monte_carlo.hpp"
#include "agtrack/sim/sweep.hpp"
#include "agtrack/sim/variants.hpp"
#include "cli_args.hpp"
#include "pareto_plot.hpp"

namespace agtrack::cli {

namespace fs = std::filesystem;

namespace {

std::string configName(const CommandArgs& a) {
  return a.positional.empty() ? "" : a.positional.front();
}

int threadsOf(const CommandArgs& a) { return parseIntArg(a.value("--threads", "0"), "--threads"); }

// A progress bar on stderr: "[#####.....] 12/40 runs".
std::function<void(int, int)> progressBar(const CommandArgs& a, std::ostream& err) {
  if (a.quiet) return {};
  return [&err](int done, int total) {
    const int width = 30, filled = total > 0 ? done * width / total : width;
    err << "\ragtrack: [" << std::string(filled, '#') << std::string(width - filled, '.') << "] "
        << done << "/" << total << " runs" << (done == total ? "\n" : "") << std::flush;
  };
}

void prepareOutDir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create output folder: " + ec.message());
}

// Writes each run's own outputs (no plots) into dir/<label>/ and the overlay plots of all.
void writeRunsAndOverlay(const std::string& dir, const std::vector<std::string>& labels,
                         const std::vector<Config>& configs,
                         const std::vector<RunOutcome>& outcomes) {
  std::vector<RunTable> tables;
  for (size_t i = 0; i < outcomes.size(); ++i) {
    const std::string ini = configs[i].effectiveIni();
    writeRunOutputs((fs::path(dir) / labels[i]).string(), outcomes[i].records, outcomes[i].metrics,
                    ini, false, false);
    tables.push_back(runTableFromRecords(outcomes[i].records, labels[i]));
    setLimitsFromIni(tables.back(), ini);
  }
  writeRunPlots(tables, (fs::path(dir) / "plots").string());
}

}  // namespace

int compareCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const CommandArgs a = parseCommandArgs(args, "compare", {"--variants", "--threads"});
  const Config base = loadConfig(a, "compare");
  const std::vector<std::string> names =
      a.values.count("--variants") ? parseVariantList(a.value("--variants")) : knownVariants();
  const std::vector<Config> configs = variantConfigs(base, names);
  const std::string dir = a.out_dir.empty() ? defaultOutDir(configName(a), "compare_") : a.out_dir;
  prepareOutDir(dir);
  const auto outcomes = runBatch(configs, threadsOf(a), progressBar(a, err), names);
  writeRunsAndOverlay(dir, names, configs, outcomes);
  const std::vector<Metrics> metrics = metricsOf(outcomes);
  const std::string md = comparisonMarkdown(names, metrics);
  writeFileAtomically((fs::path(dir) / "comparison.csv").string(), comparisonCsv(names, metrics));
  writeFileAtomically((fs::path(dir) / "comparison.md").string(), md);
  out << md << "agtrack: comparison of " << names.size() << " variants written to " << dir << "\n";
  return kExitOk;
}

int sweepCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const CommandArgs a = parseCommandArgs(args, "sweep", {"--set-grid", "--threads"});
  const Config base = loadConfig(a, "sweep");
  const auto grid = a.values.find("--set-grid");
  if (grid == a.values.end()) throw UsageError("'sweep' needs at least one --set-grid k=v1,v2");
  std::vector<GridAxis> axes;
  for (const auto& g : grid->second) axes.push_back(parseGridAxis(g));
  const auto assignments = gridAssignments(axes);
  const std::vector<Config> configs = gridConfigs(base, assignments);
  const std::string dir = a.out_dir.empty() ? defaultOutDir(configName(a), "sweep_") : a.out_dir;
  prepareOutDir(dir);
  std::vector<std::string> labels;
  for (const auto& as : assignments) labels.push_back(describeAssignment(as));
  const auto outcomes = runBatchMetrics(configs, threadsOf(a), progressBar(a, err), labels);
  const std::string md = sweepMarkdown(axes, assignments, outcomes);
  writeFileAtomically((fs::path(dir) / "sweep.csv").string(),
                      sweepCsv(axes, assignments, outcomes));
  writeParetoPlot((fs::path(dir) / "pareto.png").string(), outcomes, sweepParetoFront(outcomes));
  writeFileAtomically((fs::path(dir) / "sweep.md").string(), md);
  out << md << "agtrack: sweep of " << configs.size() << " configurations written to " << dir
      << "\n";
  return kExitOk;
}

int monteCarloCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const CommandArgs a =
      parseCommandArgs(args, "montecarlo",
                       {"--runs", "--seed", "--pose-offset-m", "--heading-offset-deg", "--threads"},
                       {"--random-phase", "--noise"});
  const Config base = loadConfig(a, "montecarlo");
  MonteCarloOptions o;
  o.runs = parseIntArg(a.value("--runs", "20"), "--runs");
  o.seed = static_cast<std::uint64_t>(parseIntArg(a.value("--seed", "1"), "--seed"));
  o.pose_offset_m = parseDoubleArg(a.value("--pose-offset-m", "0.05"), "--pose-offset-m");
  o.heading_offset_deg =
      parseDoubleArg(a.value("--heading-offset-deg", "5"), "--heading-offset-deg");
  o.random_disturbance_phase = a.has("--random-phase");
  o.noise = a.has("--noise");
  o.validate();
  const auto configs = monteCarloConfigs(base, o);
  const std::string dir =
      a.out_dir.empty() ? defaultOutDir(configName(a), "montecarlo_") : a.out_dir;
  prepareOutDir(dir);
  const auto outcomes = runBatchMetrics(configs, threadsOf(a), progressBar(a, err));
  const MonteCarloSummary summary = summarize(outcomes);
  const std::string md = monteCarloMarkdown(summary);
  writeFileAtomically((fs::path(dir) / "montecarlo_runs.csv").string(),
                      monteCarloRunsCsv(outcomes));
  writeFileAtomically((fs::path(dir) / "montecarlo.csv").string(), monteCarloCsv(summary));
  writeFileAtomically((fs::path(dir) / "montecarlo.md").string(), md);
  out << md << "agtrack: " << o.runs << " Monte Carlo runs written to " << dir << "\n";
  return kExitOk;
}

}  // namespace agtrack::cli
