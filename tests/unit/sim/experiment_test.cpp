#include "agtrack/sim/experiment.hpp"

#include <gtest/gtest.h>

#include "agtrack/io/path_loader.hpp"
#include "agtrack/sim/variants.hpp"
#include "unit/sim/experiment_test_util.hpp"

namespace agtrack {
namespace {

using testing::expectThrowWith;
using testing::shortRunConfig;

Experiment sweepOf(const Config& base) {
  Experiment e;
  e.kind = ExperimentKind::kSweep;
  e.axes = {parseGridAxis("mpc.horizon=5,8,12"), parseGridAxis("mpc.y=[1 0; 0 1],[2 0; 0 2]")};
  e.base_ini = base.effectiveIni();
  return e;
}

Experiment monteCarloOf(const Config& base) {
  Experiment e;
  e.kind = ExperimentKind::kMonteCarlo;
  e.monte_carlo.runs = 7;
  e.monte_carlo.seed = 18446744073709551615ull;  // the largest seed survives the text
  e.monte_carlo.pose_offset_m = 0.1;             // not exact in binary: needs 17 digits
  e.monte_carlo.heading_offset_deg = 2.5;
  e.monte_carlo.noise = true;
  e.base_ini = base.effectiveIni();
  return e;
}

Experiment compareOf(const Config& base) {
  Experiment e;
  e.kind = ExperimentKind::kCompare;
  e.variants = {"kanayama", "mpc_do"};
  e.base_ini = base.effectiveIni();
  return e;
}

TEST(ExperimentDefinition, EveryKindReadsBackToTheSameDefinition) {
  const Config base = shortRunConfig();
  for (const Experiment& e : {sweepOf(base), monteCarloOf(base), compareOf(base)}) {
    const std::string text = experimentDefinition(e);
    const Experiment back = parseExperimentDefinition(text, "x.txt");
    EXPECT_EQ(back.kind, e.kind);
    EXPECT_EQ(back.runCount(), e.runCount());
    EXPECT_EQ(back.runLabels(), e.runLabels());
    EXPECT_EQ(back.base_ini, e.base_ini);
    EXPECT_EQ(experimentDefinition(back), text);
  }
  const Experiment mc = parseExperimentDefinition(experimentDefinition(monteCarloOf(base)), "x");
  EXPECT_EQ(mc.monte_carlo.seed, 18446744073709551615ull);
  EXPECT_EQ(mc.monte_carlo.pose_offset_m, 0.1);  // bit for bit
  EXPECT_TRUE(mc.monte_carlo.noise);
  EXPECT_FALSE(mc.monte_carlo.random_disturbance_phase);
  EXPECT_EQ(parseExperimentDefinition(experimentDefinition(sweepOf(base)), "x").axes[1].values,
            (std::vector<std::string>{"[1 0; 0 1]", "[2 0; 0 2]"}));
}

TEST(ExperimentDefinition, DiffersWhenTheExperimentDiffers) {
  const Config base = shortRunConfig();
  Experiment other = monteCarloOf(base);
  other.monte_carlo.seed = 2;
  EXPECT_NE(experimentDefinition(other), experimentDefinition(monteCarloOf(base)));
  Config changed = base;
  changed.set("mpc.horizon=9");
  EXPECT_NE(experimentDefinition(sweepOf(changed)), experimentDefinition(sweepOf(base)));
  EXPECT_NE(textHash(experimentDefinition(sweepOf(changed))),
            textHash(experimentDefinition(sweepOf(base))));
}

TEST(ExperimentDefinition, ForeignOrEditedTextIsRejectedByLine) {
  const std::string text = experimentDefinition(monteCarloOf(shortRunConfig()));
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  expectThrowWith<DataError>([&] { parseExperimentDefinition("hello\n", "d.txt"); },
                             {"d.txt:1", "not an agtrack experiment definition"});
  expectThrowWith<DataError>(
      [&] {
        parseExperimentDefinition(replaced("written by agtrack ", "written by agtrack 9."), "d");
      },
      {"d:2", "one agtrack version"});
  expectThrowWith<DataError>(
      [&] { parseExperimentDefinition(replaced("command montecarlo", "command dance"), "d"); },
      {"unknown experiment command 'dance'"});
  expectThrowWith<DataError>(
      [&] { parseExperimentDefinition(replaced("noise true", "noise maybe"), "d"); },
      {"d:8", "maybe"});
  expectThrowWith<DataError>(
      [&] { parseExperimentDefinition(replaced("seed 18446744073709551615\n", ""), "d"); },
      {"no 'seed' line"});
  expectThrowWith<DataError>([&] { parseExperimentDefinition(replaced("runs 7", "runs 0"), "d"); },
                             {"runs = 0"});
  expectThrowWith<DataError>(
      [&] { parseExperimentDefinition(replaced("noise true\n", "noise true\nthreads 4\n"), "d"); },
      {"not in the form agtrack writes"});
  expectThrowWith<DataError>(
      [&] { parseExperimentDefinition(replaced("base config:\n", ""), "d"); },
      {"expected 'name value'"});
  expectThrowWith<DataError>(
      [&] { parseExperimentDefinition(text.substr(0, text.find("base config:")), "d"); },
      {"no 'base config:' line"});
  const std::string sweep = experimentDefinition(sweepOf(shortRunConfig()));
  expectThrowWith<DataError>(
      [&] {
        std::string t = sweep;
        t.replace(t.find("runs 6"), 6, "runs 5");  // the grid has 3 x 2 combinations
        parseExperimentDefinition(t, "d");
      },
      {"not in the form agtrack writes"});
}

TEST(ExperimentRunConfigs, SomeRunsAloneEqualTheirEntriesOfAllRuns) {
  const Config base = shortRunConfig();
  const Experiment sweep = sweepOf(base);
  const auto all = sweep.runConfigs(base, {0, 1, 2, 3, 4, 5});
  const auto some = sweep.runConfigs(base, {1, 4});
  ASSERT_EQ(some.size(), 2u);
  EXPECT_EQ(some[0].effectiveIni(), all[1].effectiveIni());
  EXPECT_EQ(some[1].effectiveIni(), all[4].effectiveIni());
  EXPECT_EQ(sweep.runLabels()[4], "mpc.horizon=12, mpc.y=[1 0; 0 1]");
  const Experiment mc = monteCarloOf(base);
  EXPECT_EQ(mc.runConfigs(base, {6})[0].effectiveIni(),
            monteCarloConfig(base, mc.monte_carlo, 6).effectiveIni());
  EXPECT_EQ(mc.runLabels()[6], "Monte Carlo run 7/7");
  const Experiment cmp = compareOf(base);
  EXPECT_EQ(cmp.runConfigs(base, {1})[0].effectiveIni(),
            applyVariant(base, "mpc_do").effectiveIni());
}

TEST(TextHash, IsFnv1aOf64Bits) {
  EXPECT_EQ(textHash(""), "cbf29ce484222325");
  EXPECT_EQ(textHash("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(textHash("foobar"), "85944171f73967e8");
}

}  // namespace
}  // namespace agtrack
