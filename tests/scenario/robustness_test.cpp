// The controller in a world it was not told about: the wall between plant truth and controller
// belief, and the observer-robustness claims of doc/robustness.md on the default scenario.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "agtrack/io/config.hpp"
#include "agtrack/sim/scenario.hpp"
#include "scenario_fixture.hpp"

namespace agtrack {
namespace {

using test::mpcAlone;
using test::shipped;
using test::ssError;

// Feeds a controller a fixed synthetic sequence (poses on a noisy spiral around a circle target)
// and returns every command, so two controllers can be compared bit for bit.
std::vector<Twist2> commandsOf(Controller& controller, int steps) {
  const CircleReference ref(Pose2::Zero(), 0.08, 0.1);
  std::vector<Twist2> out;
  ControlContext ctx;
  ctx.period = 0.02;
  ctx.preview_source = &ref;
  Pose2 pose(0.4, 0.1, 0.0);
  for (int k = 0; k < steps; ++k) {
    ctx.k = k;
    ctx.t = 0.02 * k;
    ctx.pose = pose;
    ctx.reference = ref.at(ctx.t);
    ControlDiagnostics diag;
    const Twist2 u = controller.compute(ctx, diag);
    out.push_back(u);
    // A plant the controller knows nothing about: the command plus a made-up disturbance.
    const Twist2 applied = u.cwiseMax(-0.7).cwiseMin(0.7);
    const double d = 0.03 * std::sin(1.3 * ctx.t) + 0.01;
    pose += 0.02 * Pose2(std::cos(pose(2)) * (applied(0) + d), std::sin(pose(2)) * (applied(0) + d),
                         applied(1) + d);
    controller.observe(ctx, applied, pose, ref.at(ctx.t + 0.02));
    ctx.last_command = applied;
  }
  return out;
}

TEST(ControllerWall, ScrambledPlantTruthLeavesTheControllerUnchanged) {
  const Config belief = shipped("robust_circle.ini");  // observer.model = own
  Config scrambled = belief;
  for (const char* truth :
       {"disturbance.enabled=false", "disturbance.channel=error_state", "disturbance.b_u=[3 -2]",
        "disturbance.frequency_scale=0.5", "disturbance.bias=[1 -1]",
        "disturbance.z=[0 -1; 1 0; 0 -1; 1 0; 0 -1; 1 0; 0 -1; 1 0; 0 -1; 1 0; 0 -1; 1 0]",
        "disturbance.noise_std=[0.3 0.3]", "disturbance.unmodeled_freq_radps=[5]",
        "disturbance.unmodeled_amplitude=[0.4]", "disturbance.allow_unstable=true",
        "disturbance.pose_noise_xy_m=0.1", "robot.lag_tau_s=0.3", "robot.delay_s=0.2",
        "robot.odometry_noise=true", "robot.noise_xy_std_m_per_sqrt_s=1"}) {
    scrambled.set(truth);
  }
  auto a = buildController(belief);
  auto b = buildController(scrambled);
  const auto ua = commandsOf(*a, 300), ub = commandsOf(*b, 300);
  for (size_t k = 0; k < ua.size(); ++k) ASSERT_TRUE(ua[k] == ub[k]) << "step " << k;

  // The comparison can fail: a different belief gives different commands.
  Config other = belief;
  other.set("observer.freq_radps=[1 2.5]");
  auto c = buildController(other);
  const auto uc = commandsOf(*c, 300);
  EXPECT_FALSE(ua.back() == uc.back());
}

// The default scenario with the coping switches and a fast bias mode (the "MPC+DO coping"
// controller of config/studies/observer_robustness.ini); observer.model = disturbance: the
// observer keeps the paper's six blocks.
Config withTruth(std::initializer_list<const char*> truth) {
  Config c = Config::embeddedDefault();
  for (const char* b : {"observer.measurement_std=1e-3", "observer.bias_state=true",
                        "observer.bias_process_std=3e-2", "observer.adapt_frequency=true"}) {
    c.set(b);
  }
  for (const char* t : truth) c.set(t);
  return c;
}

TEST(ObserverRobustness, FrequencyErrorIsEstimatedAndRejected) {
  const Config c = withTruth({"disturbance.frequency_scale=1.05"});
  const RunOutcome run = runScenario(c);
  const double with = run.metrics.get("rms_position_error_m_ss"), without = ssError(mpcAlone(c));
  const double scale = run.metrics.get("frequency_scale_hat_final");
  std::printf("frequency +5 %%: MPC+DO %.4f mm, MPC %.3f mm (%.0fx), scale estimate %.5f\n",
              with * 1e3, without * 1e3, without / with, scale);
  const double omega2 = run.metrics.get("omega_hat_2_final_radps") / (1.05 * 2.00053);
  std::printf("relative errors: scale %.2e, omega_2 %.2e\n", scale / 1.05 - 1, omega2 - 1);
  // Measured: 0.0052 mm, 516x, scale 1.05005 (5.2e-5 relative).
  EXPECT_LT(with, 2e-5);
  EXPECT_GE(without / with, 150.0);
  EXPECT_NEAR(scale / 1.05, 1.0, 3e-4);
  EXPECT_NEAR(omega2, 1.0, 3e-4);  // measured 5.4e-5
}

TEST(ObserverRobustness, BiasAndStepAreRejected) {
  const Config bias = withTruth({"disturbance.bias=[0.02 0.02]"});
  const Config step = withTruth({"disturbance.step=[0.02 0.02]", "disturbance.step_time_s=40"});
  const double eb = ssError(bias), es = ssError(step);
  const double mb = ssError(mpcAlone(bias)), ms = ssError(mpcAlone(step));
  std::printf("bias: %.4f mm (%.0fx); step at 40 s: %.4f mm (%.0fx)\n", eb * 1e3, mb / eb, es * 1e3,
              ms / es);
  // Measured: 0.0037 mm (849x) and 0.0297 mm (100x).
  EXPECT_LT(eb, 1.5e-5);
  EXPECT_LT(es, 1e-4);
  EXPECT_GE(mb / eb, 200.0);
  EXPECT_GE(ms / es, 30.0);
}

TEST(ObserverRobustness, NominalDefaultStaysBelowTenMicrometresWithTheSwitchesOn) {
  EXPECT_LE(ssError(withTruth({})), 1e-5);  // measured 0.0037 mm
  ASSERT_TRUE(Config::embeddedDefault().getBool("observer", "bias_state"));
  EXPECT_LE(ssError(Config::embeddedDefault()), 1e-5);  // as shipped: measured 0.0036 mm
}

TEST(PlannedFeedforward, PaperConfigWithTheObserverIsNoWorseThanWithout) {
  // The paper's bounds abs(u) <= 0.1, shortened and in the reduced formulation (same optimum,
  // 10x cheaper than the literal one; the full run is config/studies/paper_feedforward.ini).
  Config c = shipped("paper_circle.ini");
  ASSERT_EQ(c.getString("mpc", "feedforward"), "planned");
  c.set("mpc.formulation=reduced");
  c.set("simulation.duration_s=40");
  c.set("metrics.steady_state_start_s=20");
  const RunOutcome planned = runScenario(c);
  // Post-solve feed-forward clips from the first seconds on: 20 s show it (measured 542 clipped
  // steps in 20 s, 1067 in 40 s).
  Config post = c;
  post.set("mpc.feedforward=post");
  post.set("simulation.duration_s=20");
  post.set("metrics.steady_state_start_s=10");
  const RunOutcome clipped = runScenario(post);
  const double alone = ssError(mpcAlone(c));
  const double with = planned.metrics.get("rms_position_error_m_ss");
  std::printf(
      "paper config: MPC+DO planned %.1f mm, MPC alone %.1f mm (20-40 s); post %.1f mm (10-20 s)\n",
      with * 1e3, alone * 1e3, clipped.metrics.get("rms_position_error_m_ss") * 1e3);
  EXPECT_LE(with, alone);  // measured 26.6 against 28.6 mm (post: 524 mm over 20-40 s)
  // Planned: the MPC bounds the applied command, so nothing is clipped after the solve.
  EXPECT_EQ(planned.metrics.get("feedforward_clipped_steps"), 0.0);
  EXPECT_GT(clipped.metrics.get("feedforward_clipped_steps"), 150.0);  // measured 542
  for (const auto& r : planned.records) {
    ASSERT_LE(std::abs(r.command(0)), 0.1 + 1e-9) << "t = " << r.t;
    ASSERT_LE(std::abs(r.command(1)), 0.1 + 1e-9) << "t = " << r.t;
  }
}

TEST(PlannedFeedforward, RobustConfigTracksWithItsOwnModel) {
  const Config c = shipped("robust_circle.ini");
  ASSERT_EQ(c.getString("observer", "model"), "own");
  const RunOutcome run = runScenario(c);
  const double with = run.metrics.get("rms_position_error_m_ss"), alone = ssError(mpcAlone(c));
  std::printf("robust_circle: MPC+DO %.4f mm, MPC %.3f mm, scale %.4f\n", with * 1e3, alone * 1e3,
              run.metrics.get("frequency_scale_hat_final"));
  EXPECT_LT(with, 3e-4);                                                  // measured 0.094 mm
  EXPECT_GE(alone / with, 10.0);                                          // measured 29x
  EXPECT_NEAR(run.metrics.get("frequency_scale_hat_final"), 1.03, 3e-3);  // measured 1.0291
  EXPECT_EQ(run.metrics.get("fallback_steps"), 0.0);
}

}  // namespace
}  // namespace agtrack

