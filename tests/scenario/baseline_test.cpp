// Closed-loop scenarios with asserted metrics.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <utility>

#include "agtrack/io/config.hpp"
#include "agtrack/io/run_output.hpp"
#include "agtrack/sim/scenario.hpp"
#include "scenario_fixture.hpp"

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
  // Without disturbance the baseline converges. Measured: 0.0206 mm rms, 0.087 mm max.
  EXPECT_LT(ss, 1e-4);
  EXPECT_LT(run.metrics.get("max_position_error_m_ss"), 4e-4);
}

TEST(BaselineScenario, KanayamaTracksTheOtherGenerators) {
  // Bounds 3-6x the measured steady-state rms: 0.118 mm, 4.9e-13 m (the line is tracked
  // exactly: only rounding is left), 0.158 mm.
  const std::pair<const char*, double> cases[] = {
      {"lemniscate", 5e-4}, {"line", 3e-12}, {"s_curve", 6e-4}};
  for (const auto& [type, bound] : cases) {
    Config c = baselineWithoutDisturbance();
    c.set(std::string("reference.type=") + type);
    c.set("reference.v=0.3");
    const RunOutcome run = runScenario(c);
    const double ss = run.metrics.get("rms_position_error_m_ss");
    std::printf("kanayama, %s: steady-state rms position error %.3g m\n", type, ss);
    EXPECT_LT(ss, bound) << type;
  }
}

}  // namespace
}  // namespace agtrack

namespace agtrack {
namespace {

TEST(ReplayScenario, KanayamaTracksTheRealSenaLoop) {
  Config c = test::shipped("dataset_sena_loop.ini");
  const RunOutcome run = runScenario(c);
  const double rms = run.metrics.get("rms_position_error_m");
  std::printf("kanayama, SENA loop replay: rms position error %.3f mm, feasible after retime %g\n",
              rms * 1e3, run.metrics.get("reference_feasible"));
  EXPECT_EQ(run.metrics.get("steps"), 7500);
  EXPECT_LT(rms, 1.5e-3);              // measured 0.334 mm
  EXPECT_FALSE(run.warnings.empty());  // the 1.3 m/s log had to be slowed down: said so
}

}  // namespace
}  // namespace agtrack

namespace agtrack {
namespace {

TEST(ReplayScenario, ARunsOwnRawlogIsTheSameTargetForAnotherController) {
  Config first = Config::embeddedDefault();
  first.set("simulation.duration_s=6");
  first.set("metrics.steady_state_start_s=3");
  const RunOutcome original = runScenario(first);
  const std::string dir = (std::filesystem::temp_directory_path() / "agtrack_replay_run").string();
  writeRunOutputs(dir, original.records, original.metrics, first.effectiveIni(), true);
  Config replay = Config::embeddedDefault();
  replay.set("simulation.duration_s=5");
  replay.set("metrics.steady_state_start_s=3");
  replay.set("controller.type=kanayama");
  replay.set("reference.type=rawlog");
  replay.set("reference.file=" + dir + "/run.rawlog");
  replay.set("reference.label=UAV_POSE");
  const RunOutcome again = runScenario(replay);
  double worst = 0.0;
  for (size_t k = 0; k < again.records.size(); ++k) {
    const ReferenceSample& a = original.records[k].reference;
    const ReferenceSample& b = again.records[k].reference;
    worst = std::max(worst, std::hypot(a.x - b.x, a.y - b.y));
  }
  std::printf("replayed target vs original: worst position difference %.3g m\n", worst);
  EXPECT_LT(
      worst,
      3e-8);  // measured 4.6e-9 m: the same target, sample for sample (interpolated at the knots)
  // Its heading, speed and turn rate, derived from the recorded positions (eq. 2), are the
  // analytic circle's up to the one-sided slope at the first sample.
  double d_theta = 0.0, d_v = 0.0, d_w = 0.0;
  for (size_t k = 5; k < again.records.size(); ++k) {
    const ReferenceSample& a = original.records[k].reference;
    const ReferenceSample& b = again.records[k].reference;
    d_theta = std::max(d_theta, std::abs(wrapAngle(a.theta - b.theta)));
    d_v = std::max(d_v, std::abs(a.v - b.v));
    d_w = std::max(d_w, std::abs(a.w - b.w));
  }
  std::printf("replayed vs analytic: theta_r %.2g rad, v_r %.2g m/s, w_r %.2g rad/s\n", d_theta,
              d_v, d_w);
  // Measured: 5.7e-9 rad, 2.2e-7 m/s, 1.2e-6 rad/s.
  EXPECT_LT(d_theta, 3e-8);
  EXPECT_LT(d_v, 1e-6);
  EXPECT_LT(d_w, 6e-6);
}

}  // namespace
}  // namespace agtrack
