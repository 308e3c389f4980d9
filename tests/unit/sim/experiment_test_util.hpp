#pragma once
// Short runs and error-message checks shared by the experiment tests.

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include "agtrack/io/config.hpp"
#include "test_util.hpp"

namespace agtrack {
namespace testing {

/// The default scenario cut to 2 s (100 steps) with timing off, so runs are fast and outputs
/// bit-identical between identical runs.
inline Config shortRunConfig() {
  Config c = Config::embeddedDefault();
  c.set("simulation.duration_s=2");
  c.set("metrics.steady_state_start_s=1");
  c.set("output.record_timing=false");
  return c;
}

using test::expectThrowWith;

}  // namespace testing
}  // namespace agtrack
