// agtrack compare / sweep / montecarlo: many runs of one config, in parallel, on one machine or
// split into shards (--shard I/N) that `agtrack merge` joins.
#include "experiments.hpp"

#include <cstdlib>
#include <filesystem>

#include "agtrack/cli/app.hpp"
#include "agtrack/io/path_loader.hpp"
#include "agtrack/io/run_output.hpp"
#include "agtrack/sim/batch.hpp"
#include "agtrack/sim/experiment.hpp"
#include "agtrack/sim/robustness.hpp"
#include "agtrack/sim/shard_store.hpp"
#include "agtrack/sim/variants.hpp"
#include "cli_args.hpp"
#include "experiment_report.hpp"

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

template <typename T>
std::vector<T> pick(const std::vector<T>& all, const std::vector<int>& runs) {
  std::vector<T> some;
  for (int r : runs) some.push_back(all[static_cast<std::size_t>(r)]);
  return some;
}

// The runs `runs` (configs: their configs) and their metrics; compare also writes each run's
// folder into dir.
std::vector<Metrics> runSome(const CommandArgs& a, const Experiment& e,
                             const std::vector<Config>& configs, const std::vector<int>& runs,
                             const std::string& dir, std::ostream& err) {
  const std::vector<std::string> labels = pick(e.runLabels(), runs);
  if (e.kind != ExperimentKind::kCompare) {
    return runBatchMetrics(configs, threadsOf(a), progressBar(a, err), labels);
  }
  const auto outcomes = runBatch(configs, threadsOf(a), progressBar(a, err), labels);
  writeRunFolders(dir, labels, configs, outcomes);
  return metricsOf(outcomes);
}

ShardSpec shardOf(const CommandArgs& a) {
  try {
    return parseShardSpec(a.value("--shard"), std::getenv("SLURM_ARRAY_TASK_ID"));
  } catch (const ConfigError& e) {
    throw UsageError(e.what());
  }
}

// Unsharded: every run, then the report. With --shard I/N: shard I's runs, stored in
// dir/shards/I for `agtrack merge dir`, which writes the same report from all shards.
int runExperiment(const CommandArgs& a, Experiment e, const Config& base, std::ostream& out,
                  std::ostream& err) {
  e.base_ini = base.effectiveIni();
  const bool sharded = a.values.count("--shard") > 0;
  const ShardSpec shard = sharded ? shardOf(a) : ShardSpec{};
  const std::vector<int> runs = shardRuns(e.runCount(), shard);
  const std::vector<Config> configs = e.runConfigs(base, runs);  // checked before any output
  const std::string prefix = std::string(experimentKindName(e.kind)) + "_";
  const std::string dir = a.out_dir.empty() ? defaultOutDir(configName(a), prefix) : a.out_dir;
  if (!sharded) {
    const RunFolderLock folder(dir);  // a second command into dir fails at once
    out << writeReport(dir, e, runSome(a, e, configs, runs, dir, err));
    return kExitOk;
  }
  const std::string definition = experimentDefinition(e);
  const std::string shard_dir = shardDir(dir, shard.index);
  const RunFolderLock folder(shard_dir);  // the shards of one dir run side by side
  beginShard(dir, shard, definition);
  const auto metrics = runSome(a, e, configs, runs, (fs::path(shard_dir) / "runs").string(), err);
  finishShard(dir, shard, definition, e.runCount(), runs, metrics);
  out << "agtrack: shard " << describeShard(shard) << " of the " << experimentKindName(e.kind)
      << " (" << runs.size() << " of " << e.runCount() << " runs) written to " << shard_dir
      << "; when every shard is done: agtrack merge " << dir << "\n";
  return kExitOk;
}

// Copies the run folders of a merged compare from the shards into dir/<variant>/.
void collectRunFolders(const std::string& dir, const Experiment& e, int shard_count) {
  for (int i = 0; i < shard_count; ++i) {
    for (int r : shardRuns(e.runCount(), ShardSpec{i, shard_count})) {
      const std::string& name = e.variants[static_cast<std::size_t>(r)];
      const fs::path from = fs::path(shardDir(dir, i)) / "runs" / name, to = fs::path(dir) / name;
      if (!fs::exists(from / "metrics.json")) {
        throw DataError(from.string() + ": the run folder of shard " + std::to_string(i) + "/" +
                        std::to_string(shard_count) + " is missing or incomplete; rerun it");
      }
      std::error_code ec;
      fs::remove_all(to, ec);
      if (!ec) fs::copy(from, to, fs::copy_options::recursive, ec);
      if (ec)
        throw std::runtime_error(to.string() + ": cannot copy from " + from.string() + ": " +
                                 ec.message());
    }
  }
}

}  // namespace

int compareCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const CommandArgs a = parseCommandArgs(args, "compare", {"--variants", "--threads", "--shard"});
  Experiment e;
  e.kind = ExperimentKind::kCompare;
  e.variants =
      a.values.count("--variants") ? parseVariantList(a.value("--variants")) : knownVariants();
  return runExperiment(a, e, loadConfig(a, "compare"), out, err);
}

int sweepCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const CommandArgs a = parseCommandArgs(args, "sweep", {"--set-grid", "--threads", "--shard"});
  const Config base = loadConfig(a, "sweep");
  const auto grid = a.values.find("--set-grid");
  if (grid == a.values.end()) throw UsageError("'sweep' needs at least one --set-grid k=v1,v2");
  Experiment e;
  e.kind = ExperimentKind::kSweep;
  for (const auto& g : grid->second) e.axes.push_back(parseGridAxis(g));
  gridAssignments(e.axes);  // a repeated key or an oversized grid fails before anything runs
  return runExperiment(a, e, base, out, err);
}

int monteCarloCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const CommandArgs a = parseCommandArgs(
      args, "montecarlo",
      {"--runs", "--seed", "--pose-offset-m", "--heading-offset-deg", "--threads", "--shard"},
      {"--random-phase", "--noise"});
  const Config base = loadConfig(a, "montecarlo");
  Experiment e;
  e.kind = ExperimentKind::kMonteCarlo;
  MonteCarloOptions& o = e.monte_carlo;
  o.runs = parseIntArg(a.value("--runs", "20"), "--runs");
  const int seed = parseIntArg(a.value("--seed", "1"), "--seed");
  if (seed < 0) throw UsageError("--seed " + std::to_string(seed) + ": must be >= 0");
  o.seed = static_cast<std::uint64_t>(seed);
  o.pose_offset_m = parseDoubleArg(a.value("--pose-offset-m", "0.05"), "--pose-offset-m");
  o.heading_offset_deg =
      parseDoubleArg(a.value("--heading-offset-deg", "5"), "--heading-offset-deg");
  o.random_disturbance_phase = a.has("--random-phase");
  o.noise = a.has("--noise");
  o.validate();
  return runExperiment(a, e, base, out, err);
}

int mergeCommand(const std::vector<std::string>& args, std::ostream& out) {
  const CommandArgs a = parseCommandArgs(args, "merge");
  if (a.positional.size() != 1 || !a.overrides.empty() || !a.out_dir.empty()) {
    throw UsageError(
        "'merge' takes exactly one OUT folder (the --out of the shards) and no options");
  }
  const std::string& dir = a.positional.front();
  const ShardSet shards = readShards(dir);  // names a missing folder before the lock makes it
  const RunFolderLock folder(dir);
  const Experiment e =
      parseExperimentDefinition(shards.definition, shardDir(dir, 0) + "/experiment.txt");
  if (e.runCount() != static_cast<int>(shards.metrics.size())) {
    throw DataError(dir + ": the shards hold " + std::to_string(shards.metrics.size()) +
                    " runs, the experiment has " + std::to_string(e.runCount()));
  }
  if (e.kind == ExperimentKind::kCompare) collectRunFolders(dir, e, shards.shard_count);
  out << writeReport(dir, e, shards.metrics) << "agtrack: merged " << shards.shard_count
      << " shards of the " << experimentKindName(e.kind) << "\n";
  return kExitOk;
}

int robustnessCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const CommandArgs a = parseCommandArgs(args, "robustness", {"--threads"});
  if (a.positional.size() != 1) throw UsageError("'robustness' needs exactly one STUDY file");
  if (!a.overrides.empty()) {
    throw UsageError("'robustness' takes no --set: truth and beliefs belong in the study file");
  }
  const RobustnessStudy study = loadRobustnessStudy(a.positional.front());
  const std::vector<Config> configs = studyConfigs(study);
  const std::string dir =
      a.out_dir.empty() ? "results/robustness_" + fs::path(a.positional.front()).stem().string()
                        : a.out_dir;
  const RunFolderLock folder(dir);
  const auto outcomes =
      runBatchMetrics(configs, threadsOf(a), progressBar(a, err), studyLabels(study));
  const std::string md = robustnessMarkdown(study, outcomes);
  writeFileAtomically((fs::path(dir) / "robustness.csv").string(), robustnessCsv(study, outcomes));
  writeFileAtomically((fs::path(dir) / "robustness.md").string(), md);
  out << md << "agtrack: " << study.cases.size() << " case(s) x " << study.controllers.size()
      << " controller(s) written to " << dir << "\n";
  return kExitOk;
}

}  // namespace agtrack::cli
