#include "observer/pole_placement.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace agtrack {

namespace {

using Complex = std::complex<double>;

// Right eigenvector of a 2x2 block for eigenvalue lambda: a non-zero row r of (Z - lambda I)
// gives v = [r1, -r0]; the larger row is used for accuracy.
Eigen::Vector2cd blockEigenvector(const Eigen::Matrix2d& Z, Complex lambda) {
  const Eigen::Matrix2cd A = Z.cast<Complex>() - lambda * Eigen::Matrix2cd::Identity();
  const int r = A.row(0).norm() >= A.row(1).norm() ? 0 : 1;
  Eigen::Vector2cd v(A(r, 1), -A(r, 0));
  if (v.norm() == 0.0) return Eigen::Vector2cd(1.0, 0.0);  // Z = lambda I: any vector
  return v / v.norm();
}

struct Modes {
  std::vector<Complex> lambda;
  std::vector<Complex> c;  // M v_j
  Eigen::MatrixXcd V;      // eigenvectors, block diagonal
};

Modes modalForm(const Exosystem& model) {
  const int n = model.size();
  Modes modes;
  modes.V = Eigen::MatrixXcd::Zero(n, n);
  for (int i = 0; i < model.numBlocks(); ++i) {
    const HarmonicBlock& b = model.blocks()[i];
    const auto lambdas = blockEigenvalues(b.Z);
    Eigen::Matrix2cd Vi;
    for (int j = 0; j < 2; ++j) Vi.col(j) = blockEigenvector(b.Z, lambdas[j]);
    // Parallel eigenvectors = a Jordan block: no modal form, the explicit formula does not apply.
    if (std::abs(Vi.determinant()) < 1e-8) {
      throw std::invalid_argument("disturbance.block " + std::to_string(i + 1) +
                                  ": Z is not diagonalisable (repeated eigenvalue), which the "
                                  "fixed-gain design needs; use observer.gain = kalman");
    }
    modes.V.block<2, 2>(2 * i, 2 * i) = Vi;
    for (int j = 0; j < 2; ++j) {
      modes.lambda.push_back(lambdas[j]);
      modes.c.push_back((b.M.cast<Complex>() * Vi.col(j))(0));
    }
  }
  return modes;
}

Complex targetPole(Complex lambda, double radius) {
  const double mod = std::abs(lambda);
  return mod > 0.0 ? radius * lambda / mod : Complex(radius, 0.0);
}

// Many harmonics close together on the unit circle need huge gains to move all poles inward
// (paper blocks: |l| ~ 9e3 at r = 0.8, ~ 1e8 at r = 0.5); Z - l M is then so non-normal that the
// poles are not where they were asked to be, and the observer would be hypersensitive to any
// model error. Refuse instead of delivering a gain that does not do what the options say.
void verifyPlacement(const Exosystem& model, const Eigen::VectorXd& l, double radius) {
  if (model.size() == 0) return;
  const Eigen::MatrixXd closed = model.Z() - l * model.M();
  const Eigen::VectorXcd poles = closed.eigenvalues();
  const double miss = (poles.cwiseAbs().array() - radius).abs().maxCoeff();
  if (!(miss <= kPolePlacementTolerance)) {
    std::ostringstream msg;
    msg << "observer.pole_radius = " << radius << ": placing the " << model.size()
        << " poles needs a gain of norm " << l.norm() << " and misses the radius by " << miss
        << " (> " << kPolePlacementTolerance
        << "): numerically unreliable; use a pole_radius closer to 1 or observer.gain = kalman";
    throw std::invalid_argument(msg.str());
  }
}

}  // namespace

Eigen::VectorXd placeObserverPoles(const Exosystem& model, double radius) {
  const Modes modes = modalForm(model);
  const int n = model.size();
  Eigen::VectorXcd g(n);
  for (int j = 0; j < n; ++j) {
    const Complex lj = modes.lambda[j];
    // Product of ratios rather than ratio of products: neither factor under- nor overflows.
    Complex gj = (lj - targetPole(lj, radius)) / modes.c[j];
    for (int k = 0; k < n; ++k) {
      if (k != j) gj *= (lj - targetPole(modes.lambda[k], radius)) / (lj - modes.lambda[k]);
    }
    g(j) = gj;
  }
  const Eigen::VectorXcd l = modes.V * g;
  // Conjugate modes carry conjugate gains, so l is real up to rounding; anything else means the
  // modal form was not trustworthy.
  if (l.imag().norm() > 1e-6 * std::max(1.0, l.real().norm())) {
    throw std::invalid_argument(
        "observer: fixed-gain pole placement is ill-conditioned for this "
        "disturbance model (imaginary residue " +
        std::to_string(l.imag().norm()) + "); use observer.gain = kalman");
  }
  verifyPlacement(model, l.real(), radius);
  return l.real();
}

}  // namespace agtrack
