// Closed-loop MPC scenarios on the shipped configs (issue: MPC + hybrid controller).
#include <gtest/gtest.h>

#include <cmath>

#include "agtrack/io/config.hpp"
#include "agtrack/sim/scenario.hpp"
#include "scenario_fixture.hpp"

namespace agtrack {
namespace {

int fallbacks(const RunOutcome& run) {
  int n = 0;
  for (const auto& r : run.records) n += r.diagnostics.fallback_rung != 0;
  return n;
}

TEST(MpcScenario, PaperPolarFormulationLeavesALateralOffset) {
  // Erratum 3: with the published polar model (target motion ignored, alpha frozen) the target
  // ends up beside the robot, alpha -> -pi/2 and the lateral error stops converging.
  Config c = test::shipped("paper_circle.ini");
  c.set("disturbance.enabled=false");
  c.set("observer.enabled=false");
  // The reduced formulation has the literal one's optimum (the same offset and alpha to 0.1 mm
  // and 1 mrad at 30 s) at a tenth of its cost.
  c.set("mpc.formulation=reduced");
  c.set("simulation.duration_s=30");
  c.set("metrics.steady_state_start_s=20");
  const RunOutcome run = runScenario(c);
  const StepRecord& last = run.records.back();
  const double alpha = wrapAngle(
      std::atan2(last.reference.y - last.pose(1), last.reference.x - last.pose(0)) - last.pose(2));
  std::printf("paper polar MPC, no disturbance: e_lat %.1f mm, alpha %.3f rad at t = 30 s\n",
              last.error(1) * 1e3, alpha);
  // Measured: e_lat 44.6 mm, alpha -1.562 rad (0.009 rad from -pi/2).
  EXPECT_NEAR(std::abs(alpha), kPi / 2, 0.03);
  EXPECT_GT(std::abs(last.error(1)), 0.015);
  EXPECT_EQ(fallbacks(run), 0);
}

}  // namespace
}  // namespace agtrack
