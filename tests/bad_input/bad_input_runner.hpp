#pragma once
// Runs agtrack on hostile input under a wall-time and memory limit, in a separate process as a
// user would meet it: its exit status, stderr and peak resident memory. The child is the built
// executable or the engine's main in a fork of this process (Launch).

#include <filesystem>
#include <string>
#include <vector>

namespace agtrack::test {

/// How the child becomes agtrack. kExecutable execs the built executable, as a user starts it.
/// kForkedLibrary runs the engine's main (agtrack::runApp) in a fork of this process, which
/// has the libraries loaded already: the same code, limits and isolation (its own process,
/// exit status, stderr and rlimits) without the 0.2 s of dynamic linking an exec costs. The
/// corpus runs this way, and a sample of its cases is checked against the executable.
enum class Launch { kExecutable, kForkedLibrary };

struct ProcessLimits {
  double timeout_s = 10.0;
  /// RLIMIT_AS of the whole child, ignored under AddressSanitizer (see .cpp). A forked child's
  /// address space holds this process's mappings too: the engine's libraries plus GoogleTest.
  long max_address_space_mb = 1024;
};

struct ProcessResult {
  int exit_code = -1;  ///< -1 when killed by a signal
  int signal = 0;      ///< the signal that ended it, 0 when it exited
  bool timed_out = false;
  double seconds = 0.0;
  long max_rss_mb = 0;
  std::string err;  ///< stderr
};

/// A running agtrack child: start it, read its stderr so far, then wait for it or kill it.
class AppProcess {
 public:
  AppProcess(const std::vector<std::string>& args, const std::filesystem::path& cwd,
             const ProcessLimits& limits, Launch launch = Launch::kExecutable);
  ~AppProcess();
  AppProcess(const AppProcess&) = delete;
  AppProcess& operator=(const AppProcess&) = delete;

  /// Waits until stderr contains `text` or the process ends (false) or `timeout_s` passes.
  bool waitForStderr(const std::string& text, double timeout_s);
  /// Waits for the end (killing the process group at the time limit) and collects the result.
  ProcessResult wait();
  void kill(int signal);

 private:
  std::string stderrSoFar() const;
  int pid_ = -1;
  bool done_ = false;
  std::filesystem::path err_file_;
  ProcessLimits limits_;
  double start_ = 0.0;
};

/// Starts and waits: the result of one whole run.
ProcessResult runAppProcess(const std::vector<std::string>& args, const std::filesystem::path& cwd,
                            const ProcessLimits& limits = {}, Launch launch = Launch::kExecutable);

/// Every file named metrics.json below `dir` (a finished run's marker).
std::vector<std::filesystem::path> finishedRunMarkers(const std::filesystem::path& dir);

}  // namespace agtrack::test
