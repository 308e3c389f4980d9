#include "agtrack/disturbance/exosystem.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace agtrack {

namespace {

std::string blockName(int i) { return "disturbance.block " + std::to_string(i + 1); }

bool allFinite(const HarmonicBlock& b) {
  return b.Z.allFinite() && b.M.allFinite() && b.zeta0.allFinite();
}

void validateBlock(const HarmonicBlock& b, int i, bool allow_unstable) {
  if (!allFinite(b)) {
    throw std::invalid_argument(blockName(i) + ": Z, M and zeta0 must be finite");
  }
  const double radius = spectralRadius(b.Z);
  if (!allow_unstable && radius > 1.0 + kSpectralRadiusTolerance) {
    std::ostringstream msg;
    msg.precision(10);
    msg << blockName(i) << ": spectral radius " << radius
        << " > 1 (grows without bound); set allow_unstable = true to accept";
    throw std::invalid_argument(msg.str());
  }
}

}  // namespace

HarmonicBlock harmonicFromFrequency(double omega_radps, double decay_per_s, double T,
                                    const Eigen::RowVector2d& M, const Eigen::Vector2d& zeta0) {
  if (!(T > 0.0) || !std::isfinite(T)) {
    throw std::invalid_argument("harmonicFromFrequency: sample period T = " + std::to_string(T) +
                                " must be finite and > 0");
  }
  if (!std::isfinite(omega_radps) || !std::isfinite(decay_per_s)) {
    throw std::invalid_argument("harmonicFromFrequency: omega and decay must be finite");
  }
  // Exact sampling of the continuous oscillator zeta' = [-decay, -omega; omega, -decay] zeta.
  const double scale = std::exp(-decay_per_s * T);
  const double c = std::cos(omega_radps * T), s = std::sin(omega_radps * T);
  HarmonicBlock b;
  b.Z << scale * c, -scale * s, scale * s, scale * c;
  b.M = M;
  b.zeta0 = zeta0;
  return b;
}

std::vector<HarmonicBlock> paperDisturbanceBlocks(const Eigen::Vector2d& zeta0) {
  // Sec. 4.1, exactly as printed: Z_i = [a, -b; b, a], M_i.
  const double a[6] = {0.9998, 0.9992, 0.98, 0.92, 0.88, 0.82};
  const double b[6] = {0.02, 0.04, 0.08, 0.12, 0.16, 0.24};
  const double m[6][2] = {{0.2, 0.2}, {0.8, 0.8}, {1.0, 1.0}, {1.2, 1.2}, {1.6, 0.6}, {0.4, 0.4}};
  std::vector<HarmonicBlock> blocks(6);
  for (int i = 0; i < 6; ++i) {
    blocks[i].Z << a[i], -b[i], b[i], a[i];
    blocks[i].M << m[i][0], m[i][1];
    blocks[i].zeta0 = zeta0;
  }
  return blocks;
}

std::array<std::complex<double>, 2> blockEigenvalues(const Eigen::Matrix2d& Z) {
  const double half_trace = 0.5 * (Z(0, 0) + Z(1, 1));
  // disc = ((a - d) / 2)^2 + b c avoids the cancellation of tr^2 / 4 - det.
  const double half_diff = 0.5 * (Z(0, 0) - Z(1, 1));
  const double disc = half_diff * half_diff + Z(0, 1) * Z(1, 0);
  if (disc >= 0.0) {
    const double r = std::sqrt(disc);
    return {std::complex<double>(half_trace - r, 0.0), std::complex<double>(half_trace + r, 0.0)};
  }
  const double im = std::sqrt(-disc);
  return {std::complex<double>(half_trace, -im), std::complex<double>(half_trace, im)};
}

BlockRotation rotationForm(const Eigen::Matrix2d& Z) {
  BlockRotation r;
  const auto lambda = blockEigenvalues(Z);
  const double a = lambda[1].real(), b = lambda[1].imag();
  if (!(b > 0.0)) return r;
  // With the eigenvalue a + i b and its eigenvector vr + i vi, T = [vr, -vi] gives
  // T^-1 Z T = [a -b; b a]. A complex pair needs Z01 Z10 < 0, so Z01 != 0 and
  // v = [Z01, lambda - Z00] (from the first row of Z - lambda I) is an eigenvector.
  r.oscillates = true;
  r.rho = std::hypot(a, b);
  r.theta = std::atan2(b, a);
  r.T << Z(0, 1), 0.0, a - Z(0, 0), -b;
  return r;
}

double spectralRadius(const Eigen::Matrix2d& Z) {
  const auto lambda = blockEigenvalues(Z);
  return std::max(std::abs(lambda[0]), std::abs(lambda[1]));
}

Exosystem::Exosystem(std::vector<HarmonicBlock> blocks, bool allow_unstable)
    : blocks_(std::move(blocks)) {
  const int n = 2 * static_cast<int>(blocks_.size());
  Z_ = Eigen::MatrixXd::Zero(n, n);
  M_ = Eigen::RowVectorXd::Zero(n);
  zeta_ = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < numBlocks(); ++i) {
    validateBlock(blocks_[i], i, allow_unstable);
    Z_.block<2, 2>(2 * i, 2 * i) = blocks_[i].Z;
    M_.segment<2>(2 * i) = blocks_[i].M;
  }
  reset();
}

double Exosystem::output() const { return M_.dot(zeta_); }

double Exosystem::harmonicOutput(int i) const {
  if (i < 0 || i >= numBlocks()) {
    throw std::out_of_range("Exosystem::harmonicOutput: block index " + std::to_string(i) +
                            " not in [0, " + std::to_string(numBlocks()) + ")");
  }
  return blocks_[i].M.dot(zeta_.segment<2>(2 * i));
}

void Exosystem::step() {
  // Block by block: O(N) instead of the dense 2N x 2N product, and no temporaries on the heap.
  for (int i = 0; i < numBlocks(); ++i) {
    const Eigen::Vector2d next = blocks_[i].Z * zeta_.segment<2>(2 * i);
    zeta_.segment<2>(2 * i) = next;
  }
}

void Exosystem::reset() {
  for (int i = 0; i < numBlocks(); ++i) zeta_.segment<2>(2 * i) = blocks_[i].zeta0;
}

}  // namespace agtrack
