#pragma once
// Private: single-output pole placement for the block-diagonal exosystem (fixed-gain observer).

#include <Eigen/Core>

#include "agtrack/disturbance/exosystem.hpp"

namespace agtrack {

/// Largest accepted distance of a placed pole's modulus from the requested radius.
constexpr double kPolePlacementTolerance = 1e-4;

/// Returns l (2N) such that every eigenvalue lambda of Z is moved to radius * lambda / |lambda|
/// in Z - l M. Works in modal coordinates (Z = V diag(lambda) V^-1, c = M V), where the gain is
/// explicit: g_j = prod_k (lambda_j - mu_k) / (c_j prod_{k != j} (lambda_j - lambda_k)). Unlike
/// Ackermann's formula it never forms the 2N-step observability matrix, whose condition number
/// is astronomical for harmonics close together on the unit circle (the paper's Z_1, Z_2).
/// Requires an observable pair (checkObservable) and diagonalisable blocks, and verifies the
/// result (eigenvalues of Z - l M within kPolePlacementTolerance of the radius); throws
/// std::invalid_argument otherwise.
Eigen::VectorXd placeObserverPoles(const Exosystem& model, double radius);

}  // namespace agtrack
