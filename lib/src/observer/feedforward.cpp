#include "agtrack/observer/feedforward.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "agtrack/model/polar.hpp"

namespace agtrack {

Twist2 velocityFeedforward(const Eigen::Vector2d& B_u, double d_hat) { return B_u * d_hat; }

PolarFeedforward polarFeedforward(double alpha, double T, const Eigen::Vector2d& delta_hat,
                                  double min_abs_cos) {
  if (!(T > 0.0) || !std::isfinite(T)) {
    throw std::invalid_argument("polarFeedforward: sample period T = " + std::to_string(T) +
                                " must be finite and > 0");
  }
  // min_abs_cos = 0 would let cos(alpha) = 0 through to the division.
  if (!(min_abs_cos > 0.0 && min_abs_cos <= 1.0)) {
    throw std::invalid_argument("polarFeedforward: min_abs_cos = " + std::to_string(min_abs_cos) +
                                " must be in (0, 1]");
  }
  const Eigen::Matrix2d G = polarInputMatrix(alpha, T);
  PolarFeedforward out;
  // G is diagonal, so G^-1 delta_hat is two scalar divisions; the e row is G(0,0) = -T cos(alpha).
  out.u_d(1) = delta_hat(1) / G(1, 1);
  if (std::abs(std::cos(alpha)) < min_abs_cos) {
    out.guarded = true;
    out.u_d(0) = 0.0;
  } else {
    out.u_d(0) = delta_hat(0) / G(0, 0);
  }
  return out;
}

}  // namespace agtrack
