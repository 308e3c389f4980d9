#include "agtrack/io/run_output.hpp"

#include <gtest/gtest.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationRobotPose.h>
#include <mrpt/obs/CRawlog.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>

#include "agtrack/control/kanayama.hpp"
#include "agtrack/io/config.hpp"
#include "agtrack/sim/scenario.hpp"
#include "test_util.hpp"

namespace agtrack {
namespace fs = std::filesystem;
namespace {

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("agtrack_test_" + name);
  fs::remove_all(dir);
  return dir;
}

std::vector<StepRecord> shortRun(double duration) {
  Config c = Config::embeddedDefault();
  c.set("simulation.duration_s=" + std::to_string(duration));
  c.set("metrics.steady_state_start_s=0");
  return runScenario(c).records;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

TEST(RunOutput, CsvStartsWithTheFixedColumns) {
  const std::string csv = renderCsv(shortRun(0.1));
  EXPECT_EQ(csv.rfind("t,x,y,theta,x_r,y_r,theta_r,v_r,w_r,v,w,", 0), 0u);
  // 5 steps + header.
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 6);
}

TEST(RunOutput, RawlogRoundTripThroughMrptsReader) {
  const auto records = shortRun(1.0);
  const fs::path dir = freshDir("rawlog");
  fs::create_directories(dir);
  const std::string path = (dir / "run.rawlog").string();
  writeRunRawlog(path, records, "[simulation]\nperiod_s = 0.02\n");
  mrpt::obs::CRawlog log;
  ASSERT_TRUE(log.loadFromRawLogFile(path));
  EXPECT_EQ(log.getCommentText(), "[simulation]\nperiod_s = 0.02\n");
  ASSERT_EQ(log.size(), 3 * records.size());
  std::map<std::string, int> counts;
  for (size_t i = 0; i < log.size(); ++i) {
    const auto obs = log.getAsObservation(i);
    ++counts[obs->sensorLabel];
    const size_t k = i / 3;
    EXPECT_NEAR(mrpt::Clock::toDouble(obs->timestamp) - kRawlogTimeOrigin, records[k].t, 1e-6);
    if (auto odo = std::dynamic_pointer_cast<mrpt::obs::CObservationOdometry>(obs)) {
      EXPECT_TRUE(odo->hasVelocities);
      EXPECT_NEAR(odo->odometry.x(), records[k].odometry(0), 1e-12);
    } else if (auto rp = std::dynamic_pointer_cast<mrpt::obs::CObservationRobotPose>(obs)) {
      const double expect_x =
          rp->sensorLabel == kUavLabel ? records[k].reference.x : records[k].pose(0);
      EXPECT_NEAR(rp->pose.mean.x(), expect_x, 1e-12);
    } else {
      ADD_FAILURE() << "unexpected observation class at entry " << i;
    }
  }
  EXPECT_EQ(counts[kOdometryLabel], 50);
  EXPECT_EQ(counts[kGroundTruthLabel], 50);
  EXPECT_EQ(counts[kUavLabel], 50);
}

TEST(RunOutput, WritesEveryFileAndNoStagingLeftovers) {
  const auto records = shortRun(0.2);
  const fs::path dir = freshDir("outputs");
  Metrics m;
  m.add("x", 1.0);
  writeRunOutputs(dir.string(), records, m, "[simulation]\n", true);
  for (const char* f : {"run.csv", "run.rawlog", "metrics.json", "config.ini"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(e.path().extension(),
              e.path().extension() == ".tmp" ? ".none" : e.path().extension());
  }
  EXPECT_EQ(slurp(dir / "metrics.json"), "{\n  \"x\": 1\n}\n");
}

TEST(RunOutput, StreamedRunWritesTheSameFilesAsTheRecordsInMemory) {
  Config c = Config::embeddedDefault();
  c.set("simulation.duration_s=1");
  c.set("metrics.steady_state_start_s=0.5");
  c.set("output.record_timing=false");
  const RunOutcome kept = runScenario(c);
  const fs::path whole = freshDir("whole"), streamed = freshDir("streamed");
  writeRunOutputs(whole.string(), kept.records, kept.metrics, c.effectiveIni(), true);
  RunOutcome run;
  {
    RunOutputWriter writer(streamed.string(), c.effectiveIni(), true, false);
    run = runScenario(c, {}, {}, [&](const StepRecord& r) { writer.add(r); });
    writer.finish(run.metrics);
  }
  EXPECT_TRUE(run.records.empty());
  EXPECT_EQ(run.metrics.toJson(), kept.metrics.toJson());
  for (const char* f : {"run.csv", "run.rawlog", "metrics.json", "config.ini"}) {
    EXPECT_EQ(slurp(streamed / f), slurp(whole / f)) << f;
  }
  EXPECT_EQ(slurp(streamed / "run.csv"), renderCsv(kept.records));
  fs::remove_all(whole);
  fs::remove_all(streamed);
}

TEST(RunOutput, UnfinishedStreamLeavesNoStagingFilesAndKeepsTheOldRun) {
  const fs::path dir = freshDir("unfinished");
  fs::create_directories(dir);
  std::ofstream(dir / "run.csv") << "t\n0\n";
  {
    RunOutputWriter writer(dir.string(), "[simulation]\n", true, false);
    for (const auto& r : shortRun(0.1)) writer.add(r);
  }  // destroyed without finish(): a failed run
  EXPECT_EQ(slurp(dir / "run.csv"), "t\n0\n");
  EXPECT_FALSE(fs::exists(dir / "run.csv.tmp"));
  EXPECT_FALSE(fs::exists(dir / "run.rawlog.tmp"));
  fs::remove_all(dir);
}

TEST(RunOutput, NonFiniteMetricsAreRefusedBeforeAnythingIsWritten) {
  const fs::path dir = freshDir("diverged");
  Metrics m;
  m.add("rms_position_error_m", 0.1);
  m.add("max_position_error_m", std::numeric_limits<double>::infinity());
  m.add("rms_heading_error_rad", std::nan(""));
  test::expectThrowWith<std::runtime_error>(
      [&] { writeRunOutputs(dir.string(), shortRun(0.1), m, "[simulation]\n", true); },
      {"non-finite metrics", "max_position_error_m = inf", "rms_heading_error_rad = nan"});
  EXPECT_FALSE(fs::exists(dir));
}

TEST(RunFolderLock, HoldsTheFolderAndRemovesAnEarlierFinishedMarker) {
  const fs::path dir = freshDir("locked");
  fs::create_directories(dir);
  std::ofstream(dir / "metrics.json") << "{}\n";
  std::ofstream(dir / "run.csv") << "t\n0\n";
  {
    const RunFolderLock lock(dir.string());
    EXPECT_FALSE(fs::exists(dir / "metrics.json"));
    EXPECT_TRUE(fs::exists(dir / "run.csv")) << "only the marker goes";
    // flock conflicts between open file descriptions, so a second holder fails even here.
    test::expectThrowWith<OutputFolderBusy>([&] { RunFolderLock again(dir.string()); },
                                            {"agtrack_test_locked", "another agtrack run"});
  }
  EXPECT_NO_THROW(RunFolderLock(dir.string())) << "released when the holder is gone";
  fs::remove_all(dir);
}

TEST(RunOutput, UnwritableFolderIsAnErrorNamingIt) {
  const fs::path file = freshDir("blocker");
  { std::ofstream(file.string()) << "not a folder"; }
  try {
    writeRunOutputs((file / "sub").string(), {}, Metrics{}, "", false);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("agtrack_test_blocker"), std::string::npos) << e.what();
  }
  fs::remove(file);
}

TEST(RunOutput, RawlogEditReportsTheCountsAndLabels) {
  if (std::system("command -v rawlog-edit > /dev/null 2>&1") != 0) {
    GTEST_FAIL() << "rawlog-edit not installed (Debian package mrpt-apps; see .ci/install-deps)";
  }
  const auto records = shortRun(2.0);
  const fs::path dir = freshDir("rawlog_edit");
  fs::create_directories(dir);
  const std::string path = (dir / "run.rawlog").string();
  writeRunRawlog(path, records, "comment");
  const std::string cmd = "rawlog-edit --info -i '" + path + "' 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  ASSERT_TRUE(pipe);
  std::string text;
  std::array<char, 512> buf{};
  while (fgets(buf.data(), buf.size(), pipe.get())) text += buf.data();
  EXPECT_NE(text.find("Observations format               : Yes"), std::string::npos) << text;
  EXPECT_NE(text.find("Overall number of objects         : 301"), std::string::npos) << text;
  for (const char* label : {kOdometryLabel, kGroundTruthLabel, kUavLabel}) {
    const std::string row = std::string(label) + " /    100 /50.000";
    EXPECT_NE(text.find(row), std::string::npos) << "missing '" << row << "' in\n" << text;
  }
}

}  // namespace
}  // namespace agtrack
