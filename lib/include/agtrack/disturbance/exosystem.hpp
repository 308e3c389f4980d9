#pragma once
// The disturbance exosystem of paper eq. 14: N decoupled 2x2 harmonic blocks
//   zeta_i(k+1) = Z_i zeta_i(k),   d(k) = sum_i M_i zeta_i(k).

#include <Eigen/Core>
#include <array>
#include <complex>
#include <vector>

namespace agtrack {

/// One harmonic of the disturbance (eq. 14): its transition Z_i, output row M_i and initial state.
struct HarmonicBlock {
  Eigen::Matrix2d Z = Eigen::Matrix2d::Identity();
  Eigen::RowVector2d M = Eigen::RowVector2d::Zero();
  Eigen::Vector2d zeta0 = Eigen::Vector2d::Zero();
};

/// The block sampled from continuous time: Z = exp(-decay T) * rotation(omega T), so the
/// harmonic oscillates at omega [rad/s] and its envelope decays at `decay_per_s` [1/s].
/// Throws std::invalid_argument for T <= 0 or non-finite values.
HarmonicBlock harmonicFromFrequency(double omega_radps, double decay_per_s, double T,
                                    const Eigen::RowVector2d& M, const Eigen::Vector2d& zeta0);

/// The six blocks of the paper's experiment (sec. 4.1), Z_i and M_i exactly as printed, all
/// started from `zeta0` (the paper does not give the initial states). At T = 0.02 s, Z_1 and Z_2
/// are (numerically) on the unit circle at about 1 and 2 rad/s; Z_3..Z_6 decay.
std::vector<HarmonicBlock> paperDisturbanceBlocks(const Eigen::Vector2d& zeta0);

/// Eigenvalues of a 2x2 block, in closed form (a complex pair is returned as (conj, +imag)).
std::array<std::complex<double>, 2> blockEigenvalues(const Eigen::Matrix2d& Z);

/// A 2x2 block in real Jordan form: Z = T (rho R(theta)) T^-1 with R the rotation by theta
/// (0 < theta < pi), for a block with a complex eigenvalue pair rho e^(+-i theta).
struct BlockRotation {
  bool oscillates = false;  ///< false for real eigenvalues (then rho, theta and T are unset)
  double rho = 0.0;
  double theta = 0.0;  ///< [rad per step]
  Eigen::Matrix2d T = Eigen::Matrix2d::Identity();
};
BlockRotation rotationForm(const Eigen::Matrix2d& Z);

/// Largest eigenvalue modulus of a 2x2 block. For a complex pair it is sqrt(det Z).
double spectralRadius(const Eigen::Matrix2d& Z);

/// Blocks whose spectral radius exceeds 1 by more than this grow without bound and are refused
/// unless allowed explicitly. The margin accepts the paper's rounded Z_1, Z_2 (radius 1 + 2e-8
/// and 1 + 3.2e-7).
constexpr double kSpectralRadiusTolerance = 1e-6;

/// The exosystem (eq. 14). An empty block list is a valid zero disturbance.
class Exosystem {
 public:
  /// Validates every block (finite entries; spectral radius <= 1 + kSpectralRadiusTolerance
  /// unless `allow_unstable`). Errors name the block, 1-based as in the paper.
  explicit Exosystem(std::vector<HarmonicBlock> blocks, bool allow_unstable = false);

  /// d(k) = M zeta(k).
  double output() const;
  /// M_i zeta_i(k), the i-th harmonic (0-based: block i + 1 of the paper).
  double harmonicOutput(int i) const;
  /// zeta(k) -> zeta(k+1). Does not allocate.
  void step();
  /// zeta <- the blocks' zeta0.
  void reset();

  /// The stacked state [zeta_1; ...; zeta_N] (2N).
  const Eigen::VectorXd& state() const { return zeta_; }
  /// Block-diagonal diag(Z_1, ..., Z_N) (2N x 2N).
  const Eigen::MatrixXd& Z() const { return Z_; }
  /// Stacked [M_1, ..., M_N] (1 x 2N).
  const Eigen::RowVectorXd& M() const { return M_; }
  /// State dimension 2N.
  int size() const { return static_cast<int>(zeta_.size()); }
  /// Number of harmonic blocks N.
  int numBlocks() const { return static_cast<int>(blocks_.size()); }
  const std::vector<HarmonicBlock>& blocks() const { return blocks_; }

 private:
  std::vector<HarmonicBlock> blocks_;
  Eigen::MatrixXd Z_;
  Eigen::RowVectorXd M_;
  Eigen::VectorXd zeta_;
};

}  // namespace agtrack
