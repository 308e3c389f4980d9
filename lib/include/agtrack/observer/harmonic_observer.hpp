#pragma once
// The multiple-harmonics disturbance observer (paper eqs. 15-19) in its filter form
// (design notes sec. 3 "Observer"): with the innovation y(k) (measured minus
// nominal one-step prediction, m outputs) and the disturbance input matrix H(k) (m x 1),
//   zeta_hat(k+1) = Z zeta_hat(k) + L(k) (y(k) - H(k) M zeta_hat(k)),   d_hat = M zeta_hat,
// so that e_zeta(k+1) = (Z - L(k) H(k) M) e_zeta(k) (eq. 19 with its sign). The paper says L(k)
// "is solved by the MPC" (erratum 6); here it comes from a Riccati recursion or pole placement.

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "agtrack/disturbance/exosystem.hpp"

namespace agtrack {

struct ObserverOptions {
  enum class Gain {
    kKalman,  ///< time-varying L(k) from the Riccati recursion; follows a changing H(k)
    kFixed,   ///< constant L by pole placement; assumes H is constant (designed at first use)
  };
  Gain gain = Gain::kKalman;
  /// Per-step standard deviation of the process noise w on every zeta entry (Q = s^2 I). It keeps
  /// the gain from vanishing on undamped harmonics and lets the filter follow model errors.
  double process_std = 1e-3;
  /// Standard deviation of the innovation noise on each output (R = s^2 I), in output units.
  double measurement_std = 1e-3;
  /// Prior standard deviation of every zeta entry (P(0) = s^2 I); zeta_hat(0) = 0.
  double initial_std = 1.0;
  /// kFixed: every eigenvalue lambda of Z is moved to pole_radius * lambda / |lambda| (also the
  /// faster-decaying ones: all error modes then decay like pole_radius^k). Gains grow steeply as
  /// the radius shrinks; a placement that rounding defeats is refused at construction.
  double pole_radius = 0.9;

  /// Throws std::invalid_argument naming the option ("observer.<key>"), its value and the rule.
  void validate() const;
};

/// Load-time check that the pair (Z, M) is observable, i.e. that the observer can separate the
/// harmonics: every M_i != 0, each block passes the PBH test rank([lambda I - Z_i; M_i]) = 2, and
/// no two blocks share an eigenvalue (a scalar output cannot tell two equal modes apart).
/// `T` > 0 only makes the messages quote rad/s instead of rad/step. Throws std::invalid_argument
/// naming the block(s), 1-based as in the paper. `tolerance` applies to eigenvalue distances and
/// to the PBH singular value (with M_i normalised).
void checkObservable(const Exosystem& model, double T = 0.0, double tolerance = 1e-6);

class HarmonicObserver {
 public:
  /// Copies Z and M from `model` (its state is not used: zeta_hat(0) = 0), validates `options`,
  /// runs checkObservable and, for kFixed, places the poles of Z - l M (the H-independent part).
  /// `output_dim` is m (2 for the polar model, 3 for the unicycle pose).
  HarmonicObserver(const Exosystem& model, int output_dim, ObserverOptions options = {});

  /// One observer step with innovation y(k) (m) and disturbance input matrix H(k) (m x 1). After
  /// the call, stateEstimate() is zeta_hat(k+1 | k) and estimate() predicts d(k+1): what the
  /// feed-forward needs at the next control period. Does not allocate, provided y and H are
  /// evaluated vectors (e.g. Eigen::Vector3d): an expression such as B * B_u passed to the Ref
  /// is evaluated into a heap temporary by Eigen.
  void update(const Eigen::Ref<const Eigen::VectorXd>& y,
              const Eigen::Ref<const Eigen::MatrixXd>& H);

  /// kFixed: designs the constant gain L = l (H'H)^-1 H' for this H now (otherwise done at the
  /// first update) and holds it. The design assumes H constant: for a later H2 the error
  /// dynamics are Z - s l M with s = (H'H)^-1 H' H2, i.e. the placed poles only while s = 1.
  /// Throws std::invalid_argument if H is zero or not finite.
  void designFixedGain(const Eigen::Ref<const Eigen::MatrixXd>& H);

  /// d_hat = M zeta_hat.
  double estimate() const { return M_.dot(zeta_hat_); }
  const Eigen::VectorXd& stateEstimate() const { return zeta_hat_; }
  /// M_i zeta_hat_i, the estimate of harmonic i (0-based).
  double harmonicEstimate(int i) const;
  /// Frobenius norm of the gain used by the last update.
  double gainNorm() const { return L_.norm(); }
  /// The gain L(k) used by the last update (2N x m).
  const Eigen::MatrixXd& gain() const { return L_; }
  /// The Riccati covariance P(k+1) (kKalman).
  const Eigen::MatrixXd& covariance() const { return P_; }
  /// zeta_hat <- 0 and P <- P(0). A fixed gain, once designed, is kept (H is assumed constant).
  void reset();

  int outputDim() const { return m_; }
  int size() const { return static_cast<int>(zeta_hat_.size()); }
  const ObserverOptions& options() const { return options_; }

 private:
  void checkH(const Eigen::Ref<const Eigen::MatrixXd>& H) const;
  void riccatiGain(const Eigen::Ref<const Eigen::MatrixXd>& H);

  ObserverOptions options_;
  int m_;
  int num_blocks_;
  Eigen::MatrixXd Z_;
  Eigen::RowVectorXd M_;
  Eigen::VectorXd zeta_hat_;
  Eigen::MatrixXd P_;
  Eigen::MatrixXd L_;
  Eigen::VectorXd fixed_l_;  // kFixed: single-output gain placing eig(Z - l M)
  bool fixed_designed_ = false;
  // Preallocated workspace of the per-step update (sized once in the constructor).
  Eigen::MatrixXd C_;    // H M, m x 2N
  Eigen::MatrixXd PCt_;  // P C', 2N x m
  Eigen::MatrixXd K_;    // Z P C', 2N x m
  Eigen::MatrixXd Lt_;   // S^-1 K', m x 2N
  Eigen::MatrixXd S_;    // C P C' + R, m x m
  Eigen::MatrixXd ZP_;   // Z P, 2N x 2N
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::VectorXd innovation_;
  Eigen::VectorXd next_;
};

}  // namespace agtrack
