#include "bad_input_runner.hpp"

#include <malloc.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "agtrack/cli/app.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define AGTRACK_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define AGTRACK_TEST_ASAN 1
#endif
#endif

#ifdef AGTRACK_TEST_ASAN
#include <sanitizer/lsan_interface.h>
#endif

namespace agtrack::test {

namespace fs = std::filesystem;

namespace {

// Entries of /proc/self/task: the threads of this process.
long threadCount() {
  long n = 0;
  for ([[maybe_unused]] const auto& task : fs::directory_iterator("/proc/self/task")) ++n;
  return n;
}

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// In the child, before it becomes agtrack: its own process group (so a time-out kills any
// helper it started too), the working folder, stderr to `err_file`, the address-space limit.
void prepareChild(const fs::path& cwd, const fs::path& err_file, const ProcessLimits& limits) {
  setpgid(0, 0);
  if (chdir(cwd.c_str()) != 0) _exit(127);
  if (!freopen(err_file.c_str(), "w", stderr) || !freopen("/dev/null", "w", stdout)) _exit(127);
#ifndef AGTRACK_TEST_ASAN
  // AddressSanitizer reserves terabytes of address space for its shadow memory, so RLIMIT_AS
  // cannot apply there; the peak RSS check in the tests still does.
  const rlim_t bytes = static_cast<rlim_t>(limits.max_address_space_mb) << 20;
  const rlimit as{bytes, bytes};
  setrlimit(RLIMIT_AS, &as);
#else
  (void)limits;
#endif
}

// In the child: never returns.
[[noreturn]] void execApp(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  static std::string app = AGTRACK_APP_PATH;
  argv.push_back(app.data());
  std::vector<std::string> copy = args;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  execv(app.c_str(), argv.data());
  _exit(127);
}

// In the child: what app/main.cpp does, then the leak check the sanitizer would run at exit,
// then _exit. The static destructors of the 170 shared libraries are skipped (a third of a
// forked run's time); the sampled executable runs (bad_input_test.cpp) still run them.
// Never returns.
[[noreturn]] void runEngineMain(const std::vector<std::string>& args) {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  int code = 0;
  try {
    code = agtrack::runApp(args, std::cout, std::cerr);
  } catch (...) {
    std::abort();  // what an exception escaping the engine's main does (std::terminate)
  }
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
#ifdef AGTRACK_TEST_ASAN
  __lsan_do_leak_check();
#endif
  _exit(code);
}

}  // namespace

AppProcess::AppProcess(const std::vector<std::string>& args, const fs::path& cwd,
                       const ProcessLimits& limits, Launch launch)
    : limits_(limits) {
  static int counter = 0;
  err_file_ = cwd / (".stderr_" + std::to_string(getpid()) + "_" + std::to_string(counter++));
  // The child runs the engine's code without exec: sound only while this process has one
  // thread (no lock held by another thread, no other thread's allocations for the leak check).
  if (launch == Launch::kForkedLibrary && threadCount() != 1) {
    throw std::runtime_error("Launch::kForkedLibrary from a process with " +
                             std::to_string(threadCount()) + " threads");
  }
  // Nothing buffered here may be written twice, by this process and by the child.
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  start_ = now();
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    prepareChild(cwd, err_file_, limits);
    if (launch == Launch::kForkedLibrary) runEngineMain(args);
    execApp(args);
  }
}

AppProcess::~AppProcess() {
  if (!done_) {
    kill(SIGKILL);
    wait();
  }
  std::error_code ec;
  fs::remove(err_file_, ec);
}

std::string AppProcess::stderrSoFar() const {
  std::ifstream f(err_file_);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

bool AppProcess::waitForStderr(const std::string& text, double timeout_s) {
  const double end = now() + timeout_s;
  while (now() < end) {
    if (stderrSoFar().find(text) != std::string::npos) return true;
    siginfo_t info{};
    if (waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
        info.si_pid == pid_) {
      return false;  // it ended
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

void AppProcess::kill(int signal) {
  if (!done_) ::kill(-pid_, signal);
}

ProcessResult AppProcess::wait() {
  ProcessResult r;
  int status = 0;
  rusage usage{};
  const double end = start_ + limits_.timeout_s;
  for (;;) {
    const pid_t w = wait4(pid_, &status, WNOHANG, &usage);
    if (w == pid_) break;
    if (now() > end && !r.timed_out) {
      r.timed_out = true;
      ::kill(-pid_, SIGKILL);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  done_ = true;
  r.seconds = now() - start_;
  r.max_rss_mb = usage.ru_maxrss / 1024;
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.err = stderrSoFar();
  return r;
}

ProcessResult runAppProcess(const std::vector<std::string>& args, const fs::path& cwd,
                            const ProcessLimits& limits, Launch launch) {
  AppProcess p(args, cwd, limits, launch);
  return p.wait();
}

std::vector<fs::path> finishedRunMarkers(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec);
       it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it->path().filename() == "metrics.json") out.push_back(it->path());
  }
  return out;
}

}  // namespace agtrack::test
