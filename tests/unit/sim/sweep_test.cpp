#include "agtrack/sim/sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "unit/sim/experiment_test_util.hpp"

namespace agtrack {
namespace {

using testing::expectThrowWith;
using testing::shortRunConfig;
using Values = std::vector<std::string>;

TEST(ParseGridAxis, SplitsValuesOnCommasAndTrimsSpaces) {
  const GridAxis a = parseGridAxis("mpc.horizon=10,20, 30 ");
  EXPECT_EQ(a.key, "mpc.horizon");
  EXPECT_EQ(a.values, (Values{"10", "20", "30"}));
  EXPECT_EQ(parseGridAxis("observer.enabled=true").values, (Values{"true"}));
}

TEST(ParseGridAxis, CommasInsideBracketsDoNotSplit) {
  EXPECT_EQ(parseGridAxis("mpc.y=[0.1 0; 0 0.1],[1 0; 0 1]").values,
            (Values{"[0.1 0; 0 0.1]", "[1 0; 0 1]"}));
  EXPECT_EQ(parseGridAxis("mpc.du_max=[0.05, 0.2], [0.1, 0.4]").values,
            (Values{"[0.05, 0.2]", "[0.1, 0.4]"}));
}

TEST(ParseGridAxis, MalformedEntriesAreRejected) {
  expectThrowWith<ConfigError>([] { parseGridAxis("mpc.horizon"); },
                               {"'mpc.horizon'", "section.key=v1,v2", "no '='"});
  expectThrowWith<ConfigError>([] { parseGridAxis("horizon=1,2"); }, {"section.key", "'horizon'"});
  expectThrowWith<ConfigError>([] { parseGridAxis(".horizon=1"); }, {"section.key"});
  expectThrowWith<ConfigError>([] { parseGridAxis("mpc.=1"); }, {"section.key"});
  expectThrowWith<ConfigError>([] { parseGridAxis("mpc.horizon="); }, {"value 1 is empty"});
  expectThrowWith<ConfigError>([] { parseGridAxis("mpc.horizon=1,,2"); }, {"value 2 is empty"});
  expectThrowWith<ConfigError>([] { parseGridAxis("mpc.horizon=1,2,"); }, {"value 3 is empty"});
  expectThrowWith<ConfigError>([] { parseGridAxis("mpc.y=[1 0; 0 1"); },
                               {"'[' without a matching ']'"});
  expectThrowWith<ConfigError>([] { parseGridAxis("mpc.y=1 0]"); }, {"']' without a matching '['"});
  expectThrowWith<ConfigError>([] { parseGridAxis("mpc.horizon=5,5"); }, {"'5' is listed twice"});
  expectThrowWith<ConfigError>([] { parseGridAxis("mpc.horizon=5,6\n7"); },
                               {"value 2 holds a line break"});
}

TEST(GridAssignments, CartesianProductWithTheLastAxisFastest) {
  const auto g = gridAssignments({{"a.x", {"1", "2"}}, {"b.y", {"p", "q", "r"}}});
  const std::vector<Values> expected = {{"a.x=1", "b.y=p"}, {"a.x=1", "b.y=q"}, {"a.x=1", "b.y=r"},
                                        {"a.x=2", "b.y=p"}, {"a.x=2", "b.y=q"}, {"a.x=2", "b.y=r"}};
  EXPECT_EQ(g, expected);
  EXPECT_EQ(gridAssignments({}), (std::vector<Values>{Values{}}));
}

TEST(GridAssignments, GridsOfMoreThanTheRunLimitAreRejectedBeforeExpansion) {
  const GridAxis ten = {"a.x", {"0", "1", "2", "3", "4", "5", "6", "7", "8", "9"}};
  std::vector<GridAxis> axes;
  for (const char* key : {"a.x", "b.x", "c.x", "d.x", "e.x"}) axes.push_back({key, ten.values});
  EXPECT_EQ(gridAssignments(axes).size(), 100000u);  // exactly kMaxBatchRuns
  axes.push_back({"f.x", {"0", "1"}});
  expectThrowWith<ConfigError>([&] { gridAssignments(axes); },
                               {"200000 combinations", "100000 runs"});
  for (const char* key : {"g.x", "h.x", "i.x", "j.x", "k.x", "l.x", "m.x", "n.x", "o.x"}) {
    axes.push_back({key, ten.values});  // 2e14 combinations: refused without building them
  }
  expectThrowWith<ConfigError>([&] { gridAssignments(axes); }, {"2e+14 combinations"});
}

TEST(GridAssignments, RepeatedKeyIsRejected) {
  expectThrowWith<ConfigError>(
      [] {
        gridAssignments({{"mpc.horizon", {"1"}}, {"mpc.horizon", {"2"}}});
      },
      {"'mpc.horizon' is swept twice"});
}

TEST(GridConfigs, EachCombinationIsAppliedToACopy) {
  const Config base = shortRunConfig();
  const auto configs =
      gridConfigs(base, gridAssignments({parseGridAxis("mpc.horizon=5,8"),
                                         parseGridAxis("mpc.y=[0.1 0; 0 0.1],[1 0; 0 1]")}));
  ASSERT_EQ(configs.size(), 4u);
  EXPECT_EQ(configs[1].getInt("mpc", "horizon"), 5);
  EXPECT_DOUBLE_EQ(configs[1].getMatrix("mpc", "y")(0, 0), 1.0);
  EXPECT_EQ(configs[2].getInt("mpc", "horizon"), 8);
  EXPECT_DOUBLE_EQ(configs[2].getMatrix("mpc", "y")(1, 1), 0.1);
  EXPECT_EQ(base.getInt("mpc", "horizon"), 20);
}

TEST(GridConfigs, InvalidCombinationIsNamedBeforeAnythingRuns) {
  const Config base = shortRunConfig();
  expectThrowWith<ConfigError>(
      [&] { gridConfigs(base, gridAssignments({parseGridAxis("mpc.horizon=5,-1")})); },
      {"sweep combination 2/2 (mpc.horizon=-1)", "horizon"});
  // Each value valid alone; the second breaks steady_state_start_s < duration_s.
  expectThrowWith<ConfigError>(
      [&] {
        gridConfigs(base, gridAssignments({parseGridAxis("metrics.steady_state_start_s=1,5")}));
      },
      {"combination 2/2 (metrics.steady_state_start_s=5)", "below duration_s"});
  expectThrowWith<ConfigError>(
      [&] { gridConfigs(base, gridAssignments({parseGridAxis("mpc.horizn=5")})); },
      {"combination 1/1 (mpc.horizn=5)", "horizn"});
}

TEST(GridConfig, OneCombinationAloneEqualsItsEntryOfTheGridAndKeepsItsIndex) {
  const Config base = shortRunConfig();
  const auto assignments = gridAssignments({parseGridAxis("mpc.horizon=5,8,-1")});
  EXPECT_EQ(gridConfig(base, assignments, 1).effectiveIni(),
            gridConfigs(base, {assignments[0], assignments[1]})[1].effectiveIni());
  expectThrowWith<ConfigError>([&] { gridConfig(base, assignments, 2); },
                               {"sweep combination 3/3 (mpc.horizon=-1)"});
}

TEST(ParetoFront, KnownExample) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::array<double, 3>> points = {
      {1, 1, 1},    // front
      {2, 2, 2},    // dominated by the first
      {0, 5, 5},    // front: best first coordinate
      {1, 1, 1},    // equal to the first: neither dominates
      {1, 1, 2},    // dominated (worse only in the third)
      {nan, 0, 0},  // never on the front, dominates nothing
      {5, 0.5, 9},  // front: best second coordinate among finite points
  };
  EXPECT_EQ(paretoFront(points), (std::vector<bool>{true, false, true, true, false, false, true}));
  EXPECT_TRUE(paretoFront({}).empty());
}

Metrics outcome(double rms_ss, double effort, double solve) {
  Metrics m;
  m.add("rms_position_error_m_ss", rms_ss);
  m.add("control_effort", effort);
  m.add("solve_time_median_s", solve);
  return m;
}

TEST(SweepTables, KeysLeadAndTheParetoRowsAreMarked) {
  const std::vector<GridAxis> axes = {{"mpc.horizon", {"5", "8"}}};
  const auto assignments = gridAssignments(axes);
  const std::vector<Metrics> outcomes = {outcome(0.002, 1.0, 0.001), outcome(0.003, 2.0, 0.002)};
  const std::string md = sweepMarkdown(axes, assignments, outcomes);
  EXPECT_EQ(md.rfind("| mpc.horizon | RMS pos. ss [mm] |", 0), 0u) << md;
  EXPECT_NE(md.find("| 5 | 2.000 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1.000 | n/a | * |\n| 8 | 3.000 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 2.000 | n/a |  |\n"), std::string::npos) << md;
  const std::string csv = sweepCsv(axes, assignments, outcomes);
  std::istringstream in(csv);
  std::string header, row1, row2;
  std::getline(in, header);
  std::getline(in, row1);
  std::getline(in, row2);
  EXPECT_EQ(header.rfind("mpc.horizon,rms_position_error_m_ss,", 0), 0u) << header;
  EXPECT_EQ(row1.rfind("5,0.002,n/a,", 0), 0u) << row1;
  EXPECT_EQ(row1.substr(row1.size() - 2), ",1");
  EXPECT_EQ(row2.substr(row2.size() - 2), ",0");
}

TEST(SweepTables, CsvQuotesValuesWithCommas) {
  const std::vector<GridAxis> axes = {parseGridAxis("mpc.du_max=[0.05, 0.2]")};
  const std::string csv = sweepCsv(axes, gridAssignments(axes), {outcome(0.002, 1.0, 0.001)});
  EXPECT_NE(csv.find("\n\"[0.05, 0.2]\",0.002,"), std::string::npos) << csv;
}

}  // namespace
}  // namespace agtrack
