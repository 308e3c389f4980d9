// MRPT's sample datasets (Debian mrpt-common) replayed as the reference with the MPC: two SF
// rawlogs whose odometry actions carry no timestamp and a CPose3D ground-truth path text file.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "agtrack/io/config.hpp"
#include "agtrack/sim/scenario.hpp"

namespace agtrack {
namespace {

struct Dataset {
  const char* file;
  const char* type;
  const char* rate_key;
};

class MrptDatasetReplay : public ::testing::TestWithParam<Dataset> {};

TEST_P(MrptDatasetReplay, MpcTracksItToASubMillimetreSteadyState) {
  const Dataset d = GetParam();
  const std::string file = std::string("/usr/share/mrpt/datasets/") + d.file;
  ASSERT_TRUE(std::filesystem::exists(file)) << file << ": install mrpt-common";
  // The shipped dataset replay (slowed to the robot's limits where needed), with the MPC; each
  // recorded step at 0.5 s (about 0.2 m steps: 0.4 m/s).
  Config c = Config::fromFile(std::string(AGTRACK_SOURCE_DIR) + "/config/dataset_sena_loop.ini");
  c.set(std::string("reference.type=") + d.type);
  c.set("reference.file=" + file);
  c.set(std::string("reference.") + d.rate_key + "=2");
  c.set("reference.smoothing_s=1");
  c.set("controller.type=mpc");
  c.set("simulation.duration_s=30");
  c.set("metrics.steady_state_start_s=10");
  const RunOutcome run = runScenario(c);
  const double ss = run.metrics.get("rms_position_error_m_ss");
  std::printf("%s: steady-state rms %.4f mm, max %.4f mm\n", d.file, ss * 1e3,
              run.metrics.get("max_position_error_m_ss") * 1e3);
  // Measured 0.17 to 0.20 mm (rms) and 0.21 to 1.05 mm (max).
  EXPECT_LT(ss, 1e-3);
  EXPECT_LT(run.metrics.get("max_position_error_m_ss"), 5e-3);
  EXPECT_EQ(run.metrics.get("reference_feasible"), 1.0);
  EXPECT_EQ(run.metrics.get("fallback_steps"), 0.0);
  EXPECT_GT(run.metrics.get("reference_duration_s"), 40.0);  // 100 to 250 recorded steps
}

INSTANTIATE_TEST_SUITE_P(
    Datasets, MrptDatasetReplay,
    ::testing::Values(Dataset{"kf-slam_demo.rawlog", "rawlog", "rawlog_rate_hz"},
                      Dataset{"RO-SLAM_demo.rawlog", "rawlog", "rawlog_rate_hz"},
                      Dataset{"kf-slam_demo_ground_truth_robot_path.txt", "text", "text_rate_hz"}),
    [](const ::testing::TestParamInfo<Dataset>& i) {
      const std::string f = i.param.file;
      return f.find("RO-SLAM") != std::string::npos ? std::string("RoSlamRawlog")
             : f.find(".txt") != std::string::npos  ? std::string("KfSlamGroundTruthText")
                                                    : std::string("KfSlamRawlog");
    });

}  // namespace
}  // namespace agtrack
