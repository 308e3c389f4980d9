#include "agtrack/io/config.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "agtrack/io/options.hpp"
#include "agtrack/sim/scenario.hpp"
#include "test_util.hpp"

namespace agtrack {
namespace {

// Expects `f` to throw ConfigError whose message contains every fragment.
template <typename F>
void expectConfigError(F&& f, std::initializer_list<const char*> fragments) {
  test::expectThrowWith<ConfigError>(std::forward<F>(f), fragments);
}

Config load(const std::string& text) { return Config::fromText(text, "test.ini"); }

TEST(Config, EmbeddedDefaultLoadsAndMatchesTheShippedFile) {
  const Config c = Config::embeddedDefault();
  EXPECT_DOUBLE_EQ(c.getDouble("simulation", "period_s"), 0.02);
  EXPECT_DOUBLE_EQ(c.getDouble("robot", "x0"), 0.4);
  const Config shipped = Config::fromFile(std::string(AGTRACK_SOURCE_DIR) + "/config/default.ini");
  // Compare everything but the "source:" line.
  auto body = [](const std::string& s) { return s.substr(s.find('\n', s.find("source:"))); };
  EXPECT_EQ(body(c.effectiveIni()), body(shipped.effectiveIni()));
}

TEST(Config, EveryShippedConfigLoads) {
  for (const char* name : {"default.ini", "paper_circle.ini", "robust_circle.ini"}) {
    EXPECT_NO_THROW(Config::fromFile(std::string(AGTRACK_SOURCE_DIR) + "/config/" + name)) << name;
  }
}

TEST(Config, MissingFileIsAnErrorNamingThePath) {
  expectConfigError([] { Config::fromFile("/nonexistent/agtrack.ini"); },
                    {"/nonexistent/agtrack.ini", "cannot open"});
}

TEST(Config, UnknownSectionSuggestsTheClosestOne) {
  expectConfigError([] { load("[simulaton]\nperiod_s = 0.01\n"); },
                    {"test.ini", "unknown section [simulaton]", "did you mean 'simulation'"});
}

TEST(Config, UnknownKeySuggestsTheClosestOne) {
  expectConfigError([] { load("[robot]\nvmax = 1\n"); },
                    {"test.ini:2 [robot] vmax", "unknown key", "did you mean 'v_max'"});
}

TEST(Config, MalformedNumbersAreRejected) {
  expectConfigError([] { load("[robot]\nv_max = abc\n"); }, {"[robot] v_max", "'abc'", "number"});
  expectConfigError([] { load("[robot]\nv_max = 0.5m\n"); }, {"'0.5m'", "not a number"});
  expectConfigError([] { load("[robot]\nv_max = nan\n"); }, {"'nan'", "finite"});
  expectConfigError([] { load("[robot]\nv_max = 1 # comment\n"); }, {"not a number"});
}

TEST(Config, NonIntegerForAnIntegerIsRejected) {
  expectConfigError([] { load("[simulation]\nseed = 3.7\n"); },
                    {"[simulation] seed", "'3.7'", "not an integer"});
}

TEST(Config, OutOfRangeNamesTheExpectedRange) {
  expectConfigError([] { load("[simulation]\nperiod_s = 0\n"); },
                    {"period_s", "out of range", "in [0.001, 1]"});
  expectConfigError([] { load("[robot]\ndelay_s = 11\n"); }, {"delay_s", "in [0, 10]"});
}

TEST(Config, EmptyValueIsRejected) {
  expectConfigError([] { load("[robot]\nv_max =\n"); }, {"v_max", "empty value"});
}

TEST(Config, ChoiceMustBeKnown) {
  expectConfigError([] { load("[reference]\ntype = spiral\n"); },
                    {"[reference] type", "'spiral'", "one of: circle lemniscate line s_curve"});
}

TEST(Config, BooleansAreStrict) {
  expectConfigError([] { load("[output]\nrawlog = maybe\n"); }, {"rawlog", "boolean"});
  EXPECT_FALSE(load("[output]\nrawlog = false\n").getBool("output", "rawlog"));
}

TEST(Config, KeyBeforeAnySectionIsRejected) {
  expectConfigError([] { load("period_s = 0.1\n[simulation]\n"); }, {"before any [section]"});
}

TEST(Config, InlineCommentsDefinesAndCaseInsensitiveKeysWork) {
  const Config c = load(
      "// a comment line with = sign\n@define SPEED 0.3\n[Reference]\nV = ${SPEED}  // inline\n");
  EXPECT_DOUBLE_EQ(c.getDouble("reference", "v"), 0.3);
}

TEST(Config, OverridesAreValidatedAndRecorded) {
  Config c = load("[robot]\nv_max = 0.5\n");
  c.set("robot.v_max=0.25");
  EXPECT_DOUBLE_EQ(c.getDouble("robot", "v_max"), 0.25);
  ASSERT_EQ(c.overrides().size(), 1u);
  EXPECT_NE(c.effectiveIni().find("--set robot.v_max=0.25"), std::string::npos);
  expectConfigError([&] { c.set("robot.v_max"); }, {"expected section.key=value"});
  expectConfigError([&] { c.set("robt.v_max=1"); }, {"unknown section", "did you mean 'robot'"});
  expectConfigError([&] { c.set("robot.v_max=fast"); }, {"--set robot.v_max", "'fast'"});
}

TEST(Config, EffectiveIniLoadsBackToTheSameValues) {
  Config c = load("[robot]\nv_max = 0.33\n[reference]\ntype = lemniscate\n");
  c.set("simulation.seed=42");
  const Config back = Config::fromText(c.effectiveIni(), "effective.ini");
  EXPECT_DOUBLE_EQ(back.getDouble("robot", "v_max"), 0.33);
  EXPECT_EQ(back.getString("reference", "type"), "lemniscate");
  EXPECT_EQ(back.getInt("simulation", "seed"), 42);
  for (const auto& d : optionDefinitions()) {
    EXPECT_EQ(back.isSet(d.section, d.key), c.isSet(d.section, d.key)) << d.key;
  }
}

TEST(ValueParsers, VectorsAndMatricesHaveStrictShapes) {
  EXPECT_EQ(parseVector("[1 2 3]", "v").size(), 3);
  EXPECT_EQ(parseVector("1, 2", "v").size(), 2);
  const Eigen::MatrixXd m = parseMatrix("[1 2; 3 4]", "m");
  EXPECT_EQ(m.rows(), 2);
  EXPECT_DOUBLE_EQ(m(1, 0), 3.0);
  EXPECT_THROW(parseMatrix("[1 2; 3]", "m"), ConfigError);
  EXPECT_THROW(parseMatrix("1 2; 3 4", "m"), ConfigError);
  EXPECT_THROW(parseVector("[1 2", "v"), ConfigError);
  EXPECT_THROW(parseVector("[]", "v"), ConfigError);
  EXPECT_THROW(parseVector("[1 x]", "v"), ConfigError);
}

TEST(ValueParsers, CommaListsSplitOutsideBracketsAndKeepEmptyItems) {
  using Items = std::vector<std::string>;
  EXPECT_EQ(splitCommaList(" a , [1, 2] ,b", "l"), (Items{"a", "[1, 2]", "b"}));
  EXPECT_EQ(splitCommaList(",,tcp://[::1]:5555", "l"), (Items{"", "", "tcp://[::1]:5555"}));
  EXPECT_EQ(splitCommaList("", "l"), (Items{""}));
  EXPECT_EQ(splitCommaList("a,", "l"), (Items{"a", ""}));
  test::expectThrowWith<ConfigError>([] { splitCommaList("a, [1, 2", "sweep x"); },
                                     {"sweep x: '[' without a matching ']'"});
  test::expectThrowWith<ConfigError>([] { splitCommaList("a], b", "sweep x"); },
                                     {"sweep x: ']' without a matching '['"});
}

TEST(ValueParsers, EmptyAndDegenerateLiteralsAreErrorsNotCrashes) {
  for (const char* text : {"[]", "[ ]", "[", "]", ""}) {
    test::expectThrowWith<ConfigError>([&] { parseMatrix(text, "mpc.v"); }, {"mpc.v"});
  }
  test::expectThrowWith<ConfigError>([] { parseMatrix("[;]", "m"); }, {"empty row"});
  test::expectThrowWith<ConfigError>([] { parseMatrix("[1 0; 0 1;]", "m"); }, {"empty row"});
  test::expectThrowWith<ConfigError>([] { parseMatrix("[[1 0; 0 1]]", "m"); }, {"bracket"});
  for (const char* text : {"1,,2", ",1", "1,", "[1 , , 2]"}) {
    test::expectThrowWith<ConfigError>([&] { parseVector(text, "v"); }, {"empty entry"});
  }
}

// Every number a user can type derives a count, a scale or a state: an unbounded one can make a
// run hang, exhaust memory or end in non-finite results, so the registry bounds them all.
TEST(OptionTable, EveryNumberHasAFiniteRange) {
  for (const auto& d : optionDefinitions()) {
    const bool numeric = d.kind == OptionKind::kDouble || d.kind == OptionKind::kInt ||
                         d.kind == OptionKind::kVector || d.kind == OptionKind::kMatrix;
    if (!numeric) continue;
    EXPECT_TRUE(std::isfinite(d.min) && std::isfinite(d.max))
        << d.section << "." << d.key << ": " << describeExpected(d);
  }
}

TEST(OptionTable, EveryDefaultIsInItsRange) {
  for (const auto& d : optionDefinitions()) {
    EXPECT_NO_THROW(load("[" + d.section + "]\n" + d.key + " = " + d.default_value + "\n"))
        << d.section << "." << d.key << " = " << d.default_value;
  }
}

TEST(ClosestMatch, FindsNearMissesOnly) {
  EXPECT_EQ(closestMatch("perod_s", {"period_s", "duration_s"}), "period_s");
  EXPECT_EQ(closestMatch("zzzzzz", {"period_s", "duration_s"}), "");
}

TEST(OptionsReference, ListsEveryOption) {
  const std::string md = optionsReferenceMarkdown();
  for (const auto& d : optionDefinitions()) {
    EXPECT_NE(md.find("| `" + d.key + "` |"), std::string::npos) << d.key;
  }
}

}  // namespace
}  // namespace agtrack

