// The simulated UAV as the reference (issue: quadrotor, projection, preview).
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "agtrack/io/config.hpp"
#include "agtrack/model/unicycle.hpp"
#include "agtrack/sim/scenario.hpp"
#include "scenario_fixture.hpp"

namespace agtrack {
namespace {

using test::shipped;

TEST(UavScenario, ShippedQuadrotorConfigsTrackTheProjection) {
  // Bounds 3-4x the measured steady-state rms: 0.374 mm and 1.794 mm.
  const std::pair<const char*, double> cases[] = {{"quadrotor_circle.ini", 1.5e-3},
                                                  {"quadrotor_waypoints.ini", 6e-3}};
  for (const auto& [name, bound] : cases) {
    const RunOutcome run = runScenario(shipped(name));
    const double ss = run.metrics.get("rms_position_error_m_ss");
    std::printf("%s: steady-state rms position error %.3f mm, fallbacks %g\n", name, ss * 1e3,
                run.metrics.get("fallback_steps"));
    EXPECT_LT(ss, bound) << name;
    EXPECT_EQ(run.metrics.get("fallback_steps"), 0) << name;
    EXPECT_GT(run.records.back().reference.z, 1.0) << name << ": the UAV flies";
  }
}

TEST(UavScenario, BroadcastRateAndLatencyAreHonouredInTheLoop) {
  Config c = shipped("quadrotor_circle.ini");
  c.set("simulation.duration_s=5");
  c.set("metrics.steady_state_start_s=1");
  const RunOutcome run = runScenario(c);
  for (const auto& r : run.records) {
    if (r.t < 0.2) continue;
    EXPECT_GE(r.reference_age_s, 0.05 - 1e-9) << r.t;
    EXPECT_LE(r.reference_age_s, 0.15 + 1e-9) << r.t;
  }
}

TEST(UavScenario, ConvertedReferenceSatisfiesEquation2) {
  // Re-integrating (v_r, w_r) with eq. 2 reproduces the projected path of a real flight.
  Config c = shipped("quadrotor_circle.ini");
  std::vector<std::string> warnings;
  const auto ref = buildQuadrotorReference(c, warnings);
  const double dt = 0.002;
  Pose2 x = ref->at(10.0).pose();
  for (double t = 10.0; t < 20.0 - 1e-9; t += dt) {
    x = unicycleStep(x, ref->at(t).twist(), dt, Integration::kExactArc);
  }
  const ReferenceSample end = ref->at(20.0);
  const double drift = std::hypot(x(0) - end.x, x(1) - end.y);
  std::printf("eq. 2 re-integration over 10 s of flight: %.2f mm\n", drift * 1e3);
  EXPECT_LT(drift, 2e-3);  // measured 0.43 mm
}

TEST(UavScenario, FastFlightIsReportedInfeasibleAndRetimingFixesIt) {
  Config c = shipped("quadrotor_circle.ini");
  c.set("uav.speed_mps=1.2");
  c.set("uav.radius_m=1.5");
  c.set("uav.max_accel_mps2=1.0");
  c.set("simulation.duration_s=20");
  c.set("metrics.steady_state_start_s=10");
  Scenario s = buildScenario(c);
  EXPECT_GT(s.feasibility.speed_violations, 0);
  bool said = false;
  for (const auto& w : s.warnings) said |= w.find("over v_max") != std::string::npos;
  EXPECT_TRUE(said);
  c.set("reference.retime_to_limits=true");
  const Scenario retimed = buildScenario(c);
  EXPECT_EQ(retimed.feasibility.speed_violations, 0);
}

}  // namespace
}  // namespace agtrack

namespace agtrack {
namespace {

TEST(UavScenario, WindNeedsOneFrequencyPerAmplitudeRow) {
  Config c = shipped("quadrotor_circle.ini");
  c.set("uav.wind_omega_radps=[1]");
  try {
    buildScenario(c);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("wind_amplitude_n has 2 rows"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace agtrack
