#include "agtrack/io/path_loader.hpp"

#include <gtest/gtest.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CRawlog.h>
#include <zlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "agtrack/io/run_output.hpp"
#include "test_util.hpp"

namespace agtrack {
namespace fs = std::filesystem;
namespace {

const std::string kData = std::string(AGTRACK_SOURCE_DIR) + "/datasets/";
const std::string kSena = kData + "2006-01ENE-21-SENA_Telecom_Faculty_one_loop_only.rawlog";
const std::string kDemo = kData + "localization_demo.rawlog";
const std::string kGt = kData + "range_030_bearing_015.rawlog.GT.txt";

std::string tempFile(const std::string& name, const std::string& content) {
  const fs::path p = fs::temp_directory_path() / ("agtrack_path_" + name);
  std::ofstream(p, std::ios::binary) << content;
  return p.string();
}

template <typename F>
std::string errorOf(F&& f) {
  return test::errorMessage<std::runtime_error>(std::forward<F>(f));
}

TEST(RawlogPath, SfOdometryMatchesAnIndependentCompositionOfTheIncrements) {
  const LoadedPath path = loadRawlogPath(kSena, {});
  // Independent: MRPT's whole-file reader and the composition written out by hand.
  mrpt::obs::CRawlog log;
  ASSERT_TRUE(log.loadFromRawLogFile(kSena));
  double x = 0, y = 0, phi = 0;
  std::vector<Eigen::Vector3d> expected{{0, 0, 0}};
  for (size_t i = 0; i < log.size(); ++i) {
    if (log.getType(i) != mrpt::obs::CRawlog::etActionCollection) continue;
    const auto mov = log.getAsAction(i)->getBestMovementEstimation();
    ASSERT_TRUE(mov);
    const auto& d = mov->rawOdometryIncrementReading;
    x += d.x() * std::cos(phi) - d.y() * std::sin(phi);
    y += d.x() * std::sin(phi) + d.y() * std::cos(phi);
    phi += d.phi();
    expected.emplace_back(x, y, phi);
  }
  EXPECT_EQ(expected.size(), 225u);  // 224 increments + the origin
  ASSERT_EQ(path.samples.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(path.samples[i].x, expected[i](0), 1e-9) << i;
    EXPECT_NEAR(path.samples[i].y, expected[i](1), 1e-9) << i;
  }
  const double span = path.samples.back().t - path.samples.front().t;
  EXPECT_NEAR(span, 58.9, 0.5);
}

TEST(TextPath, GroundTruthFileLoadsWithTheRightCountAndSpan) {
  const LoadedPath path = loadTextPath(kGt, {});
  EXPECT_EQ(path.samples.size(), 1461u);
  EXPECT_NEAR(path.samples.back().t - path.samples.front().t, 187.0, 1.0);
  EXPECT_EQ(path.format, "text t x y phi");
}

TEST(TextPath, RowsWithoutTimeUseTheGivenRate) {
  const std::string f = tempFile("xyphi.txt", "# x y phi\n0 0 0\n1 0 0\n2 0 0\n");
  PathLoadOptions o;
  EXPECT_NE(errorOf([&] { loadTextPath(f, o); }).find("set reference.text_rate_hz"),
            std::string::npos);
  o.text_rate_hz = 2.0;
  const LoadedPath p = loadTextPath(f, o);
  ASSERT_EQ(p.samples.size(), 3u);
  EXPECT_DOUBLE_EQ(p.samples[2].t, 1.0);
}

TEST(TextPath, MalformedInputsAreErrorsNamingTheLine) {
  EXPECT_NE(errorOf([&] { loadTextPath(tempFile("empty.txt", ""), {}); }).find("no path samples"),
            std::string::npos);
  const std::string nan =
      errorOf([&] { loadTextPath(tempFile("nan.txt", "0 0 0 0\n0.1 nan 0 0\n"), {}); });
  EXPECT_NE(nan.find("agtrack_path_nan.txt:2"), std::string::npos) << nan;
  const std::string back =
      errorOf([&] { loadTextPath(tempFile("back.txt", "0 0 0 0\n1 1 0 0\n0.5 2 0 0\n"), {}); });
  EXPECT_NE(back.find("line 3 goes back in time"), std::string::npos) << back;
  const std::string cols =
      errorOf([&] { loadTextPath(tempFile("cols.txt", "0 0 0 0\n1 1 0\n"), {}); });
  EXPECT_NE(cols.find(":2: expected 4 columns"), std::string::npos) << cols;
  const std::string word =
      errorOf([&] { loadTextPath(tempFile("word.txt", "0 0 0 0\n1 x 0 0\n"), {}); });
  EXPECT_NE(word.find("'x' is not a number"), std::string::npos) << word;
  const std::string gap =
      errorOf([&] { loadTextPath(tempFile("gap.txt", "0 0 0 0\n10 1 0 0\n"), {}); });
  EXPECT_NE(gap.find("exceeds max_gap_s"), std::string::npos) << gap;
  EXPECT_NE(errorOf([&] { loadTextPath("/nonexistent.txt", {}); }).find("cannot open"),
            std::string::npos);
}

TEST(TextPath, DuplicateTimestampsAreDroppedWithAWarning) {
  const LoadedPath p =
      loadTextPath(tempFile("dup.txt", "0 0 0 0\n1 1 0 0\n1 1 0 0\n2 2 0 0\n"), {});
  EXPECT_EQ(p.samples.size(), 3u);
  ASSERT_EQ(p.warnings.size(), 1u);
  EXPECT_NE(p.warnings[0].find("line 3 repeats the timestamp"), std::string::npos);
}

// A gzip file holding the first `fraction` of the uncompressed stream of `src`.
std::string truncatedCopy(const std::string& src, double fraction, const std::string& name) {
  gzFile in = gzopen(src.c_str(), "rb");
  std::string data;
  char buf[4096];
  int n;
  while ((n = gzread(in, buf, sizeof buf)) > 0) data.append(buf, static_cast<size_t>(n));
  gzclose(in);
  const std::string out = (fs::temp_directory_path() / ("agtrack_path_" + name)).string();
  gzFile o = gzopen(out.c_str(), "wb");
  gzwrite(o, data.data(), static_cast<unsigned>(data.size() * fraction));
  gzclose(o);
  return out;
}

TEST(RawlogPath, TruncatedFileIsAnErrorNamingTheEntry) {
  const std::string f = truncatedCopy(kDemo, 0.5, "truncated.rawlog");
  const std::string e = errorOf([&] { loadRawlogPath(f, {}); });
  EXPECT_NE(e.find("rawlog entry"), std::string::npos) << e;
  EXPECT_NE(e.find("truncated"), std::string::npos) << e;
}

TEST(RawlogPath, GarbageFileIsAnError) {
  const std::string e = errorOf([&] { loadRawlogPath(tempFile("garbage.rawlog", "hello"), {}); });
  EXPECT_NE(e.find("rawlog entry 0"), std::string::npos) << e;
}

TEST(RawlogPath, RecordedRunReplaysByLabelAndListsLabelsWhenMissing) {
  std::vector<StepRecord> records(50);
  for (size_t k = 0; k < records.size(); ++k) {
    records[k].t = 0.02 * k;
    records[k].reference.x = 0.1 * k;
    records[k].reference.y = 1.0;
    records[k].pose = Pose2(0.1 * k, 0.9, 0.0);
  }
  const std::string f = (fs::temp_directory_path() / "agtrack_path_run.rawlog").string();
  writeRunRawlog(f, records, "");
  PathLoadOptions o;
  o.label = kUavLabel;
  const LoadedPath p = loadRawlogPath(f, o);
  ASSERT_EQ(p.samples.size(), 50u);
  EXPECT_NEAR(p.samples[10].x, 1.0, 1e-12);
  EXPECT_NEAR(p.samples[10].t - p.samples[0].t, 0.2, 1e-6);
  o.label = "NOPE";
  const std::string e = errorOf([&] { loadRawlogPath(f, o); });
  EXPECT_NE(e.find("no pose stream with label 'NOPE'"), std::string::npos) << e;
  EXPECT_NE(e.find("UAV_POSE (CObservationRobotPose)"), std::string::npos) << e;
  EXPECT_NE(e.find("AMR_ODOMETRY (CObservationOdometry)"), std::string::npos) << e;
}

}  // namespace
}  // namespace agtrack
