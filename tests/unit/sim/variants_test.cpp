#include "agtrack/sim/variants.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "unit/sim/experiment_test_util.hpp"

namespace agtrack {
namespace {

using testing::expectThrowWith;

struct Expected {
  const char* name;
  const char* type;
  const char* model;  // nullptr: left as in the base config
  bool observer;
};

TEST(ApplyVariant, EachPresetSetsItsControllerModelAndObserver) {
  Config base = Config::embeddedDefault();
  base.set("mpc.model=polar");  // so that "left as in the base" is visible for kanayama
  base.set("observer.enabled=false");
  const Expected expected[] = {
      {"mpc_do", "mpc", "unicycle", true},      {"mpc", "mpc", "unicycle", false},
      {"polar_mpc_do", "mpc", "polar", true},   {"polar_mpc", "mpc", "polar", false},
      {"kanayama", "kanayama", nullptr, false}, {"kanayama_do", "kanayama", nullptr, true}};
  ASSERT_EQ(knownVariants().size(), std::size(expected));
  for (const auto& e : expected) {
    const Config c = applyVariant(base, e.name);
    EXPECT_EQ(c.getString("controller", "type"), e.type) << e.name;
    EXPECT_EQ(c.getString("mpc", "model"), e.model ? e.model : "polar") << e.name;
    EXPECT_EQ(c.getBool("observer", "enabled"), e.observer) << e.name;
  }
}

TEST(ApplyVariant, OnlyControllerModelAndObserverKeysChange) {
  const Config base = Config::embeddedDefault();
  for (const auto& name : knownVariants()) {
    const Config c = applyVariant(base, name);
    for (const auto& o : c.overrides()) {
      const bool allowed = o.rfind("controller.type=", 0) == 0 || o.rfind("mpc.model=", 0) == 0 ||
                           o.rfind("observer.enabled=", 0) == 0;
      EXPECT_TRUE(allowed) << name << ": " << o;
    }
    EXPECT_EQ(c.getDouble("robot", "x0"), base.getDouble("robot", "x0"));
    EXPECT_EQ(c.getInt("simulation", "seed"), base.getInt("simulation", "seed"));
    EXPECT_EQ(c.getMatrix("disturbance", "zeta0"), base.getMatrix("disturbance", "zeta0"));
  }
}

TEST(ApplyVariant, UnknownNameListsTheKnownOnes) {
  expectThrowWith<ConfigError>([] { applyVariant(Config::embeddedDefault(), "mpc-do"); },
                               {"unknown controller variant 'mpc-do'", "did you mean 'mpc_do'",
                                "mpc_do, mpc, polar_mpc_do", "kanayama_do"});
}

TEST(VariantConfigs, VariantTheBaseCannotRunIsNamedBeforeAnythingRuns) {
  Config base = Config::embeddedDefault();
  base.set("disturbance.enabled=false");
  for (const char* key : {"z", "m", "zeta0"}) {  // no blocks left: nothing for the observer
    base.set("disturbance." + std::string(key) + "=");
  }
  const auto ok = variantConfigs(base, {"mpc", "kanayama"});
  ASSERT_EQ(ok.size(), 2u);
  EXPECT_EQ(ok[1].getString("controller", "type"), "kanayama");
  expectThrowWith<ConfigError>(
      [&] {
        variantConfigs(base, {"mpc", "kanayama_do"});
      },
      {"controller variant 'kanayama_do'", "[observer] enabled = true"});
  expectThrowWith<ConfigError>([&] { variantConfigs(base, {"pid"}); }, {"'pid'"});
}

TEST(ParseVariantList, SplitsOnCommasAndTrimsSpaces) {
  EXPECT_EQ(parseVariantList("mpc_do, kanayama ,polar_mpc"),
            (std::vector<std::string>{"mpc_do", "kanayama", "polar_mpc"}));
  EXPECT_EQ(parseVariantList("mpc"), (std::vector<std::string>{"mpc"}));
}

TEST(ParseVariantList, MalformedListsAreRejected) {
  expectThrowWith<ConfigError>([] { parseVariantList(""); }, {"empty", "known variants"});
  expectThrowWith<ConfigError>([] { parseVariantList("mpc,,kanayama"); },
                               {"empty entry", "'mpc,,kanayama'"});
  expectThrowWith<ConfigError>([] { parseVariantList("mpc,"); }, {"empty entry"});
  expectThrowWith<ConfigError>([] { parseVariantList("mpc,mpc"); }, {"'mpc' listed twice"});
  expectThrowWith<ConfigError>([] { parseVariantList("mpc,pid"); }, {"'pid'", "known variants"});
}

Metrics withSteadyError(double rms_ss) {
  Metrics m;
  m.add("rms_position_error_m_ss", rms_ss);
  m.add("control_effort", 0.0123456789012);
  return m;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(ComparisonMarkdown, RowsAreRankedBySteadyStateErrorMissingLast) {
  Metrics missing;  // no metrics at all
  const std::vector<std::string> names = {"a", "b", "c", "d"};
  const std::vector<Metrics> outcomes = {withSteadyError(0.005), withSteadyError(0.002), missing,
                                         withSteadyError(0.003)};
  const auto md = lines(comparisonMarkdown(names, outcomes));
  ASSERT_EQ(md.size(), 6u);
  EXPECT_NE(md[0].find("| rank | variant | RMS pos. ss [mm] |"), std::string::npos) << md[0];
  EXPECT_EQ(md[2].rfind("| 1 | b | 2.000 | n/a |", 0), 0u) << md[2];
  EXPECT_EQ(md[3].rfind("| 2 | d | 3.000 |", 0), 0u) << md[3];
  EXPECT_EQ(md[4].rfind("| 3 | a | 5.000 |", 0), 0u) << md[4];
  EXPECT_EQ(md[5].rfind("| 4 | c | n/a |", 0), 0u) << md[5];
  EXPECT_NE(md[2].find("| 0.0123 |"), std::string::npos) << md[2];
}

TEST(ComparisonCsv, RowsKeepTheGivenOrderWithTenSignificantDigits) {
  const auto csv =
      lines(comparisonCsv({"x", "y"}, {withSteadyError(0.005), withSteadyError(0.002)}));
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_EQ(csv[0].rfind("variant,rms_position_error_m_ss,rms_position_error_m,", 0), 0u);
  EXPECT_EQ(csv[1].rfind("x,0.005,n/a,n/a,n/a,n/a,n/a,0.0123456789,", 0), 0u) << csv[1];
  EXPECT_EQ(csv[2].rfind("y,0.002,", 0), 0u) << csv[2];
}

TEST(ComparisonMarkdown, MismatchedSizesAreRejected) {
  EXPECT_THROW(comparisonMarkdown({"a"}, {}), std::invalid_argument);
  EXPECT_THROW(comparisonCsv({}, {Metrics{}}), std::invalid_argument);
}

}  // namespace
}  // namespace agtrack
