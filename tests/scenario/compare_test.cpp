// The controller comparison on the default scenario (issue: experiments).
#include <gtest/gtest.h>

#include <algorithm>

#include "agtrack/io/config.hpp"
#include "agtrack/sim/batch.hpp"
#include "agtrack/sim/variants.hpp"

namespace agtrack {
namespace {

TEST(CompareScenario, UnicycleMpcWithObserverRanksFirstOnTheDefaultConfig) {
  const Config base = Config::embeddedDefault();
  const std::vector<std::string> names = knownVariants();
  const auto outcomes = runBatch(variantConfigs(base, names), 2);
  size_t best = 0;
  for (size_t i = 0; i < names.size(); ++i) {
    const double ss = outcomes[i].metrics.get("rms_position_error_m_ss");
    std::printf("%-14s steady-state rms %.4f mm\n", names[i].c_str(), ss * 1e3);
    if (ss < outcomes[best].metrics.get("rms_position_error_m_ss")) best = i;
  }
  EXPECT_EQ(names[best], "mpc_do");
}

}  // namespace
}  // namespace agtrack
