#include "agtrack/control/hybrid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "agtrack/model/unicycle.hpp"

namespace agtrack {
namespace {

constexpr double kT = 0.02;

// A feedback law that always asks for the same u_m.
class ConstantLaw final : public Controller {
 public:
  explicit ConstantLaw(const Twist2& u) : u_(u) {}
  Twist2 compute(const ControlContext&, ControlDiagnostics&) override { return u_; }
  std::string name() const override { return "constant"; }

 private:
  Twist2 u_;
};

// One harmonic at 1 rad/s, amplitude 0.05 m/s, entering both channels (D = [1, 1]).
Exosystem slowHarmonic() {
  return Exosystem({harmonicFromFrequency(1.0, 0.0, kT, {1.0, 0.0}, {0.05, 0.0})});
}

TEST(HybridController, CommandIsTheFeedbackMinusTheObserversEstimate) {
  const Twist2 u_m(0.3, 0.2);
  const Eigen::Vector2d D(1.0, 1.0);
  HarmonicObserver twin(slowHarmonic(), 3);  // fed by hand with the same innovations
  HybridController hybrid(std::make_unique<ConstantLaw>(u_m), twin, CompensationOptions{}, kT);
  Exosystem truth = slowHarmonic();
  Pose2 pose(0.5, -0.2, 0.4);
  ControlContext ctx;
  ctx.period = kT;
  double d_prev = 0.0, worst_cancel = 0.0, worst_innovation = 0.0;
  Pose2 pose_prev = pose;
  for (int k = 0; k < 1000; ++k) {
    ctx.k = k;
    ctx.t = k * kT;
    ctx.pose = pose;
    ControlDiagnostics diag;
    const Twist2 u = hybrid.compute(ctx, diag);
    // u = u_m - u_d with u_d = D d_hat(k), the estimate predicted by the update at k - 1.
    ASSERT_EQ(diag.u_feedback, u_m);
    ASSERT_NEAR((diag.u_feedforward - D * twin.estimate()).norm(), 0.0, 1e-15) << "k = " << k;
    ASSERT_NEAR((u - (u_m - D * twin.estimate())).norm(), 0.0, 1e-15) << "k = " << k;
    ASSERT_EQ(diag.d_hat, twin.estimate());
    if (k > 0) {
      // The innovation y(k-1) = p(k) - f(p(k-1), u(k-1)) of an Euler plant pushed by D d is
      // exactly B(theta) D d: T d (cos theta, sin theta, 1).
      const Eigen::Vector3d want =
          kT * d_prev * Eigen::Vector3d(std::cos(pose_prev(2)), std::sin(pose_prev(2)), 1.0);
      worst_innovation = std::max(worst_innovation, (diag.innovation - want).norm());
    }
    const double d = truth.output();
    // The disturbance pushes the applied velocities: u + D d.
    const Pose2 next = unicycleStep(pose, u + D * d, kT, Integration::kEuler);
    Eigen::Matrix<double, 3, 2> B;
    const Pose2 predicted = unicycleStep(pose, u, kT, Integration::kEuler, nullptr, &B);
    Eigen::Vector3d y = next - predicted;
    y(2) = wrapAngle(y(2));
    const Eigen::Vector3d BD = B * D;
    twin.update(y, BD);
    hybrid.observe(ctx, u, next, ReferenceSample{});
    if (k >= 500) worst_cancel = std::max(worst_cancel, (u + D * d - u_m).norm());
    d_prev = d;
    pose_prev = pose;
    pose = next;
    truth.step();
  }
  std::printf("hybrid: worst innovation error %.2e, worst |u + D d - u_m| after 10 s %.2e\n",
              worst_innovation, worst_cancel);
  EXPECT_LT(worst_innovation, 5e-15);  // measured 8.5e-16
  // After the transient the feed-forward cancels the disturbance: the robot moves with u_m. With
  // the sign reversed (u = u_m + u_d) this would be 2 |D d| ~ 0.14.
  EXPECT_LT(worst_cancel, 5e-9);  // measured 6.7e-10
}

TEST(HybridController, WithoutAnObserverItIsTheFeedbackLaw) {
  const Twist2 u_m(0.3, -0.1);
  HybridController hybrid(std::make_unique<ConstantLaw>(u_m), std::nullopt, CompensationOptions{},
                          kT);
  ControlContext ctx;
  ControlDiagnostics diag;
  EXPECT_EQ(hybrid.compute(ctx, diag), u_m);
  EXPECT_EQ(diag.u_feedforward, Twist2::Zero());
  EXPECT_EQ(diag.d_hat, 0.0);
  EXPECT_EQ(diag.harmonics, 0);
  EXPECT_EQ(hybrid.name(), "constant");
  HybridController with(std::make_unique<ConstantLaw>(u_m), HarmonicObserver(slowHarmonic(), 3),
                        CompensationOptions{}, kT);
  EXPECT_EQ(with.name(), "constant+do");
}

TEST(HybridController, RefusesTheErrorStateChannelInTheUnicycleModel) {
  CompensationOptions o;
  o.channel = DisturbanceChannel::kErrorState;
  try {
    HybridController h(std::make_unique<ConstantLaw>(Twist2::Zero()),
                       HarmonicObserver(slowHarmonic(), 3), o, kT);
    FAIL() << "nothing thrown";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("disturbance.channel = error_state"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace agtrack
