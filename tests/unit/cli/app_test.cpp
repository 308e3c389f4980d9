#include "agtrack/cli/app.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace agtrack {
namespace fs = std::filesystem;
namespace {

struct Result {
  int code;
  std::string out, err;
};

Result run(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  const int code = runApp(args, out, err);
  return {code, out.str(), err.str()};
}

TEST(App, HelpAndVersionSucceed) {
  const Result h = run({"--help"});
  EXPECT_EQ(h.code, kExitOk);
  EXPECT_NE(h.out.find("agtrack run [CONFIG]"), std::string::npos);
  const Result v = run({"--version"});
  EXPECT_EQ(v.code, kExitOk);
  EXPECT_NE(v.out.find("agtrack "), std::string::npos);
}

TEST(App, UsageErrorsExitWith2) {
  EXPECT_EQ(run({}).code, kExitUsage);
  const Result r = run({"fly"});
  EXPECT_EQ(r.code, kExitUsage);
  EXPECT_NE(r.err.find("unknown command 'fly'"), std::string::npos);
  EXPECT_EQ(run({"run", "--bogus"}).code, kExitUsage);
  EXPECT_EQ(run({"run", "--set"}).code, kExitUsage);
  EXPECT_EQ(run({"run", "a.ini", "b.ini"}).code, kExitUsage);
}

TEST(App, ConfigErrorsExitWith2AndNameTheKey) {
  const Result r = run({"run", "--set", "robot.v_max=fast", "--out", "/tmp/agtrack_never"});
  EXPECT_EQ(r.code, kExitUsage);
  EXPECT_NE(r.err.find("robot.v_max"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists("/tmp/agtrack_never"));
  EXPECT_EQ(run({"run", "/nonexistent.ini"}).code, kExitUsage);
}

TEST(App, RuntimeFailureExitsWith1) {
  const fs::path blocker = fs::temp_directory_path() / "agtrack_app_blocker";
  { std::ofstream(blocker.string()) << "x"; }
  const Result r = run({"run", "--quiet", "--set", "simulation.duration_s=0.1", "--set",
                        "metrics.steady_state_start_s=0", "--out", (blocker / "out").string()});
  EXPECT_EQ(r.code, kExitRuntime);
  EXPECT_NE(r.err.find("agtrack_app_blocker"), std::string::npos) << r.err;
  fs::remove(blocker);
}

TEST(App, RunWritesResultsAndIsDeterministic) {
  const fs::path a = fs::temp_directory_path() / "agtrack_app_a";
  const fs::path b = fs::temp_directory_path() / "agtrack_app_b";
  for (const auto& d : {a, b}) {
    fs::remove_all(d);
    const Result r = run({"run", "--quiet", "--set", "simulation.duration_s=2", "--set",
                          "metrics.steady_state_start_s=1", "--set", "robot.odometry_noise=true",
                          "--set", "disturbance.pose_noise_xy_m=0.001", "--set",
                          "output.record_timing=false", "--out", d.string()});
    ASSERT_EQ(r.code, kExitOk) << r.err;
  }
  auto read = [](const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  for (const char* f : {"run.csv", "metrics.json", "config.ini", "run.rawlog"}) {
    EXPECT_EQ(read(a / f), read(b / f)) << f << " differs between identical runs";
  }
  EXPECT_NE(read(a / "config.ini").find("odometry_noise = true"), std::string::npos);
}

}  // namespace
}  // namespace agtrack

namespace agtrack {
namespace {

TEST(App, RunLeavesPlotsAndPlotRecreatesThemFromTheRecordedRun) {
  const fs::path dir = fs::temp_directory_path() / "agtrack_app_plots";
  fs::remove_all(dir);
  ASSERT_EQ(run({"run", "--quiet", "--set", "simulation.duration_s=2", "--set",
                 "metrics.steady_state_start_s=1", "--out", dir.string()})
                .code,
            kExitOk);
  EXPECT_TRUE(fs::exists(dir / "plots" / "overview.png"));
  EXPECT_TRUE(fs::exists(dir / "plots" / "top_view.png"));
  const fs::path replot = fs::temp_directory_path() / "agtrack_app_replot";
  fs::remove_all(replot);
  const Result from_rawlog = run({"plot", (dir / "run.rawlog").string(), "--out", replot.string()});
  ASSERT_EQ(from_rawlog.code, kExitOk) << from_rawlog.err;
  EXPECT_TRUE(fs::exists(replot / "top_view.png"));
  const Result overlay = run({"plot", dir.string(), dir.string(), "--out", replot.string()});
  EXPECT_EQ(overlay.code, kExitOk) << overlay.err;
  EXPECT_NE(overlay.out.find("of 2 run(s)"), std::string::npos);
}

TEST(App, PlotOfAMissingRunIsAnInputError) {
  const Result r = run({"plot", "/nonexistent/run"});
  EXPECT_EQ(r.code, kExitUsage);
  EXPECT_NE(r.err.find("/nonexistent/run"), std::string::npos) << r.err;
  EXPECT_EQ(run({"plot"}).code, kExitUsage);
}

}  // namespace
}  // namespace agtrack
