#include "agtrack/sim/batch.hpp"

#include <gtest/gtest.h>

#include <thread>

#include "agtrack/sim/variants.hpp"
#include "unit/sim/experiment_test_util.hpp"

namespace agtrack {
namespace {

using testing::expectThrowWith;
using testing::shortRunConfig;

bool isTiming(const std::string& name) { return name.rfind("solve_time_", 0) == 0; }

// Every metric but the wall-clock solve times, and every recorded pose and command, bit for bit.
void expectIdentical(const RunOutcome& a, const RunOutcome& b, const std::string& what) {
  const auto& ma = a.metrics.values();
  const auto& mb = b.metrics.values();
  ASSERT_EQ(ma.size(), mb.size()) << what;
  for (std::size_t i = 0; i < ma.size(); ++i) {
    ASSERT_EQ(ma[i].first, mb[i].first) << what;
    if (isTiming(ma[i].first)) continue;
    EXPECT_EQ(ma[i].second, mb[i].second) << what << " " << ma[i].first;
  }
  ASSERT_EQ(a.records.size(), b.records.size()) << what;
  for (std::size_t k = 0; k < a.records.size(); ++k) {
    EXPECT_EQ(a.records[k].pose, b.records[k].pose) << what << " step " << k;
    EXPECT_EQ(a.records[k].command, b.records[k].command) << what << " step " << k;
  }
}

// Four different runs (controllers, observer, noise), so a mix-up of indices would show.
std::vector<Config> mixedConfigs() {
  const Config base = shortRunConfig();
  std::vector<Config> configs = {applyVariant(base, "mpc_do"), applyVariant(base, "kanayama"),
                                 applyVariant(base, "polar_mpc"), applyVariant(base, "mpc")};
  configs[3].set("disturbance.pose_noise_xy_m=0.002");
  return configs;
}

TEST(RunBatch, OutcomesAreBitIdenticalWithOneAndTwoThreads) {
  const std::vector<Config> configs = mixedConfigs();
  const auto one = runBatch(configs, 1);
  const auto two = runBatch(configs, 2);
  ASSERT_EQ(one.size(), configs.size());
  ASSERT_EQ(two.size(), configs.size());
  for (std::size_t i = 0; i < configs.size(); ++i) {
    expectIdentical(one[i], two[i], "run " + std::to_string(i));
  }
  // Stored by index: run i is configs[i]'s run, and the runs really differ.
  expectIdentical(two[1], runScenario(configs[1]), "kanayama vs direct");
  EXPECT_NE(one[0].metrics.get("rms_position_error_m"), one[1].metrics.get("rms_position_error_m"));
}

TEST(RunBatchMetrics, GivesTheMetricsOfRunBatchAndNamesFailures) {
  const std::vector<Config> configs = mixedConfigs();
  const auto full = runBatch(configs, 2);
  const std::vector<Metrics> metrics = runBatchMetrics(configs, 2);
  ASSERT_EQ(metrics.size(), configs.size());
  for (std::size_t i = 0; i < configs.size(); ++i) {
    RunOutcome metrics_only;
    metrics_only.metrics = metrics[i];
    metrics_only.records = full[i].records;
    expectIdentical(full[i], metrics_only, "run " + std::to_string(i));
  }
  expectThrowWith<ConfigError>(
      [&] {
        std::vector<Config> bad = configs;
        bad[2].set("metrics.steady_state_start_s=5");  // rejected by buildScenario
        runBatchMetrics(bad, 2, {}, {"a", "b", "c", "d"});
      },
      {"run 3/4 (c):"});
}

TEST(RunBatch, ProgressCountsEveryRunInIncreasingOrder) {
  const Config base = applyVariant(shortRunConfig(), "kanayama");
  const std::vector<Config> configs(5, base);
  std::vector<int> seen;
  int total_seen = 0;
  runBatch(configs, 2, [&](int done, int total) {
    seen.push_back(done);  // never concurrent, per the contract
    total_seen = total;
  });
  EXPECT_EQ(seen, (std::vector<int>{1, 2, 3, 4, 5}));
  EXPECT_EQ(total_seen, 5);
}

TEST(RunBatch, LowestFailingRunIsRethrownWithItsNameWhenRunsFail) {
  Config bad = applyVariant(shortRunConfig(), "kanayama");
  bad.set("metrics.steady_state_start_s=5");  // valid alone, rejected by buildScenario
  const Config good = applyVariant(shortRunConfig(), "kanayama");
  const std::vector<Config> configs = {good, bad, good, bad};
  const std::vector<std::string> labels = {"a", "b", "c", "d"};
  for (int threads : {1, 2}) {
    expectThrowWith<ConfigError>([&] { runBatch(configs, threads, {}, labels); },
                                 {"run 2/4 (b)", "steady_state_start_s"});
  }
  expectThrowWith<ConfigError>([&] { runBatch(configs, 2); }, {"run 2/4:"});
}

TEST(RunBatch, LowerIndexWinsWhenItFailsAfterAHigherOne) {
  // Run 1 fails only after its whole closed loop (compare_without_compensation needs the
  // observer), run 2 at once: with two threads run 2 fails first in time, run 1 is reported.
  Config late = applyVariant(shortRunConfig(), "mpc");
  late.set("metrics.compare_without_compensation=true");
  Config early = shortRunConfig();
  early.set("metrics.steady_state_start_s=5");
  expectThrowWith<ConfigError>(
      [&] {
        runBatch({late, early}, 2);
      },
      {"run 1/2:", "compare_without_compensation"});
}

TEST(RunBatch, MismatchedLabelsAreRejected) {
  const std::vector<Config> configs(2, shortRunConfig());
  EXPECT_THROW(runBatch(configs, 1, {}, {"only one"}), std::invalid_argument);
}

TEST(RunBatch, EmptyBatchGivesNoOutcomes) { EXPECT_TRUE(runBatch({}, 2).empty()); }

TEST(BatchThreadCount, NonPositiveMeansHardwareThreadsCappedByRuns) {
  const int hw = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  EXPECT_EQ(batchThreadCount(0, 1000), hw);
  EXPECT_EQ(batchThreadCount(-3, 1000), hw);
  EXPECT_EQ(batchThreadCount(8, 3), 3);
  EXPECT_EQ(batchThreadCount(2, 0), 1);
}

}  // namespace
}  // namespace agtrack
