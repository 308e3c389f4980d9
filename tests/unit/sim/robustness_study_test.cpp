#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "agtrack/sim/robustness.hpp"
#include "test_util.hpp"

namespace agtrack {
namespace {

class StudyFile : public ::testing::Test {
 protected:
  std::string write(const std::string& text) {
    const auto dir = scratch_.fresh("study");
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "s.ini").string();
    std::ofstream(path) << text;
    return path;
  }
  test::ScratchDir scratch_{"agtrack_robustness_study_"};
};

const std::string kBase =
    "[study]\nbase = " + std::string(AGTRACK_SOURCE_DIR) + "/config/default.ini\nreference = MPC\n";

TEST_F(StudyFile, LoadsCasesControllersAndTheReference) {
  const RobustnessStudy s =
      loadRobustnessStudy(write(
          kBase + "set = simulation.duration_s=2  // shorter\nset = "
                  "metrics.steady_state_start_s=1\n[case none]\n[case bias]\n"
                  "truth = disturbance.bias=[0.01 0]\n[controller MPC]\nbelief = "
                  "observer.enabled=false\n[controller MPC+DO]\nbelief = observer.enabled=true\n"));
  ASSERT_EQ(s.cases.size(), 2u);
  ASSERT_EQ(s.controllers.size(), 2u);
  EXPECT_EQ(s.cases[1].truth.front(), "disturbance.bias=[0.01 0]");
  EXPECT_EQ(s.common.front(), "simulation.duration_s=2");
  const auto configs = studyConfigs(s);
  ASSERT_EQ(configs.size(), 4u);  // case-major
  EXPECT_FALSE(configs[0].getBool("observer", "enabled"));
  EXPECT_TRUE(configs[3].getBool("observer", "enabled"));
  EXPECT_EQ(configs[3].getVector("disturbance", "bias")(0), 0.01);
  EXPECT_EQ(studyLabels(s)[3], "bias / MPC+DO");
}

TEST_F(StudyFile, TheWallBetweenTruthAndBeliefIsEnforcedWithTheLine) {
  test::expectThrowWith<ConfigError>(
      [&] { loadRobustnessStudy(write(kBase + "[case a]\ntruth = observer.enabled=false\n")); },
      {"s.ini:5", "[observer] is what the controller believes, not plant truth"});
  test::expectThrowWith<ConfigError>(
      [&] {
        loadRobustnessStudy(
            write(kBase + "[case a]\n[controller MPC]\nbelief = robot.lag_tau_s=0.05\n"));
      },
      {"s.ini:6", "[robot] is the simulated world's truth, not a controller belief"});
  test::expectThrowWith<ConfigError>(
      [&] { loadRobustnessStudy(write(kBase + "set = mpc.horizon=10\n")); },
      {"s.ini:4", "controller belief"});
}

TEST_F(StudyFile, MalformedFilesNameTheLine) {
  const auto err = [&](const std::string& text, std::initializer_list<const char*> frags) {
    test::expectThrowWith<ConfigError>([&] { loadRobustnessStudy(write(text)); }, frags);
  };
  err(kBase + "[case a]\n[case a]\n", {"s.ini:5", "duplicate case 'a'"});
  err(kBase + "[cases a]\n", {"s.ini:4", "unknown section"});
  err(kBase + "[case a]\ntruth disturbance.bias\n", {"s.ini:5", "not key = value"});
  err(kBase + "[case a]\ntruth = disturbance.bias=[0 0 0]\n", {"s.ini:5", "bias"});
  err(kBase + "[case a]\nbelief = mpc.horizon=5\n", {"s.ini:5", "unknown key 'belief'"});
  err("[case a]\n[controller MPC]\n", {"s.ini", "base = CONFIG is missing"});
  err(kBase + "[case a]\n[controller X]\n", {"reference = MPC names no [controller]"});
  err(kBase, {"needs at least one [case NAME] and one [controller NAME]"});
  test::expectThrowWith<ConfigError>([&] { loadRobustnessStudy("/nonexistent/study.ini"); },
                                     {"/nonexistent/study.ini", "not a regular file"});
}

TEST_F(StudyFile, TablesStateTruthBeliefAndTheGain) {
  const RobustnessStudy s =
      loadRobustnessStudy(write(
          kBase + "[case bias]\ntruth = disturbance.bias=[0.01 0]\n[controller MPC]\nbelief = "
                  "observer.enabled=false\n[controller MPC+DO]\nbelief = observer.enabled=true\n"));
  Metrics alone, with;
  alone.add("rms_position_error_m_ss", 3e-3);
  with.add("rms_position_error_m_ss", 1.5e-5);
  const std::string md = robustnessMarkdown(s, {alone, with});
  EXPECT_NE(md.find("| bias | disturbance.bias=[0.01 0] | 3.000 | 0.0150 (200x) |"),
            std::string::npos)
      << md;
  EXPECT_NE(
      md.find("| bias | disturbance.bias=[0.01 0] | MPC+DO | observer.enabled=true | 0.0150 |"),
      std::string::npos)
      << md;
  const std::string csv = robustnessCsv(s, {alone, with});
  EXPECT_EQ(csv.substr(0, csv.find('\n')).substr(0, 27), "case,truth,controller,belie");
  EXPECT_THROW(robustnessMarkdown(s, {alone}), std::invalid_argument);
}

}  // namespace
}  // namespace agtrack
