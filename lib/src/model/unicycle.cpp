#include "agtrack/model/unicycle.hpp"

#include <cmath>

namespace agtrack {

double wrapAngle(double angle) {
  double a = std::fmod(angle + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

namespace {

// Below this |w dt| the exact arc uses its Taylor expansion: sin(x)/x and (1-cos x)/x lose
// precision as x -> 0.
constexpr double kSmallTurn = 1e-6;

Pose2 eulerStep(const Pose2& x, const Twist2& u, double dt, Eigen::Matrix3d* A,
                Eigen::Matrix<double, 3, 2>* B) {
  const double c = std::cos(x(2)), s = std::sin(x(2));
  if (A) {
    *A << 1, 0, -u(0) * s * dt, 0, 1, u(0) * c * dt, 0, 0, 1;
  }
  if (B) {
    *B << c * dt, 0, s * dt, 0, 0, dt;
  }
  return {x(0) + u(0) * c * dt, x(1) + u(0) * s * dt, x(2) + u(1) * dt};
}

// Exact ZOH solution: x' = x + v dt [sinc-like terms]. Written with
// a = w dt, S = sin(a)/a, C = (1 - cos a)/a so that the small-turn limit is smooth.
Pose2 arcStep(const Pose2& x, const Twist2& u, double dt, Eigen::Matrix3d* A,
              Eigen::Matrix<double, 3, 2>* B) {
  const double v = u(0), w = u(1), th = x(2);
  const double a = w * dt;
  double S, C, dS, dC;  // and their derivatives with respect to a
  if (std::abs(a) < kSmallTurn) {
    S = 1.0 - a * a / 6.0;
    C = a / 2.0 - a * a * a / 24.0;
    dS = -a / 3.0;
    dC = 0.5 - a * a / 8.0;
  } else {
    S = std::sin(a) / a;
    C = (1.0 - std::cos(a)) / a;
    dS = (std::cos(a) - S) / a;
    dC = (std::sin(a) - C) / a;
  }
  const double c = std::cos(th), s = std::sin(th);
  // Displacement in the start frame is v dt (S, C); rotate by theta.
  const double lx = v * dt * S, ly = v * dt * C;
  const Pose2 next{x(0) + c * lx - s * ly, x(1) + s * lx + c * ly, th + a};
  if (A) {
    *A << 1, 0, -s * lx - c * ly, 0, 1, c * lx - s * ly, 0, 0, 1;
  }
  if (B) {
    const double dlx_dw = v * dt * dS * dt, dly_dw = v * dt * dC * dt;
    *B << dt * (c * S - s * C), c * dlx_dw - s * dly_dw, dt * (s * S + c * C),
        s * dlx_dw + c * dly_dw, 0, dt;
  }
  return next;
}

}  // namespace

Pose2 unicycleStep(const Pose2& x, const Twist2& u, double dt, Integration method,
                   Eigen::Matrix3d* A, Eigen::Matrix<double, 3, 2>* B) {
  return method == Integration::kEuler ? eulerStep(x, u, dt, A, B) : arcStep(x, u, dt, A, B);
}

}  // namespace agtrack