namespace agtrack {
namespace {

Config withDisturbance(const std::string& extra) {
  return Config::fromText("[disturbance]\nenabled = true\n" + extra, "d.ini");
}

TEST(DisturbanceConfig, PaperBlocksLoadFromTheDefault) {
  const Config c = Config::embeddedDefault();
  const DisturbanceOptions d = disturbanceFromConfig(c, 0.02);
  ASSERT_EQ(d.blocks.size(), 6u);
  EXPECT_DOUBLE_EQ(d.blocks[4].M(0), 1.6);
  EXPECT_DOUBLE_EQ(d.blocks[5].Z(0, 1), -0.24);
  EXPECT_DOUBLE_EQ(d.blocks[0].zeta0(0), 0.05);
}

TEST(DisturbanceConfig, FrequencyBlocksConvertWithThePeriod) {
  const Config c = withDisturbance("freq_radps = [1.0]\ndecay_per_s = [0.5]\nm = [1 0]\n");
  const DisturbanceOptions d = disturbanceFromConfig(c, 0.02);
  ASSERT_EQ(d.blocks.size(), 1u);
  EXPECT_NEAR(d.blocks[0].Z(1, 0), std::exp(-0.01) * std::sin(0.02), 1e-15);
}

TEST(DisturbanceConfig, BadBlocksAreClearErrors) {
  expectConfigError(
      [] { disturbanceFromConfig(withDisturbance("z = [1.01 0; 0 1.01]\nm = [1 0]\n"), 0.02); },
      {"d.ini", "block 1", "spectral radius", "allow_unstable"});
  expectConfigError([] { disturbanceFromConfig(withDisturbance("z = [1 0; 0 1]\n"), 0.02); },
                    {"d.ini [disturbance]", "m is missing"});
  expectConfigError(
      [] {
        disturbanceFromConfig(withDisturbance("z = [1 0; 0 1]\nfreq_radps = [1]\nm = [1 1]\n"),
                              0.02);
      },
      {"either freq_radps or z"});
  expectConfigError(
      [] { disturbanceFromConfig(withDisturbance("z = [1 0; 0 1; 1 0]\nm = [1 1]\n"), 0.02); },
      {"z has 3 rows", "stacked"});
  expectConfigError(
      [] { disturbanceFromConfig(withDisturbance("freq_radps = [1 2]\nm = [1 1]\n"), 0.02); },
      {"m has 1 rows but the model has 2 blocks"});
  expectConfigError(
      [] {
        disturbanceFromConfig(
            withDisturbance("freq_radps = [1 2]\nm = [1 1; 1 0]\nzeta0 = [0 1; 1 0; 1 1]\n"), 0.02);
      },
      {"zeta0 has 3 rows but the model has 2 blocks"});
  expectConfigError([] { disturbanceFromConfig(withDisturbance("m = [1 1]\n"), 0.02); },
                    {"m is set but no block is"});
  expectConfigError([] { disturbanceFromConfig(withDisturbance(""), 0.02); },
                    {"no block is defined"});
  expectConfigError([] { withDisturbance("z = [1 0 0; 0 1 0]\n"); }, {"z", "2x3", "x2"});
  // The numbered keys before 0.2 name their replacement.
  expectConfigError([] { withDisturbance("z3 = [1 0; 0 1]\n"); },
                    {"d.ini:3", "z3", "rows 5-6 of `z`", "doc/migration.md"});
  expectConfigError([] { withDisturbance("zeta0_2 = [1 0]\n"); }, {"row 2 of `zeta0`"});
  expectConfigError([] { withDisturbance("freq_radps_12 = 1\n"); }, {"entry 12 of `freq_radps`"});
}

TEST(DisturbanceConfig, UnobservableObserverModelIsRefused) {
  Config c =
      withDisturbance("freq_radps = [1.0 1.0]\nm = [1 0; 0 1]\n[observer]\nenabled = true\n");
  expectConfigError([&] { observerFromConfig(c, observerBeliefFromConfig(c), 3); },
                    {"d.ini", "blocks 1 and 2", "same frequency"});
}

TEST(DisturbanceConfig, ErrorStateChannelWithThePoseInnovationIsRefused) {
  Config c = Config::embeddedDefault();
  c.set("controller.type=kanayama");
  c.set("disturbance.channel=error_state");
  c.set("observer.innovation=pose");
  expectConfigError([&] { buildScenario(c); }, {"innovation = pose", "error_state", "polar"});
  c.set("observer.innovation=auto");  // the polar innovation, where the disturbance enters
  EXPECT_NO_THROW(buildScenario(c));
}

TEST(DisturbanceConfig, PlantOnlyTermsAreCheckedByKey) {
  expectConfigError([] { withDisturbance("noise_std = [-0.1 0]\n"); },
                    {"d.ini", "[disturbance] noise_std", "out of range"});
  expectConfigError([] { withDisturbance("frequency_scale = 0\n"); },
                    {"[disturbance] frequency_scale", "out of range", "(0, 10]"});
  expectConfigError([] { withDisturbance("noise_bandwidth_hz = 0\n"); },
                    {"[disturbance] noise_bandwidth_hz", "out of range"});
  const Config mismatched = withDisturbance(
      "z = [0.9998 -0.02; 0.02 0.9998]\nm = [1 1]\nunmodeled_freq_radps = [3 4]\n"
      "unmodeled_amplitude = [0.1]\n");
  expectConfigError(
      [&] { disturbanceFromConfig(mismatched, 0.02); },
      {"d.ini", "disturbance.unmodeled_amplitude", "has 1 entries", "unmodeled_freq_radps has 2"});
}

TEST(ObserverConfig, BandThatExcludesTheNominalIsRefused) {
  for (const char* band : {"[1.05 1.3]", "[0.7 0.95]"}) {
    Config c = Config::embeddedDefault();
    c.set(std::string("observer.frequency_band=") + band);
    expectConfigError([&] { buildController(c); },
                      {"observer.frequency_band", "must contain the nominal"});
  }
}

TEST(ObserverConfig, OwnModelNeedsExactlyOneBlockDescription) {
  Config c = Config::embeddedDefault();
  c.set("observer.model=own");
  expectConfigError([&] { buildController(c); }, {"[observer]", "exactly one of freq_radps or z"});
  c.set("observer.freq_radps=[1 2]");
  c.set("observer.decay_per_s=[0]");
  expectConfigError([&] { buildController(c); },
                    {"[observer]", "decay_per_s has 1 entries but freq_radps has 2"});
  c.set("observer.decay_per_s=[0 0]");
  c.set("observer.m=[1 0]");
  expectConfigError([&] { buildController(c); }, {"m has 1 rows but the model has 2 blocks"});
  c.set("observer.m=[1 0; 0 1]");
  EXPECT_NO_THROW(buildController(c));
  c.set("observer.freq_radps=[1 1]");  // two equal frequencies cannot be told apart
  expectConfigError([&] { buildController(c); }, {"observer model block", "same frequency"});
}

TEST(ObserverConfig, OwnModelFromStackedTransitions) {
  Config c = Config::embeddedDefault();
  c.set("observer.model=own");
  c.set("observer.z=[0.9998 -0.02; 0.02 0.9998; 0.9992 -0.04; 0.04 0.9992]");
  c.set("observer.m=[0.2 0.2; 0.8 0.8]");
  const auto controller = buildController(c);
  EXPECT_EQ(controller->name(), "mpc-unicycle+do");
  c.set("observer.z=[0.9998 -0.02; 0.02 0.9998; 0.9992 -0.04]");
  expectConfigError([&] { buildController(c); }, {"[observer] z has 3 rows"});
}

}  // namespace
}  // namespace agtrack
