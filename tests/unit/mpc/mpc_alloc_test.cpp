// ModelPredictiveController::step must not allocate on the C++ heap once warmed up (STYLE.md:
// no heap allocation in the per-step control loop). Counted by replacing the global operator new
// for this test binary. NLopt's own C-level malloc inside nlopt_optimize (SLSQP workspace) is not
// visible here and not under our control.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "agtrack/io/config.hpp"
#include "agtrack/model/unicycle.hpp"
#include "agtrack/mpc/mpc.hpp"
#include "agtrack/reference/reference.hpp"
#include "agtrack/tracker.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
// The nothrow form too, or the runtime's (AddressSanitizer's) would hand this delete its blocks.
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(size == 0 ? 1 : size);
}
// GCC 12 at -O1 sees malloc'ed blocks of the replaced operator new reach free() through the
// replaced delete and warns of a mismatch that is the very point of the replacement.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace agtrack {
namespace {

// Allocations in steps 2..49 (returned) and in steps 0..1 (warm_up: the backend creates its
// nlopt::opt there, so a positive count shows the counter works).
long allocationsDuringSteps(const MpcOptions& options, long* warm_up = nullptr) {
  constexpr double kT = 0.02;
  ModelPredictiveController mpc(options, kT);
  const CircleReference circle(Pose2(0.0, 0.0, 0.0), 0.3, 0.3);
  std::vector<ReferenceSample> preview;
  Pose2 pose(0.0, 0.02, 0.05);
  Twist2 u(0.3, 0.3);
  long during = 0, first = 0;
  for (int k = 0; k < 50; ++k) {
    MpcInput in;
    in.t = k * kT;
    in.reference = circle.at(in.t);
    circle.preview(in.t, kT, options.horizon, preview);
    in.preview = &preview;
    in.pose = pose;
    in.u_prev = u;
    const long before = g_allocations.load();
    const MpcResult r = mpc.step(in);
    (k >= 2 ? during : first) += g_allocations.load() - before;
    EXPECT_EQ(r.fallback_rung, kRungSolved);
    u = r.u_m;
    pose = unicycleStep(pose, u, kT, Integration::kEuler);
  }
  if (warm_up) *warm_up = first;
  return during;
}

TEST(ModelPredictiveControllerAllocation, StepDoesNotAllocateAfterWarmUpReducedPreconditioned) {
  long warm_up = 0;
  EXPECT_EQ(allocationsDuringSteps(MpcOptions{}, &warm_up), 0);
  EXPECT_GT(warm_up, 0);
}

TEST(ModelPredictiveControllerAllocation, StepDoesNotAllocateAfterWarmUpLiteralWithStateBounds) {
  MpcOptions o;
  o.formulation = MpcFormulation::kLiteral;
  o.state_bounds = true;
  EXPECT_EQ(allocationsDuringSteps(o), 0);
}

TEST(ModelPredictiveControllerAllocation, StepDoesNotAllocateAfterWarmUpLbfgsFiniteDifference) {
  MpcOptions o;
  o.algorithm = MpcAlgorithm::kLbfgs;
  o.gradient = MpcGradient::kFiniteDifference;
  EXPECT_EQ(allocationsDuringSteps(o), 0);
}

// The whole controller behind the library API (default config: MPC with the planned
// feed-forward of the Kalman-gain observer), as a robot's program calls it.
TEST(TrackerAllocation, StepDoesNotAllocateAfterWarmUpWithTheDefaultController) {
  const long before_construction = g_allocations.load();
  Tracker tracker(Config::embeddedDefault());
  EXPECT_GT(g_allocations.load(), before_construction);  // the counter counts
  const CircleReference circle(Pose2(0.0, 0.0, 0.0), 0.08, 0.1);
  Pose2 pose(0.4, 0.1, 0.0);
  TrackerInput in;
  long during = 0;
  for (int k = 0; k < 50; ++k) {
    in.t = k * tracker.period();
    in.pose = pose;
    in.target = circle.at(in.t);
    const long before = g_allocations.load();
    const TrackerOutput out = tracker.step(in);
    if (k >= 2) during += g_allocations.load() - before;
    ASSERT_EQ(out.status, TrackerStatus::kOk);
    in.applied = out.command;
    pose = unicycleStep(pose, out.command, tracker.period(), Integration::kExactArc);
  }
  EXPECT_EQ(during, 0);
}

}  // namespace
}  // namespace agtrack
