// checkObservable (harmonic_observer.hpp): the PBH test for the block-diagonal exosystem.
// With a scalar output d = M zeta and block-diagonal Z, (Z, M) is observable iff every block is
// observable on its own and no eigenvalue is shared by two blocks (a shared eigenvalue has
// geometric multiplicity 2, which one output row cannot observe). Checking block by block lets
// the message name the culprit instead of reporting a rank deficiency of a 2N x 2N matrix.

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>
#include <stdexcept>
#include <string>

#include "agtrack/observer/harmonic_observer.hpp"

namespace agtrack {

namespace {

using Complex = std::complex<double>;

std::string formatEigenvalue(Complex lambda) {
  std::ostringstream s;
  s.precision(6);
  s << lambda.real();
  if (lambda.imag() != 0.0) s << " +- " << std::abs(lambda.imag()) << "i";
  return s.str();
}

// "frequency 1 rad/s and decay 0 1/s" with T, "angle 0.02 rad/step and modulus 1" without.
std::string describeMode(Complex lambda, double T) {
  std::ostringstream s;
  s.precision(6);
  const double angle = std::abs(std::arg(lambda));
  if (T > 0.0) {
    s << "frequency " << angle / T << " rad/s and decay " << -std::log(std::abs(lambda)) / T
      << " 1/s";
  } else {
    s << "angle " << angle << " rad/step and modulus " << std::abs(lambda);
  }
  s << " (eigenvalue " << formatEigenvalue(lambda) << ")";
  return s.str();
}

// PBH: rank([lambda I - Z_i; M_i]) = 2 for each eigenvalue of the block, M_i normalised so the
// tolerance does not depend on the disturbance amplitude.
void checkBlockPbh(const HarmonicBlock& b, int i, double T, double tolerance) {
  const Eigen::RowVector2d m = b.M / b.M.norm();
  for (const Complex lambda : blockEigenvalues(b.Z)) {
    Eigen::Matrix<Complex, 3, 2> A;
    A.topRows<2>() = lambda * Eigen::Matrix2cd::Identity() - b.Z.cast<Complex>();
    A.row(2) = m.cast<Complex>();
    const double sigma_min = Eigen::JacobiSVD<Eigen::Matrix<Complex, 3, 2>>(A).singularValues()(1);
    if (sigma_min < tolerance) {
      throw std::invalid_argument(
          "disturbance.block " + std::to_string(i + 1) + ": the mode with " +
          describeMode(lambda, T) +
          " does not reach d = M_i zeta_i (PBH rank test fails: M_i is orthogonal to its "
          "eigenvector, or Z_i is a multiple of the identity); the observer cannot estimate it");
    }
  }
}

void checkDistinctSpectra(const Exosystem& model, double T, double tolerance) {
  const auto& blocks = model.blocks();
  for (int i = 0; i < model.numBlocks(); ++i) {
    for (int j = i + 1; j < model.numBlocks(); ++j) {
      for (const Complex li : blockEigenvalues(blocks[i].Z)) {
        for (const Complex lj : blockEigenvalues(blocks[j].Z)) {
          if (std::abs(li - lj) < tolerance * std::max(1.0, std::abs(li))) {
            throw std::invalid_argument(
                "disturbance blocks " + std::to_string(i + 1) + " and " + std::to_string(j + 1) +
                " have the same " + describeMode(li, T) + ": the observer cannot separate them");
          }
        }
      }
    }
  }
}

}  // namespace

void checkObservable(const Exosystem& model, double T, double tolerance) {
  if (!(tolerance > 0.0)) {
    throw std::invalid_argument("checkObservable: tolerance = " + std::to_string(tolerance) +
                                " must be > 0");
  }
  const auto& blocks = model.blocks();
  for (int i = 0; i < model.numBlocks(); ++i) {
    if (blocks[i].M.isZero(0.0)) {
      throw std::invalid_argument("disturbance.block " + std::to_string(i + 1) +
                                  ": M = [0, 0], so the harmonic never reaches d and the "
                                  "observer cannot estimate it; give M a non-zero entry");
    }
    checkBlockPbh(blocks[i], i, T, tolerance);
  }
  checkDistinctSpectra(model, T, tolerance);
}

}  // namespace agtrack