namespace agtrack {
namespace {

TEST(PoseEstimator, CovarianceMatchesItsEmpiricalErrorOnASeededRun) {
  // A world the filter is told exactly: slip of 2 mm/sqrt(s) (per step 2 mm sqrt(T)) and 5 mm
  // of pose noise; no disturbance, so its motion model (the commands) is right.
  Config c = Config::embeddedDefault();
  for (const char* s :
       {"disturbance.enabled=false", "observer.enabled=false", "robot.odometry_noise=true",
        "robot.noise_xy_std_m_per_sqrt_s=0.002", "robot.noise_phi_std_rad_per_sqrt_s=0.002",
        "disturbance.pose_noise_xy_m=0.005", "disturbance.pose_noise_theta_rad=0.005",
        "estimator.type=kalman", "estimator.position_std_m=0.005",
        "estimator.heading_std_rad=0.005", "estimator.process_position_std_m=2.828e-4",
        "estimator.process_heading_std_rad=2.828e-4"}) {
    c.set(s);
  }
  const RunOutcome run = runScenario(c);
  double predicted = 0.0, empirical = 0.0, raw = 0.0;
  int n = 0;
  for (const auto& r : run.records) {
    if (r.t < 5.0) continue;  // the filter's own transient
    predicted += std::pow(r.diagnostics.pose_estimate_std.head<2>().norm(), 2);
    empirical += (r.diagnostics.pose_estimate - r.pose).head<2>().squaredNorm();
    raw += (r.measured - r.pose).head<2>().squaredNorm();
    ++n;
  }
  const double ratio = std::sqrt(empirical / predicted);
  std::printf("pose filter: predicted %.3f mm, empirical %.3f mm (ratio %.3f), raw %.3f mm\n",
              std::sqrt(predicted / n) * 1e3, std::sqrt(empirical / n) * 1e3, ratio,
              std::sqrt(raw / n) * 1e3);
  EXPECT_NEAR(ratio, 1.0, 0.2);
  EXPECT_LT(empirical, 0.5 * raw);  // it filters
}

}  // namespace
}  // namespace agtrack

