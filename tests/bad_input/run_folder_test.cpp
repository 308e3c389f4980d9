// Races and kills on one output folder: a second run into a folder in use fails at once and
// the first one's result is complete; a run that is killed leaves no finished-run marker (not
// even an older run's) and no lock that blocks the next run.

#include <gtest/gtest.h>

#include <csignal>
#include <fstream>

#include "agtrack/io/run_output.hpp"
#include "bad_input_runner.hpp"

namespace agtrack::test {
namespace {

namespace fs = std::filesystem;

// Long enough that the other process surely starts while this one simulates (MPC + observer,
// about 1.5 s wall time per simulated minute in a release build).
const std::vector<std::string> kLongRun = {"run", "--set", "simulation.duration_s=300"};

fs::path freshFolder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("agtrack_run_folder_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> into(std::vector<std::string> args, const fs::path& out) {
  args.push_back("--out");
  args.push_back(out.string());
  return args;
}

// A folder holding an older finished run (its marker and a table).
fs::path folderWithAFinishedRun(const fs::path& dir) {
  const fs::path out = dir / "out";
  fs::create_directories(out);
  std::ofstream(out / "metrics.json") << "{}\n";
  std::ofstream(out / "run.csv") << "t,x\n0,0\n";
  return out;
}

// A one-second run, finished in well under a second.
const std::vector<std::string> kShortRun = {"run",   "--quiet",
                                            "--set", "simulation.duration_s=1",
                                            "--set", "metrics.steady_state_start_s=0",
                                            "--set", "output.plots=false"};

ProcessLimits patient() {
  ProcessLimits l;
  l.timeout_s = 300;
  return l;
}

TEST(RunFolder, ASecondRunIntoAFolderInUseFailsAtOnceAndTheFirstFinishes) {
  const fs::path dir = freshFolder("race");
  const fs::path out = dir / "out";
  AppProcess first(into({"run", "--set", "simulation.duration_s=120"}, out), dir, patient());
  ASSERT_TRUE(first.waitForStderr("simulating  10 %", 120)) << "the first run never started";
  const ProcessResult second = runAppProcess(into(kShortRun, out), dir);
  EXPECT_EQ(second.exit_code, 2) << second.err;
  EXPECT_NE(second.err.find("another agtrack run is writing into this folder"), std::string::npos)
      << second.err;
  EXPECT_LT(second.seconds, 10.0);
  const ProcessResult r = first.wait();
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"metrics.json", "run.csv", "run.rawlog", "config.ini"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  std::ifstream ini(out / "config.ini");
  const std::string text((std::istreambuf_iterator<char>(ini)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("simulation.duration_s=120"), std::string::npos) << "not the first run's";
  fs::remove_all(dir);
}

// The experiments lock their folder too (a shard its own shard folder, so that the shards of
// one folder run side by side): each fails at once, exit 2, while another process holds it.
TEST(RunFolder, ExperimentsIntoAFolderInUseFailAtOnce) {
  const fs::path dir = freshFolder("experiments");
  const std::vector<std::string> small = {"--quiet", "--set", "simulation.duration_s=1", "--set",
                                          "metrics.steady_state_start_s=0"};
  auto with = [&](std::vector<std::string> args, const fs::path& out) {
    args.insert(args.end(), small.begin(), small.end());
    return into(args, out);
  };
  const fs::path out = dir / "out";
  auto refused = [&](const std::vector<std::string>& args, const fs::path& locked) {
    const RunFolderLock held(locked.string());
    const ProcessResult r = runAppProcess(args, dir);
    EXPECT_EQ(r.exit_code, 2) << args[0] << ": " << r.err;
    EXPECT_NE(r.err.find("another agtrack run is writing into this folder"), std::string::npos)
        << args[0] << ": " << r.err;
    EXPECT_LT(r.seconds, 10.0) << args[0];
  };
  refused(with({"sweep", "--set-grid", "mpc.horizon=10,20"}, out), out);
  refused(with({"montecarlo", "--runs", "2"}, out), out);
  refused(with({"compare", "--variants", "mpc,kanayama"}, out), out);
  const std::vector<std::string> shard0 =
      with({"montecarlo", "--runs", "2", "--shard", "0/2"}, out);
  const std::vector<std::string> shard1 =
      with({"montecarlo", "--runs", "2", "--shard", "1/2"}, out);
  refused(shard1, out / "shards" / "1");
  EXPECT_TRUE(finishedRunMarkers(dir).empty());
  {
    // The shards of one folder run side by side: shard 0 runs while shard 1 is held.
    const RunFolderLock other((out / "shards" / "1").string());
    const ProcessResult r = runAppProcess(shard0, dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
  ASSERT_EQ(runAppProcess(shard1, dir).exit_code, 0);
  refused({"merge", out.string()}, out);
  EXPECT_EQ(runAppProcess({"merge", out.string()}, dir).exit_code, 0);
  fs::remove_all(dir);
}

TEST(RunFolder, AKilledRunLeavesNoFinishedMarkerAndNoStaleLock) {
  const fs::path dir = freshFolder("kill");
  const fs::path out = folderWithAFinishedRun(dir);
  AppProcess killed(into(kLongRun, out), dir, patient());
  ASSERT_TRUE(killed.waitForStderr("simulating  10 %", 120)) << "the run never started";
  EXPECT_FALSE(fs::exists(out / "metrics.json")) << "the older run still looks finished";
  killed.kill(SIGKILL);
  const ProcessResult k = killed.wait();
  EXPECT_EQ(k.signal, SIGKILL);
  EXPECT_TRUE(finishedRunMarkers(dir).empty());
  // The kernel dropped the lock with the process: the next run goes ahead.
  const ProcessResult next = runAppProcess(into(kShortRun, out), dir);
  EXPECT_EQ(next.exit_code, 0) << next.err;
  EXPECT_TRUE(fs::exists(out / "metrics.json"));
  fs::remove_all(dir);
}

TEST(RunFolder, ARunThatFailsLeavesNoFinishedMarker) {
  const fs::path dir = freshFolder("fail");
  const fs::path out = folderWithAFinishedRun(dir);
  // Valid config, but the recorded reference it names is missing: found only while building.
  const ProcessResult r =
      runAppProcess(into({"run", "--quiet", "--set", "reference.type=text", "--set",
                          "reference.file=" + (dir / "missing.txt").string()},
                         out),
                    dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("missing.txt"), std::string::npos) << r.err;
  EXPECT_TRUE(finishedRunMarkers(dir).empty());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace agtrack::test
