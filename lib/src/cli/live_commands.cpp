#include "live_commands.hpp"

#include <atomic>
#include <csignal>

#include "cli_args.hpp"
#include "live/live.hpp"

namespace agtrack::cli {

namespace {

std::atomic<bool> g_stop{false};

extern "C" void onStopSignal(int) { g_stop = true; }

// SIGINT and SIGTERM end the run at the next period, so the outputs are complete.
class StopSignals {
 public:
  StopSignals() {
    g_stop = false;
    old_int_ = std::signal(SIGINT, onStopSignal);
    old_term_ = std::signal(SIGTERM, onStopSignal);
  }
  ~StopSignals() {
    std::signal(SIGINT, old_int_);
    std::signal(SIGTERM, old_term_);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  void (*old_int_)(int);
  void (*old_term_)(int);
};

// --endpoints POSE,TARGET,COMMAND: the three live.*_endpoint options in one flag (an empty
// item keeps the config's value), applied after the --set overrides.
void addEndpointOverrides(CommandArgs& a) {
  const std::string text = a.value("--endpoints");
  if (!a.values.count("--endpoints")) return;
  std::vector<std::string> items;
  try {
    items = splitCommaList(text, "--endpoints '" + text + "'");
  } catch (const ConfigError& e) {
    throw UsageError(e.what());
  }
  if (items.size() != 3) {
    throw UsageError(
        "--endpoints needs POSE,TARGET,COMMAND (three HOST:PORT separated by commas, "
        "an empty one keeps the config's), got '" +
        text + "'");
  }
  const char* keys[] = {"pose_endpoint", "target_endpoint", "command_endpoint"};
  for (std::size_t i = 0; i < 3; ++i) {
    if (!items[i].empty()) a.overrides.push_back(std::string("live.") + keys[i] + "=" + items[i]);
  }
}

template <typename Run>
int liveProcess(const std::vector<std::string>& args, const std::string& name, Run run,
                std::ostream& out, std::ostream& err) {
  CommandArgs a = parseCommandArgs(args, name, {"--endpoints"});
  addEndpointOverrides(a);
  const Config config = loadConfig(a, name);
  const std::string out_dir =
      a.out_dir.empty()
          ? defaultOutDir(a.positional.empty() ? "" : a.positional.front(), name + "_")
          : a.out_dir;
  const StopSignals signals;
  const int rc = run(config, out_dir, g_stop, err);
  out << "agtrack: " << name << (g_stop ? " stopped by a signal" : " finished")
      << "; results written to " << out_dir << "\n";
  return rc;
}

}  // namespace

int liveCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  return liveProcess(args, "live", live::runController, out, err);
}

int plantCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  return liveProcess(args, "plant", live::runPlant, out, err);
}

}  // namespace agtrack::cli