namespace agtrack {
namespace {

Config withActuator(double lag, double delay, bool told) {
  Config c = Config::embeddedDefault();
  c.set("robot.lag_tau_s=" + std::to_string(lag));
  c.set("robot.delay_s=" + std::to_string(delay));
  if (told) {
    c.set("controller.assumed_lag_tau_s=" + std::to_string(lag));
    c.set("controller.assumed_delay_s=" + std::to_string(delay));
  }
  return c;
}

TEST(ActuatorRobustness, ToldLagAndDelayAreCompensated) {
  const Config told = withActuator(0.05, 0.04, true);
  const double with = ssError(told), alone = ssError(mpcAlone(withActuator(0.05, 0.04, false)));
  Config kanayama = withActuator(0.2, 0.0, true);
  kanayama.set("controller.type=kanayama");
  const double lag200 = ssError(withActuator(0.2, 0.0, true)), k200 = ssError(kanayama);
  std::printf(
      "told lag 50 + delay 40 ms: MPC+DO %.4f mm, MPC %.3f mm; lag 200 ms: %.4f mm, "
      "Kanayama+DO %.4f mm\n",
      with * 1e3, alone * 1e3, lag200 * 1e3, k200 * 1e3);
  // Measured: 0.0073 mm, 2.78 mm (382x); 0.0167 mm against 0.0685 mm.
  EXPECT_LE(with, 5e-5);
  EXPECT_GE(alone / with, 100.0);
  EXPECT_LT(lag200, 6e-5);
  EXPECT_LT(lag200, k200);
}

TEST(ActuatorRobustness, UntoldLagAndDelayDoNotStartALimitCycle) {
  const RunOutcome untold = runScenario(withActuator(0.05, 0.04, false));
  const RunOutcome nominal = runScenario(Config::embeddedDefault());
  const double alone = ssError(mpcAlone(withActuator(0.05, 0.04, false)));
  const double with = untold.metrics.get("rms_position_error_m_ss");
  const double spread = untold.metrics.get("std_v_ss") / nominal.metrics.get("std_v_ss");
  std::printf("untold lag 50 + delay 40 ms: MPC+DO %.4f mm, MPC %.3f mm, std v ratio %.5f\n",
              with * 1e3, alone * 1e3, spread);
  // Measured: 0.132 mm against 2.78 mm; std of v 1.00023 x the nominal run's.
  EXPECT_LE(with, alone);
  EXPECT_LT(with, 5e-4);
  EXPECT_NEAR(spread, 1.0, 2e-3);  // a limit cycle would widen the spread of v
}

TEST(ActuatorRobustness, FilteredPoseNoiseKeepsTheSolverEffortBounded) {
  Config noisy = Config::embeddedDefault();
  noisy.set("simulation.duration_s=20");  // the solver's effort: 1000 steps are plenty
  noisy.set("metrics.steady_state_start_s=10");
  for (const char* s : {"disturbance.pose_noise_xy_m=0.01", "disturbance.pose_noise_theta_rad=0.01",
                        "estimator.type=kalman", "estimator.position_std_m=0.01",
                        "estimator.heading_std_rad=0.01"}) {
    noisy.set(s);
  }
  const RunOutcome run = runScenario(noisy);
  Config quiet = Config::embeddedDefault();
  quiet.set("simulation.duration_s=20");
  quiet.set("metrics.steady_state_start_s=10");
  const double clean = runScenario(quiet).metrics.get("evaluations_median");
  const double median = run.metrics.get("evaluations_median");
  Config raw = noisy;
  raw.set("estimator.type=none");
  const double unfiltered = runScenario(raw).metrics.get("evaluations_median");
  std::printf(
      "pose noise 1 cm: median evaluations %.0f (noise-free %.0f, unfiltered %.0f), "
      "MPC+DO %.3f mm\n",
      median, clean, unfiltered, run.metrics.get("rms_position_error_m_ss") * 1e3);
  // Measured over 20 s: 7 against 7 noise-free and 9 unfiltered (the Gauss-Newton start keeps
  // the noisy problem cheap: 61 with SLSQP from the shifted plan); 2.2 mm steady state.
  EXPECT_LE(median, 2.0 * clean);
  EXPECT_LE(unfiltered, 2.0 * clean);
  EXPECT_LT(run.metrics.get("rms_position_error_m_ss"), 7e-3);
}

}  // namespace
}  // namespace agtrack
