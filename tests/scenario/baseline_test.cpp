// Closed-loop scenarios with asserted metrics.
#include <gtest/gtest.h>

#include "agtrack/io/config.hpp"
#include "agtrack/sim/scenario.hpp"

namespace agtrack {
namespace {

Config baselineWithoutDisturbance() {
  Config c = Config::embeddedDefault();
  c.set("controller.type=kanayama");
  c.set("disturbance.enabled=false");
  c.set("observer.enabled=false");
  return c;
}

TEST(BaselineScenario, KanayamaTracksTheDefaultCircle) {
  const Config c = baselineWithoutDisturbance();
  const RunOutcome run = runScenario(c);
  const double ss = run.metrics.get("rms_position_error_m_ss");
  std::printf("kanayama, default circle: rms position error %.4f mm overall, %.4f mm steady\n",
              run.metrics.get("rms_position_error_m") * 1e3, ss * 1e3);
  EXPECT_LT(ss, 1e-3);  // 1 mm: without disturbance the baseline converges
  EXPECT_LT(run.metrics.get("max_position_error_m_ss"), 2e-3);
}

TEST(BaselineScenario, KanayamaTracksTheOtherGenerators) {
  for (const char* type : {"lemniscate", "line", "s_curve"}) {
    Config c = baselineWithoutDisturbance();
    c.set(std::string("reference.type=") + type);
    c.set("reference.v=0.3");
    const RunOutcome run = runScenario(c);
    const double ss = run.metrics.get("rms_position_error_m_ss");
    std::printf("kanayama, %s: steady-state rms position error %.4f mm\n", type, ss * 1e3);
    EXPECT_LT(ss, 5e-3) << type;
  }
}

}  // namespace
}  // namespace agtrack

namespace agtrack {
namespace {

TEST(ReplayScenario, KanayamaTracksTheRealSenaLoop) {
  Config c = Config::fromFile(std::string(AGTRACK_SOURCE_DIR) + "/config/dataset_sena_loop.ini");
  const RunOutcome run = runScenario(c);
  const double rms = run.metrics.get("rms_position_error_m");
  std::printf("kanayama, SENA loop replay: rms position error %.3f mm, feasible after retime %g\n",
              rms * 1e3, run.metrics.get("reference_feasible"));
  EXPECT_EQ(run.metrics.get("steps"), 7500);
  EXPECT_LT(rms, 0.01);
  EXPECT_FALSE(run.warnings.empty());  // the 1.3 m/s log had to be slowed down: said so
}

}  // namespace
}  // namespace agtrack
