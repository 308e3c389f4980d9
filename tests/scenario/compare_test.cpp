// The six controller variants on the default scenario, run once: the ranking of
// doc/results.md and the claims about each variant's pair with and without the observer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "agtrack/io/config.hpp"
#include "agtrack/sim/batch.hpp"
#include "agtrack/sim/variants.hpp"

namespace agtrack {
namespace {

// Every variant of the default config, simulated once (60 s, steady state from 30 s: the
// observer needs about 30 s to reach its micrometre error, so the run is not shortened).
struct DefaultComparison {
  std::vector<std::string> names = knownVariants();
  std::vector<RunOutcome> outcomes = runBatch(variantConfigs(Config::embeddedDefault(), names), 2);

  const RunOutcome& operator[](const std::string& name) const {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) throw std::out_of_range("no variant " + name);
    return outcomes[static_cast<size_t>(it - names.begin())];
  }
  double ss(const std::string& name) const {
    return (*this)[name].metrics.get("rms_position_error_m_ss");
  }
};

TEST(CompareScenario, OnTheDefaultConfigMpcWithObserverRanksFirstAndEachObserverHelps) {
  const DefaultComparison runs;
  size_t best = 0;
  for (size_t i = 0; i < runs.names.size(); ++i) {
    std::printf("%-14s steady-state rms %.4f mm\n", runs.names[i].c_str(),
                runs.ss(runs.names[i]) * 1e3);
    if (runs.ss(runs.names[i]) < runs.ss(runs.names[best])) best = i;
  }
  EXPECT_EQ(runs.names[best], "mpc_do");

  // Unicycle MPC + DO against the MPC alone. Measured: 0.0035 mm against 2.71 mm (ratio 767).
  const double with = runs.ss("mpc_do"), without = runs.ss("mpc");
  EXPECT_LE(with, 1.5e-5);
  EXPECT_GE(without / with, 150.0);
  for (const auto& r : runs["mpc_do"].records) {
    ASSERT_EQ(r.diagnostics.solver_status, 0) << "t = " << r.t;
    ASSERT_EQ(r.diagnostics.fallback_rung, 0) << "the nominal run took a fallback at t = " << r.t;
  }

  // Kanayama + DO against Kanayama alone. Measured: 0.0217 mm against 15.18 mm (ratio 699).
  const double k_with = runs.ss("kanayama_do"), k_without = runs.ss("kanayama");
  EXPECT_GE(k_without / k_with, 150.0);
  EXPECT_GT(k_without, 3e-3);  // the disturbance really hurts without compensation
  // d_hat tracks d after the transient. Measured: rms d 0.0415, estimation error 1.19e-5.
  const Metrics& m = runs["kanayama_do"].metrics;
  const double rms_d = m.get("rms_disturbance_ss");
  const double rms_e = m.get("rms_disturbance_estimation_error_ss");
  std::printf("d: rms %.4f, estimation error rms %.2e (%.4f %%)\n", rms_d, rms_e,
              100 * rms_e / rms_d);
  EXPECT_GT(rms_d, 0.01);
  EXPECT_LT(rms_e, 1e-3 * rms_d);
}

}  // namespace
}  // namespace agtrack
