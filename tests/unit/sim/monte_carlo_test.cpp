#include "agtrack/sim/monte_carlo.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "agtrack/sim/batch.hpp"
#include "agtrack/sim/variants.hpp"
#include "unit/sim/experiment_test_util.hpp"

namespace agtrack {
namespace {

using testing::expectThrowWith;
using testing::shortRunConfig;

MonteCarloOptions everything(std::uint64_t seed, int runs) {
  MonteCarloOptions o;
  o.runs = runs;
  o.seed = seed;
  o.pose_offset_m = 0.05;
  o.heading_offset_deg = 5.0;
  o.random_disturbance_phase = true;
  o.noise = true;
  return o;
}

std::string tables(const Config& base, const MonteCarloOptions& o, int threads) {
  const auto outcomes = runBatchMetrics(monteCarloConfigs(base, o), threads);
  const MonteCarloSummary s = summarize(outcomes);
  return monteCarloMarkdown(s) + monteCarloCsv(s) + monteCarloRunsCsv(outcomes);
}

TEST(MonteCarlo, SameSeedGivesIdenticalTablesWithOneAndTwoThreads) {
  Config base = applyVariant(shortRunConfig(), "mpc_do");
  base.set("disturbance.pose_noise_xy_m=0.001");  // so the per-run seed matters too
  const std::string one = tables(base, everything(7, 4), 1);
  EXPECT_EQ(one, tables(base, everything(7, 4), 2));
  EXPECT_NE(one, tables(base, everything(8, 4), 2));
}

TEST(MonteCarloConfigs, RunIDoesNotDependOnTheNumberOfRuns) {
  const Config base = Config::embeddedDefault();
  const auto three = monteCarloConfigs(base, everything(3, 3));
  const auto five = monteCarloConfigs(base, everything(3, 5));
  for (int i = 0; i < 3; ++i) EXPECT_EQ(three[i].effectiveIni(), five[i].effectiveIni()) << i;
  EXPECT_NE(five[0].effectiveIni(), five[1].effectiveIni());
}

TEST(MonteCarloConfigs, OneRunAloneEqualsItsRowOfTheBatch) {
  const Config base = Config::embeddedDefault();
  const MonteCarloOptions o = everything(11, 6);
  const auto all = monteCarloConfigs(base, o);
  EXPECT_EQ(monteCarloConfig(base, o, 4).effectiveIni(), all[4].effectiveIni());
  EXPECT_EQ(monteCarloConfig(base, o, 0).effectiveIni(), all[0].effectiveIni());
  expectThrowWith<ConfigError>([&] { monteCarloConfig(base, o, 6); },
                               {"run 7 does not exist", "runs = 6"});
}

TEST(MonteCarloConfigs, DisabledPerturbationsLeaveTheConfigUntouched) {
  MonteCarloOptions o;
  o.runs = 2;
  for (const Config& c : monteCarloConfigs(Config::embeddedDefault(), o)) {
    EXPECT_TRUE(c.overrides().empty());
  }
  o.noise = true;  // only the seed changes
  const auto noisy = monteCarloConfigs(Config::embeddedDefault(), o);
  ASSERT_EQ(noisy[0].overrides().size(), 1u);
  EXPECT_EQ(noisy[0].overrides()[0].rfind("simulation.seed=", 0), 0u);
  EXPECT_NE(noisy[0].getInt("simulation", "seed"), noisy[1].getInt("simulation", "seed"));
}

TEST(MonteCarloConfigs, PhaseRotationKeepsEachHarmonicsAmplitude) {
  MonteCarloOptions o;
  o.runs = 3;
  o.random_disturbance_phase = true;
  Config base = Config::embeddedDefault();
  base.set("disturbance.zeta0=[0.05 0; 0.03 0.04; 0.05 0; 0.05 0; 0.05 0; 0.05 0]");
  for (const Config& c : monteCarloConfigs(base, o)) {
    const Eigen::MatrixXd z = c.getMatrix("disturbance", "zeta0");
    ASSERT_EQ(z.rows(), 6);  // one row per defined block, no more
    for (Eigen::Index b = 0; b < z.rows(); ++b) EXPECT_NEAR(z.row(b).norm(), 0.05, 1e-15);
    EXPECT_GT(std::abs(z(0, 1)), 1e-6);  // rotated away from [0.05 0]
  }
  // Without zeta0 every defined block starts from the documented [0.05 0], rotated.
  Config unset = Config::fromText(
      "[disturbance]\nenabled = true\nfreq_radps = [1 2]\nm = [1 0; 0 1]\n", "mc.ini");
  for (const Config& c : monteCarloConfigs(unset, o)) {
    const Eigen::MatrixXd z = c.getMatrix("disturbance", "zeta0");
    ASSERT_EQ(z.rows(), 2);
    EXPECT_NEAR(z.row(1).norm(), 0.05, 1e-15);
  }
}

TEST(MonteCarloConfigs, PoseOffsetsHaveTheRequestedSpread) {
  MonteCarloOptions o;
  o.runs = 400;
  o.pose_offset_m = 0.1;
  o.heading_offset_deg = 10.0;
  const Config base = Config::embeddedDefault();
  double sx = 0, sxx = 0, sth2 = 0;
  for (const Config& c : monteCarloConfigs(base, o)) {
    const double dx = c.getDouble("robot", "x0") - 0.4;
    sx += dx;
    sxx += dx * dx;
    sth2 += std::pow(c.getDouble("robot", "theta0_deg"), 2);
  }
  // 400 samples: the sample std has a relative spread of 1/sqrt(800) = 3.5 %; 10 % is ~3 sigma.
  EXPECT_NEAR(std::sqrt(sxx / 400), 0.1, 0.01);
  EXPECT_NEAR(sx / 400, 0.0, 0.015);
  EXPECT_NEAR(std::sqrt(sth2 / 400), 10.0, 1.0);
}

TEST(MonteCarloOptions, InvalidValuesAreRejectedByName) {
  MonteCarloOptions o;
  o.runs = 0;
  expectThrowWith<ConfigError>([&] { o.validate(); }, {"runs = 0", "[1, 100000]"});
  o.runs = kMaxBatchRuns + 1;
  expectThrowWith<ConfigError>([&] { o.validate(); }, {"runs = 100001", "[1, 100000]"});
  o.runs = 1;
  o.pose_offset_m = -0.1;
  expectThrowWith<ConfigError>([&] { o.validate(); }, {"pose_offset_m = -0.1"});
  o.pose_offset_m = 0.0;
  o.heading_offset_deg = std::nan("");
  expectThrowWith<ConfigError>([&] { monteCarloConfigs(Config::embeddedDefault(), o); },
                               {"heading_offset_deg"});
}

Metrics withError(double v) {
  Metrics m;
  m.add("rms_position_error_m_ss", v);
  return m;
}

TEST(Summarize, MeanSampleStdAndWorstOfKnownValues) {
  const MonteCarloSummary s = summarize({withError(0.001), withError(0.003), withError(0.002)});
  EXPECT_EQ(s.runs, 3);
  ASSERT_EQ(s.metrics.size(), monteCarloMetricNames().size());
  const MetricStatistics& m = s.metrics[0];
  EXPECT_EQ(m.name, "rms_position_error_m_ss");
  EXPECT_EQ(m.count, 3);
  EXPECT_NEAR(m.mean, 0.002, 1e-15);
  EXPECT_NEAR(m.stddev, 0.001, 1e-15);
  EXPECT_EQ(m.worst, 0.003);
  EXPECT_EQ(m.worst_run, 1);
  const MetricStatistics& missing = s.metrics[1];  // rms_position_error_m: never computed
  EXPECT_EQ(missing.count, 0);
  EXPECT_TRUE(std::isnan(missing.mean));
  EXPECT_EQ(missing.worst_run, -1);
  const std::string md = monteCarloMarkdown(s);
  EXPECT_NE(md.find("| RMS pos. ss [mm] | 3 | 2.000 | 1.000 | 3.000 | 2 |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| RMS pos. [mm] | 0 | n/a | n/a | n/a | n/a |"), std::string::npos) << md;
  EXPECT_NE(monteCarloCsv(s).find("rms_position_error_m_ss,3,0.002,0.001,0.003,2\n"),
            std::string::npos)
      << monteCarloCsv(s);
}

}  // namespace
}  // namespace agtrack

namespace agtrack {
namespace {

TEST(MonteCarloMarkdown, StepCountStatisticsKeepOneDecimal) {
  std::vector<Metrics> outcomes(3);
  const double steps[] = {1, 2, 4};
  for (int i = 0; i < 3; ++i) outcomes[i].add("slack_active_steps", steps[i]);
  const std::string md = monteCarloMarkdown(summarize(outcomes));
  // mean 7/3, sample std sqrt(7/3) = 1.53, worst 4 (run 3).
  EXPECT_NE(md.find("| slack steps | 3 | 2.3 | 1.5 | 4.0 | 3 |"), std::string::npos) << md;
}

}  // namespace
}  // namespace agtrack
