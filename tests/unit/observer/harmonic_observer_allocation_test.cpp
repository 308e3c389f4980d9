// The per-step calls of the exosystem, the observer and the feed-forward must not touch the heap
// (STYLE.md: no allocation in the control loop). glibc lets an executable interpose malloc; this
// file forwards every call to glibc's own __libc_malloc and counts the calls made while a test
// has armed the counter. operator new and Eigen's aligned_malloc both end in malloc. Under
// AddressSanitizer, whose allocator must own every block, the sanitizer's allocation hook counts
// instead (interposing malloc there hands ASan foreign blocks and aborts at start-up).

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdlib>

#include "agtrack/observer/feedforward.hpp"
#include "agtrack/observer/harmonic_observer.hpp"

namespace {
// Plain globals, not thread_local: malloc can run before TLS of the executable is usable.
volatile bool g_counting = false;
volatile long g_allocations = 0;
}  // namespace

#ifdef AGTRACK_SANITIZE
#include <sanitizer/allocator_interface.h>

namespace {
void countAllocation(const volatile void*, std::size_t) {
  if (g_counting) g_allocations = g_allocations + 1;
}
void ignoreFree(const volatile void*) {}
[[maybe_unused]] const int kHooksInstalled =
    __sanitizer_install_malloc_and_free_hooks(countAllocation, ignoreFree);
}  // namespace
#else
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* __libc_realloc(void* ptr, std::size_t size);

extern "C" void* malloc(std::size_t size) noexcept {
  if (g_counting) g_allocations = g_allocations + 1;
  return __libc_malloc(size);
}

extern "C" void* realloc(void* ptr, std::size_t size) noexcept {
  if (g_counting) g_allocations = g_allocations + 1;
  return __libc_realloc(ptr, size);
}
#endif

namespace agtrack {
namespace {

constexpr double kT = 0.02;

// Runs `steps` closed-loop-like observer steps and returns the number of heap allocations.
long allocationsPerRun(ObserverOptions::Gain gain, int output_dim, int steps) {
  Exosystem exo(paperDisturbanceBlocks({0.1, 0.0}));
  ObserverOptions o;
  o.gain = gain;
  HarmonicObserver obs(exo, output_dim, o);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(output_dim);
  Eigen::VectorXd H = Eigen::VectorXd::Constant(output_dim, kT);
  obs.update(y, H);  // kFixed designs its gain here; not part of the steady loop
  double sink = 0.0;
  g_allocations = 0;
  g_counting = true;
  for (int k = 0; k < steps; ++k) {
    H(0) = kT * std::cos(0.01 * k);
    y = H * exo.output();
    obs.update(y, H);
    exo.step();
    sink += obs.estimate() + obs.harmonicEstimate(k % 6) + obs.gainNorm();
    sink += velocityFeedforward(Eigen::Vector2d(1.0, 1.0), obs.estimate())(0);
    sink += polarFeedforward(0.1 * k, kT, Eigen::Vector2d::Constant(obs.estimate()), 0.1).u_d(1);
  }
  g_counting = false;
  EXPECT_TRUE(std::isfinite(sink));
  return g_allocations;
}

TEST(HarmonicObserverAllocation, CounterSeesHeapAllocations) {
  // Guards the test itself: if interposition did not work, the zero counts below mean nothing.
  g_allocations = 0;
  g_counting = true;
  Eigen::VectorXd v = Eigen::VectorXd::Zero(1000);
  g_counting = false;
  EXPECT_GE(g_allocations, 1);
  EXPECT_EQ(v.size(), 1000);
}

TEST(HarmonicObserverAllocation, KalmanStepsDoNotAllocate) {
  EXPECT_EQ(allocationsPerRun(ObserverOptions::Gain::kKalman, 3, 200), 0);
  EXPECT_EQ(allocationsPerRun(ObserverOptions::Gain::kKalman, 2, 200), 0);
}

TEST(HarmonicObserverAllocation, FixedGainStepsDoNotAllocate) {
  EXPECT_EQ(allocationsPerRun(ObserverOptions::Gain::kFixed, 3, 200), 0);
}

}  // namespace
}  // namespace agtrack

namespace agtrack {
namespace {

// The bias mode and the frequency estimator (extended Kalman filter) with a 3 x 2 H and the
// horizon forecast the planned feed-forward asks for every step.
TEST(HarmonicObserverAllocation, CopingStepsAndForecastsDoNotAllocate) {
  Exosystem exo(paperDisturbanceBlocks({0.1, 0.0}));
  ObserverOptions o;
  o.bias_state = true;
  o.adapt_frequency = true;
  o.block_process_std = 1e-5;
  HarmonicObserver obs(exo, 3, o);
  Eigen::Matrix<double, 3, 2> H = Eigen::Matrix<double, 3, 2>::Zero();
  Eigen::Vector3d y = Eigen::Vector3d::Zero();
  Eigen::Matrix2Xd forecast(2, 20);
  double sink = 0.0;
  g_allocations = 0;
  g_counting = true;
  for (int k = 0; k < 200; ++k) {
    H << kT * std::cos(0.01 * k), 0.0, kT * std::sin(0.01 * k), 0.0, 0.0, kT;
    y = H * Eigen::Vector2d::Constant(exo.output());
    obs.update(y, H);
    exo.step();
    obs.channelForecast(20, 1, forecast);
    sink += obs.channelEstimate().sum() + forecast.sum() + obs.frequencyScale();
  }
  g_counting = false;
  EXPECT_TRUE(std::isfinite(sink));
  EXPECT_EQ(g_allocations, 0);
}

}  // namespace
}  // namespace agtrack
