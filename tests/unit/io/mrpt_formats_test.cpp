// MRPT's own formats as users have them: its sample datasets (Debian mrpt-common) and CPose2D /
// CPose3D path text, loaded by io/path_loader.hpp.
#include <gtest/gtest.h>
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "agtrack/io/path_loader.hpp"
#include "test_util.hpp"

namespace agtrack {
namespace fs = std::filesystem;
namespace {

const std::string kMrptData = "/usr/share/mrpt/datasets/";

std::string mrptDataset(const std::string& name) {
  const std::string p = kMrptData + name;
  if (!fs::exists(p)) ADD_FAILURE() << p << " missing: install mrpt-common (.ci/install-deps)";
  return p;
}

std::string tempFile(const std::string& name, const std::string& content) {
  const fs::path p = fs::temp_directory_path() / ("agtrack_mrpt_" + name);
  std::ofstream(p, std::ios::binary) << content;
  return p.string();
}

template <typename F>
std::string errorOf(F&& f) {
  return test::errorMessage<std::runtime_error>(std::forward<F>(f));
}

TEST(MrptFormats, KfSlamGroundTruthPathLoadsAsCPose3DRowsAtTheGivenRate) {
  PathLoadOptions o;
  const std::string f = mrptDataset("kf-slam_demo_ground_truth_robot_path.txt");
  EXPECT_NE(errorOf([&] { loadTextPath(f, o); }).find("set reference.text_rate_hz"),
            std::string::npos);
  o.text_rate_hz = 1.0;
  const LoadedPath p = loadTextPath(f, o);
  EXPECT_EQ(p.format, "text x y z yaw pitch roll");
  // 250 rows, of which the first three repeat the origin pose but not its time.
  ASSERT_EQ(p.samples.size(), 250u);
  EXPECT_DOUBLE_EQ(p.samples.back().t, 249.0);
  EXPECT_NEAR(p.samples.back().x, 8.4, 1e-6);
  EXPECT_NEAR(p.headings.back(), 1.1780974527252748, 1e-12);  // the yaw column
}

TEST(MrptFormats, TimedCPose3DRowsKeepTheirTimeAndAltitude) {
  const LoadedPath p = loadTextPath(
      tempFile("t6.txt", "% t x y z yaw pitch roll\n0 0 0 1.5 0 0.1 0\n0.5 1 0 1.6 0.2 0 0\n"), {});
  EXPECT_EQ(p.format, "text t x y z yaw pitch roll");
  ASSERT_EQ(p.samples.size(), 2u);
  EXPECT_DOUBLE_EQ(p.samples[1].t, 0.5);
  EXPECT_DOUBLE_EQ(p.samples[1].z, 1.6);
  EXPECT_DOUBLE_EQ(p.headings[1], 0.2);
  const std::string five = errorOf([] { loadTextPath(tempFile("c5.txt", "0 0 0 0 0\n"), {}); });
  EXPECT_NE(five.find("c5.txt:1: expected 4 columns"), std::string::npos) << five;
  EXPECT_NE(five.find("6 'x y z yaw pitch roll', got 5"), std::string::npos) << five;
}

// kf-slam_demo and RO-SLAM_demo: SF rawlogs written by MRPT's simulator, whose odometry actions
// carry no timestamp and whose observations all bear the few milliseconds of writing: a
// clear error without reference.rawlog_rate_hz, a path at that rate with it.
TEST(MrptFormats, SimulatedSfRawlogsNeedTheRawlogRate) {
  for (const char* name : {"kf-slam_demo.rawlog", "RO-SLAM_demo.rawlog"}) {
    const std::string f = mrptDataset(name);
    const std::string e = errorOf([&] { loadRawlogPath(f, {}); });
    EXPECT_NE(e.find("written at once, not recorded); set reference.rawlog_rate_hz"),
              std::string::npos)
        << e;
    PathLoadOptions o;
    o.rawlog_rate_hz = 2.0;
    const LoadedPath p = loadRawlogPath(f, o);
    EXPECT_GT(p.samples.size(), 95u) << name;
    EXPECT_DOUBLE_EQ(p.samples[0].t, 0.0);
    EXPECT_DOUBLE_EQ(p.samples.back().t, 0.5 * static_cast<double>(p.samples.size() - 1)) << name;
    EXPECT_TRUE(p.warnings.empty()) << name << ": " << p.warnings.front();
  }
}

// An SF rawlog of `n` untimed odometry actions, each followed by a frame holding one
// observation (timed or not).
std::string untimedSfRawlog(const std::string& name, int n, bool timed_observations) {
  const std::string path = (fs::temp_directory_path() / ("agtrack_mrpt_" + name)).string();
  mrpt::io::CFileGZOutputStream out(path);
  auto ar = mrpt::serialization::archiveFrom(out);
  for (int k = 0; k < n; ++k) {
    mrpt::obs::CActionCollection acts;
    mrpt::obs::CActionRobotMovement2D mov;
    mrpt::obs::CActionRobotMovement2D::TMotionModelOptions opts;
    mov.computeFromOdometry(mrpt::poses::CPose2D(0.1, 0, 0.05), opts);
    mov.timestamp = INVALID_TIMESTAMP;
    acts.insert(mov);
    ar << acts;
    mrpt::obs::CSensoryFrame sf;
    auto obs = mrpt::obs::CObservationOdometry::Create();
    obs->timestamp =
        timed_observations ? mrpt::Clock::fromDouble(100.0 + 0.25 * k) : INVALID_TIMESTAMP;
    sf.insert(obs);
    ar << sf;
  }
  return path;
}

TEST(MrptFormats, SfActionsTakeTheTimeOfTheFollowingFramesObservations) {
  const LoadedPath p = loadRawlogPath(untimedSfRawlog("obs_timed.rawlog", 5, true), {});
  ASSERT_EQ(p.samples.size(), 6u);  // the origin + 5 increments
  EXPECT_DOUBLE_EQ(p.samples[1].t, 100.0);
  EXPECT_DOUBLE_EQ(p.samples[5].t, 101.0);
  EXPECT_DOUBLE_EQ(p.samples[0].t, 99.75);  // one typical step before the first
}

TEST(MrptFormats, SfActionsWithoutAnyTimeNeedTheRawlogRate) {
  const std::string f = untimedSfRawlog("untimed.rawlog", 5, false);
  const std::string e = errorOf([&] { loadRawlogPath(f, {}); });
  EXPECT_NE(e.find("agtrack_mrpt_untimed.rawlog: rawlog entry"), std::string::npos) << e;
  EXPECT_NE(e.find("set reference.rawlog_rate_hz"), std::string::npos) << e;
  PathLoadOptions o;
  o.rawlog_rate_hz = 4.0;
  const LoadedPath p = loadRawlogPath(f, o);
  ASSERT_EQ(p.samples.size(), 6u);
  EXPECT_DOUBLE_EQ(p.samples[5].t, 1.25);
}

}  // namespace
}  // namespace agtrack
